#pragma once
/// @file
/// @brief The one place where Fast DDS return codes become the project's transport Status.

#include <fastrtps/types/TypesBase.h>

#include "row/transport/status.hpp"

namespace row::transport::fastdds {

/// @brief Converts a Fast DDS return code.
/// @return ok for RETCODE_OK; invalid_argument for BAD_PARAMETER and INCONSISTENT_POLICY (a bad value or config);
///         not_supported for UNSUPPORTED; unavailable for OUT_OF_RESOURCES (for example the instance limit is
///         reached); timeout for TIMEOUT; vendor_error for every other code. Thread-safe, does not allocate.
Status to_status(const eprosima::fastrtps::types::ReturnCode_t& code) noexcept;

}  // namespace row::transport::fastdds
