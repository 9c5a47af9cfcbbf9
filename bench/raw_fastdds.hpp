#pragma once
/// @file
/// @brief The Fast DDS ends of the raw ping-pong (raw_pingpong.hpp); built when ROW_WITH_FASTDDS is on.

#include <memory>
#include <string>

#include "bench/raw_pingpong.hpp"

namespace row::bench {

/// config/fastdds-loopback.xml, embedded at build time: the raw participants use the project's profile.
extern const char* const fastdds_loopback_xml;

/// @return the pinger on `domain`, or null with `error` saying which entity Fast DDS did not create.
std::unique_ptr<RawPinger> make_fastdds_pinger(int domain, std::string& error);
/// @return the echo on `domain`, or null with `error` saying which entity Fast DDS did not create.
std::unique_ptr<RawEcho> make_fastdds_echo(int domain, std::string& error);

}  // namespace row::bench
