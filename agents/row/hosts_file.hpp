#pragma once
/// @file
/// @brief Hosts files (idl/row/hosts.proto): which vehicles of a scenario each host of a split fleet runs, and on
/// which network (docs/deployment.md).
///
/// The split depends on the scenario and the file alone, so every host computes the same one:
/// @code
///   auto hosts = row::cli::load_hosts("hosts.textproto", plan);   // plan: the scenario every host runs
///   if (auto* parts = std::get_if<std::vector<row::cli::HostPart>>(&hosts)) {
///     const auto& mine = (*parts)[k];   // mine.vehicles: indices into plan.vehicles, in scenario order
///   }
/// @endcode

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "row/scenario/scenario.hpp"

namespace row::cli {

/// One host's share of a split fleet.
struct HostPart {
  std::string name;                   ///< the file's name, or "part K"
  std::string network;                ///< the --network spec; "loopback" when the file gives none
  std::vector<std::size_t> vehicles;  ///< indices into Plan::vehicles, ascending
};

using PartsOrProblems = std::variant<std::vector<HostPart>, std::vector<scenario::Problem>>;

/// @brief Parses hosts-file text and splits `plan`'s vehicles over its parts: a part's named vehicles are its own;
/// the vehicles no part names go, in scenario order, to the parts that name none, in contiguous blocks whose sizes
/// differ by at most one (the first parts take the larger blocks).
/// @return the parts, or every problem as file:line:column (a syntax error, schema_version other than 1, no part,
/// a vehicle id the scenario does not have or that two parts name, a --network spec that does not parse, vehicles
/// left over with no part to take them). Pure; allocates.
PartsOrProblems parse_hosts(const std::string& text, const std::string& file, const scenario::Plan& plan);

/// @brief Reads the file and calls parse_hosts(). @return as parse_hosts(), or a problem when the file is unreadable.
PartsOrProblems load_hosts(const std::string& path, const scenario::Plan& plan);

}  // namespace row::cli
