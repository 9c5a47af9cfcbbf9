#pragma once
/// @file
/// @brief One incoming sample as the fuzzer's bytes, field by field (decode_sample), and the inverse for the seed
/// corpus (encode_sample): the receiver's time (8 bytes), the topic (1 byte, Message's alternative index), then the
/// fields of idl/row/messages.idl in order (the table of row/protocol/message_fields.hpp). Strings: a length byte and
/// the bytes; numbers: a selector byte (>= 8: the next 8 bytes are the double's bits; below: an edge value, see
/// FuzzInput::number); integers little-endian.

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <variant>

#include "fuzz_input.hpp"
#include "row/protocol/message_fields.hpp"

namespace row::fuzz {

/// @return the receiver's own run time. Not outside input, so within a run's range (0 .. about 100 days), where
/// the seam's window arithmetic (now +- max_future / max_age) cannot overflow.
inline row::Time receiver_time(FuzzInput& in) {
  return row::Time{static_cast<std::int64_t>(in.integral<std::uint64_t>() % (std::uint64_t{1} << 53))};
}

inline row::Time stamp(FuzzInput& in) { return row::Time{in.integral<std::int64_t>()}; }

/// One field of the table (row/protocol/message_fields.hpp) from the fuzzer's bytes.
inline void read_field(FuzzInput& in, std::string& f) { f = in.string(); }
inline void read_field(FuzzInput& in, row::Time& f) { f = stamp(in); }
inline void read_field(FuzzInput& in, bool& f) { f = in.boolean(); }
inline void read_field(FuzzInput& in, double& f) { f = in.number(); }
template <typename T, std::enable_if_t<std::is_integral_v<T> || std::is_enum_v<T>, int> = 0>
void read_field(FuzzInput& in, T& f) {
  if constexpr (std::is_enum_v<T>) {
    f = static_cast<T>(in.integral<std::uint8_t>());  // the wire's octet: any raw number
  } else {
    f = in.integral<T>();
  }
}

/// A message of the alternative the topic byte names, its fields in the table's order.
template <std::size_t I>
row::Message decode_alternative(FuzzInput& in) {
  std::variant_alternative_t<I, row::Message> m;
  row::for_each_field(m, [&in](const char*, auto& field) { read_field(in, field); });
  return m;
}

inline row::Message decode_sample(FuzzInput& in) {
  switch (in.integral<std::uint8_t>() % row::topic_count) {
    case 0: return decode_alternative<0>(in);
    case 1: return decode_alternative<1>(in);
    case 2: return decode_alternative<2>(in);
    case 3: return decode_alternative<3>(in);
    case 4: return decode_alternative<4>(in);
    case 5: return decode_alternative<5>(in);
    default: return decode_alternative<6>(in);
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
  /// One field of the table, as read_field reads it.
  SampleWriter& field(const std::string& s) { return string(s); }
  SampleWriter& field(row::Time t) { return stamp(t); }
  SampleWriter& field(bool b) { return boolean(b); }
  SampleWriter& field(double d) { return number(d); }
  template <typename T, std::enable_if_t<std::is_integral_v<T> || std::is_enum_v<T>, int> = 0>
  SampleWriter& field(T v) {
    if constexpr (std::is_enum_v<T>) {
      return integral(static_cast<std::uint8_t>(v));
    } else {
      return integral(v);
    }
  }
  const std::string& bytes() const noexcept { return bytes_; }

 private:
  std::string bytes_;
};

/// @return the bytes decode_sample turns into `m` received at `now`.
inline std::string encode_sample(const row::Message& m, row::Time now) {
  SampleWriter w;
  w.integral(static_cast<std::uint64_t>(now.count())).integral(static_cast<std::uint8_t>(m.index()));
  std::visit([&w](const auto& x) { row::for_each_field(x, [&w](const char*, const auto& field) { w.field(field); }); },
             m);
  return w.bytes();
}

}  // namespace row::fuzz
