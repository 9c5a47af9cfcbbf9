// row::trace: every message through a file and back, the digest, hostile bytes, summary, blame and the plot.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "row/io/input_file.hpp"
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

/// The record of an empty footer: the end record of a trace without events.
std::string footer_bytes() {
  pb::TraceRecord footer;
  footer.mutable_footer();
  return delimited(footer);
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

TEST(TraceRoundTrip, WithoutEventsAndWithInitialStep) {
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
  EXPECT_EQ(w.write_events({}), std::nullopt);
  EXPECT_EQ(w.close(), std::nullopt);
  auto read = read_trace(path);
  ASSERT_TRUE(std::holds_alternative<Trace>(read));
  EXPECT_TRUE(std::get<Trace>(read).entries.empty());
  std::filesystem::remove(path);
}

// Issue 19: what a writer has flushed is a readable trace while the writer is still open (a fleet killed after the
// flush leaves just that), and records written after the last flush are not on disk yet, so none is cut in half.
TEST(TraceWriter, AFlushedPrefixReadsWhileTheWriterIsOpen) {
  const std::string path = temp_path("flushed.trace");
  const Trace original = small_trace();
  auto opened = TraceWriter::open(path);
  ASSERT_TRUE(std::holds_alternative<TraceWriter>(opened));
  auto& w = std::get<TraceWriter>(opened);
  ASSERT_EQ(w.write_header(original.header), std::nullopt);
  // Without its end record the file is incomplete: refused by the strict reader, summarised as far as it goes.
  const auto header_only = summarize_file(path);
  ASSERT_TRUE(header_only.error.has_value());
  EXPECT_TRUE(header_only.error->incomplete) << to_string(*header_only.error);
  EXPECT_NE(header_only.text.find("steps: 0"), std::string::npos) << header_only.text;
  std::size_t flushed = 0;
  for (std::size_t i = 0; i < original.entries.size(); ++i) {
    ASSERT_EQ(w.write(original.entries[i].first, original.entries[i].second), std::nullopt);
    if (i == 9) {
      ASSERT_EQ(w.flush(), std::nullopt);
      flushed = i + 1;
    }
  }
  struct Count final : TraceSink {
    void on_header(const TraceHeader&) override {}
    void on_entry(const TraceEntry&) override { ++entries; }
    void on_events(const std::vector<TraceEvent>&) override { ++footers; }
    std::size_t entries = 0;
    std::size_t footers = 0;
  } prefix;
  const auto cut = stream_trace_file(path, prefix);
  ASSERT_TRUE(cut.has_value());
  EXPECT_TRUE(cut->incomplete) << to_string(*cut);
  EXPECT_EQ(prefix.entries, flushed);
  EXPECT_EQ(prefix.footers, 0U);
  EXPECT_FALSE(std::holds_alternative<Trace>(read_trace(path)));  // the strict reader refuses it
  ASSERT_EQ(w.write_events(original.events), std::nullopt);
  ASSERT_EQ(w.close(), std::nullopt);
  auto whole = read_trace(path);
  ASSERT_TRUE(std::holds_alternative<Trace>(whole));
  EXPECT_EQ(std::get<Trace>(whole).entries.size(), original.entries.size());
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
  EXPECT_NE(w.write(0, state("ghost", 0, 0.0, 1, 1, 0.0)), std::nullopt);  // not a vehicle of the header
  VehicleState reversing = state("ego", 0, 0.0, 1, 1, 0.0);
  reversing.speed_mps = -1e300;
  EXPECT_NE(w.write(0, reversing), std::nullopt);
  ASSERT_EQ(w.write(3, state("ego", 3, 0.0, 1, 1, 0.0)), std::nullopt);
  EXPECT_NE(w.write(2, state("t1", 2, 0.0, 2, 2, 0.0)), std::nullopt);  // a step back
  EXPECT_EQ(w.write(3, state("t1", 3, 0.0, 2, 2, 0.0)), std::nullopt);  // the same step again: its next message
  EXPECT_NE(w.write_events({TraceEvent{1s, "", "ego", "", ""}}), std::nullopt);
  EXPECT_NE(w.write_events({TraceEvent{1s, "collision", "ego", "ghost", ""}}), std::nullopt);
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

TEST(TraceParse, EveryTruncationIsAnError) {
  // The footer is the end record: a trace cut anywhere, at a record boundary too, is refused.
  const std::string bytes = bytes_of(small_trace());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    auto r = parse_trace(std::string_view(bytes).substr(0, n));
    ASSERT_TRUE(std::holds_alternative<TraceError>(r)) << "cut at " << n;
    EXPECT_LE(std::get<TraceError>(r).offset, n);
  }
  EXPECT_TRUE(std::holds_alternative<Trace>(parse_trace(bytes)));
}

TEST(TraceParse, CutAtARecordBoundaryIsIncomplete) {
  Trace t{header(), {{-1, state("ego", 0, 1.0, 1, 1, 0.0)}, {4, state("ego", 4, 2.0, 1, 1, 0.0)}}, {}};
  pb::TraceRecord footer;
  footer.mutable_footer();
  const std::string bytes = bytes_of(t);
  const std::string cut = bytes.substr(0, bytes.size() - delimited(footer).size());
  expect_error(cut, [&](const TraceError& e) {
    EXPECT_EQ(e.offset, cut.size());
    EXPECT_EQ(e.message, "trace ends after step 4 without its end record (footer): incomplete");
    EXPECT_TRUE(e.incomplete);
  });
  const std::string header_only = bytes_of(Trace{header(), {}, {}});
  expect_error(header_only.substr(0, header_only.size() - delimited(footer).size()), [](const TraceError& e) {
    EXPECT_EQ(e.message, "trace ends after its header without its end record (footer): incomplete");
    EXPECT_TRUE(e.incomplete);
  });
}

TEST(TraceParse, CutInsideARecordNamesItsOffset) {
  pb::TraceRecord footer;
  footer.mutable_footer();
  Trace t{header(), {{0, state("ego", 0, 1.0, 1, 1, 0.0)}}, {}};
  const std::string bytes = bytes_of(t);
  expect_error(std::string_view(bytes).substr(0, bytes.size() - 1), [&](const TraceError& e) {
    EXPECT_EQ(e.offset, bytes.size() - delimited(footer).size());  // the footer's record is the one cut
    EXPECT_NE(e.message.find("truncated"), std::string::npos);
  });
}

TEST(TraceParse, OversizedAndMalformedLengthPrefixes) {
  const std::string full = bytes_of(Trace{header(), {}, {}});
  const std::string head = full.substr(0, full.size() - footer_bytes().size());  // the header record alone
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
  for (const char* id : {"ego", "t1"}) {
    auto& v = *h.add_vehicles();
    v.set_id(id);
    v.set_role(std::string(id) == "ego" ? "merging" : "driving");
  }
  return r;
}

TEST(TraceParse, HandMadeHeaderIsAccepted) {
  EXPECT_TRUE(std::holds_alternative<Trace>(parse_trace(delimited(header_record(1)) + footer_bytes())));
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

// Each refusal names its record and says why in one line (docs/trace.md, "What the reader refuses").
TEST(TraceParse, RefusesWhatNoRunSays) {
  const std::string head = delimited(header_record(1));
  auto state_at = [](std::int64_t step, const char* id, auto fill) {
    pb::TraceRecord r;
    r.mutable_entry()->set_step(step);
    auto& v = *r.mutable_entry()->mutable_vehicle_state();
    v.set_id(id);
    fill(v);
    return delimited(r);
  };
  const auto plain = [](pb::VehicleState&) {};
  pb::TraceRecord ghost_event;
  auto& e = *ghost_event.mutable_footer()->add_events();
  e.set_kind("collision");
  e.set_vehicle("ego");
  e.set_other("ghost");
  pb::TraceRecord ghost_answer;
  ghost_answer.mutable_entry()->set_step(1);
  ghost_answer.mutable_entry()->mutable_merge_response()->set_from("ghost");
  ghost_answer.mutable_entry()->mutable_merge_response()->set_to("ego");
  struct Case {
    const char* name;
    std::string bytes;
    std::size_t offset;
    const char* message;
  };
  const std::string ok = state_at(5, "ego", plain);
  const std::vector<Case> cases = {
      {"unknown vehicle", head + state_at(0, "ghost", plain), head.size(),
       "record 1: entry: vehicle_state id 'ghost' is not a vehicle of the header"},
      {"answer from an unknown vehicle", head + delimited(ghost_answer), head.size(),
       "record 1: entry: merge_response from 'ghost' is not a vehicle of the header"},
      {"event about an unknown vehicle", head + delimited(ghost_event), head.size(),
       "record 1: footer: event 0: event other 'ghost' is not a vehicle of the header"},
      {"speed -1e300", head + state_at(0, "ego", [](pb::VehicleState& v) { v.set_speed_mps(-1e300); }), head.size(),
       "record 1: entry: vehicle_state speed_mps -1e+300 is outside 0 .. 60"},
      {"position 1e300", head + state_at(0, "ego", [](pb::VehicleState& v) { v.set_position_m(1e300); }), head.size(),
       "record 1: entry: vehicle_state position_m 1e+300 is outside -1e+07 .. 1e+07"},
      {"lateral progress 2", head + state_at(0, "ego", [](pb::VehicleState& v) { v.set_lateral_progress(2); }),
       head.size(), "record 1: entry: vehicle_state lateral_progress 2 is outside 0 .. 1"},
      {"step backwards", head + ok + state_at(4, "t1", plain), head.size() + ok.size(),
       "record 2: entry: step 4 after step 5: steps never go back"},
      {"step repeated after a later one", head + ok + state_at(6, "t1", plain) + state_at(5, "t1", plain),
       head.size() + ok.size() + state_at(6, "t1", plain).size(),
       "record 3: entry: step 5 after step 6: steps never go back"},
      {"cut at a record boundary", head + ok, head.size() + ok.size(),
       "trace ends after step 5 without its end record (footer): incomplete"},
  };
  for (const auto& c : cases) {
    expect_error(c.bytes, [&](const TraceError& error) {
      EXPECT_EQ(error.offset, c.offset) << c.name;
      EXPECT_EQ(error.message, c.message) << c.name;
      EXPECT_EQ(error.message.find('\n'), std::string::npos) << c.name;
    });
  }
  // The same step again, straight after itself, is the next message of that step: accepted.
  EXPECT_TRUE(std::holds_alternative<Trace>(parse_trace(head + ok + state_at(5, "t1", plain) + footer_bytes())));
}

// A file that is not a regular file is refused before it is read: a device would never end, a FIFO would block.
TEST(TraceRead, NotARegularFileIsRefusedAtOnce) {
  const std::string dir = temp_path("dir");
  std::filesystem::create_directories(dir);
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"/dev/zero", "cannot open: a character device, not a regular file"},
      {"/dev/urandom", "cannot open: a character device, not a regular file"},
      {dir, "cannot open: a directory, not a regular file"},
      {fifo, "cannot open: a FIFO, not a regular file"},
      {dir + "/missing.trace", "cannot open: No such file or directory"},
  };
  for (const auto& [path, message] : cases) {
    // Bounded: should the read block (a FIFO opened for reading waits for a writer), a writer opened here without
    // blocking releases it, and the test fails instead of hanging.
    std::promise<std::variant<Trace, TraceError>> promise;
    auto future = promise.get_future();
    std::thread reader([&promise, p = path] { promise.set_value(read_trace(p)); });
    if (future.wait_for(10s) != std::future_status::ready) {
      ADD_FAILURE() << path << ": read_trace blocked";
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) ::close(fd);
    }
    reader.join();
    const auto read = future.get();
    ASSERT_TRUE(std::holds_alternative<TraceError>(read)) << path;
    EXPECT_EQ(std::get<TraceError>(read).offset, 0u) << path;
    EXPECT_EQ(std::get<TraceError>(read).message, message) << path;
  }
  std::filesystem::remove_all(dir);
}

