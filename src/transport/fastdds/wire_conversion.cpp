#include "wire_conversion.hpp"

#include <cstdint>
#include <type_traits>

#include "row/protocol/message_fields.hpp"

namespace row::transport::fastdds {
namespace {

// A field of the table (row/protocol/message_fields.hpp) onto the generated type and back: strings as they are,
// everything else as the number it travels as.
const std::string& out(const std::string& s) noexcept { return s; }
template <typename T, std::enable_if_t<!std::is_same_v<T, std::string>, int> = 0>
auto out(T v) noexcept {
  return as_number(v);
}
void in(std::string& member, const std::string& w) { member = w; }
template <typename T, typename W, std::enable_if_t<!std::is_same_v<T, std::string>, int> = 0>
void in(T& member, W w) noexcept {
  member = from_number<T>(w);
}

/// @return the key string of a message, or null for a keyless topic.
const std::string* key_of(const Message& m) noexcept {
  switch (topic_of(m)) {
    case Topic::vehicle_state: return &std::get<VehicleState>(m).id;
    case Topic::merge_intent: return &std::get<MergeIntent>(m).vehicle;
    case Topic::merge_request: return &std::get<MergeRequest>(m).from;
    case Topic::merge_response: return &std::get<MergeResponse>(m).from;
    case Topic::merge_status: return &std::get<MergeStatus>(m).vehicle;
    case Topic::clock_tick: return nullptr;
    case Topic::step_report: return &std::get<StepReport>(m).vehicle;
  }
  return nullptr;
}

}  // namespace

bool key_fits(const Message& m) noexcept {
  const std::string* key = key_of(m);
  return key == nullptr || key->size() <= max_key_length;
}

#define ROW_TO_WIRE(member, wire, trace) w.wire(out(m.member));
#define ROW_FROM_WIRE(member, wire, trace) in(m.member, w.wire());
#define ROW_DEFINE_CONVERSIONS(T)           \
  wire::T to_wire(const T& m) {             \
    wire::T w;                              \
    ROW_FIELDS_##T(ROW_TO_WIRE) return w;   \
  }                                         \
  T from_wire(const wire::T& w) {           \
    T m;                                    \
    ROW_FIELDS_##T(ROW_FROM_WIRE) return m; \
  }
ROW_MESSAGES(ROW_DEFINE_CONVERSIONS)
#undef ROW_DEFINE_CONVERSIONS
#undef ROW_FROM_WIRE
#undef ROW_TO_WIRE

}  // namespace row::transport::fastdds
