#include "row/scenario/scenario.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "row/io/input_file.hpp"
#include "row/model/areas.hpp"
#include "row/protocol/validation.hpp"
#include "row/scenario.pb.h"
#include "row/sim/traffic.hpp"
#include "scenario_parts.hpp"

namespace row::scenario {
namespace {

namespace pb = ::row::pb;

class Collector final : public google::protobuf::io::ErrorCollector {
 public:
  Collector(std::string file, std::vector<Problem>& out) : file_(std::move(file)), out_(out) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    out_.push_back(Problem{file_, line + 1, column + 1, message});
  }
  void AddWarning(int line, google::protobuf::io::ColumnNumber column, const std::string& message) override {
    out_.push_back(Problem{file_, line + 1, column + 1, "warning: " + message});
  }

 private:
  std::string file_;
  std::vector<Problem>& out_;
};

// Where each message of the parsed tree started, for problems found after parsing.
using Locations = google::protobuf::TextFormat::ParseInfoTree;

int line_of(const Locations& tree, const google::protobuf::Message& m, const char* field, int index = -1) {
  const auto* f = m.GetDescriptor()->FindFieldByName(field);
  if (!f) return 0;
  const auto loc = tree.GetLocation(f, index);
  return loc.line >= 0 ? loc.line + 1 : 0;
}

void apply(const pb::Params& in, row::Params& p) {
  if (in.has_vehicle_length_m()) p.vehicle_length_m = in.vehicle_length_m();
  if (in.has_a_max_accel_mps2()) p.a_max_accel_mps2 = in.a_max_accel_mps2();
  if (in.has_a_min_brake_mps2()) p.a_min_brake_mps2 = in.a_min_brake_mps2();
  if (in.has_a_max_brake_mps2()) p.a_max_brake_mps2 = in.a_max_brake_mps2();
  if (in.has_rho_s()) p.rho_s = in.rho_s();
  if (in.has_rho_human_s()) p.rho_human_s = in.rho_human_s();
  if (in.has_v_max_mps()) p.v_max_mps = in.v_max_mps();
  if (in.has_feedback_window_s() && std::isfinite(in.feedback_window_s())) {
    p.feedback_window = from_seconds(in.feedback_window_s());
  }
  if (in.has_lateral_duration_s()) p.lateral_duration_s = in.lateral_duration_s();
  if (in.has_lane_entry_progress()) p.lane_entry_progress = in.lane_entry_progress();
  if (in.has_accel_tolerance_mps2()) p.accel_tolerance_mps2 = in.accel_tolerance_mps2();
  if (in.has_state_freshness_s() && std::isfinite(in.state_freshness_s())) {
    p.state_freshness = from_seconds(in.state_freshness_s());
  }
  if (in.has_comfort_brake_mps2()) p.comfort_brake_mps2 = in.comfort_brake_mps2();
  if (in.has_search_horizon_m()) p.search_horizon_m = in.search_horizon_m();
  if (in.has_drop_back_speed_delta_mps()) p.drop_back_speed_delta_mps = in.drop_back_speed_delta_mps();
}

ResponderKind responder_of(pb::Responder r) {
  switch (r) {
    case pb::PROBABILISTIC: return ResponderKind::probabilistic;
    case pb::HUMAN: return ResponderKind::human;
    default: return ResponderKind::rational;
  }
}

bool known_vendor(const std::string& v) { return v == "cyclonedds" || v == "fastdds" || v == "inproc" || v == "mixed"; }

/// Every text field of a scenario (name, vendor, ids, prefixes, expectation names): at most this many bytes of
/// valid UTF-8. A name reaches file names, trace headers and summary lines.
constexpr std::size_t max_text_bytes = 256;

/// @return whether `s` is well-formed UTF-8 (no overlong forms, no surrogates, nothing beyond U+10FFFF).
bool valid_utf8(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    // The continuation bytes a lead byte announces, and the smallest code point that needs that many.
    const std::size_t extra = c >= 0xC2 && c <= 0xDF ? 1 : c >= 0xE0 && c <= 0xEF ? 2 : c >= 0xF0 && c <= 0xF4 ? 3 : 0;
    if (extra == 0 || i + extra >= s.size()) return false;
    const std::uint32_t smallest = extra == 1 ? 0x80 : extra == 2 ? 0x800 : 0x10000;
    std::uint32_t code = c & (0x3FU >> extra);
    for (std::size_t k = 1; k <= extra; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if ((b & 0xC0U) != 0x80U) return false;
      code = (code << 6U) | (b & 0x3FU);
    }
    if (code < smallest || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += extra + 1;
  }
  return true;
}

/// Appends to `out` a problem for every enum field of `m` (nested messages included) whose number the schema does
/// not name (the text format takes `strategy: 7` for an enum), and for every text field that is longer than
/// max_text_bytes or not valid UTF-8. `tree`: where the fields of `m` stood, or null.
void check_fields(const google::protobuf::Message& m, const google::protobuf::TextFormat::ParseInfoTree* tree,
                  const std::string& file, std::vector<Problem>& out) {
  using google::protobuf::FieldDescriptor;
  const auto* reflection = m.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  reflection->ListFields(m, &fields);
  for (const auto* f : fields) {
    const int count = f->is_repeated() ? reflection->FieldSize(m, f) : 1;
    for (int i = 0; i < count; ++i) {
      const int index = f->is_repeated() ? i : -1;
      const int line = tree ? tree->GetLocation(f, index).line + 1 : 0;
      auto problem = [&](const std::string& message) { out.push_back(Problem{file, line, 0, message}); };
      if (f->cpp_type() == FieldDescriptor::CPPTYPE_ENUM) {
        const int value = f->is_repeated() ? reflection->GetRepeatedEnumValue(m, f, i) : reflection->GetEnumValue(m, f);
        if (f->enum_type()->FindValueByNumber(value) == nullptr) {
          std::string names;
          for (int k = 0; k < f->enum_type()->value_count(); ++k) {
            names += (k == 0 ? "" : ", ") + f->enum_type()->value(k)->name();
          }
          problem(f->name() + " " + std::to_string(value) + " is not one of " + names);
        }
      } else if (f->cpp_type() == FieldDescriptor::CPPTYPE_STRING) {
        const std::string text =
            f->is_repeated() ? reflection->GetRepeatedString(m, f, i) : reflection->GetString(m, f);
        if (text.size() > max_text_bytes) {
          problem(f->name() + " is " + std::to_string(text.size()) + " bytes long, more than " +
                  std::to_string(max_text_bytes));
        } else if (!valid_utf8(text)) {
          problem(f->name() + " is not valid UTF-8");
        }
      } else if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
        const auto& nested = f->is_repeated() ? reflection->GetRepeatedMessage(m, f, i) : reflection->GetMessage(m, f);
        check_fields(nested, tree ? tree->GetTreeForNested(f, index) : nullptr, file, out);
      }
    }
  }
}

