#include "hosts_file.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "row/hosts.pb.h"
#include "row/io/input_file.hpp"
#include "row/transport/network_config.hpp"

namespace row::cli {
namespace {

class Collector final : public google::protobuf::io::ErrorCollector {
 public:
  Collector(std::string file, std::vector<scenario::Problem>& out) : file_(std::move(file)), out_(out) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    out_.push_back({file_, line + 1, column + 1, message});
  }
  void AddWarning(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    out_.push_back({file_, line + 1, column + 1, "warning: " + message});
  }

 private:
  std::string file_;
  std::vector<scenario::Problem>& out_;
};

using Locations = google::protobuf::TextFormat::ParseInfoTree;

/// 1-based line of `field` (element `index`) of `m`, or 0.
int line_of(const Locations& tree, const google::protobuf::Message& m, const char* field, int index = -1) {
  const auto* f = m.GetDescriptor()->FindFieldByName(field);
  if (!f) return 0;
  const auto at = tree.GetLocation(f, index);
  return at.line >= 0 ? at.line + 1 : 0;
}

}  // namespace

PartsOrProblems parse_hosts(const std::string& text, const std::string& file, const scenario::Plan& plan) {
  std::vector<scenario::Problem> problems;
  Collector collector(file, problems);
  Locations where;
  pb::Hosts hosts;
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&collector);
  parser.WriteLocationsTo(&where);
  if (!parser.ParseFromString(text, &hosts)) return problems;
  problems.clear();  // warnings only: none is fatal
  auto problem = [&](int line, std::string message) { problems.push_back({file, line, 0, std::move(message)}); };

  if (hosts.schema_version() != 1) {
    problem(line_of(where, hosts, "schema_version"), "schema_version must be 1");
  }
  if (hosts.part_size() == 0) problem(0, "no part: a hosts file names at least one host");

  std::map<VehicleId, std::size_t> index_of;
  for (std::size_t i = 0; i < plan.vehicles.size(); ++i) index_of.emplace(plan.vehicles[i].setup.id, i);
  std::vector<HostPart> parts(static_cast<std::size_t>(hosts.part_size()));
  std::map<std::size_t, int> owner;  // vehicle index -> part that names it
  for (int k = 0; k < hosts.part_size(); ++k) {
    const auto& in = hosts.part(k);
    const Locations* tree = where.GetTreeForNested(pb::Hosts::descriptor()->FindFieldByName("part"), k);
    auto line = [&](const char* field, int index = -1) { return tree ? line_of(*tree, in, field, index) : 0; };
    auto& out = parts[static_cast<std::size_t>(k)];
    out.name = in.name().empty() ? "part " + std::to_string(k) : in.name();
    out.network = in.network().empty() ? "loopback" : in.network();
    const auto network = transport::parse_network(out.network);
    if (const auto* e = std::get_if<transport::Error>(&network)) problem(line("network"), e->message);
    for (int j = 0; j < in.vehicles_size(); ++j) {
      const auto& id = in.vehicles(j);
      const auto it = index_of.find(id);
      if (it == index_of.end()) {
        problem(line("vehicles", j), "part " + std::to_string(k) + ": the scenario has no vehicle '" + id + "'");
      } else if (const auto [at, fresh] = owner.emplace(it->second, k); !fresh) {
        problem(line("vehicles", j), "vehicle '" + id + "' is named by part " + std::to_string(at->second) +
                                         " and part " + std::to_string(k));
      } else {
        out.vehicles.push_back(it->second);
      }
    }
  }

  std::vector<std::size_t> rest;
  for (std::size_t i = 0; i < plan.vehicles.size(); ++i) {
    if (owner.count(i) == 0) rest.push_back(i);
  }
  std::vector<std::size_t> sharing;
  for (int k = 0; k < hosts.part_size(); ++k) {
    if (hosts.part(k).vehicles_size() == 0) sharing.push_back(static_cast<std::size_t>(k));
  }
  if (!rest.empty() && sharing.empty() && hosts.part_size() > 0) {
    problem(0, std::to_string(rest.size()) + " vehicles (the first: '" + plan.vehicles[rest.front()].setup.id +
                   "') belong to no part, and every part names its vehicles");
  }
  std::size_t next = 0;
  for (std::size_t s = 0; s < sharing.size(); ++s) {
    const std::size_t count = rest.size() / sharing.size() + (s < rest.size() % sharing.size() ? 1 : 0);
    auto& v = parts[sharing[s]].vehicles;
    v.insert(v.end(), rest.begin() + static_cast<std::ptrdiff_t>(next),
             rest.begin() + static_cast<std::ptrdiff_t>(next + count));
    next += count;
  }
  for (auto& p : parts) std::sort(p.vehicles.begin(), p.vehicles.end());
  if (!problems.empty()) return problems;
  return parts;
}

PartsOrProblems load_hosts(const std::string& path, const scenario::Plan& plan) {
  auto text = io::read_input(path, io::max_hosts_bytes);
  if (auto* e = std::get_if<io::InputError>(&text)) {
    return std::vector<scenario::Problem>{{path, 0, 0, "cannot read the hosts file: " + e->reason}};
  }
  return parse_hosts(std::get<std::string>(text), path, plan);
}

}  // namespace row::cli
