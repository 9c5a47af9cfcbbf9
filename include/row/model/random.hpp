#pragma once
/// @file
/// @brief A seeded random generator whose every output is fixed by the C++ standard, so that the same seed gives
/// the same traffic and the same answers on every standard library.
///
/// std::mt19937_64's output sequence is specified by the standard; the std:: distributions are not. This class
/// therefore converts the engine's bits itself: uniform doubles from the top 53 bits, normals by Box-Muller.

#include <cmath>
#include <cstdint>
#include <random>

namespace row {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// @return a uniform double in [0, 1).
  double uniform() noexcept { return static_cast<double>(engine_() >> 11U) * 0x1.0p-53; }

  /// @return true with probability p (p <= 0 never, p >= 1 always).
  bool bernoulli(double p) noexcept { return uniform() < p; }

  /// @return a standard normal variate (Box-Muller; one uniform pair per call, the second value is not kept).
  double normal() noexcept {
    const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
  }

  /// @return a log-normal variate exp(mu + sigma Z) (Eq 8).
  double lognormal(double mu, double sigma) noexcept { return std::exp(mu + sigma * normal()); }

  /// @return a new generator seeded from this one; streams split this way are independent of call order elsewhere.
  Rng split() noexcept { return Rng(engine_()); }

 private:
  static constexpr double pi = 3.14159265358979323846;
  std::mt19937_64 engine_;
};

/// Eq 9: E(h) = 3600 / lambda = exp(mu + sigma^2 / 2). @return mu for a flow of lambda veh/h and scale sigma.
inline double lognormal_location_for_flow(double flow_veh_h, double sigma) noexcept {
  return std::log(3600.0 / flow_veh_h) - sigma * sigma / 2.0;
}

}  // namespace row