/// Appends a problem for every two vehicles of the same lane whose fronts are closer than a vehicle length at the
/// start (the referee would call that a collision at 0 s). `lines[i]`: the line of vehicle i (its traffic block).
void check_overlaps(const Plan& plan, const std::vector<int>& lines, const std::string& file,
                    std::vector<Problem>& out) {
  std::vector<std::size_t> order(plan.vehicles.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto at = [&](std::size_t i) -> const VehicleSetup& { return plan.vehicles[i].setup; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return at(a).lane != at(b).lane ? at(a).lane < at(b).lane : at(a).position_m < at(b).position_m;
  });
  const double length = plan.params.vehicle_length_m;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const auto& rear = at(order[k - 1]);
    const auto& front = at(order[k]);
    if (rear.lane != front.lane || front.position_m - rear.position_m >= length) continue;
    std::ostringstream why;
    why << "vehicles '" << rear.id << "' and '" << front.id << "' overlap in lane " << front.lane
        << " at the start: their fronts are " << front.position_m - rear.position_m
        << " m apart, less than a vehicle length (" << length << " m)";
    out.push_back(Problem{file, std::max(lines[order[k - 1]], lines[order[k]]), 0, why.str()});
  }
}

constexpr LaneIndex lane_count = 4;  // L0..L3 (Fig 11); the seam's validation allows the same
// Positions the seam accepts: a vehicle beyond would have every state refused as out_of_range.
const double position_bound_m = ValidationLimits{}.max_abs_position_m;

}  // namespace

std::string to_string(const Problem& p) {
  std::ostringstream os;
  os << p.file;
  if (p.line > 0) os << ':' << p.line;
  if (p.line > 0 && p.column > 0) os << ':' << p.column;
  os << ": " << p.message;
  return os.str();
}

std::uint64_t vehicle_seed(std::uint64_t seed, std::size_t index) noexcept {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(index) + 1);
  z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31U);
}

