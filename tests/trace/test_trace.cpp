// row::trace: every message through a file and back, the digest, hostile bytes, summary, blame and the plot.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "row/sim/merge_trial.hpp"
#include "row/trace.pb.h"
#include "row/trace/plot.hpp"
#include "row/trace/summary.hpp"
#include "row/trace/trace.hpp"

namespace row::trace {
namespace {

using namespace std::chrono_literals;

// ---------------------------------------------------------------------------------------------------------------
// A small trace with every recorded message type, every field away from its default.
//
//   L2   [t1]-->  (f2: asked twice: rejects #1, consents #2)
//   L1          [ego]-->  requests, then a lateral move, completed at 2.0 s
// ---------------------------------------------------------------------------------------------------------------

VehicleState state(const VehicleId& id, std::int64_t k, double x, LaneIndex lane, LaneIndex target, double progress) {
  VehicleState v;
  v.id = id;
  v.seq = static_cast<std::uint64_t>(k) + 7;
  v.stamp = Time{k * 100'000'000};
  v.position_m = x;
  v.lane = lane;
  v.target_lane = target;
  v.speed_mps = 19.75;
  v.accel_mps2 = -0.5;
  v.lateral_progress = progress;
  return v;
}

MergeRequest request(RequestId id, Time at) {
  MergeRequest r;
  r.version = 3;
  r.request_id = id;
  r.from = "ego";
  r.to = "t1";
  r.target_lane = 2;
  r.sent_at = at;
  r.gap_m = 48.25;
  return r;
}

MergeResponse response(RequestId id, Decision d, RejectReason why, Time at) {
  MergeResponse r;
  r.version = 4;
  r.request_id = id;
  r.from = "t1";
  r.to = "ego";
  r.decision = d;
  r.reason = why;
  r.sent_at = at;
  return r;
}

MergeStatus status(MergePhase phase, StatusReason reason, RequestId id, Time at) {
  MergeStatus s;
  s.version = 5;
  s.vehicle = "ego";
  s.request_id = id;
  s.phase = phase;
  s.reason = reason;
  s.stamp = at;
  return s;
}

TraceHeader header() {
  TraceHeader h;
  h.scenario = "fig2-small";
  h.seed = 0xDEADBEEFCAFEull;
  h.vendor = "mixed";
  h.step = 100ms;
  h.until = 30s;
  h.vehicles = {TraceVehicle{"ego", "merging", 1, 2, "new", ""}, TraceVehicle{"t1", "driving", 2, 2, "", "human"}};
  h.params.rho_human_s = 0.9;
  h.params.feedback_window = 2500ms;
  return h;
}

Trace small_trace() {
  Trace t;
  t.header = header();
  MergeIntent intent;
  intent.vehicle = "ego";
  intent.from_lane = 1;
  intent.to_lane = 2;
  intent.since = 100ms;
  intent.active = false;
  intent.stamp = 1900ms;
  for (std::int64_t k = 0; k <= 20; ++k) {
    const double progress = k >= 10 ? std::min(1.0, static_cast<double>(k - 10) / 10.0) : 0.0;
    const bool moving = k >= 10 && k < 20;
    t.entries.emplace_back(
        k, state("ego", k, 100.0 + 2.0 * static_cast<double>(k), k >= 20 ? 2 : 1, moving || k >= 20 ? 2 : 1, progress));
    t.entries.emplace_back(k, state("t1", k, 40.0 + 1.9 * static_cast<double>(k), 2, 2, 0.0));
    if (k == 1) t.entries.emplace_back(k, request(1, 100ms));
    if (k == 2) t.entries.emplace_back(k, response(1, Decision::reject, RejectReason::policy, 200ms));
    if (k == 4) t.entries.emplace_back(k, request(2, 400ms));
    if (k == 5) t.entries.emplace_back(k, response(2, Decision::consent, RejectReason::none, 500ms));
    if (k == 6) t.entries.emplace_back(k, request(3, 600ms));  // never answered
    if (k == 10) t.entries.emplace_back(k, status(MergePhase::started, StatusReason::consented, 2, 1s));
    if (k == 19) t.entries.emplace_back(k, intent);
    if (k == 20) t.entries.emplace_back(k, status(MergePhase::completed, StatusReason::lane_reached, 2, 2s));
  }
  t.events = {TraceEvent{1500ms, "violation", "ego", "t1", "entered_negotiable_area: d = 30.00 m < 108.67 m"},
              TraceEvent{1200ms, "vehicle_lost", "t1", "", "no state for 0.5 s"}};
  return t;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("row_test_trace_" + name)).string();
}

std::string bytes_of(const Trace& t) {
  auto s = serialize_trace(t);
  EXPECT_TRUE(std::holds_alternative<std::string>(s)) << to_string(std::get<TraceError>(s));
  return std::holds_alternative<std::string>(s) ? std::get<std::string>(s) : std::string();
}

std::string delimited(const pb::TraceRecord& r) {
  std::string body = r.SerializeAsString();
  std::string out;
  auto n = body.size();
  do {
    const auto low = static_cast<unsigned char>(n & 0x7Fu);
    n >>= 7;
    out += static_cast<char>(n ? (low | 0x80u) : low);
  } while (n);
  return out + body;
}

void expect_same(const TraceHeader& a, const TraceHeader& b) {
  EXPECT_EQ(a.schema_version, b.schema_version);
  EXPECT_EQ(a.scenario, b.scenario);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.vendor, b.vendor);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.until, b.until);
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (std::size_t i = 0; i < a.vehicles.size(); ++i) {
    EXPECT_EQ(a.vehicles[i].id, b.vehicles[i].id);
    EXPECT_EQ(a.vehicles[i].role, b.vehicles[i].role);
    EXPECT_EQ(a.vehicles[i].lane, b.vehicles[i].lane);
    EXPECT_EQ(a.vehicles[i].target_lane, b.vehicles[i].target_lane);
    EXPECT_EQ(a.vehicles[i].strategy, b.vehicles[i].strategy);
    EXPECT_EQ(a.vehicles[i].responder, b.vehicles[i].responder);
  }
  EXPECT_EQ(a.params.rho_human_s, b.params.rho_human_s);
  EXPECT_EQ(a.params.feedback_window, b.params.feedback_window);
  EXPECT_EQ(a.params.vehicle_length_m, b.params.vehicle_length_m);
  EXPECT_EQ(a.params.drop_back_speed_delta_mps, b.params.drop_back_speed_delta_mps);
}

