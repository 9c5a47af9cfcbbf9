#include "bench/raw_pingpong.hpp"

#if ROW_HAVE_CYCLONEDDS
#include "bench/raw_cyclonedds.hpp"
#endif
#if ROW_HAVE_FASTDDS
#include "bench/raw_fastdds.hpp"
#endif

namespace row::bench {

std::unique_ptr<RawPinger> make_raw_pinger(std::string_view vendor, int domain, std::string& error) {
#if ROW_HAVE_CYCLONEDDS
  if (vendor == "cyclonedds") return make_cyclonedds_pinger(domain, error);
#endif
#if ROW_HAVE_FASTDDS
  if (vendor == "fastdds") return make_fastdds_pinger(domain, error);
#endif
  error = "raw ping-pong: vendor '" + std::string{vendor} + "' is not built in (cyclonedds, fastdds)";
  return nullptr;
}

std::unique_ptr<RawEcho> make_raw_echo(std::string_view vendor, int domain, std::string& error) {
#if ROW_HAVE_CYCLONEDDS
  if (vendor == "cyclonedds") return make_cyclonedds_echo(domain, error);
#endif
#if ROW_HAVE_FASTDDS
  if (vendor == "fastdds") return make_fastdds_echo(domain, error);
#endif
  error = "raw ping-pong: vendor '" + std::string{vendor} + "' is not built in (cyclonedds, fastdds)";
  return nullptr;
}

}  // namespace row::bench