namespace {

/// What the checks of one scenario file share: its text's locations and the problems found so far.
struct Reader {
  const pb::Scenario& s;
  Locations& where;
  const std::string& file;
  std::vector<Problem>& problems;
  void problem(int line, std::string message) { problems.push_back(Problem{file, line, 0, std::move(message)}); }
  int line(const char* field, int index = -1) { return line_of(where, s, field, index); }
};

/// The scenario's own fields: name, seed, vendor, clock, step, duration, domain, parameters.
void read_header(Reader& r, const Overrides& overrides, Plan& plan) {
  const pb::Scenario& s = r.s;
  plan.name = s.name();
  if (s.schema_version() != 1) r.problem(r.line("schema_version"), "schema_version must be 1");
  plan.seed = overrides.seed.value_or(s.seed());
  plan.vendor = overrides.vendor.value_or(s.vendor().empty() ? "cyclonedds" : s.vendor());
  if (!known_vendor(plan.vendor)) {
    r.problem(r.line("vendor"), "vendor '" + plan.vendor + "' is not cyclonedds, fastdds, inproc or mixed");
  }
  plan.clock = s.clock() == pb::REALTIME ? ClockMode::realtime : ClockMode::lockstep;
  const double step_s = s.step_s() == 0.0 ? 0.1 : s.step_s();
  if (!(std::isfinite(step_s) && step_s >= 0.001 && step_s <= 1.0)) {
    r.problem(r.line("step_s"), "step_s must lie in [0.001, 1] s");
  } else {
    plan.step = from_seconds(step_s);
  }
  const double until_s = overrides.until_s.value_or(s.until_s() == 0.0 ? 60.0 : s.until_s());
  if (!(std::isfinite(until_s) && until_s > 0.0 && until_s <= 86400.0)) {
    r.problem(r.line("until_s"), "until_s must lie in (0, 86400] s");
  } else {
    plan.until = from_seconds(until_s);
  }
  plan.domain_id = static_cast<int>(s.domain_id());
  if (s.domain_id() > 232) r.problem(r.line("domain_id"), "domain_id must be at most 232");
  apply(s.params(), plan.params);
  if (auto bad = validate(plan.params)) r.problem(r.line("params"), *bad);
}

/// The checks every vehicle of a plan passes, placed or generated; ids must be unique across them.
class VehicleChecks {
 public:
  VehicleChecks(Reader& r, const Params& p) : r_(r), p_(p) {}
  void check(const VehicleSetup& v, int line) {
    if (!valid_vehicle_id(v.id)) r_.problem(line, "vehicle id '" + v.id + "' is not 1..31 of [A-Za-z0-9_-]");
    if (!ids_.insert(v.id).second) r_.problem(line, "vehicle id '" + v.id + "' is used twice");
    if (v.lane < 0 || v.lane >= lane_count) r_.problem(line, "lane " + std::to_string(v.lane) + " is not 0..3");
    if (!speed_in_range(v.speed_mps, p_) || !speed_in_range(v.desired_speed_mps, p_)) {
      r_.problem(line, "vehicle '" + v.id + "': speeds must lie in [0, v_max]");
    }
    if (!(std::abs(v.position_m) <= position_bound_m)) {
      r_.problem(line, "vehicle '" + v.id + "': position must be finite, within +-1e7 m");
    }
    if (v.role == Role::merging &&
        (v.target_lane < 0 || v.target_lane >= lane_count || std::abs(v.target_lane - v.lane) != 1)) {
      r_.problem(line, "vehicle '" + v.id + "': target_lane must be a lane next to lane " + std::to_string(v.lane));
    }
    if (v.role == Role::driving && !(v.consent_probability >= 0.0 && v.consent_probability <= 1.0)) {
      r_.problem(line, "vehicle '" + v.id + "': consent_probability must lie in [0, 1]");
    }
  }

