/// @file
/// @brief Rng: the same seed gives the same sequence on every standard library (mt19937_64 is fixed by the
/// standard, the conversions are the project's own), and the log-normal headways of Eq 8-9 have the right mean.

#include "row/model/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace row {
namespace {

constexpr double kTolerance = 1e-12;
constexpr std::uint64_t kDefaultSeed = 5489;  ///< std::mt19937_64::default_seed

/// uniform() is the top 53 bits of one engine output times 2^-53.
double uniform_from_output(std::uint64_t engine_output) {
  return static_cast<double>(engine_output >> 11U) * 0x1.0p-53;
}

// --- Determinism -------------------------------------------------------------------------------------------------

TEST(Rng, SameSeedSameSequence) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.uniform(), b.uniform()) << "draw " << i;
    ASSERT_EQ(a.normal(), b.normal()) << "draw " << i;
    ASSERT_EQ(a.lognormal(1.0, 0.8), b.lognormal(1.0, 0.8)) << "draw " << i;
    ASSERT_EQ(a.bernoulli(0.5), b.bernoulli(0.5)) << "draw " << i;
  }
}

TEST(Rng, DifferentSeedsDifferentSequences) {
  Rng a(1);
  Rng b(2);
  int equal = 0;
  for (int i = 0; i < 100; ++i) equal += (a.uniform() == b.uniform()) ? 1 : 0;
  EXPECT_EQ(equal, 0);
}

TEST(Rng, FirstValuesOfTheDefaultSeedAreTheStandardMt19937_64Outputs) {
  // mt19937_64 with seed 5489 starts 14514284786278117030, 4620546740167642908, 13109570281517897720:
  //   14514284786278117030 >> 11 = 7087053118299861; * 2^-53 = 0.7868209548678019
  //    4620546740167642908 >> 11 = 2256126337972481; * 2^-53 = 0.2504803406880286
  //   13109570281517897720 >> 11 = 6401157364022410; * 2^-53 = 0.7106712289786554
  Rng rng(kDefaultSeed);
  EXPECT_EQ(rng.uniform(), uniform_from_output(14514284786278117030ULL));
  EXPECT_EQ(rng.uniform(), uniform_from_output(4620546740167642908ULL));
  EXPECT_EQ(rng.uniform(), uniform_from_output(13109570281517897720ULL));
  Rng again(kDefaultSeed);
  EXPECT_NEAR(again.uniform(), 0.7868209548678019, kTolerance);
  EXPECT_NEAR(again.uniform(), 0.2504803406880286, kTolerance);
  EXPECT_NEAR(again.uniform(), 0.7106712289786554, kTolerance);
}

TEST(Rng, TenThousandthValueIsTheOneTheStandardFixes) {
  // [rand.predef]: the 10000th consecutive invocation of a default-constructed mt19937_64 produces
  // 9981545732273789042. 9981545732273789042 >> 11 = 4873801627086811; * 2^-53 = 0.5411006783847329
  Rng rng(kDefaultSeed);
  for (int i = 1; i < 10000; ++i) rng.uniform();
  const double u = rng.uniform();
  EXPECT_EQ(u, uniform_from_output(9981545732273789042ULL));
  EXPECT_NEAR(u, 0.5411006783847329, kTolerance);
}

TEST(Rng, SplitIsSeededWithTheNextOutput) {
  // split() seeds a new generator with the parent's next engine output: the child of Rng(5489) is
  // Rng(14514284786278117030), and the parent goes on with its second output.
  Rng parent(kDefaultSeed);
  Rng child = parent.split();
  Rng expected_child(14514284786278117030ULL);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(child.uniform(), expected_child.uniform());
  EXPECT_EQ(parent.uniform(), uniform_from_output(4620546740167642908ULL));
}

// --- uniform ----------------------------------------------------------------------------------------------------

