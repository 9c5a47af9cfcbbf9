#include "cyclonedds/wire_conversion.hpp"

#include <cstdint>
#include <string>
#include <type_traits>
#include <variant>

#include "row/protocol/message_fields.hpp"

namespace row::transport::cyclonedds {
namespace {

/// @return s's characters as the char* the generated C types use; dds_write only reads through it.
char* borrow(const std::string& s) noexcept { return const_cast<char*>(s.c_str()); }

/// @return a copy of a received C string; "" for a null pointer.
std::string copy(const char* s) { return s != nullptr ? std::string{s} : std::string{}; }

/// @return true when s holds no '\0' (it would end the C string early).
bool no_nul(const std::string& s) noexcept { return s.find('\0') == std::string::npos; }

// A field of the table (row/protocol/message_fields.hpp) onto the C type and back: strings borrowed (and copied
// back), everything else as the number it travels as.
char* out(const std::string& s) noexcept { return borrow(s); }
template <typename T, std::enable_if_t<!std::is_same_v<T, std::string>, int> = 0>
auto out(T v) noexcept {
  return as_number(v);
}
void in(std::string& member, const char* w) { member = copy(w); }
template <typename T, typename W, std::enable_if_t<!std::is_same_v<T, std::string>, int> = 0>
void in(T& member, W w) noexcept {
  member = from_number<T>(w);
}

}  // namespace

#define ROW_TO_WIRE(member, wire, trace) w.wire = out(v.member);
#define ROW_FROM_WIRE(member, wire, trace) in(v.member, w.wire);
#define ROW_DEFINE_CONVERSIONS(T)             \
  row_wire_##T to_wire(const T& v) noexcept { \
    row_wire_##T w{};                         \
    ROW_FIELDS_##T(ROW_TO_WIRE) return w;     \
  }                                           \
  T from_wire(const row_wire_##T& w) {        \
    T v;                                      \
    ROW_FIELDS_##T(ROW_FROM_WIRE) return v;   \
  }
ROW_MESSAGES(ROW_DEFINE_CONVERSIONS)
#undef ROW_DEFINE_CONVERSIONS
#undef ROW_FROM_WIRE
#undef ROW_TO_WIRE

bool wire_can_carry(const Message& message) noexcept {
  return std::visit(
      [](const auto& m) noexcept {
        bool carried = true;
        for_each_field(m, [&carried](const char*, const auto& field) noexcept {
          if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::string>) carried = carried && no_nul(field);
        });
        return carried;
      },
      message);
}

const dds_topic_descriptor_t* descriptor_of(Topic t) noexcept {
  switch (t) {
    case Topic::vehicle_state: return &row_wire_VehicleState_desc;
    case Topic::merge_intent: return &row_wire_MergeIntent_desc;
    case Topic::merge_request: return &row_wire_MergeRequest_desc;
    case Topic::merge_response: return &row_wire_MergeResponse_desc;
    case Topic::merge_status: return &row_wire_MergeStatus_desc;
    case Topic::clock_tick: return &row_wire_ClockTick_desc;
    case Topic::step_report: return &row_wire_StepReport_desc;
  }
  return nullptr;
}

dds_return_t write_message(dds_entity_t writer, const Message& message) noexcept {
  return std::visit(
      [writer](const auto& value) noexcept -> dds_return_t {
        const auto wire = to_wire(value);
        return dds_write(writer, &wire);
      },
      message);
}

Message message_from_sample(Topic t, const void* sample) {
  switch (t) {
    case Topic::vehicle_state: return from_wire(*static_cast<const row_wire_VehicleState*>(sample));
    case Topic::merge_intent: return from_wire(*static_cast<const row_wire_MergeIntent*>(sample));
    case Topic::merge_request: return from_wire(*static_cast<const row_wire_MergeRequest*>(sample));
    case Topic::merge_response: return from_wire(*static_cast<const row_wire_MergeResponse*>(sample));
    case Topic::merge_status: return from_wire(*static_cast<const row_wire_MergeStatus*>(sample));
    case Topic::clock_tick: return from_wire(*static_cast<const row_wire_ClockTick*>(sample));
    case Topic::step_report: return from_wire(*static_cast<const row_wire_StepReport*>(sample));
  }
  return Message{};  // unreachable: the backend makes readers for the enumerators above only
}

VehicleId vehicle_state_key(const void* sample) { return copy(static_cast<const row_wire_VehicleState*>(sample)->id); }

}  // namespace row::transport::cyclonedds
