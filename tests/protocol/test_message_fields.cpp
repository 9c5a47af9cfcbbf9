// The field table (row/protocol/message_fields.hpp): it lists every member of every message, in the order of
// idl/row/messages.idl, and every field it lists counts in equality.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "row/protocol/message_fields.hpp"

namespace row {
namespace {

// How many members an aggregate has: the most initialisers `T{...}` takes (each converts to any member type). The
// probes leave members out on purpose.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
struct AnyField {
  template <typename U>
  operator U() const;  // unevaluated only
};
template <typename T, typename... A>
constexpr auto takes(int) -> decltype(T{std::declval<A>()...}, true) {
  return true;
}
template <typename T, typename... A>
constexpr bool takes(...) {
  return false;
}
template <typename T, typename... A>
constexpr std::size_t member_count() {
  if constexpr (takes<T, A..., AnyField>(0)) {
    return member_count<T, A..., AnyField>();
  } else {
    return sizeof...(A);
  }
}
#pragma GCC diagnostic pop
template <typename T>
std::size_t table_count() {
  std::size_t n = 0;
  T m;
  for_each_field(m, [&n](const char*, const auto&) { ++n; });
  return n;
}

// A new member of a message that is not in the table would go on no wire and into no trace: caught here.
#define ROW_TABLE_LISTS_EVERY_MEMBER(T)  \
  static_assert(std::is_aggregate_v<T>); \
  TEST(MessageFields, TheTableListsEveryMemberOf##T) { EXPECT_EQ(table_count<T>(), member_count<T>()); }
ROW_MESSAGES(ROW_TABLE_LISTS_EVERY_MEMBER)
#undef ROW_TABLE_LISTS_EVERY_MEMBER

std::vector<std::string> wire_names(const Message& m) {
  std::vector<std::string> names;
  std::visit(
      [&names](const auto& x) { for_each_field(x, [&names](const char* n, const auto&) { names.push_back(n); }); }, m);
  return names;
}

TEST(MessageFields, WireNamesAreTheIdlFieldsInOrder) {
  EXPECT_EQ(wire_names(MergeRequest{}), (std::vector<std::string>{"version", "from_id", "request_id", "to_id",
                                                                  "target_lane", "sent_at_ns", "gap_m"}));
  EXPECT_EQ(wire_names(VehicleState{}),
            (std::vector<std::string>{"id", "seq", "stamp_ns", "position_m", "lane", "target_lane", "speed_mps",
                                      "accel_mps2", "lateral_progress", "negotiates", "grant_to", "grant_request",
                                      "echo_to", "echo_request", "echo_answer", "echo_reason"}));
  EXPECT_EQ(wire_names(ClockTick{}), (std::vector<std::string>{"step", "time_ns", "expected_samples"}));
}

// Change one field at a time (the visitor writes it): each change makes the copy unequal.
template <typename T>
void each_field_counts_in_equality() {
  const T original{};
  std::size_t fields = 0;
  for_each_field(T{}, [&fields](const char*, const auto&) { ++fields; });
  for (std::size_t k = 0; k < fields; ++k) {
    T changed{};
    std::size_t i = 0;
    for_each_field(changed, [&](const char*, auto& f) {
      using F = std::decay_t<decltype(f)>;
      if (i++ != k) return;
      if constexpr (std::is_same_v<F, std::string>) {
        f = "x";
      } else if constexpr (std::is_same_v<F, Time>) {
        f = Time{1};
      } else if constexpr (std::is_same_v<F, bool>) {
        f = !f;
      } else {
        f = static_cast<F>(static_cast<int>(f) + 1);
      }
    });
    EXPECT_FALSE(changed == original) << "field " << k;
  }
}

TEST(MessageFields, EveryFieldOfTheTableCountsInEquality) {
  each_field_counts_in_equality<VehicleState>();
  each_field_counts_in_equality<MergeIntent>();
  each_field_counts_in_equality<MergeRequest>();
  each_field_counts_in_equality<MergeResponse>();
  each_field_counts_in_equality<MergeStatus>();
  each_field_counts_in_equality<ClockTick>();
  each_field_counts_in_equality<StepReport>();
}

}  // namespace
}  // namespace row
