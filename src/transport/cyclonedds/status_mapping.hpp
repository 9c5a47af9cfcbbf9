#pragma once
/// @file
/// @brief The one place where Cyclone DDS return codes become the project's Status (STYLE.md: "each adapter converts
/// vendor errors to the project's own result codes in one place").

#include <dds/dds.h>

#include <string>

#include "row/transport/status.hpp"

namespace row::transport::cyclonedds {

/// @brief Maps a Cyclone return code, or an entity handle / sample count (>= 0), to a Status.
/// @return ok for rc >= 0; invalid_argument (BAD_PARAMETER, INCONSISTENT_POLICY, IMMUTABLE_POLICY); not_supported
///         (UNSUPPORTED); unavailable (OUT_OF_RESOURCES, NOT_ALLOWED_BY_SECURITY, NO_NETWORK, HOST_NOT_FOUND,
///         NO_CONNECTION); timeout (TIMEOUT); vendor_error for every other code. Never allocates; thread-safe.
Status to_status(dds_return_t rc) noexcept;

/// @brief Builds the Error a factory returns when a Cyclone call failed.
/// @return Error{to_status(rc), "<what>: <Cyclone's text for rc>"}. Allocates; thread-safe.
Error to_error(dds_return_t rc, const std::string& what);

}  // namespace row::transport::cyclonedds
