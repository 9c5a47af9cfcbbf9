#include "row/protocol/message_text.hpp"

#include <cstdio>
#include <tuple>

namespace row {
namespace {

std::string seconds_text(Time t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", to_seconds(t));
  return buf;
}

std::string text(const VehicleState& v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "state %s #%llu x %.3f m lane %d->%d v %.3f m/s a %.3f m/s2 lat %.3f", v.id.c_str(),
                static_cast<unsigned long long>(v.seq), v.position_m, v.lane, v.target_lane, v.speed_mps, v.accel_mps2,
                v.lateral_progress);
  return std::string(buf) + " at " + seconds_text(v.stamp) + " s";
}
std::string text(const MergeIntent& i) {
  return "intent " + i.vehicle + " " + std::to_string(i.from_lane) + "->" + std::to_string(i.to_lane) +
         (i.active ? " on" : " off") + " since " + seconds_text(i.since) + " s at " + seconds_text(i.stamp) + " s";
}
std::string text(const MergeRequest& r) {
  char gap[32];
  std::snprintf(gap, sizeof gap, "%.3f", r.gap_m);
  return "request " + r.from + "->" + r.to + " #" + std::to_string(r.request_id) + " lane " +
         std::to_string(r.target_lane) + " gap " + gap + " m v" + std::to_string(r.version) + " at " +
         seconds_text(r.sent_at) + " s";
}
std::string text(const MergeResponse& r) {
  return "response " + r.from + "->" + r.to + " #" + std::to_string(r.request_id) + " " + to_string(r.decision) +
         (r.decision == Decision::reject ? std::string(" (") + to_string(r.reason) + ")" : std::string()) + " v" +
         std::to_string(r.version) + " at " + seconds_text(r.sent_at) + " s";
}
std::string text(const MergeStatus& s) {
  return "status " + s.vehicle + " " + to_string(s.phase) + " (" + to_string(s.reason) + ") #" +
         std::to_string(s.request_id) + " at " + seconds_text(s.stamp) + " s";
}
std::string text(const ClockTick& t) {
  return "tick " + std::to_string(t.step) + " at " + seconds_text(t.time) + " s expecting " +
         std::to_string(t.expected_samples);
}
std::string text(const StepReport& r) {
  return "report " + r.vehicle + " step " + std::to_string(r.step) + " wrote " + std::to_string(r.samples_written);
}

auto key(const VehicleState& v) {
  return std::tie(v.stamp, v.seq, v.position_m, v.lane, v.target_lane, v.speed_mps, v.accel_mps2, v.lateral_progress);
}
auto key(const MergeIntent& i) { return std::tie(i.stamp, i.from_lane, i.to_lane, i.since, i.active); }
auto key(const MergeRequest& r) { return std::tie(r.request_id, r.to, r.version, r.target_lane, r.sent_at, r.gap_m); }
auto key(const MergeResponse& r) { return std::tie(r.request_id, r.to, r.version, r.decision, r.reason, r.sent_at); }
auto key(const MergeStatus& s) { return std::tie(s.stamp, s.request_id, s.phase, s.reason, s.version); }
auto key(const ClockTick& t) { return std::tie(t.step, t.time, t.expected_samples); }
auto key(const StepReport& r) { return std::tie(r.step, r.samples_written); }

}  // namespace

std::string to_text(const Message& m) {
  return std::visit([](const auto& x) { return text(x); }, m);
}

bool canonical_less(const Message& a, const Message& b) {
  if (a.index() != b.index()) return a.index() < b.index();
  const VehicleId& sa = sender_of(a);
  const VehicleId& sb = sender_of(b);
  if (sa != sb) return sa < sb;
  return std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        return key(x) < key(std::get<T>(b));
      },
      a);
}

}  // namespace row
