// make_validation_corpus TRACE OUTDIR: the seed corpus of fuzz_validation from a recorded run. Writes the first two
// samples of each recorded topic in TRACE (states, intents, requests, responses, statuses), each as received 1 ms
// after it was sent, plus the clock ticks and step reports of the trace's first two steps (which traces do not
// record), in the form of sample_fields.hpp. The committed corpus came from
//   make_validation_corpus tests/fuzz/corpus/trace/make_trace-seed3-cap3s-request-reject.trace
//   tests/fuzz/corpus/validation
#include <array>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <variant>

#include "row/trace/trace.hpp"
#include "sample_fields.hpp"

namespace {

row::Time sent_at(const row::Message& m) {
  if (const auto* s = std::get_if<row::VehicleState>(&m)) return s->stamp;
  if (const auto* i = std::get_if<row::MergeIntent>(&m)) return i->stamp;
  if (const auto* r = std::get_if<row::MergeRequest>(&m)) return r->sent_at;
  if (const auto* a = std::get_if<row::MergeResponse>(&m)) return a->sent_at;
  if (const auto* s = std::get_if<row::MergeStatus>(&m)) return s->stamp;
  if (const auto* c = std::get_if<row::ClockTick>(&m)) return c->time;
  return row::Time{};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: make_validation_corpus TRACE OUTDIR\n";
    return 2;
  }
  const auto read = row::trace::read_trace(argv[1]);
  if (const auto* error = std::get_if<row::trace::TraceError>(&read)) {
    std::cerr << "make_validation_corpus: " << argv[1] << ": " << row::trace::to_string(*error) << '\n';
    return 1;
  }
  const auto& trace = std::get<row::trace::Trace>(read);
  std::map<std::string, row::Message> samples;  // file name -> sample
  std::array<int, row::topic_count> taken{};
  std::map<std::int64_t, std::map<row::VehicleId, std::uint32_t>> written;  // step -> vehicle -> samples
  for (const auto& [step, message] : trace.entries) {
    const auto topic = static_cast<std::size_t>(topic_of(message));
    if (taken[topic] < 2) {
      samples[std::string(row::topic_name(topic_of(message))) + "-" + std::to_string(taken[topic]++)] = message;
    }
    ++written[step][row::sender_of(message)];
  }
  int ticks = 0;
  for (const auto& [step, per_vehicle] : written) {
    if (step < 0) continue;
    if (ticks++ == 2) break;
    std::uint32_t total = 0;
    for (const auto& [vehicle, n] : per_vehicle) total += n;
    samples["row_clock_tick-" + std::to_string(step)] =
        row::ClockTick{static_cast<std::uint64_t>(step), trace.header.step * step, total};
    const auto& [vehicle, n] = *per_vehicle.begin();
    samples["row_step_report-" + std::to_string(step)] = row::StepReport{vehicle, static_cast<std::uint64_t>(step), n};
  }
  for (const auto& [name, message] : samples) {
    const std::string path = std::string(argv[2]) + "/" + name + ".sample";
    std::ofstream out(path, std::ios::binary);
    out << row::fuzz::encode_sample(message, sent_at(message) + std::chrono::milliseconds{1});
    if (!out) {
      std::cerr << "make_validation_corpus: cannot write " << path << '\n';
      return 1;
    }
  }
  std::cout << "wrote " << samples.size() << " samples to " << argv[2] << '\n';
  return 0;
}
