// Fuzz target: incoming samples through the seam's validation (include/row/protocol/validation.hpp).
//
// The core-only build has no CDR decoder that runs without a DDS participant, so the sample is built from the
// fuzzer's bytes field by field (sample_fields.hpp), as an adapter fills the project's message values from a
// decoded sample: the receiver's time, one byte for the topic, then every field of that topic's struct in the IDL's
// order (ids as arbitrary bytes, numbers with NaN / infinities / raw bits, enumerations as any octet, stamps as any
// int64). The seed corpus holds real samples of a recorded run in that form (make_validation_corpus).
//
// Properties checked beyond "no crash, no sanitizer report":
//  - validate is a pure function: the same answer twice;
//  - an accepted message has the guarantees the core relies on (valid ids, finite numbers, known enumerations);
//  - an accepted message renders (to_text) and orders (canonical_less is irreflexive);
//  - an accepted recorded message survives the trace format: serialize_trace then parse_trace gives it back equal.
#include <cmath>
#include <cstdint>
#include <string>
#include <variant>

#include "fuzz_input.hpp"
#include "row/protocol/message_text.hpp"
#include "row/protocol/validation.hpp"
#include "row/trace/trace.hpp"
#include "sample_fields.hpp"

namespace {

bool finite_state(const row::VehicleState& s) {
  return std::isfinite(s.position_m) && std::isfinite(s.speed_mps) && std::isfinite(s.accel_mps2) &&
         std::isfinite(s.lateral_progress);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  row::fuzz::FuzzInput in(data, size);
  const row::Time now = row::fuzz::receiver_time(in);
  const row::Message message = row::fuzz::decode_sample(in);
  const row::ValidationLimits limits;

  const auto refusal = row::validate(message, now, limits);
  ROW_FUZZ_CHECK(refusal == row::validate(message, now, limits));
  if (refusal) {
    ROW_FUZZ_CHECK(std::string(row::to_string(*refusal)) != "unknown");
    return 0;
  }

  // Accepted: what the core may now assume.
  ROW_FUZZ_CHECK(topic_of(message) == row::Topic::clock_tick || row::valid_vehicle_id(sender_of(message)));
  if (const auto* s = std::get_if<row::VehicleState>(&message)) ROW_FUZZ_CHECK(finite_state(*s));
  if (const auto* r = std::get_if<row::MergeRequest>(&message))
    ROW_FUZZ_CHECK(std::isfinite(r->gap_m) && r->from != r->to);
  ROW_FUZZ_CHECK(!row::to_text(message).empty());
  ROW_FUZZ_CHECK(!row::canonical_less(message, message));

  // Through the trace format and back.
  if (row::trace::is_recorded(topic_of(message))) {
    row::trace::Trace trace;
    trace.header.scenario = "fuzz";
    // A trace names every vehicle its records mention in its header (the reader refuses others).
    std::vector<row::VehicleId> ids{sender_of(message)};
    if (const auto* r = std::get_if<row::MergeRequest>(&message)) ids.push_back(r->to);
    if (const auto* r = std::get_if<row::MergeResponse>(&message)) ids.push_back(r->to);
    for (const auto& id : ids) {
      if (!id.empty() && (trace.header.vehicles.empty() || trace.header.vehicles.front().id != id)) {
        row::trace::TraceVehicle v;
        v.id = id;
        trace.header.vehicles.push_back(v);
      }
    }
    trace.entries.emplace_back(0, message);
    const auto bytes = row::trace::serialize_trace(trace);
    if (const auto* error = std::get_if<row::trace::TraceError>(&bytes)) {
      std::fprintf(stderr, "a message the seam accepts cannot be recorded: %s\n  %s\n",
                   row::trace::to_string(*error).c_str(), row::to_text(message).c_str());
      std::abort();
    }
    const auto back = row::trace::parse_trace(std::get<std::string>(bytes));
    ROW_FUZZ_CHECK(std::holds_alternative<row::trace::Trace>(back));
    const auto& entries = std::get<row::trace::Trace>(back).entries;
    ROW_FUZZ_CHECK(entries.size() == 1 && entries[0].first == 0 && entries[0].second == message);
  }
  return 0;
}
