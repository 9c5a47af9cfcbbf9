#pragma once
/// @file
/// @brief The fuzzer's bytes as typed fields, front to back (the idea of libFuzzer's FuzzedDataProvider, in a form
/// that also builds with g++ for the corpus replay). Once the bytes run out every field reads as zero or empty.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

namespace row::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  /// @return the next sizeof(T) bytes as a T (little-endian), zero-padded when fewer remain.
  template <typename T>
  T integral() noexcept {
    static_assert(std::is_integral_v<T>);
    std::make_unsigned_t<T> u = 0;
    for (std::size_t i = 0; i < sizeof(T) && pos_ < size_; ++i) {
      u = static_cast<decltype(u)>(u | static_cast<decltype(u)>(static_cast<decltype(u)>(data_[pos_++]) << (8 * i)));
    }
    return static_cast<T>(u);
  }

  /// @return a double: one selector byte picks an edge value (NaN, +-inf, +-0, huge, tiny, a bound of the seam's
  /// limits) or the raw bits of the next 8 bytes, or a small integer. The edges reach every branch of a range check.
  double number() noexcept {
    const auto selector = integral<std::uint8_t>();
    switch (selector % 16) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -std::numeric_limits<double>::infinity();
      case 3: return -0.0;
      case 4: return std::numeric_limits<double>::max();
      case 5: return std::numeric_limits<double>::denorm_min();
      case 6: return static_cast<double>(integral<std::int16_t>());
      case 7: return static_cast<double>(integral<std::int32_t>()) / 1000.0;
      default: {
        const auto bits = integral<std::uint64_t>();
        double d = 0.0;
        std::memcpy(&d, &bits, sizeof d);
        return d;
      }
    }
  }

  /// @return a string of up to max_length bytes: a length byte, then that many bytes (fewer when they run out).
  std::string string(std::size_t max_length = 40) {
    const std::size_t length = integral<std::uint8_t>() % (max_length + 1);
    std::string s;
    for (std::size_t i = 0; i < length && pos_ < size_; ++i) s.push_back(static_cast<char>(data_[pos_++]));
    return s;
  }

  bool boolean() noexcept { return (integral<std::uint8_t>() & 1U) != 0; }
  bool empty() const noexcept { return pos_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace row::fuzz

/// A property of the code under test that must hold for every input: on failure, say which and abort (libFuzzer
/// then saves the input as a crash).
#define ROW_FUZZ_CHECK(cond)                                                                \
  do {                                                                                      \
    if (!(cond)) {                                                                          \
      std::fprintf(stderr, "%s:%d: fuzz property failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                         \
    }                                                                                       \
  } while (0)
