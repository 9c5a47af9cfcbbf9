#pragma once
/// @file
/// @brief The checks of a BackendConfig that every DDS adapter makes before it creates a participant, written once
/// (as ROS 2's rmw_dds_common holds what its DDS adapters share).

#include <cstdint>
#include <optional>
#include <string_view>

#include "row/transport/backend.hpp"

namespace row::transport {

/// The largest domain id whose RTPS ports (7400 + 250 * id + offsets) still fit in 16 bits.
inline constexpr int max_domain_id = 232;
/// The largest max_instances: max_instances * history depth stays far inside the int32 the vendors count in.
inline constexpr std::int32_t max_instances_limit = 1 << 20;

/// @return Error{invalid_argument, "<vendor>: ..."} naming the first field of `config` a DDS adapter cannot use:
///         domain_id outside 0..max_domain_id, max_instances outside 1..max_instances_limit, a liveliness lease
///         that is not positive, a subscription that names no topic; nothing when it is usable. Allocates on error.
std::optional<Error> check_config(const BackendConfig& config, std::string_view vendor);

}  // namespace row::transport
