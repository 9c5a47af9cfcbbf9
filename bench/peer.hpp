#pragma once
/// @file
/// @brief The child processes of `row bench` (hidden `row bench peer`): a vehicle that publishes its state, a
/// vehicle that also answers merge requests, and the raw echo.
///
/// Roles:
///  - `state`: opens a Transport like a vehicle process (every topic subscribed), publishes its VehicleState at
///    `rate_hz` stamped with CLOCK_MONOTONIC, and tracks its neighbours: when it first held a state of every one of
///    `neighbours` others, and, at each of its own steps after that, the age of the newest state of each neighbour.
///  - `responder`: the same, and answers every MergeRequest addressed to it with a ResponderEndpoint (a rational
///    policy, the one `row vehicle` uses) as soon as it is drained, not at the next step.
///  - `echo`: the raw ping-pong's echo (raw_pingpong.hpp), no Transport.
/// Each ends at `stop` or after `limit`; `state`/`responder` then write a report (peer_report.hpp) to `report_path`
/// when one is given, and, the moment they have heard every neighbour, an empty-ish marker `report_path.heard`
/// (its CLOCK_MONOTONIC instant) that the scale benchmark polls for.

#include <atomic>
#include <cstdint>
#include <string>

namespace row::bench {

struct PeerOptions {
  std::string role = "state";  ///< state, responder, echo
  std::string vendor = "cyclonedds";
  int domain = 170;
  std::string id = "bg0";         ///< the vehicle id (1..31 of [A-Za-z0-9_-])
  double rate_hz = 20.0;          ///< state publications per second
  double limit_s = 120.0;         ///< the process ends by itself after this
  double position_m = 0.0;        ///< where the vehicle stands on the road (20 m/s, it does not move)
  int lane = 1;                   ///< its lane
  double segment_length_m = 0.0;  ///< BackendConfig::segment_length_m: road-segment partitions; 0 off
  std::int64_t neighbours = 0;    ///< how many other vehicles it must hear (discovery ends when it has them all)
  std::string report_path;        ///< where the report goes; empty: none
};

/// @brief Runs one peer until `stop` is set or the limit passes.
/// @return 0 ok; 2 the transport (or the raw endpoint) could not be opened, or the report not written.
int run_peer(const PeerOptions& options, const std::atomic<bool>& stop);

}  // namespace row::bench
