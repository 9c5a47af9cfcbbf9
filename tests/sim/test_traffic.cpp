// Log-normal target-lane traffic (Eq 8, Eq 9).
#include <gtest/gtest.h>

#include <cmath>

#include "row/sim/traffic.hpp"

namespace row::sim {
namespace {

TEST(GenerateTraffic, MeanHeadwayMatchesTheFlow) {
  for (double flow : {400.0, 1200.0, 1600.0}) {
    Rng rng(11);
    TrafficSpec spec;
    spec.flow_veh_h = flow;
    spec.from_m = -2.0e6;
    spec.to_m = 0.0;
    const auto v = generate_traffic(spec, Params{}, rng);
    ASSERT_GT(v.size(), 1000U);
    const double mean_spacing = (v.front().position_m - v.back().position_m) / double(v.size() - 1);
    // E(h) = 3600 / lambda (Eq 9); spacing = h * 20 m/s. The minimum spacing (16.5 m, 0.83 s) lengthens the
    // shortest headways, which raises the mean by a few per cent at high flows.
    EXPECT_NEAR(mean_spacing / spec.speed_mps, 3600.0 / flow, 0.05 * 3600.0 / flow) << flow;
  }
}

TEST(GenerateTraffic, FrontToBackWithinRangeNoOverlap) {
  Rng rng(5);
  TrafficSpec spec;
  const auto v = generate_traffic(spec, Params{}, rng);
  ASSERT_FALSE(v.empty());
  EXPECT_LE(v.front().position_m, spec.to_m);
  EXPECT_GE(v.back().position_m, spec.from_m);
  for (std::size_t i = 1; i < v.size(); ++i) {
    // Nobody starts inside the forbidden area ahead: at 20 m/s F = 11.524 m (Eq 1-1, rho 0.1 s).
    EXPECT_GE(v[i - 1].position_m - v[i].position_m, Params{}.vehicle_length_m + 11.5238);
    EXPECT_EQ(v[i].lane, spec.lane);
    EXPECT_EQ(v[i].id, "t" + std::to_string(i));
  }
}

TEST(GenerateTraffic, SameSeedSameTraffic) {
  Rng a(99), b(99);
  const auto x = generate_traffic(TrafficSpec{}, Params{}, a);
  const auto y = generate_traffic(TrafficSpec{}, Params{}, b);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i].position_m, y[i].position_m);
}

}  // namespace
}  // namespace row::sim
