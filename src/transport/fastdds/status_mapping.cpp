#include "status_mapping.hpp"

namespace row::transport::fastdds {

Status to_status(const eprosima::fastrtps::types::ReturnCode_t& code) noexcept {
  using Code = eprosima::fastrtps::types::ReturnCode_t;
  switch (code()) {
    case Code::RETCODE_OK: return Status::ok;
    case Code::RETCODE_BAD_PARAMETER:
    case Code::RETCODE_INCONSISTENT_POLICY: return Status::invalid_argument;
    case Code::RETCODE_UNSUPPORTED: return Status::not_supported;
    case Code::RETCODE_OUT_OF_RESOURCES: return Status::unavailable;
    case Code::RETCODE_TIMEOUT: return Status::timeout;
    case Code::RETCODE_ERROR:
    case Code::RETCODE_PRECONDITION_NOT_MET:
    case Code::RETCODE_NOT_ENABLED:
    case Code::RETCODE_IMMUTABLE_POLICY:
    case Code::RETCODE_ALREADY_DELETED:
    case Code::RETCODE_NO_DATA:
    case Code::RETCODE_ILLEGAL_OPERATION:
    case Code::RETCODE_NOT_ALLOWED_BY_SECURITY:
    default: return Status::vendor_error;
  }
}

}  // namespace row::transport::fastdds