// --- Round trip ------------------------------------------------------------------------------------------------

TEST(TraceRoundTrip, EveryMessageTypeThroughAFile) {
  const Trace original = small_trace();
  const std::string path = temp_path("round_trip.trace");
  {
    auto opened = TraceWriter::open(path);
    ASSERT_TRUE(std::holds_alternative<TraceWriter>(opened)) << std::get<std::string>(opened);
    auto& w = std::get<TraceWriter>(opened);
    ASSERT_EQ(w.write_header(original.header), std::nullopt);
    for (const auto& [step, m] : original.entries) ASSERT_EQ(w.write(step, m), std::nullopt);
    ASSERT_EQ(w.write_events(original.events), std::nullopt);
    ASSERT_EQ(w.close(), std::nullopt);
    EXPECT_EQ(w.entries_written(), original.entries.size());
  }
  auto read = read_trace(path);
  ASSERT_TRUE(std::holds_alternative<Trace>(read)) << to_string(std::get<TraceError>(read));
  const Trace& back = std::get<Trace>(read);
  expect_same(original.header, back.header);
  ASSERT_EQ(back.entries.size(), original.entries.size());
  for (std::size_t i = 0; i < back.entries.size(); ++i) {
    EXPECT_EQ(back.entries[i].first, original.entries[i].first) << i;
    EXPECT_TRUE(back.entries[i].second == original.entries[i].second) << i;
  }
  ASSERT_EQ(back.events.size(), original.events.size());
  for (std::size_t i = 0; i < back.events.size(); ++i) {
    EXPECT_EQ(back.events[i].time, original.events[i].time);
    EXPECT_EQ(back.events[i].kind, original.events[i].kind);
    EXPECT_EQ(back.events[i].vehicle, original.events[i].vehicle);
    EXPECT_EQ(back.events[i].other, original.events[i].other);
    EXPECT_EQ(back.events[i].detail, original.events[i].detail);
  }
  // The writer and serialize_trace give the same bytes.
  std::ifstream in(path, std::ios::binary);
  std::ostringstream file;
  file << in.rdbuf();
  EXPECT_EQ(file.str(), bytes_of(original));
  std::filesystem::remove(path);
}

