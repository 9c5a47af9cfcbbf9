#include "cyclonedds/status_mapping.hpp"

namespace row::transport::cyclonedds {

Status to_status(dds_return_t rc) noexcept {
  if (rc >= 0) {
    return Status::ok;  // DDS_RETCODE_OK, an entity handle or a sample count
  }
  switch (rc) {
    case DDS_RETCODE_BAD_PARAMETER:
    case DDS_RETCODE_INCONSISTENT_POLICY:
    case DDS_RETCODE_IMMUTABLE_POLICY: return Status::invalid_argument;
    case DDS_RETCODE_UNSUPPORTED: return Status::not_supported;
    case DDS_RETCODE_OUT_OF_RESOURCES:
    case DDS_RETCODE_NOT_ALLOWED_BY_SECURITY:
    case DDS_RETCODE_NO_NETWORK:
    case DDS_RETCODE_HOST_NOT_FOUND:
    case DDS_RETCODE_NO_CONNECTION: return Status::unavailable;
    case DDS_RETCODE_TIMEOUT: return Status::timeout;
    default:
      // ERROR, PRECONDITION_NOT_MET, NOT_ENABLED, ALREADY_DELETED, NO_DATA, ILLEGAL_OPERATION, TRY_AGAIN, ...
      return Status::vendor_error;
  }
}

Error to_error(dds_return_t rc, const std::string& what) {
  return Error{to_status(rc), what + ": " + dds_strretcode(rc)};
}

}  // namespace row::transport::cyclonedds
