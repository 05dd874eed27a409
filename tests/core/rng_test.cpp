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

}  // namespace
}  // namespace firetrack::core