TEST(RngUniform, LiesInTheHalfOpenUnitInterval) {
  Rng rng(7);
  double sum = 0.0;
  constexpr int kDraws = 1'000'000;
  for (int i = 0; i < kDraws; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // Mean 1/2, standard error sqrt(1/12 / 1e6) = 0.00029: 0.002 is about 7 standard errors.
  EXPECT_NEAR(sum / kDraws, 0.5, 0.002);
}

TEST(RngUniform, LargestPossibleValueIsBelowOne) {
  // The largest engine output 2^64 - 1 gives (2^53 - 1) * 2^-53 = 1 - 2^-53 < 1.
  EXPECT_EQ(uniform_from_output(~std::uint64_t{0}), 1.0 - 0x1.0p-53);
  EXPECT_LT(uniform_from_output(~std::uint64_t{0}), 1.0);
  EXPECT_EQ(uniform_from_output(0), 0.0);
}

// --- bernoulli ----------------------------------------------------------------------------------------------------

TEST(RngBernoulli, EdgeProbabilities) {
  Rng rng(11);
  for (int i = 0; i < 10000; ++i) {
    ASSERT_FALSE(rng.bernoulli(0.0));
    ASSERT_FALSE(rng.bernoulli(-1.0));
    ASSERT_TRUE(rng.bernoulli(1.0));
    ASSERT_TRUE(rng.bernoulli(2.0));
  }
}

TEST(RngBernoulli, Frequency) {
  Rng rng(13);
  constexpr int kDraws = 200'000;
  int hits = 0;
  for (int i = 0; i < kDraws; ++i) hits += rng.bernoulli(0.3) ? 1 : 0;
  // Standard error sqrt(0.3*0.7/2e5) = 0.001: 0.005 is 5 standard errors.
  EXPECT_NEAR(static_cast<double>(hits) / kDraws, 0.3, 0.005);
}

// --- normal -------------------------------------------------------------------------------------------------------

TEST(RngNormal, MeanAndVariance) {
  Rng rng(17);
  constexpr int kDraws = 200'000;
  double sum = 0.0;
  double sum_sq = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double z = rng.normal();
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum_sq += z * z;
  }
  const double mean = sum / kDraws;
  const double variance = sum_sq / kDraws - mean * mean;
  // Standard errors: mean 1/sqrt(2e5) = 0.0022, variance sqrt(2/2e5) = 0.0032.
  EXPECT_NEAR(mean, 0.0, 0.012);
  EXPECT_NEAR(variance, 1.0, 0.016);
}

// --- Eq 8, Eq 9: log-normal headways --------------------------------------------------------------------------------

TEST(LognormalLocationForFlow, Eq9HandValue) {
  // lambda = 1200 veh/h, sigma = 0.8: mu = ln(3600/1200) - 0.8^2/2 = ln 3 - 0.32 = 1.0986123 - 0.32 = 0.7786123
  EXPECT_NEAR(lognormal_location_for_flow(1200.0, 0.8), std::log(3.0) - 0.32, kTolerance);
  EXPECT_NEAR(lognormal_location_for_flow(1200.0, 0.8), 0.7786122886681097, kTolerance);
  // lambda = 3600, sigma = 0: mu = ln 1 - 0 = 0
  EXPECT_EQ(lognormal_location_for_flow(3600.0, 0.0), 0.0);
}

TEST(LognormalLocationForFlow, Eq9ClosedFormOverTheFlowsOfFig9) {
  // exp(mu + sigma^2/2) = 3600 / lambda for lambda = 200 .. 1600 veh/h (Section 5.2).
  for (int flow = 200; flow <= 1600; flow += 100) {
    for (const double sigma : {0.4, 0.8, 1.2}) {
      const double mu = lognormal_location_for_flow(flow, sigma);
      EXPECT_NEAR(std::exp(mu + sigma * sigma / 2.0), 3600.0 / flow, 1e-9) << "lambda = " << flow;
    }
  }
}

TEST(RngLognormal, SampleMeanIsTheHeadwayOfEq9) {
  // lambda = 1200 veh/h, sigma = 0.8: E(h) = 3600/1200 = 3 s. Var(h) = (e^0.64 - 1) * 9 = 8.07, so the standard error
  // of a 200000-draw mean is 2.84 / 447 = 0.0064 s (0.2 %); the 1 % bound is about 4.7 standard errors. Fixed seed.
  const double sigma = 0.8;
  const double mu = lognormal_location_for_flow(1200.0, sigma);
  Rng rng(2024);
  constexpr int kDraws = 200'000;
  double sum = 0.0;
  std::vector<double> draws;
  draws.reserve(kDraws);
  for (int i = 0; i < kDraws; ++i) {
    const double h = rng.lognormal(mu, sigma);
    ASSERT_GT(h, 0.0);
    ASSERT_TRUE(std::isfinite(h));
    sum += h;
    draws.push_back(h);
  }
  const double mean = sum / kDraws;
  EXPECT_NEAR(mean, 3.0, 0.01 * 3.0);
  // The median of a log-normal is exp(mu) = 3 e^-0.32 = 2.1785 s; the sample median within 1 %.
  std::nth_element(draws.begin(), draws.begin() + kDraws / 2, draws.end());
  EXPECT_NEAR(draws[kDraws / 2], std::exp(mu), 0.01 * std::exp(mu));
}

TEST(RngLognormal, ZeroSigmaIsTheConstantExpMu) {
  Rng rng(3);
  for (int i = 0; i < 100; ++i) ASSERT_NEAR(rng.lognormal(1.0, 0.0), std::exp(1.0), kTolerance);
}

}  // namespace
}  // namespace row
