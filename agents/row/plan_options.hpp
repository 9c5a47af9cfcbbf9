#pragma once
// The scenario options `row fleet` and `row vehicle` share, so that a fleet can hand its vehicles exactly the plan
// it runs.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "row/scenario/scenario.hpp"
#include "row/transport/backend.hpp"

namespace row::cli {

struct PlanOptions {
  std::string scenario;  ///< file; empty: the built-in default
  std::optional<std::string> vendor;
  std::optional<std::uint64_t> seed;
  std::optional<std::size_t> vehicles;
  std::optional<double> flow;
  std::optional<double> until;
  std::optional<int> domain;
  std::optional<std::string> secure;   ///< --secure DIR: DDS Security with the files of `row security init DIR`
  std::optional<std::string> network;  ///< --network SPEC (row/transport/network_config.hpp); none: loopback

  void add_to(CLI::App& cmd, bool scenario_positional);
  scenario::Overrides overrides() const;
  /// The flags that reproduce these options, for a child process.
  std::vector<std::string> as_args() const;
  /// Loads the plan; prints the problems to stderr (with --secure, also a plan that mixes vendors: the secure
  /// handshake fails upstream, docs/security.md). @return the plan, or nullopt.
  std::optional<scenario::Plan> load(const char* command) const;
};

/// @brief DDS Security for the participant of `identity` (a vehicle id, or "fleet"): the files of
/// `row security init DIR` (DIR/ca_cert.pem, DIR/governance.p7s, DIR/<identity>/{cert,key}.pem, permissions.p7s),
/// and its writers in the partition named after it, the only one its permissions allow.
void use_security(const std::string& dir, const std::string& identity, transport::BackendConfig& config);

/// @brief The vendor XML of `--network SPEC` (a spec add_to() has checked) for a participant of `vendor`, in
/// `config.vendor_config_text`. @return why it cannot be made (e.g. Cyclone DDS and a discovery server), or nullopt.
std::optional<std::string> apply_network(const std::optional<std::string>& spec, const std::string& vendor,
                                         transport::BackendConfig& config);

/// @return why `plan` cannot run with DDS Security, or nullopt: in-process vendor, or vendors mixed (a Fast DDS
///         participant that starts the handshake with a Cyclone DDS one fails: cyclonedds #701, #1547, Fast-DDS #3259).
std::optional<std::string> secure_plan_problem(const scenario::Plan& plan);

}  // namespace row::cli