TEST(TraceRoundTrip, EveryTypeAppearsInTheSmallTrace) {
  std::array<int, 5> seen{};
  for (const auto& e : small_trace().entries) ++seen.at(static_cast<std::size_t>(topic_of(e.second)));
  for (int n : seen) EXPECT_GT(n, 0);
}

TEST(TraceRoundTrip, WithoutFooterAndWithInitialStep) {
  Trace t = small_trace();
  t.events.clear();
  t.entries.insert(t.entries.begin(), TraceEntry{-1, state("ego", 0, 100.0, 1, 1, 0.0)});
  auto read = parse_trace(bytes_of(t));
  ASSERT_TRUE(std::holds_alternative<Trace>(read)) << to_string(std::get<TraceError>(read));
  EXPECT_EQ(std::get<Trace>(read).entries.front().first, -1);
  EXPECT_TRUE(std::get<Trace>(read).events.empty());
}

TEST(TraceWriter, SkipsTicksAndReports) {
  const std::string path = temp_path("skips.trace");
  auto opened = TraceWriter::open(path);
  ASSERT_TRUE(std::holds_alternative<TraceWriter>(opened));
  auto& w = std::get<TraceWriter>(opened);
  ASSERT_EQ(w.write_header(header()), std::nullopt);
  EXPECT_EQ(w.write(0, ClockTick{3, 300ms, 12}), std::nullopt);
  EXPECT_EQ(w.write(0, StepReport{"ego", 3, 2}), std::nullopt);
  EXPECT_EQ(w.entries_written(), 0u);
  EXPECT_EQ(w.close(), std::nullopt);
  auto read = read_trace(path);
  ASSERT_TRUE(std::holds_alternative<Trace>(read));
  EXPECT_TRUE(std::get<Trace>(read).entries.empty());
  std::filesystem::remove(path);
}

TEST(TraceWriter, RefusesWhatTheReaderWouldRefuse) {
  const std::string path = temp_path("refuses.trace");
  auto opened = TraceWriter::open(path);
  ASSERT_TRUE(std::holds_alternative<TraceWriter>(opened));
  auto& w = std::get<TraceWriter>(opened);
  EXPECT_NE(w.write(0, state("ego", 0, 0.0, 1, 1, 0.0)), std::nullopt);  // before the header
  TraceHeader bad = header();
  bad.vehicles.push_back(bad.vehicles.front());
  EXPECT_NE(w.write_header(bad), std::nullopt);  // duplicate id
  bad = header();
  bad.step = 0ns;
  EXPECT_NE(w.write_header(bad), std::nullopt);
  ASSERT_EQ(w.write_header(header()), std::nullopt);
  EXPECT_NE(w.write_header(header()), std::nullopt);
  EXPECT_NE(w.write(0, state("ego", 0, std::nan(""), 1, 1, 0.0)), std::nullopt);
  EXPECT_NE(w.write(0, state("bad id!", 0, 0.0, 1, 1, 0.0)), std::nullopt);
  EXPECT_NE(w.write(0, state("ego", 0, 0.0, -1, 1, 0.0)), std::nullopt);
  EXPECT_NE(w.write(-2, state("ego", 0, 0.0, 1, 1, 0.0)), std::nullopt);
  MergeResponse r = response(1, Decision::consent, RejectReason::none, 1s);
  r.reason = static_cast<RejectReason>(9);
  EXPECT_NE(w.write(0, r), std::nullopt);
  EXPECT_NE(w.write_events({TraceEvent{1s, "", "ego", "", ""}}), std::nullopt);
  ASSERT_EQ(w.write_events({}), std::nullopt);
  EXPECT_NE(w.write_events({}), std::nullopt);
  EXPECT_NE(w.write(1, state("ego", 1, 0.0, 1, 1, 0.0)), std::nullopt);  // after the footer
  EXPECT_EQ(w.close(), std::nullopt);
  EXPECT_TRUE(std::holds_alternative<Trace>(read_trace(path)));
  std::filesystem::remove(path);
}

