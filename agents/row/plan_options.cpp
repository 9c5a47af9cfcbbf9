#include "plan_options.hpp"

#include <filesystem>
#include <iostream>
#include <set>

#include "option_checks.hpp"
#include "row/transport/network_config.hpp"

namespace row::cli {

void PlanOptions::add_to(CLI::App& cmd, bool scenario_positional) {
  if (scenario_positional) {
    cmd.add_option("scenario", scenario, "scenario file (Protobuf text format); default: the built-in Fig 2 scene");
  } else {
    cmd.add_option("--scenario", scenario, "scenario file; default: the built-in Fig 2 scene");
  }
  cmd.add_option("--vendor", vendor, "cyclonedds, fastdds, inproc or mixed (overrides the scenario)")
      ->check(CLI::IsMember({"cyclonedds", "fastdds", "inproc", "mixed"}));
  cmd.add_option("--seed", seed, "seed (overrides the scenario)")->transform(unsigned_decimal());
  cmd.add_option("--vehicles", vehicles, "at most this many vehicles")->transform(integer_in(1, 1000));
  cmd.add_option("--flow", flow, "traffic flow, veh/h, of every traffic block")->check(finite_in(10.0, 5000.0));
  cmd.add_option("--until", until, "run length, simulated s")->check(finite_in(0.1, 86400.0));
  cmd.add_option("--domain", domain, "DDS domain id (overrides the scenario)")->transform(integer_in(0, 232));
  cmd.add_option("--network", network,
                 "how participants reach other hosts: loopback (default), interface:NAME (multicast), "
                 "peers:ADDR,...@NAME (unicast), discovery-server:ADDR:PORT@NAME (Fast DDS); docs/deployment.md")
      ->check([](const std::string& spec) {
        const auto parsed = transport::parse_network(spec);
        const auto* e = std::get_if<transport::Error>(&parsed);
        return e ? e->message : std::string{};
      });
  cmd.add_option("--secure", secure,
                 "DDS Security (authentication, access control, encryption) with the files of "
                 "`row security init DIR`; single-vendor fleets only (docs/security.md)");
}

scenario::Overrides PlanOptions::overrides() const {
  scenario::Overrides o;
  o.vendor = vendor;
  o.seed = seed;
  o.vehicles = vehicles;
  o.flow_veh_h = flow;
  o.until_s = until;
  return o;
}

std::vector<std::string> PlanOptions::as_args() const {
  std::vector<std::string> a;
  if (!scenario.empty()) a.push_back("--scenario=" + scenario);
  if (vendor) a.push_back("--vendor=" + *vendor);
  if (seed) a.push_back("--seed=" + std::to_string(*seed));
  if (vehicles) a.push_back("--vehicles=" + std::to_string(*vehicles));
  if (flow) a.push_back("--flow=" + std::to_string(*flow));
  if (until) a.push_back("--until=" + std::to_string(*until));
  if (domain) a.push_back("--domain=" + std::to_string(*domain));
  if (secure) a.push_back("--secure=" + *secure);
  if (network) a.push_back("--network=" + *network);
  return a;
}

std::optional<scenario::Plan> PlanOptions::load(const char* command) const {
  auto loaded = scenario.empty() ? scenario::parse(scenario::default_scenario_text(), "<built-in>", overrides())
                                 : scenario::load(scenario, overrides());
  if (auto* problems = std::get_if<std::vector<scenario::Problem>>(&loaded)) {
    for (const auto& p : *problems) std::cerr << command << ": " << to_string(p) << '\n';
    return std::nullopt;
  }
  auto plan = std::get<scenario::Plan>(std::move(loaded));
  if (domain) plan.domain_id = *domain;
  if (auto problem = secure ? secure_plan_problem(plan) : std::nullopt) {
    std::cerr << command << ": " << *problem << '\n';
    return std::nullopt;
  }
  return plan;
}

std::optional<std::string> apply_network(const std::optional<std::string>& spec, const std::string& vendor,
                                         transport::BackendConfig& config) {
  if (!spec) return std::nullopt;
  const auto parsed = transport::parse_network(*spec);
  if (const auto* e = std::get_if<transport::Error>(&parsed)) return e->message;
  if (auto e = transport::use_network(std::get<transport::NetworkSettings>(parsed), vendor, config)) return e->message;
  return std::nullopt;
}

void use_security(const std::string& dir, const std::string& identity, transport::BackendConfig& config) {
  const std::filesystem::path d{dir};
  auto& s = config.security;
  s.identity_ca = (d / "ca_cert.pem").string();
  s.permissions_ca = (d / "ca_cert.pem").string();
  s.governance = (d / "governance.p7s").string();
  s.identity_certificate = (d / identity / "cert.pem").string();
  s.private_key = (d / identity / "key.pem").string();
  s.permissions = (d / identity / "permissions.p7s").string();
  config.partition = identity;
}

std::optional<std::string> secure_plan_problem(const scenario::Plan& plan) {
  std::set<std::string> vendors{plan.vendor == "mixed" ? std::string{"cyclonedds"} : plan.vendor};
  if (plan.vendor == "mixed") vendors.insert("fastdds");
  for (const auto& v : plan.vehicles) vendors.insert(v.vendor);
  if (vendors.count("inproc") > 0)
    return std::string{"--secure needs a DDS vendor (cyclonedds or fastdds), not inproc"};
  if (vendors.size() > 1) {
    return std::string{
        "--secure with a fleet that mixes vendors (cyclonedds and fastdds) is not supported: the DDS Security "
        "handshake fails whenever the Fast DDS side starts it (upstream: eclipse-cyclonedds/cyclonedds#701 and "
        "#1547, eProsima/Fast-DDS#3259). Run a secure fleet on one vendor: --vendor cyclonedds or --vendor fastdds "
        "(docs/security.md)"};
  }
  return std::nullopt;
}

}  // namespace row::cli
