#pragma once
/// @file
/// @brief One incoming sample as the fuzzer's bytes, field by field (decode_sample), and the inverse for the seed
/// corpus (encode_sample): the receiver's time (8 bytes), the topic (1 byte, Message's alternative index), then the
/// fields of idl/row/messages.idl in order. Strings: a length byte and the bytes; numbers: a selector byte (>= 8:
/// the next 8 bytes are the double's bits; below: an edge value, see FuzzInput::number); integers little-endian.

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <variant>

#include "fuzz_input.hpp"
#include "row/protocol/messages.hpp"

namespace row::fuzz {

/// @return the receiver's own run time. Not outside input, so within a run's range (0 .. about 100 days), where
/// the seam's window arithmetic (now +- max_future / max_age) cannot overflow.
inline row::Time receiver_time(FuzzInput& in) {
  return row::Time{static_cast<std::int64_t>(in.integral<std::uint64_t>() % (std::uint64_t{1} << 53))};
}

inline row::Time stamp(FuzzInput& in) { return row::Time{in.integral<std::int64_t>()}; }

inline row::Message decode_sample(FuzzInput& in) {
  switch (in.integral<std::uint8_t>() % row::topic_count) {
    case 0: {
      row::VehicleState m;
      m.id = in.string();
      m.seq = in.integral<std::uint64_t>();
      m.stamp = stamp(in);
      m.position_m = in.number();
      m.lane = in.integral<std::int32_t>();
      m.target_lane = in.integral<std::int32_t>();
      m.speed_mps = in.number();
      m.accel_mps2 = in.number();
      m.lateral_progress = in.number();
      return m;
    }
    case 1: {
      row::MergeIntent m;
      m.vehicle = in.string();
      m.from_lane = in.integral<std::int32_t>();
      m.to_lane = in.integral<std::int32_t>();
      m.since = stamp(in);
      m.active = in.boolean();
      m.stamp = stamp(in);
      return m;
    }
    case 2: {
      row::MergeRequest m;
      m.version = in.integral<std::uint16_t>();
      m.request_id = in.integral<std::uint64_t>();
      m.from = in.string();
      m.to = in.string();
      m.target_lane = in.integral<std::int32_t>();
      m.sent_at = stamp(in);
      m.gap_m = in.number();
      return m;
    }
    case 3: {
      row::MergeResponse m;
      m.version = in.integral<std::uint16_t>();
      m.request_id = in.integral<std::uint64_t>();
      m.from = in.string();
      m.to = in.string();
      m.decision = static_cast<row::Decision>(in.integral<std::uint8_t>());
      m.reason = static_cast<row::RejectReason>(in.integral<std::uint8_t>());
      m.sent_at = stamp(in);
      return m;
    }
    case 4: {
      row::MergeStatus m;
      m.version = in.integral<std::uint16_t>();
      m.vehicle = in.string();
      m.request_id = in.integral<std::uint64_t>();
      m.phase = static_cast<row::MergePhase>(in.integral<std::uint8_t>());
      m.reason = static_cast<row::StatusReason>(in.integral<std::uint8_t>());
      m.stamp = stamp(in);
      return m;
    }
    case 5: {
      row::ClockTick m;
      m.step = in.integral<std::uint64_t>();
      m.time = stamp(in);
      m.expected_samples = in.integral<std::uint32_t>();
      return m;
    }
    default: {
      row::StepReport m;
      m.vehicle = in.string();
      m.step = in.integral<std::uint64_t>();
      m.samples_written = in.integral<std::uint32_t>();
      return m;
    }
  }
}

/// Writes a sample in the form decode_sample reads. Allocates.
class SampleWriter {
 public:
  template <typename T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
  SampleWriter& integral(T v) {
    const auto u = static_cast<std::make_unsigned_t<T>>(v);
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      bytes_.push_back(static_cast<char>(static_cast<std::uint8_t>(static_cast<std::uint64_t>(u) >> (8 * i))));
    }
    return *this;
  }
  template <typename E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  SampleWriter& integral(E v) {
    return integral(static_cast<std::underlying_type_t<E>>(v));
  }
  SampleWriter& number(double d) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &d, sizeof d);
    bytes_.push_back(static_cast<char>(15));  // selector: raw bits
    return integral(bits);
  }
  SampleWriter& string(const std::string& s) {
    bytes_.push_back(static_cast<char>(s.size()));  // callers pass at most 40 characters (valid ids: 31)
    bytes_ += s;
    return *this;
  }
  SampleWriter& stamp(row::Time t) { return integral(static_cast<std::int64_t>(t.count())); }
  SampleWriter& boolean(bool b) { return integral(static_cast<std::uint8_t>(b ? 1 : 0)); }
  const std::string& bytes() const noexcept { return bytes_; }

 private:
  std::string bytes_;
};

/// @return the bytes decode_sample turns into `m` received at `now`.
inline std::string encode_sample(const row::Message& m, row::Time now) {
  SampleWriter w;
  w.integral(static_cast<std::uint64_t>(now.count())).integral(static_cast<std::uint8_t>(m.index()));
  if (const auto* s = std::get_if<row::VehicleState>(&m)) {
    w.string(s->id).integral(s->seq).stamp(s->stamp).number(s->position_m).integral(s->lane).integral(s->target_lane);
    w.number(s->speed_mps).number(s->accel_mps2).number(s->lateral_progress);
  } else if (const auto* i = std::get_if<row::MergeIntent>(&m)) {
    w.string(i->vehicle).integral(i->from_lane).integral(i->to_lane).stamp(i->since).boolean(i->active).stamp(i->stamp);
  } else if (const auto* r = std::get_if<row::MergeRequest>(&m)) {
    w.integral(r->version).integral(r->request_id).string(r->from).string(r->to).integral(r->target_lane);
    w.stamp(r->sent_at).number(r->gap_m);
  } else if (const auto* a = std::get_if<row::MergeResponse>(&m)) {
    w.integral(a->version).integral(a->request_id).string(a->from).string(a->to).integral(a->decision);
    w.integral(a->reason).stamp(a->sent_at);
  } else if (const auto* st = std::get_if<row::MergeStatus>(&m)) {
    w.integral(st->version).string(st->vehicle).integral(st->request_id).integral(st->phase).integral(st->reason);
    w.stamp(st->stamp);
  } else if (const auto* c = std::get_if<row::ClockTick>(&m)) {
    w.integral(c->step).stamp(c->time).integral(c->expected_samples);
  } else if (const auto* p = std::get_if<row::StepReport>(&m)) {
    w.string(p->vehicle).integral(p->step).integral(p->samples_written);
  }
  return w.bytes();
}

}  // namespace row::fuzz