TEST(TraceWriter, UnwritablePathIsAnError) {
  auto opened = TraceWriter::open("/nonexistent-dir/x.trace");
  ASSERT_TRUE(std::holds_alternative<std::string>(opened));
  EXPECT_NE(std::get<std::string>(opened).find("/nonexistent-dir/x.trace"), std::string::npos);
}

// --- Digest ----------------------------------------------------------------------------------------------------

TEST(TraceDigest, HexIsSixteenDigits) {
  EXPECT_EQ(digest_hex(0), "0000000000000000");
  EXPECT_EQ(digest_hex(0xcbf29ce484222325ull), "cbf29ce484222325");
  EXPECT_EQ(trace_digest(Trace{}), 0xcbf29ce484222325ull);  // FNV-1a 64 of nothing: the offset basis
}

TEST(TraceDigest, StableThroughAFileAndInsensitiveToHeaderAndEvents) {
  const Trace t = small_trace();
  const std::uint64_t d = trace_digest(t);
  auto read = parse_trace(bytes_of(t));
  ASSERT_TRUE(std::holds_alternative<Trace>(read));
  EXPECT_EQ(trace_digest(std::get<Trace>(read)), d);

  Trace other = t;
  other.header.vendor = "cyclonedds";
  other.header.seed = 1;
  other.header.scenario = "renamed";
  other.header.until = 99s;
  other.header.params.rho_s = 0.2;
  other.events.clear();
  EXPECT_EQ(trace_digest(other), d);
}

TEST(TraceDigest, SensitiveToStepsAndFields) {
  const Trace t = small_trace();
  Trace moved = t;
  std::get<VehicleState>(moved.entries[0].second).position_m += 1e-9;
  EXPECT_NE(trace_digest(moved), trace_digest(t));
  Trace restepped = t;
  restepped.entries[0].first = 1;
  EXPECT_NE(trace_digest(restepped), trace_digest(t));
  Trace reordered = t;
  std::swap(reordered.entries[0], reordered.entries[1]);
  EXPECT_NE(trace_digest(reordered), trace_digest(t));
}

TEST(TraceDigest, SameTrialSameDigest) {
  // Two in-process runs of the same trial, recorded as make_trace does: the same digest.
  auto record = [](std::uint64_t seed) {
    sim::MergeTrialSetup setup;
    setup.flow_veh_h = 800.0;
    setup.time_cap = 20s;
    sim::World world = sim::make_merge_world(setup, seed);
    Trace t;
    const auto step_of = [&](Time at) { return at.count() / setup.step.count(); };
    for (const auto& s : world.states()) t.entries.emplace_back(step_of(s.stamp), s);
    world.on_message = [&](const Message& m, Time at) {
      if (is_recorded(topic_of(m))) t.entries.emplace_back(step_of(at), m);
    };
    while (world.now() < setup.time_cap) world.step();
    return t;
  };
  const Trace a = record(5);
  EXPECT_GT(a.entries.size(), 1000u);
  EXPECT_EQ(trace_digest(a), trace_digest(record(5)));
  EXPECT_NE(trace_digest(a), trace_digest(record(6)));
}

// --- Hostile bytes ---------------------------------------------------------------------------------------------

template <typename Check>
void expect_error(std::string_view bytes, Check check) {
  auto r = parse_trace(bytes);
  ASSERT_TRUE(std::holds_alternative<TraceError>(r));
  check(std::get<TraceError>(r));
}

TEST(TraceParse, EmptyInput) {
  expect_error("", [](const TraceError& e) {
    EXPECT_EQ(e.offset, 0u);
    EXPECT_NE(e.message.find("empty"), std::string::npos);
  });
}

TEST(TraceParse, EveryTruncationIsAnErrorOrAShorterTrace) {
  const Trace t = small_trace();
  const std::string bytes = bytes_of(t);
  std::size_t errors = 0;
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    auto r = parse_trace(std::string_view(bytes).substr(0, n));
    if (auto* e = std::get_if<TraceError>(&r)) {
      EXPECT_LE(e->offset, n);
      ++errors;
    } else {
      EXPECT_LE(std::get<Trace>(r).entries.size(), t.entries.size());
      EXPECT_TRUE(std::get<Trace>(r).events.empty());  // the footer is last: a cut never keeps it
    }
  }
  EXPECT_GT(errors, bytes.size() * 9 / 10);
}