 private:
  Reader& r_;
  const Params& p_;
  std::set<std::string> ids_;
};

/// One placed vehicle (`vehicles { }`), its problems reported at `line`.
VehicleSetup placed_vehicle(Reader& r, const pb::Vehicle& in, int line, const Params& params) {
  VehicleSetup v;
  v.id = in.id();
  v.lane = in.lane();
  v.position_m = in.position_m();
  v.speed_mps = in.speed_mps();
  v.desired_speed_mps = in.has_desired_speed_mps() ? in.desired_speed_mps() : in.speed_mps();
  if (in.has_merging()) {
    v.role = Role::merging;
    v.strategy = in.merging().strategy() == pb::RSS ? StrategyKind::rss : StrategyKind::new_strategy;
    v.target_lane = in.merging().target_lane();
    v.responder = responder_of(in.merging().answers().responder());
    v.consent_probability =
        in.merging().answers().has_consent_probability() ? in.merging().answers().consent_probability() : 1.0;
    const double after = in.merging().merge_after_s();
    if (!(std::isfinite(after) && after >= 0.0 && after <= 86400.0)) {
      r.problem(line, "vehicle '" + v.id + "': merge_after_s must lie in [0, 86400]");
    } else {
      v.merge_after = from_seconds(after);
    }
  } else {
    v.role = Role::driving;
    v.responder = responder_of(in.driving().responder());
    v.consent_probability = in.driving().has_consent_probability() ? in.driving().consent_probability() : 1.0;
  }
  if (in.has_fault()) {
    if (auto bad = detail::fault_of(in.fault(), params, v.fault)) r.problem(line, "vehicle '" + v.id + "': " + *bad);
  }
  return v;
}

/// One traffic block (`traffic { }`) as a TrafficSpec, or nullopt (reported at `line`) when it cannot be
/// generated.
std::optional<sim::TrafficSpec> traffic_spec(Reader& r, const pb::Traffic& in, int line, const Overrides& overrides,
                                             const Params& p, std::string& prefix) {
  sim::TrafficSpec spec;
  spec.lane = in.lane();
  spec.flow_veh_h = overrides.flow_veh_h.value_or(in.flow_veh_h());
  spec.sigma = in.has_sigma() ? in.sigma() : 0.8;
  spec.speed_mps = in.speed_mps();
  spec.from_m = in.from_m();
  spec.to_m = in.to_m();
  spec.responder = responder_of(in.driving().responder());
  spec.consent_probability = in.driving().has_consent_probability() ? in.driving().consent_probability() : 1.0;
  prefix = in.id_prefix().empty() ? "t" : in.id_prefix();
  spec.id_prefix = prefix.c_str();
  if (!(std::isfinite(spec.flow_veh_h) && spec.flow_veh_h >= 10.0 && spec.flow_veh_h <= 5000.0)) {
    r.problem(line, "traffic flow_veh_h must lie in [10, 5000]");
    return std::nullopt;
  }
  if (!(std::isfinite(spec.sigma) && spec.sigma > 0.0 && spec.sigma < 3.0)) {
    r.problem(line, "traffic sigma must lie in (0, 3)");
    return std::nullopt;
  }
  // Checked before generating: with an infinite speed the first position is infinite and the headways never
  // move it, so generate_traffic would never end.
  if (!speed_in_range(spec.speed_mps, p)) {
    r.problem(line, "traffic speed_mps must lie in [0, v_max]");
    return std::nullopt;
  }
  // Within the seam's range, where a spacing of a few metres is far above the doubles' resolution: further out,
  // x -= spacing may leave x unchanged and generate_traffic would never end.
  if (!(std::abs(spec.from_m) <= position_bound_m && std::abs(spec.to_m) <= position_bound_m &&
        spec.from_m < spec.to_m && spec.to_m - spec.from_m <= 1.0e5)) {
    r.problem(line, "traffic needs from_m < to_m within +-1e7 m, at most 100 km apart");
    return std::nullopt;
  }
  return spec;
}

/// The vehicles of the plan: the placed ones in order, then each traffic block's. `lines` gets each vehicle's
/// line (its own, or its block's), `explicit_seeds` the placed vehicles with a seed of their own.
void read_vehicles(Reader& r, const Overrides& overrides, Plan& plan, std::vector<int>& lines,
                   std::map<std::size_t, std::uint64_t>& explicit_seeds) {
  const pb::Scenario& s = r.s;
  const Params& p = plan.params;
  VehicleChecks checks(r, p);
  for (int i = 0; i < s.vehicles_size(); ++i) {
    const int line = r.line("vehicles", i);
    const VehicleSetup v = placed_vehicle(r, s.vehicles(i), line, plan.params);
    checks.check(v, line);
    plan.vehicles.push_back(PlannedVehicle{v, "", 0});
    lines.push_back(line);
    if (s.vehicles(i).has_seed()) explicit_seeds[plan.vehicles.size() - 1] = s.vehicles(i).seed();
  }
  Rng traffic_rng(plan.seed);
  for (int i = 0; i < s.traffic_size(); ++i) {
    const auto& in = s.traffic(i);
    const int line = r.line("traffic", i);
    std::string prefix;
    const auto spec = traffic_spec(r, in, line, overrides, p, prefix);
    if (!spec) continue;
    Rng block = traffic_rng.split();
    auto generated = sim::generate_traffic(*spec, p, block);
    if (in.max_vehicles() > 0 && generated.size() > in.max_vehicles()) generated.resize(in.max_vehicles());
    for (auto& v : generated) {
      checks.check(v, line);
      plan.vehicles.push_back(PlannedVehicle{std::move(v), "", 0});
      lines.push_back(line);
    }
  }
}

}  // namespace

