#pragma once
/// @file
/// @brief What a `state` peer reports when it ends: when it had heard every neighbour, and the ages of the newest
/// neighbour states it held at its own steps (a histogram in bins of age_bin_us). One JSON object per file.

#include <cstdint>
#include <optional>
#include <string>

#include "bench/histogram.hpp"

namespace row::bench {

/// Width and number of the state-age bins: 0.1 ms up to 5 s.
inline constexpr std::int64_t age_bin_us = 100;
inline constexpr std::int64_t age_bins = 50000;

struct PeerReport {
  std::string id;
  std::int64_t neighbours_heard = 0;         ///< distinct other vehicles whose state it received
  std::optional<std::int64_t> all_heard_ns;  ///< CLOCK_MONOTONIC when it held every neighbour's state
  Histogram ages{age_bin_us, age_bins};      ///< state ages after all_heard_ns, one per neighbour per step
  std::uint64_t refused = 0;                 ///< samples the transport refused (should stay 0)
};

/// @return `report` as one JSON object.
std::string to_json(const PeerReport& report);
/// @return the report in `text`, or nullopt when it is not one.
std::optional<PeerReport> parse_peer_report(const std::string& text);

}  // namespace row::bench