TEST(TraceParse, CutInsideARecordNamesItsOffset) {
  const std::string header_only = bytes_of(Trace{header(), {}, {}});
  Trace t{header(), {{0, state("ego", 0, 1.0, 1, 1, 0.0)}}, {}};
  const std::string bytes = bytes_of(t);
  expect_error(std::string_view(bytes).substr(0, bytes.size() - 1), [&](const TraceError& e) {
    EXPECT_EQ(e.offset, header_only.size());
    EXPECT_NE(e.message.find("truncated"), std::string::npos);
  });
}

TEST(TraceParse, OversizedAndMalformedLengthPrefixes) {
  const std::string head = bytes_of(Trace{header(), {}, {}});
  expect_error(head + "\xff\xff\xff\xff\x0f", [&](const TraceError& e) {
    EXPECT_EQ(e.offset, head.size());
    EXPECT_NE(e.message.find("exceeds"), std::string::npos);
  });
  // 1 MiB + 1 (varint 0x100001) is one byte over the limit; the body need not even be there.
  expect_error(std::string("\x81\x80\x40", 3),
               [](const TraceError& e) { EXPECT_NE(e.message.find("exceeds"), std::string::npos); });
  expect_error(std::string("\xff\xff\xff\xff\xff\x01", 6),
               [](const TraceError& e) { EXPECT_NE(e.message.find("varint"), std::string::npos); });
  expect_error(std::string("\x80", 1),
               [](const TraceError& e) { EXPECT_NE(e.message.find("cut off"), std::string::npos); });
  expect_error(std::string("\x00", 1),
               [](const TraceError& e) { EXPECT_NE(e.message.find("empty record"), std::string::npos); });
}

pb::TraceRecord header_record(std::uint32_t schema) {
  pb::TraceRecord r;
  auto& h = *r.mutable_header();
  h.set_schema_version(schema);
  h.set_step_ns(100'000'000);
  auto& p = *h.mutable_params();
  const Params d;
  p.set_vehicle_length_m(d.vehicle_length_m);
  p.set_a_max_accel_mps2(d.a_max_accel_mps2);
  p.set_a_min_brake_mps2(d.a_min_brake_mps2);
  p.set_a_max_brake_mps2(d.a_max_brake_mps2);
  p.set_rho_s(d.rho_s);
  p.set_rho_human_s(d.rho_human_s);
  p.set_v_max_mps(d.v_max_mps);
  p.set_feedback_window_ns(d.feedback_window.count());
  p.set_lateral_duration_s(d.lateral_duration_s);
  p.set_lane_entry_progress(d.lane_entry_progress);
  p.set_accel_tolerance_mps2(d.accel_tolerance_mps2);
  p.set_state_freshness_ns(d.state_freshness.count());
  p.set_comfort_brake_mps2(d.comfort_brake_mps2);
  p.set_search_horizon_m(d.search_horizon_m);
  p.set_drop_back_speed_delta_mps(d.drop_back_speed_delta_mps);
  return r;
}

TEST(TraceParse, HandMadeHeaderIsAccepted) {
  EXPECT_TRUE(std::holds_alternative<Trace>(parse_trace(delimited(header_record(1)))));
}

TEST(TraceParse, WrongSchemaVersion) {
  for (std::uint32_t v : {0u, 2u, 0xFFFFFFFFu}) {
    expect_error(delimited(header_record(v)), [](const TraceError& e) {
      EXPECT_EQ(e.offset, 0u);
      EXPECT_NE(e.message.find("schema_version"), std::string::npos);
    });
  }
}

TEST(TraceParse, RecordOrder) {
  const std::string head = delimited(header_record(1));
  pb::TraceRecord footer;
  footer.mutable_footer();
  pb::TraceRecord entry;
  entry.mutable_entry()->set_step(0);
  auto& s = *entry.mutable_entry()->mutable_merge_status();
  s.set_vehicle("ego");
  const std::string e = delimited(entry);
  EXPECT_TRUE(std::holds_alternative<Trace>(parse_trace(head + e + delimited(footer))));
  expect_error(e + head,
               [](const TraceError& x) { EXPECT_NE(x.message.find("before the header"), std::string::npos); });
  expect_error(head + head, [](const TraceError& x) { EXPECT_NE(x.message.find("second header"), std::string::npos); });
  expect_error(head + delimited(footer) + e, [&](const TraceError& x) {
    EXPECT_EQ(x.offset, head.size() + delimited(footer).size());
    EXPECT_NE(x.message.find("after the footer"), std::string::npos);
  });
}

