#pragma once
// The scenario options `row fleet` and `row vehicle` share, so that a fleet can hand its vehicles exactly the plan
// it runs.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "row/scenario/scenario.hpp"

namespace row::cli {

struct PlanOptions {
  std::string scenario;  ///< file; empty: the built-in default
  std::optional<std::string> vendor;
  std::optional<std::uint64_t> seed;
  std::optional<std::size_t> vehicles;
  std::optional<double> flow;
  std::optional<double> until;
  std::optional<int> domain;

  void add_to(CLI::App& cmd, bool scenario_positional);
  scenario::Overrides overrides() const;
  /// The flags that reproduce these options, for a child process.
  std::vector<std::string> as_args() const;
  /// Loads the plan; prints the problems to stderr. @return the plan, or nullopt.
  std::optional<scenario::Plan> load(const char* command) const;
};

}  // namespace row::cli
