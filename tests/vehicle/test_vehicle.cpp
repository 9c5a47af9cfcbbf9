// The vehicle (src/vehicle/vehicle.cpp): the driving vehicle's cruise controller at its desired speed.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "row/vehicle/vehicle.hpp"

namespace row {
namespace {

constexpr Duration step = std::chrono::milliseconds{100};

VehicleSetup cruising(double speed_mps, double desired_mps) {
  VehicleSetup s;
  s.id = "f2";
  s.lane = 2;
  s.target_lane = 2;
  s.speed_mps = speed_mps;
  s.desired_speed_mps = desired_mps;
  return s;
}

// The controller's approach v' = v + 0.08 (v_d - v) stalls a few ulps short of v_d (18 -> 20 m/s settles at
// 19.99999999999998 m/s); the state then shows an acceleration of exactly 0, not a residual that a requester with
// tolerance 0 reads as an answer (accelerating: an implicit reject, or decelerating: an implicit consent).
TEST(Vehicle, ACruiseThatConvergedShowsExactlyZeroAcceleration) {
  for (const double start : {18.0, 22.0, 0.0}) {
    Vehicle v(cruising(start, 20.0), Params{}, Rng(1), nullptr);
    std::vector<Message> out;
    for (int k = 0; k < 1000; ++k) v.step(step * k, step, {}, {}, out);
    EXPECT_NEAR(v.state().speed_mps, 20.0, 1e-9) << "from " << start;
    EXPECT_EQ(v.state().accel_mps2, 0.0) << "from " << start << ": " << v.state().accel_mps2;
  }
}

TEST(Vehicle, OutsideTheDeadbandTheCruiseStillAccelerates) {
  Vehicle v(cruising(20.0 - 1e-6, 20.0), Params{}, Rng(1), nullptr);
  std::vector<Message> out;
  v.step(Time{}, step, {}, {}, out);
  EXPECT_GT(v.state().accel_mps2, 0.0);
  EXPECT_NEAR(v.state().accel_mps2, 0.8e-6, 1e-12);
}

TEST(Vehicle, AtItsDesiredSpeedTheCruiseIsExactlyZero) {
  Vehicle v(cruising(20.0, 20.0), Params{}, Rng(1), nullptr);
  std::vector<Message> out;
  v.step(Time{}, step, {}, {}, out);
  EXPECT_EQ(v.state().accel_mps2, 0.0);
  EXPECT_EQ(v.state().speed_mps, 20.0);
}

}  // namespace
}  // namespace row