TEST(InputFile, LimitAndKind) {
  const std::string path = temp_path("limit.txt");
  { std::ofstream(path) << std::string(100, 'x'); }
  ASSERT_TRUE(std::holds_alternative<std::string>(io::read_input(path, 100)));
  EXPECT_EQ(std::get<std::string>(io::read_input(path, 100)).size(), 100u);
  const auto big = io::read_input(path, 99);
  ASSERT_TRUE(std::holds_alternative<io::InputError>(big));
  EXPECT_EQ(std::get<io::InputError>(big).reason, "100 bytes, more than the limit of 99 bytes for this kind of file");
  EXPECT_EQ(std::get<io::InputError>(io::read_input("", 10)).reason, "an empty path");
  EXPECT_EQ(std::get<io::InputError>(io::read_input("/dev/null", 10)).reason, "a character device, not a regular file");
  std::filesystem::remove(path);
}

// A trace read as a stream gives what the whole read gives, and its summary is the same text.
TEST(TraceRead, StreamedSummaryIsTheWholeOne) {
  const std::string path = temp_path("streamed.trace");
  const Trace t = small_trace();
  { std::ofstream(path, std::ios::binary) << bytes_of(t); }
  const auto summary = summary_text_of_file(path);
  ASSERT_TRUE(std::holds_alternative<std::string>(summary)) << to_string(std::get<TraceError>(summary));
  EXPECT_EQ(std::get<std::string>(summary), summary_text(t));
  const auto blamed = blame_text_of_file(path);
  ASSERT_TRUE(std::holds_alternative<std::string>(blamed));
  EXPECT_EQ(std::get<std::string>(blamed), blame_text(t));
  const auto fingerprint = fingerprint_of_file(path);
  ASSERT_TRUE(std::holds_alternative<TraceFingerprint>(fingerprint));
  EXPECT_EQ(std::get<TraceFingerprint>(fingerprint).entries, t.entries.size());
  EXPECT_EQ(std::get<TraceFingerprint>(fingerprint).digest, trace_digest(t));
  std::filesystem::remove(path);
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

/// small_trace without its completion: no completed status, and the ego's last state short of lane 2.
Trace without_completion() {
  Trace t = small_trace();
  t.entries.pop_back();  // the completed status
  for (auto& [k, m] : t.entries) {
    auto* v = std::get_if<VehicleState>(&m);
    if (v && v->id == "ego" && k == 20) *v = state("ego", 20, 140.0, 1, 2, 0.95);
  }
  return t;
}

TEST(TraceSummary, OutcomeWithoutCompletion) {
  Trace t = without_completion();
  t.entries.emplace_back(20, status(MergePhase::returned, StatusReason::f2_accelerated, 2, 2s));
  EXPECT_EQ(summarize(t).merges.front().outcome, "returned");
  t.entries.emplace_back(21, status(MergePhase::aborted, StatusReason::gave_up, 0, 2100ms));
  EXPECT_EQ(summarize(t).merges.front().outcome, "aborted");
  Trace unfinished = without_completion();
  EXPECT_EQ(summarize(unfinished).merges.front().outcome, "unfinished");  // started, still moving at the end
  Trace none = small_trace();
  none.entries.clear();
  EXPECT_EQ(summarize(none).merges.front().outcome, "none");
}

TEST(TraceSummary, TheStatesSayCompletedNotTheStatus) {
  // A completed status while the ego's states show lane 1 (issue 19: a forged MergeStatus): a claim, not taken.
  Trace forged = without_completion();
  forged.entries.emplace_back(20, status(MergePhase::completed, StatusReason::lane_reached, 2, 2s));
  const TraceSummary s = summarize(forged);
  EXPECT_EQ(s.merges.front().outcome, "unfinished");
  EXPECT_FALSE(s.merges.front().completed_at);
  ASSERT_EQ(s.contradicted.size(), 1u);
  EXPECT_EQ(s.contradicted[0].vehicle, "ego");
  EXPECT_NE(summary_text(forged).find("claims that contradict the motion (not taken): 1\n  2.000 s  ego completed\n"),
            std::string::npos)
      << summary_text(forged);
  // States in the target lane with no status at all: completed, at the stamp of the first such state.
  Trace silent = small_trace();
  silent.entries.pop_back();
  EXPECT_EQ(summarize(silent).merges.front().outcome, "completed");
  EXPECT_EQ(summarize(silent).merges.front().completed_at, 2s);
  EXPECT_TRUE(summarize(small_trace()).contradicted.empty());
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