TEST(TraceParse, OutOfRangeValues) {
  const std::string head = delimited(header_record(1));
  auto entry_with = [&](auto fill) {
    pb::TraceRecord r;
    r.mutable_entry()->set_step(1);
    fill(*r.mutable_entry());
    return head + delimited(r);
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"decision", entry_with([](pb::TraceEntry& e) {
         auto& m = *e.mutable_merge_response();
         m.set_from("t1");
         m.set_to("ego");
         m.set_decision(2);
       })},
      {"reject reason", entry_with([](pb::TraceEntry& e) {
         auto& m = *e.mutable_merge_response();
         m.set_from("t1");
         m.set_to("ego");
         m.set_reason(5);
       })},
      {"phase", entry_with([](pb::TraceEntry& e) {
         auto& m = *e.mutable_merge_status();
         m.set_vehicle("ego");
         m.set_phase(static_cast<std::uint32_t>(last_merge_phase) + 1);
       })},
      {"status reason", entry_with([](pb::TraceEntry& e) {
         auto& m = *e.mutable_merge_status();
         m.set_vehicle("ego");
         m.set_reason(static_cast<std::uint32_t>(last_status_reason) + 1);
       })},
      {"16 bits", entry_with([](pb::TraceEntry& e) {
         auto& m = *e.mutable_merge_request();
         m.set_from("ego");
         m.set_to("t1");
         m.set_version(70000);
       })},
      {"not finite", entry_with([](pb::TraceEntry& e) {
         auto& m = *e.mutable_vehicle_state();
         m.set_id("ego");
         m.set_speed_mps(std::numeric_limits<double>::infinity());
       })},
      {"lane", entry_with([](pb::TraceEntry& e) {
         auto& m = *e.mutable_merge_intent();
         m.set_vehicle("ego");
         m.set_to_lane(16);
       })},
      {"epoch", entry_with([](pb::TraceEntry& e) {
         auto& m = *e.mutable_vehicle_state();
         m.set_id("ego");
         m.set_stamp_ns(-5);
       })},
      {"A-Za-z0-9", entry_with([](pb::TraceEntry& e) { e.mutable_vehicle_state()->set_id(""); })},
      {"without a message", entry_with([](pb::TraceEntry&) {})},
  };
  for (const auto& [needle, bytes] : cases) {
    expect_error(bytes, [&, n = needle](const TraceError& e) {
      EXPECT_EQ(e.offset, head.size()) << n;
      EXPECT_NE(e.message.find(n), std::string::npos) << n << ": " << e.message;
    });
  }
}

TEST(TraceParse, GarbageNeverCrashes) {
  std::mt19937_64 rng(20240601);  // fixed seed: the same bytes every run
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> length(0, 300);
  for (int i = 0; i < 5000; ++i) {
    std::string bytes(length(rng), '\0');
    for (auto& c : bytes) c = static_cast<char>(byte(rng));
    const auto r = parse_trace(bytes);
    if (const auto* e = std::get_if<TraceError>(&r)) {
      EXPECT_LE(e->offset, bytes.size());
    }
  }
}

TEST(TraceParse, MutatedTracesNeverCrash) {
  const std::string bytes = bytes_of(small_trace());
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> where(0, bytes.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  std::size_t read = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string m = bytes;
    for (int k = 0; k < 1 + i % 4; ++k) m[where(rng)] = static_cast<char>(byte(rng));
    const auto r = parse_trace(m);
    if (const auto* t = std::get_if<Trace>(&r)) {
      read += 1;
      summary_text(*t);  // whatever survives the checks, the summary and blame handle
      blame_text(*t);
    }
  }
  SUCCEED() << read << " mutated traces still parsed";
}