PlanOrProblems parse(const std::string& text, const std::string& file, const Overrides& overrides) {
  std::vector<Problem> problems;
  pb::Scenario s;
  Locations where;
  Collector collector(file, problems);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&collector);
  parser.WriteLocationsTo(&where);
  if (!parser.ParseFromString(text, &s)) {
    if (problems.empty()) problems.push_back(Problem{file, 0, 0, "not a valid scenario"});
    return problems;
  }
  check_fields(s, &where, file, problems);
  if (!problems.empty()) return problems;  // later messages quote these texts

  Reader r{s, where, file, problems};
  Plan plan;
  read_header(r, overrides, plan);
  if (!problems.empty()) return problems;  // later checks need valid parameters

  std::vector<int> lines;                               // of each vehicle of the plan: its own line or its block's
  std::map<std::size_t, std::uint64_t> explicit_seeds;  // placed vehicles with a seed of their own
  read_vehicles(r, overrides, plan, lines, explicit_seeds);
  if (overrides.vehicles && plan.vehicles.size() > *overrides.vehicles) plan.vehicles.resize(*overrides.vehicles);
  if (plan.vehicles.empty()) r.problem(0, "the scenario has no vehicles");
  check_overlaps(plan, lines, file, problems);
  for (int i = 0; i < s.channel_faults_size(); ++i) {
    if (auto bad = detail::channel_fault_of(s.channel_faults(i), plan.channel_faults)) {
      r.problem(r.line("channel_faults", i), *bad);
    }
  }
  plan.expect = detail::expectations_of(s.expect());
  for (const auto& id : detail::unknown_ids(plan.expect, plan)) {
    r.problem(r.line("expect"), "expect names vehicle '" + id + "', which the scenario does not have");
  }
  if (!problems.empty()) return problems;

  for (std::size_t i = 0; i < plan.vehicles.size(); ++i) {
    auto& v = plan.vehicles[i];
    const auto given = explicit_seeds.find(i);
    v.seed = given != explicit_seeds.end() ? given->second : vehicle_seed(plan.seed, i);
    v.vendor = plan.vendor == "mixed" ? (i % 2 == 0 ? "cyclonedds" : "fastdds") : plan.vendor;
  }
  return plan;
}

std::uint64_t channel_seed(std::uint64_t vehicle_seed) noexcept {
  return scenario::vehicle_seed(vehicle_seed ^ 0xC4A77E1FA017ULL, 0);
}

PlanOrProblems load(const std::string& path, const Overrides& overrides) {
  auto text = io::read_input(path, io::max_scenario_bytes);
  if (auto* e = std::get_if<io::InputError>(&text)) {
    return std::vector<Problem>{Problem{path, 0, 0, "cannot read the scenario: " + e->reason}};
  }
  return parse(std::get<std::string>(text), path, overrides);
}

const std::string& default_scenario_text() {
  static const std::string text =
      R"(# The paper's Fig 2 situation: V_ego in L1 merges into log-normal traffic in L2 (1200 veh/h).
schema_version: 1
name: "fig2-default"
seed: 1
vendor: "cyclonedds"
clock: LOCKSTEP
step_s: 0.1
until_s: 120
vehicles { id: "ego" lane: 1 position_m: 0 speed_mps: 20 merging { strategy: NEW target_lane: 2 } }
vehicles { id: "l1" lane: 1 position_m: 150 speed_mps: 20 driving { responder: RATIONAL } }
traffic {
  lane: 2 flow_veh_h: 1200 speed_mps: 20 from_m: -1300 to_m: 300 id_prefix: "t" max_vehicles: 19
  driving { responder: PROBABILISTIC consent_probability: 0.5 }
}
)";
  return text;
}

}  // namespace row::scenario
