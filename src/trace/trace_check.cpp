// The checks a trace's values pass before they are written and after they are read.
#include <cmath>
#include <cstdio>
#include <set>

#include "row/protocol/validation.hpp"
#include "trace_codec.hpp"

namespace row::trace::codec {
namespace {

constexpr std::size_t max_id_length = 31;
constexpr std::size_t max_name_length = 256;
constexpr std::size_t max_detail_length = 4096;

bool id_char(char c) noexcept {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}
bool valid_id(const std::string& id) noexcept {
  if (id.empty() || id.size() > max_id_length) return false;
  for (char c : id) {
    if (!id_char(c)) return false;
  }
  return true;
}

/// `s` as it may appear in a message: at most 32 bytes, anything outside printable ASCII as '?'.
std::string shown(const std::string& s) {
  std::string out = s.substr(0, 32);
  for (char& c : out) {
    if (c < 0x20 || c > 0x7E) c = '?';
  }
  return out;
}

/// Free text (names, details): bounded, and no control characters that could rewrite a terminal.
std::optional<std::string> text_problem(const char* what, const std::string& text, std::size_t max_length) {
  if (text.size() > max_length) return std::string(what) + " longer than " + std::to_string(max_length) + " bytes";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) return std::string(what) + " holds a control character";
  }
  return std::nullopt;
}

// Each helper returns the problem, or std::nullopt; `what` names the field.
std::optional<std::string> id_problem(const char* what, const std::string& id) {
  if (valid_id(id)) return std::nullopt;
  return std::string(what) + " id '" + shown(id) + "' is not 1.." + std::to_string(max_id_length) +
         " characters of [A-Za-z0-9_-]";
}
std::optional<std::string> lane_problem(const char* what, LaneIndex lane) {
  if (lane >= 0 && lane <= max_lane) return std::nullopt;
  return std::string(what) + " " + std::to_string(lane) + " is outside 0.." + std::to_string(max_lane);
}
std::optional<std::string> number_problem(const char* what, double x) {
  if (std::isfinite(x)) return std::nullopt;
  return std::string(what) + " is not finite";
}
/// The seam's physical bounds (row::ValidationLimits): a trace holds no value the seam would refuse.
const ValidationLimits physical{};

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}
/// A finite number within [lo, hi].
std::optional<std::string> range_problem(const char* what, double x, double lo, double hi) {
  if (auto p = number_problem(what, x)) return p;
  if (x >= lo && x <= hi) return std::nullopt;
  return std::string(what) + " " + number_text(x) + " is outside " + number_text(lo) + " .. " + number_text(hi);
}
std::optional<std::string> time_problem(const char* what, Time t) {
  if (t.count() >= 0) return std::nullopt;
  return std::string(what) + " " + std::to_string(t.count()) + " ns is before the run's epoch";
}
template <typename Enum>
std::optional<std::string> enum_problem(const char* what, Enum value, Enum last) {
  if (static_cast<unsigned>(value) <= static_cast<unsigned>(last)) return std::nullopt;
  return std::string("unknown ") + what + " " + std::to_string(static_cast<unsigned>(value));
}

// The first problem of a list, in order.
std::optional<std::string> first(std::initializer_list<std::optional<std::string>> problems) {
  for (const auto& p : problems) {
    if (p) return p;
  }
  return std::nullopt;
}

// A stance's id: empty (nobody) or an id.
std::optional<std::string> stance_id_problem(const char* what, const std::string& id) {
  return id.empty() ? std::nullopt : id_problem(what, id);
}

std::optional<std::string> problem_of(const VehicleState& v) {
  return first({id_problem("vehicle_state", v.id), stance_id_problem("vehicle_state grant_to", v.grant_to),
                stance_id_problem("vehicle_state echo_to", v.echo_to), time_problem("vehicle_state stamp", v.stamp),
                range_problem("vehicle_state position_m", v.position_m, -physical.max_abs_position_m,
                              physical.max_abs_position_m),
                lane_problem("vehicle_state lane", v.lane), lane_problem("vehicle_state target_lane", v.target_lane),
                range_problem("vehicle_state speed_mps", v.speed_mps, 0.0, physical.max_speed_mps),
                range_problem("vehicle_state accel_mps2", v.accel_mps2, -physical.max_abs_accel_mps2,
                              physical.max_abs_accel_mps2),
                range_problem("vehicle_state lateral_progress", v.lateral_progress, 0.0, 1.0)});
}
std::optional<std::string> problem_of(const MergeIntent& i) {
  return first({id_problem("merge_intent vehicle", i.vehicle), lane_problem("merge_intent from_lane", i.from_lane),
                lane_problem("merge_intent to_lane", i.to_lane), time_problem("merge_intent since", i.since),
                time_problem("merge_intent stamp", i.stamp)});
}
std::optional<std::string> problem_of(const MergeRequest& r) {
  return first({id_problem("merge_request from", r.from), id_problem("merge_request to", r.to),
                lane_problem("merge_request target_lane", r.target_lane),
                time_problem("merge_request sent_at", r.sent_at),
                range_problem("merge_request gap_m", r.gap_m, -physical.max_abs_gap_m, physical.max_abs_gap_m)});
}
std::optional<std::string> problem_of(const MergeResponse& r) {
  return first({id_problem("merge_response from", r.from), id_problem("merge_response to", r.to),
                enum_problem("merge_response decision", r.decision, Decision::reject),
                enum_problem("merge_response reject reason", r.reason, RejectReason::bad_request),
                time_problem("merge_response sent_at", r.sent_at)});
}
std::optional<std::string> problem_of(const MergeStatus& s) {
  return first(
      {id_problem("merge_status vehicle", s.vehicle), enum_problem("merge_status phase", s.phase, last_merge_phase),
       enum_problem("merge_status reason", s.reason, last_status_reason), time_problem("merge_status stamp", s.stamp)});
}
std::optional<std::string> problem_of(const ClockTick&) { return std::string("clock ticks are not recorded"); }
std::optional<std::string> problem_of(const StepReport&) { return std::string("step reports are not recorded"); }

