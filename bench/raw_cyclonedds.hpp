#pragma once
/// @file
/// @brief The Cyclone DDS ends of the raw ping-pong (raw_pingpong.hpp); built when ROW_WITH_CYCLONEDDS is on.

#include <memory>
#include <string>

#include "bench/raw_pingpong.hpp"

namespace row::bench {

/// config/cyclonedds-loopback.xml, embedded at build time: the raw participants bind where the project's do.
extern const char* const cyclonedds_loopback_xml;

/// @return the pinger on `domain`, or null with `error` naming the failed Cyclone call.
std::unique_ptr<RawPinger> make_cyclonedds_pinger(int domain, std::string& error);
/// @return the echo on `domain`, or null with `error` naming the failed Cyclone call.
std::unique_ptr<RawEcho> make_cyclonedds_echo(int domain, std::string& error);

}  // namespace row::bench
