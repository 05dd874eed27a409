// Golden values of the portable random numbers (core/rng): the fire's heat sources come from
// them, so a compiler, standard library or libm change that would move every fire fails here
// first. The expected values were computed by a second implementation: MT19937-64 written
// out from Matsumoto and Nishimura's mt19937-64.c in Python (it reproduces the C++ standard's
// check value below), with the same uniform and Box-Muller formulas as Rng, on glibc 2.36.

#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace firetrack::core {
namespace {

TEST(RngTest, TheStandardEngineGivesTheStandardsCheckValue) {
  // [rand.predef]: the 10000th consecutive invocation of a default-constructed
  // std::mt19937_64 produces 9981545732273789042.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

TEST(RngTest, UniformDrawsOfSeed101AreTheGoldenOnes) {
  // (x >> 11) x 2^-53 of the first four engine outputs: exact in a double.
  Rng rng(101);
  EXPECT_EQ(rng.Uniform01(), 0x1.f425eeef97570p-5);
  EXPECT_EQ(rng.Uniform01(), 0x1.0dae998e5b750p-5);
  EXPECT_EQ(rng.Uniform01(), 0x1.4496923836530p-1);
  EXPECT_EQ(rng.Uniform01(), 0x1.0e28154546242p-1);
}

TEST(RngTest, NormalDrawsAreTheGoldenOnes) {
  // Box-Muller, two engine outputs per draw; log, sqrt and cos of glibc. Bit for bit: a libm
  // that rounds one of them differently moves the fire, and this says so.
  Rng a(101);
  EXPECT_EQ(a.Normal(0.0, 1.0), 0x1.63b9df4f461a4p-2);
  EXPECT_EQ(a.Normal(0.0, 1.0), -0x1.657b74cae165cp+0);
  EXPECT_EQ(a.Normal(0.0, 1.0), 0x1.889d4d21b6ac9p-3);
  EXPECT_EQ(a.Normal(0.0, 1.0), -0x1.b26b193c97498p-1);
  Rng b(2026);  // the paper's intensity distribution, Normal(6, 2)
  EXPECT_EQ(b.Normal(6.0, 2.0), 0x1.40bdcc1dbdd2cp+2);
  EXPECT_EQ(b.Normal(6.0, 2.0), 0x1.88832e92db050p+2);
  EXPECT_EQ(b.Normal(6.0, 2.0), 0x1.5cdc40a34814ep+2);
}

TEST(RngTest, ATruncatedNormalRedrawsUntilInside) {
  // Seed 2026's Normal(6, 2) stream starts 5.01, 6.13, 5.45: with [5.5, 10] the first draw is
  // redrawn and the second taken.
  Rng rng(2026);
  EXPECT_EQ(rng.TruncatedNormal(6.0, 2.0, 5.5, 10.0), 0x1.88832e92db050p+2);
  EXPECT_THROW(rng.TruncatedNormal(6.0, 2.0, 3.0, 2.0), std::invalid_argument);
}

TEST(StreamRngTest, SplitMix64IsTheReferenceGenerator) {
  // Vigna's splitmix64.c from state 0: its first two outputs.
  EXPECT_EQ(SplitMix64(0), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(SplitMix64(0x9E3779B97F4A7C15ull), 0x6E789E6AA1B965F4ull);
}

TEST(StreamRngTest, ZigguratNormalsAreIndependentStandardNormals) {
  // 10^6 pairs (a, b) of consecutive ziggurat draws. Standard errors: 1e-3 for a mean or a correlation,
  // 1.4e-3 for a variance, 2.8e-3 for E[a^2 b^2] (var = 9 - 1), 9.8e-3 for E[a^4] (var =
  // 105 - 9), 4.7e-4 and 1.5e-4 for P(|a| < 1) = 0.682689 and P(a > 2) = 0.022750 (the
  // normal's); tolerances five of them.
  StreamRng rng(2024);
  constexpr int kPairs = 1000000;
  double sa = 0.0, sb = 0.0, saa = 0.0, sbb = 0.0, sab = 0.0, sa2b2 = 0.0, sa4 = 0.0, s_next = 0.0;
  int within_1 = 0, above_2 = 0, tail = 0;
  double last_b = 0.0;
  for (int k = 0; k < kPairs; ++k) {
    const double a = rng.StandardNormal();
    const double b = rng.StandardNormal();
    sa += a;
    sb += b;
    saa += a * a;
    sbb += b * b;
    sab += a * b;
    sa2b2 += a * a * b * b;
    sa4 += a * a * a * a;
    s_next += last_b * a;  // one pair's b against the next pair's a
    last_b = b;
    within_1 += std::abs(a) < 1.0;
    above_2 += b > 2.0;
    tail += std::abs(a) > 3.442619855899;  // beyond the ziggurat's R: its tail branch
  }
  const double n = kPairs;
  EXPECT_NEAR(sa / n, 0.0, 5e-3);
  EXPECT_NEAR(sb / n, 0.0, 5e-3);
  EXPECT_NEAR(saa / n, 1.0, 7e-3);
  EXPECT_NEAR(sbb / n, 1.0, 7e-3);
  EXPECT_NEAR(sab / n, 0.0, 5e-3);
  EXPECT_NEAR(sa2b2 / n, 1.0, 0.014);  // uncorrelated squares: independent, not only uncorrelated
  EXPECT_NEAR(s_next / n, 0.0, 5e-3);
  EXPECT_NEAR(sa4 / n, 3.0, 0.05);
  EXPECT_NEAR(within_1 / n, 0.682689, 2.4e-3);
  EXPECT_NEAR(above_2 / n, 0.022750, 7.5e-4);
  EXPECT_NEAR(tail / n, 5.7614e-4, 1.2e-4);  // erfc(R / sqrt 2); standard error 2.4e-5
  // The same seed, the same draws.
  StreamRng x(9), y(9);
  for (int k = 0; k < 200; ++k) ASSERT_EQ(x.StandardNormal(), y.StandardNormal());
}

}  // namespace
}  // namespace firetrack::core
