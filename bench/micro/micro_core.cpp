// Google Benchmark microbenchmarks of the core: the area formulas, gap acceptance, one strategy step.
// `row_microbench` (built when libbenchmark-dev is found); docs/performance.md quotes it. Speeds are swept over the
// paper's range (Section 5.1: 0..v_max), so no branch is measured only on its fast path.
#include <benchmark/benchmark.h>

#include <memory>

#include "row/model/areas.hpp"
#include "row/model/gap_acceptance.hpp"
#include "row/vehicle/strategy.hpp"

namespace row {
namespace {

/// Ego and neighbour speeds 10..30 m/s, stepped by 0.5 m/s so the branch predictor sees varied input.
double speed_at(std::int64_t i) { return 10.0 + 0.5 * static_cast<double>(i % 41); }

void BM_ForbiddenF2(benchmark::State& state) {  // Eq 6
  const Params p;
  std::int64_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(forbidden_f2(speed_at(i), speed_at(i + 7), p));
    ++i;
  }
}
BENCHMARK(BM_ForbiddenF2);

void BM_NegotiableBoundaryF2(benchmark::State& state) {  // Eq 7
  const Params p;
  std::int64_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(negotiable_boundary_f2(speed_at(i), speed_at(i + 3), p));
    ++i;
  }
}
BENCHMARK(BM_NegotiableBoundaryF2);

void BM_RssSafeDistance(benchmark::State& state) {
  const Params p;
  std::int64_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rss_front(speed_at(i), speed_at(i + 5), p));
    ++i;
  }
}
BENCHMARK(BM_RssSafeDistance);

/// A scene with l1, l2 and f2 at gaps that move through every verdict as `i` grows.
GapScene scene_at(std::int64_t i) {
  GapScene s;
  s.v_ego_mps = speed_at(i);
  s.l1 = GapNeighbour{20.0 + static_cast<double>(i % 60), speed_at(i + 1), 0.0};
  s.l2 = GapNeighbour{5.0 + static_cast<double>(i % 80), speed_at(i + 2), 0.0};
  s.f2 = GapNeighbour{10.0 + static_cast<double>(i % 120), speed_at(i + 3), 0.0};
  return s;
}

void BM_ClassifyGap(benchmark::State& state) {  // Eq 2, then Eq 3
  const Params p;
  std::int64_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(classify_gap(scene_at(i), p));
    ++i;
  }
}
BENCHMARK(BM_ClassifyGap);

void BM_RssGap(benchmark::State& state) {
  const Params p;
  std::int64_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rss_gap(scene_at(i), p).accepted());
    ++i;
  }
}
BENCHMARK(BM_RssGap);

VehicleState vehicle(const char* id, LaneIndex lane, double position) {
  VehicleState v;
  v.id = id;
  v.lane = lane;
  v.target_lane = lane;
  v.position_m = position;
  v.speed_mps = 20.0;
  return v;
}

/// One step of a strategy in stage 1 (adjusting, looking for a gap): the ego in lane 1, six vehicles in lane 2 at
/// 25 m spacing, none far enough apart to merge, so every step runs the whole gap search. A fresh strategy every
/// 1,000 steps keeps it from reaching another stage.
void strategy_step(benchmark::State& state, StrategyKind kind) {
  const Params p;
  Perception perceived;
  const char* ids[] = {"a", "b", "c", "d", "e", "f"};
  for (int k = 0; k < 6; ++k) perceived[ids[k]] = Perceived{vehicle(ids[k], 2, -60.0 + 25.0 * k), false};
  VehicleState ego = vehicle("ego", 1, 0.0);
  std::unique_ptr<LaneChangeStrategy> strategy;
  std::int64_t i = 0;
  for (auto _ : state) {
    if (i % 1000 == 0) {
      state.PauseTiming();
      strategy = make_strategy(StrategySetup{kind, "ego", 1, 2, p});
      state.ResumeTiming();
    }
    StrategyInput in;
    in.now = std::chrono::milliseconds{100 * (i % 1000)};
    ego.stamp = in.now;
    in.ego = &ego;
    in.perceived = &perceived;
    benchmark::DoNotOptimize(strategy->step(in));
    ++i;
  }
}
void BM_NewStrategyStep(benchmark::State& state) { strategy_step(state, StrategyKind::new_strategy); }
void BM_RssStrategyStep(benchmark::State& state) { strategy_step(state, StrategyKind::rss); }
BENCHMARK(BM_NewStrategyStep);
BENCHMARK(BM_RssStrategyStep);

}  // namespace
}  // namespace row

BENCHMARK_MAIN();
