#include "row/transport/backend_factory.hpp"

#include <string>
#include <utility>

#ifdef ROW_HAVE_CYCLONEDDS
#include "cyclonedds/cyclonedds_backend.hpp"
#endif
#ifdef ROW_HAVE_FASTDDS
#include "fastdds/fastdds_backend.hpp"
#endif

namespace row::transport {

BackendOrError make_backend(std::string_view vendor, const BackendConfig& config, std::shared_ptr<IncomingQueue> queue,
                            std::shared_ptr<InprocBus> bus) {
  if (!queue) return Error{Status::invalid_argument, "make_backend: no incoming queue"};
  if (vendor == "inproc") {
    if (!bus) return Error{Status::invalid_argument, "make_backend: the inproc backend needs a bus"};
    return std::make_unique<InprocBackend>(config, std::move(queue), std::move(bus));
  }
  if (vendor == "cyclonedds") {
#ifdef ROW_HAVE_CYCLONEDDS
    return cyclonedds::make_backend(config, std::move(queue));
#else
    return Error{Status::not_supported, "cyclonedds: not built in (configure with -DROW_WITH_CYCLONEDDS=ON)"};
#endif
  }
  if (vendor == "fastdds") {
#ifdef ROW_HAVE_FASTDDS
    return fastdds::make_backend(config, std::move(queue));
#else
    return Error{Status::not_supported, "fastdds: not built in (configure with -DROW_WITH_FASTDDS=ON)"};
#endif
  }
  return Error{Status::invalid_argument,
               "unknown vendor '" + std::string(vendor) + "' (use inproc, cyclonedds or fastdds)"};
}

std::vector<std::string_view> available_vendors() {
  std::vector<std::string_view> v{"inproc"};
#ifdef ROW_HAVE_CYCLONEDDS
  v.push_back("cyclonedds");
#endif
#ifdef ROW_HAVE_FASTDDS
  v.push_back("fastdds");
#endif
  return v;
}

}  // namespace row::transport
