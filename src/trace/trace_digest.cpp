// trace_digest: FNV-1a 64 over the entries' records, as a replay fingerprint.
#include <cstdio>

#include "row/trace/trace.hpp"
#include "trace_codec.hpp"

namespace row::trace {
namespace {

constexpr std::uint64_t fnv_prime = 0x100000001b3ull;

std::uint64_t fnv1a(std::uint64_t h, const std::string& bytes) noexcept {
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= fnv_prime;
  }
  return h;
}

}  // namespace

void TraceDigester::add(const TraceEntry& entry) {
  const auto& [step, message] = entry;
  if (!is_recorded(topic_of(message))) return;
  hash_ = fnv1a(hash_, codec::delimited(codec::entry_record(step, message)));
}

std::uint64_t trace_digest(const Trace& trace) {
  TraceDigester digester;
  for (const auto& entry : trace.entries) digester.add(entry);
  return digester.value();
}

std::string digest_hex(std::uint64_t digest) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(digest));
  return buf;
}

}  // namespace row::trace
