#include "row/transport/backend_factory.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>

#include "row/io/input_file.hpp"

#include "row/protocol/validation.hpp"

#ifdef ROW_HAVE_CYCLONEDDS
#include "cyclonedds/cyclonedds_backend.hpp"
#endif
#ifdef ROW_HAVE_FASTDDS
#include "fastdds/fastdds_backend.hpp"
#endif

namespace row::transport {
namespace {

/// @brief Checks the vendor-neutral parts of the partition and security settings, and makes the security file
/// paths absolute (the vendors read them as file: URIs, possibly from another working directory).
/// @return the config to hand to the adapter, or Error{invalid_argument} naming what is wrong.
std::variant<BackendConfig, Error> checked(std::string_view vendor, const BackendConfig& config) {
  BackendConfig c = config;
  // A partition is a vehicle id: no DDS wildcard characters, nothing a permissions file could read as a pattern.
  if (!c.partition.empty() && !valid_vehicle_id(c.partition)) {
    return Error{Status::invalid_argument, "make_backend: partition '" + c.partition + "' is not a vehicle id"};
  }
  if (!c.security.enabled()) return c;
  if (vendor == "inproc") return Error{Status::not_supported, "make_backend: the inproc backend has no DDS Security"};
  SecurityFiles& f = c.security;
  const std::pair<const char*, std::string*> files[] = {
      {"identity_ca", &f.identity_ca}, {"identity_certificate", &f.identity_certificate},
      {"private_key", &f.private_key}, {"permissions_ca", &f.permissions_ca},
      {"governance", &f.governance},   {"permissions", &f.permissions}};
  for (const auto& [name, path] : files) {
    if (path->empty()) return Error{Status::invalid_argument, std::string{"security: no "} + name + " file"};
    std::error_code ec;
    const auto absolute = std::filesystem::absolute(*path, ec);
    if (ec) {
      return Error{Status::invalid_argument,
                   std::string{"security: cannot read the "} + name + " file '" + *path + "'"};
    }
    // The vendor's security plugins open the file themselves: refuse a FIFO, a device or a huge file first.
    auto checked = io::open_input(absolute.string(), io::max_security_file_bytes);
    if (auto* e = std::get_if<io::InputError>(&checked)) {
      return Error{Status::invalid_argument,
                   std::string{"security: cannot read the "} + name + " file '" + *path + "': " + e->reason};
    }
    *path = absolute.string();
  }
  return c;
}

}  // namespace

BackendOrError make_backend(std::string_view vendor, const BackendConfig& given, std::shared_ptr<IncomingQueue> queue,
                            std::shared_ptr<InprocBus> bus) {
  if (!queue) return Error{Status::invalid_argument, "make_backend: no incoming queue"};
  auto made = checked(vendor, given);
  if (auto* error = std::get_if<Error>(&made)) return std::move(*error);
  const BackendConfig& config = std::get<BackendConfig>(made);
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