std::optional<std::string> problem_of(const TraceVehicle& v) {
  if (auto p = first({id_problem("vehicle", v.id), lane_problem("vehicle lane", v.lane),
                      lane_problem("vehicle target_lane", v.target_lane)})) {
    return p;
  }
  if (v.role != "merging" && v.role != "driving") return "vehicle " + v.id + ": unknown role '" + shown(v.role) + "'";
  if (v.strategy != "new" && v.strategy != "rss" && !v.strategy.empty()) {
    return "vehicle " + v.id + ": unknown strategy '" + shown(v.strategy) + "'";
  }
  if (v.responder != "rational" && v.responder != "probabilistic" && v.responder != "human" && !v.responder.empty()) {
    return "vehicle " + v.id + ": unknown responder '" + shown(v.responder) + "'";
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> check(const TraceHeader& h) {
  if (h.schema_version != schema_version) return "unknown schema_version " + std::to_string(h.schema_version);
  if (auto p = text_problem("scenario name", h.scenario, max_name_length)) return p;
  if (auto p = text_problem("vendor", h.vendor, max_name_length)) return p;
  if (h.step.count() <= 0) return "step " + std::to_string(h.step.count()) + " ns is not positive";
  if (h.until.count() < 0) return "until " + std::to_string(h.until.count()) + " ns is negative";
  std::set<VehicleId> ids;
  for (const TraceVehicle& v : h.vehicles) {
    if (auto p = problem_of(v)) return p;
    if (!ids.insert(v.id).second) return "vehicle " + v.id + " appears twice";
  }
  if (auto p = validate(h.params)) return "params: " + *p;
  return std::nullopt;
}

std::optional<std::string> check(std::int64_t step, const Message& message) {
  if (step < -1) return "step " + std::to_string(step) + " is before the initial states (-1)";
  return std::visit([](const auto& m) { return problem_of(m); }, message);
}

std::optional<std::string> check(const TraceEvent& e) {
  if (auto p = time_problem("event time", e.time)) return p;
  if (!valid_id(e.kind)) return "event kind '" + shown(e.kind) + "' is not a name";
  if (!e.vehicle.empty()) {
    if (auto p = id_problem("event vehicle", e.vehicle)) return p;
  }
  if (!e.other.empty()) {
    if (auto p = id_problem("event other", e.other)) return p;
  }
  if (auto p = text_problem("event detail", e.detail, max_detail_length)) return p;
  return std::nullopt;
}

RunCheck::RunCheck(const TraceHeader& header) {
  for (const TraceVehicle& v : header.vehicles) vehicles_.insert(v.id);
}

std::optional<std::string> RunCheck::unknown(const char* what, const VehicleId& id) const {
  if (vehicles_.count(id)) return std::nullopt;
  return std::string(what) + " '" + shown(id) + "' is not a vehicle of the header";
}

std::optional<std::string> RunCheck::admit(const TraceEntry& entry) {
  const auto& [step, message] = entry;
  if (any_entry_ && step < last_step_) {
    return "step " + std::to_string(step) + " after step " + std::to_string(last_step_) + ": steps never go back";
  }
  std::optional<std::string> problem;
  if (const auto* v = std::get_if<VehicleState>(&message)) problem = unknown("vehicle_state id", v->id);
  if (const auto* i = std::get_if<MergeIntent>(&message)) problem = unknown("merge_intent vehicle", i->vehicle);
  if (const auto* r = std::get_if<MergeRequest>(&message)) {
    problem = first({unknown("merge_request from", r->from), unknown("merge_request to", r->to)});
  }
  if (const auto* r = std::get_if<MergeResponse>(&message)) {
    problem = first({unknown("merge_response from", r->from), unknown("merge_response to", r->to)});
  }
  if (const auto* st = std::get_if<MergeStatus>(&message)) problem = unknown("merge_status vehicle", st->vehicle);
  if (problem) return problem;
  last_step_ = step;
  any_entry_ = true;
  return std::nullopt;
}

std::optional<std::string> RunCheck::check(const TraceEvent& event) const {
  if (!event.vehicle.empty()) {
    if (auto p = unknown("event vehicle", event.vehicle)) return p;
  }
  if (!event.other.empty()) return unknown("event other", event.other);
  return std::nullopt;
}

}  // namespace row::trace::codec