TEST(TraceRead, MissingFile) {
  auto r = read_trace(temp_path("does_not_exist.trace"));
  ASSERT_TRUE(std::holds_alternative<TraceError>(r));
  EXPECT_NE(std::get<TraceError>(r).message.find("cannot open"), std::string::npos);
}

// --- Summary and blame -----------------------------------------------------------------------------------------

TEST(TraceSummary, CountsTheNegotiation) {
  const TraceSummary s = summarize(small_trace());
  EXPECT_EQ(s.steps, 21u);
  EXPECT_EQ(s.first_step, 0);
  EXPECT_EQ(s.last_step, 20);
  EXPECT_EQ(s.last_stamp, 2s);
  EXPECT_EQ(s.per_topic[0], 42u);
  EXPECT_EQ(s.per_topic[1], 1u);
  EXPECT_EQ(s.per_topic[2], 3u);
  EXPECT_EQ(s.per_topic[3], 2u);
  EXPECT_EQ(s.per_topic[4], 2u);
  ASSERT_EQ(s.merges.size(), 1u);
  const MergeSummary& m = s.merges.front();
  EXPECT_EQ(m.vehicle, "ego");
  EXPECT_EQ(m.outcome, "completed");
  EXPECT_EQ(m.completed_at, 2s);
  EXPECT_EQ(m.started_at, 1s);
  EXPECT_EQ(m.requests, 3u);
  EXPECT_EQ(m.consents, 1u);
  EXPECT_EQ(m.rejects, 1u);
  EXPECT_EQ(m.timed_out, 1u);
  EXPECT_EQ(m.returns, 0u);
  EXPECT_EQ(m.last_reason, StatusReason::lane_reached);
}

TEST(TraceSummary, OutcomeWithoutCompletion) {
  Trace t = small_trace();
  t.entries.pop_back();  // the completed status
  t.entries.emplace_back(20, status(MergePhase::returned, StatusReason::f2_accelerated, 2, 2s));
  EXPECT_EQ(summarize(t).merges.front().outcome, "returned");
  t.entries.emplace_back(21, status(MergePhase::aborted, StatusReason::gave_up, 0, 2100ms));
  EXPECT_EQ(summarize(t).merges.front().outcome, "aborted");
  Trace unfinished = small_trace();
  unfinished.entries.pop_back();
  EXPECT_EQ(summarize(unfinished).merges.front().outcome, "unfinished");  // started, still moving at the end
  Trace none = small_trace();
  none.entries.clear();
  EXPECT_EQ(summarize(none).merges.front().outcome, "none");
}

TEST(TraceSummary, AnswerFromSomeoneElseIsNotAnAnswer) {
  Trace t = small_trace();
  MergeResponse stranger = response(3, Decision::consent, RejectReason::none, 700ms);
  stranger.from = "t9";
  t.entries.emplace_back(7, stranger);
  EXPECT_EQ(summarize(t).merges.front().timed_out, 1u);
  EXPECT_EQ(summarize(t).merges.front().consents, 1u);
}

TEST(TraceSummary, TextNamesEverything) {
  const std::string text = summary_text(small_trace());
  for (const char* needle :
       {"scenario 'fig2-small'", "seed 244837814094590", "vendor mixed", "vehicles: 2 (1 merging, 1 driving)",
        "ego  merging L1 -> L2, strategy new", "1 driving in L2, responder human: t1", "steps: 21 (0 .. 20)",
        "row_merge_request           3", "merging vehicle ego: completed, time cost 2.000 s",
        "requests sent 3, consents 1, rejects 1, timed out 1", "events: 2", "1.500 s  violation  ego / t1",
        "digest: "}) {
    EXPECT_NE(text.find(needle), std::string::npos) << needle << "\n" << text;
  }
  EXPECT_NE(text.find(digest_hex(trace_digest(small_trace()))), std::string::npos);
}

TEST(TraceBlame, NoCollision) {
  Trace t = small_trace();
  t.events.clear();
  EXPECT_EQ(blame_text(t), "no collision\n");
}

