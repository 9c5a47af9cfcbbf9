// trace_digest: FNV-1a 64 over the entries' records, as a replay fingerprint.
#include <cstdio>

#include "row/trace/trace.hpp"
#include "trace_codec.hpp"

namespace row::trace {
namespace {

constexpr std::uint64_t fnv_offset_basis = 0xcbf29ce484222325ull;
constexpr std::uint64_t fnv_prime = 0x100000001b3ull;

std::uint64_t fnv1a(std::uint64_t h, const std::string& bytes) noexcept {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= fnv_prime;
  }
  return h;
}

}  // namespace

std::uint64_t trace_digest(const Trace& trace) {
  std::uint64_t h = fnv_offset_basis;
  for (const auto& [step, message] : trace.entries) {
    if (!is_recorded(topic_of(message))) continue;
    h = fnv1a(h, codec::delimited(codec::entry_record(step, message)));
  }
  return h;
}

std::string digest_hex(std::uint64_t digest) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(digest));
  return buf;
}

}  // namespace row::trace
