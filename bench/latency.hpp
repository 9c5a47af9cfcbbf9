#pragma once
/// @file
/// @brief `row bench latency`: the negotiation round trip through the project's real path against a raw ping-pong
/// of the same vendor, measured in the same run, under the same background of vehicle processes.
///
/// Processes (all on this host, loopback): this one is V_ego, a vehicle with a Transport on `domain` that asks with
/// a RequesterSession; one `row bench peer --role=responder` is V_f2 (a Transport, a ResponderEndpoint with the
/// rational policy; validation on both sides); `background` peers `--role=state` publish their state at 20 Hz on
/// the same domain, and V_ego and V_f2 read them as vehicles do. The raw pair is this process's RawPinger and a
/// `--role=echo` peer, on `domain + 1` (a domain of their own: a raw participant must not share a Cyclone domain
/// with the adapter's, and has no state topics to read). Samples alternate, one raw, one negotiation, so that both
/// see the same load; each round trip is CLOCK_MONOTONIC from just before the write to just after the reply was
/// read (the negotiation: the session ended `consented` or `rejected`). Each answer carries the instant its writer
/// stamped it (MergeResponse::sent_at; the raw echo's reply likewise), so every round trip splits into a request leg
/// (write -> the answer is written: the responder's receive path and decision) and a response leg (-> read back).
///
/// @code
///   row::bench::LatencyOptions o;
///   o.vendor = "cyclonedds";
///   auto r = row::bench::run_latency(o, launcher, stop);
/// @endcode

#include <atomic>
#include <string>
#include <variant>
#include <vector>

#include "bench/launcher.hpp"

namespace row::bench {

struct LatencyOptions {
  std::string vendor = "cyclonedds";
  int samples = 1000;      ///< round trips of each kind
  int background = 20;     ///< vehicle processes publishing state at 20 Hz meanwhile
  int domain = 170;        ///< the negotiation's domain; the raw pair uses domain + 1
  double limit_s = 300.0;  ///< the whole run ends after this, whatever is measured by then
};

/// The answered round trips of one kind, in microseconds; each vector ascending on its own.
struct RoundTrips {
  std::vector<double> total_us;
  std::vector<double> request_leg_us;   ///< write of the request -> write of the answer
  std::vector<double> response_leg_us;  ///< write of the answer -> read back
  void add(double total, double request_leg);
  void sort();
};

struct LatencyResult {
  std::string vendor;
  int background = 0;
  RoundTrips raw;
  RoundTrips negotiation;
  int raw_unanswered = 0;          ///< raw pings without echo within 3 s
  int negotiation_unanswered = 0;  ///< sessions that reached the 3 s feedback window without a response
};

/// @brief Starts the processes, measures, ends every process it started (through `launcher`), and returns.
/// @return the result, or why it could not be measured (a peer failed, the responder was never heard, ...).
/// Bounded by options.limit_s plus the launcher's grace.
std::variant<LatencyResult, std::string> run_latency(const LatencyOptions& options, Launcher& launcher,
                                                     const std::atomic<bool>& stop);

}  // namespace row::bench