TEST(TraceBlame, FirstViolationOfEitherParty) {
  Trace t = small_trace();
  t.events = {TraceEvent{3s, "collision", "t1", "ego", ""},
              TraceEvent{2500ms, "violation", "t1", "ego", "entered_granted_area: d = 1 m < 100 m"},
              TraceEvent{1500ms, "violation", "ego", "t1", "entered_negotiable_area: d = 30 m < 108 m"},
              TraceEvent{1000ms, "violation", "t7", "t8", "closed_into_forbidden_area"},
              TraceEvent{1200ms, "vehicle_lost", "t1", "", ""}};
  const Blame b = blame(t);
  ASSERT_EQ(b.incidents.size(), 4u);
  EXPECT_EQ(b.incidents.front().vehicle, "t7");  // time order
  ASSERT_EQ(b.collisions.size(), 1u);
  ASSERT_TRUE(b.collisions.front().second.has_value());
  EXPECT_EQ(b.collisions.front().second->vehicle, "ego");
  const std::string text = blame_text(t);
  EXPECT_NE(text.find("3.000 s  collision  t1 hit ego"), std::string::npos) << text;
  EXPECT_NE(text.find("ego broke the right-of-way first (entered_negotiable_area"), std::string::npos) << text;
  EXPECT_EQ(text.find("no collision"), std::string::npos);
}

TEST(TraceBlame, CollisionWithoutViolation) {
  Trace t = small_trace();
  t.events = {TraceEvent{3s, "collision", "t1", "ego", ""}};
  EXPECT_NE(blame_text(t).find("no right-of-way violation recorded before it"), std::string::npos);
}

// --- Plot ------------------------------------------------------------------------------------------------------

TEST(TracePlot, ScriptAndDataForTheSmallTrace) {
  PlotOptions o;
  o.png_path = "/tmp/x.png";
  o.data_dir = "/tmp/d";
  auto made = time_space_plot(small_trace(), o);
  ASSERT_TRUE(std::holds_alternative<PlotFiles>(made));
  const PlotFiles& f = std::get<PlotFiles>(made);
  for (const char* needle : {"pngcairo", "set output '/tmp/x.png'", "time t [s]", "position x of the front bumper [m]",
                             "'/tmp/d/bands.dat'", "filledcurves", "Eq 6", "Eq 7", "merging vehicle in L1",
                             "merging vehicle in L2", "traffic in L2 (target lane)", "completed (lane_reached)"}) {
    EXPECT_NE(f.script.find(needle), std::string::npos) << needle << "\n" << f.script;
  }
  std::set<std::string> names;
  for (const auto& d : f.data) {
    names.insert(d.name);
    EXPECT_FALSE(d.content.empty()) << d.name;
  }
  for (const char* n : {"bands.dat", "traffic_lane2.dat", "merging_lane1.dat", "merging_lateral.dat",
                        "merging_lane2.dat", "requests.dat", "consents.dat", "rejects.dat", "statuses.dat"}) {
    EXPECT_TRUE(names.count(n)) << n;
  }
}

TEST(TracePlot, BandsAreFTwoAreasAheadOfFTwo) {
  // At 1.0 s (k = 10) the ego (19.75 m/s) moves sideways with t1 (19.75 m/s) behind it: the forbidden band starts
  // one vehicle length ahead of t1's front bumper and is F(f2,ego) long (Eq 6 with rho_human = 0.9 s).
  PlotOptions o;
  auto made = time_space_plot(small_trace(), o);
  ASSERT_TRUE(std::holds_alternative<PlotFiles>(made));
  for (const auto& d : std::get<PlotFiles>(made).data) {
    if (d.name != "bands.dat") continue;
    EXPECT_NE(d.content.find("1.000 64.000 "), std::string::npos) << d.content;  // 40 + 1.9 * 10 + 5
  }
}

TEST(TracePlot, NothingToDrawWithoutStates) {
  Trace t = small_trace();
  t.entries.clear();
  EXPECT_TRUE(std::holds_alternative<std::string>(time_space_plot(t, PlotOptions{})));
}

TEST(TracePlot, QuotesInPathsAreEscaped) {
  PlotOptions o;
  o.png_path = "/tmp/it's.png";
  auto made = time_space_plot(small_trace(), o);
  ASSERT_TRUE(std::holds_alternative<PlotFiles>(made));
  EXPECT_NE(std::get<PlotFiles>(made).script.find("set output '/tmp/it''s.png'"), std::string::npos);
}

}  // namespace
}  // namespace row::trace
