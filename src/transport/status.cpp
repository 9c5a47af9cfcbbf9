#include "row/transport/status.hpp"

namespace row::transport {

const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::invalid_argument: return "invalid_argument";
    case Status::not_supported: return "not_supported";
    case Status::unavailable: return "unavailable";
    case Status::timeout: return "timeout";
    case Status::vendor_error: return "vendor_error";
  }
  return "unknown";
}

}  // namespace row::transport
