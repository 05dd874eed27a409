// Axis ticks of the figures (plot/plot_canvas.hpp): ordinary ranges give the 1-2-5 ticks a
// reader expects; degenerate ranges (span 0, one ulp, wider than the doubles, a step below
// the ulp, k x step that no longer advances) give at most kMaxAxisTicks increasing ticks
// inside the range, where the tick loop used to append without end (issue 22).

#include "plot/plot_canvas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace firetrack::plot {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kTiny = std::numeric_limits<double>::denorm_min();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// What every tick list must be: at most the documented maximum, finite, inside [lo, hi],
// strictly increasing.
void ExpectSaneTicks(const std::vector<double>& ticks, double lo, double hi, const std::string& what) {
  EXPECT_LE(ticks.size(), static_cast<std::size_t>(kMaxAxisTicks)) << what;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_TRUE(std::isfinite(ticks[i])) << what << " tick " << i;
    EXPECT_GE(ticks[i], lo) << what << " tick " << i;
    EXPECT_LE(ticks[i], hi) << what << " tick " << i;
    if (i > 0) {
      EXPECT_GT(ticks[i], ticks[i - 1]) << what << " tick " << i;
    }
  }
}

TEST(TickValuesTest, OrdinaryRangesGiveTheMultiplesOfTheStep) {
  // Oracle by hand: the multiples of 200 in [0, 1000], of 0.2 in [-0.05, 1.05].
  EXPECT_EQ(TickValues(0.0, 1000.0, 200.0), (std::vector<double>{0.0, 200.0, 400.0, 600.0, 800.0, 1000.0}));
  const std::vector<double> fifths = TickValues(-0.05, 1.05, 0.2);
  ASSERT_EQ(fifths.size(), 6u);
  for (std::size_t i = 0; i < fifths.size(); ++i) EXPECT_NEAR(fifths[i], 0.2 * static_cast<double>(i), 1e-15);
  // An end tick within the slack (1e-9 of the range) is kept, and clamped into the range.
  const std::vector<double> ends = TickValues(1e-12, 1.0 - 1e-12, 0.5);
  ASSERT_EQ(ends.size(), 3u);
  EXPECT_EQ(ends.front(), 1e-12);
  EXPECT_EQ(ends.back(), 1.0 - 1e-12);
  // No "-0".
  const std::vector<double> signed_ticks = TickValues(-1.0, 1.0, 0.5);
  ASSERT_EQ(signed_ticks.size(), 5u);
  EXPECT_FALSE(std::signbit(signed_ticks[2]));
}

TEST(TickValuesTest, DegenerateRangesGiveFewIncreasingTicksInsideTheRange) {
  struct Range {
    std::string name;
    double lo, hi;
  };
  const std::vector<Range> ranges{
      {"one ulp at 1", 1.0, std::nextafter(1.0, 2.0)},
      {"one ulp at 1e300", 1e300, std::nextafter(1e300, kMax)},
      {"one subnormal", 0.0, kTiny},
      {"eight subnormals", -4.0 * kTiny, 4.0 * kTiny},
      {"[-1e308, 1e308]: the span overflows", -1e308, 1e308},
      {"every double", -kMax, kMax},
      {"one ulp below the largest", std::nextafter(kMax, 0.0), kMax},
      {"k beyond 2^53, where k + 1 == k", 1e17, 1e17 + 64.0},
  };
  for (const Range& r : ranges) {
    for (const int intervals : {1, 5, 10}) {
      const double step = NiceTickStep(r.lo, r.hi, intervals);
      EXPECT_TRUE(std::isfinite(step) && step > 0.0) << r.name << ": step " << step;
      ExpectSaneTicks(TickValues(r.lo, r.hi, step), r.lo, r.hi, r.name + ", NiceTickStep");
    }
    // Steps no caller should pass: far below the ulp (k x step stops advancing), the
    // smallest subnormal, far above the range.
    for (const double step : {1.0, 1e-300, kTiny, 1e300, kMax}) {
      ExpectSaneTicks(TickValues(r.lo, r.hi, step), r.lo, r.hi, r.name + ", step " + std::to_string(step));
    }
  }
}

TEST(TickValuesTest, AnEmptyRangeOrABoundThatIsNotFiniteGivesNoTicks) {
  EXPECT_TRUE(TickValues(1.0, 1.0, 0.1).empty());   // span 0
  EXPECT_TRUE(TickValues(2.0, 1.0, 0.1).empty());   // reversed
  EXPECT_TRUE(TickValues(-kInf, kInf, 1.0).empty());  // what the OAT figure used to pass
  EXPECT_TRUE(TickValues(kNaN, 1.0, 0.1).empty());
  for (const double step : {0.0, -1.0, kNaN, kInf}) EXPECT_TRUE(TickValues(0.0, 1.0, step).empty()) << step;
}

TEST(TickValuesTest, AStepTooFineForItsRangeGivesAtMostTheMaximum) {
  // 0 .. 0.99 in steps of 0.01: exactly kMaxAxisTicks = 100 multiples, all returned.
  static_assert(kMaxAxisTicks == 100);
  EXPECT_EQ(TickValues(0.0, 0.99, 0.01).size(), 100u);
  // One more multiple, or a billion: none rather than a flood.
  EXPECT_TRUE(TickValues(0.0, 1.0, 0.01).empty());
  EXPECT_TRUE(TickValues(0.0, 1.0, 1e-9).empty());
}

TEST(NiceTickStepTest, StepsAreOneTwoOrFiveTimesAPowerOfTenAndAlwaysFinite) {
  EXPECT_DOUBLE_EQ(NiceTickStep(1.1, 6), 0.2);
  EXPECT_DOUBLE_EQ(NiceTickStep(5.6e-4, 6), 1e-4);
  // Oracle by hand: 2e308 / 5 = 4e307; the next 1-2-5 step is 5e307.
  EXPECT_DOUBLE_EQ(NiceTickStep(-1e308, 1e308, 5), 5e307);
  // One interval over every double would need 2e308 or more: the largest double instead.
  EXPECT_EQ(NiceTickStep(-kMax, kMax, 1), kMax);
  // A span that underflows on division: still a positive step.
  EXPECT_GT(NiceTickStep(kTiny, 10), 0.0);
  EXPECT_EQ(NiceTickStep(0.0, 5), 1.0);
  EXPECT_EQ(NiceTickStep(kInf, 5), 1.0);
  EXPECT_EQ(NiceTickStep(1.0, 1.0, 5), 1.0);
}

TEST(PaddedAxisRangeTest, OneUlpIsWidenedAndOverflowingSpansStayFinite) {
  // One ulp at 1, at least 1e-9 wide after: ticks at distinct values, bounds inside.
  const double next = std::nextafter(1.0, 2.0);
  const AxisRange ulp = PaddedAxisRange(1.0, next, 0.05, 1e-9);
  EXPECT_LE(ulp.lo, 1.0);
  EXPECT_GE(ulp.hi, next);
  EXPECT_GE(ulp.hi - ulp.lo, 1e-9 * (1.0 - 1e-6));
  const std::vector<double> ticks = TickValues(ulp.lo, ulp.hi, NiceTickStep(ulp.lo, ulp.hi, 5));
  EXPECT_GE(ticks.size(), 3u);
  ExpectSaneTicks(ticks, ulp.lo, ulp.hi, "one ulp, widened");
  // [-1e308, 1e308] with 5 % of 2e308 each side: [-1.1e308, 1.1e308], by hand.
  const AxisRange wide = PaddedAxisRange(-1e308, 1e308, 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(wide.lo, -1.1e308);
  EXPECT_DOUBLE_EQ(wide.hi, 1.1e308);
  // Beyond the doubles: clamped to them.
  const AxisRange all = PaddedAxisRange(-kMax, kMax, 0.05, 1e-9);
  EXPECT_EQ(all.lo, -kMax);
  EXPECT_EQ(all.hi, kMax);
  // A single value, 0: at least the smallest normal double wide.
  const AxisRange zero = PaddedAxisRange(0.0, 0.0, 0.05, 1e-9);
  EXPECT_GE(zero.hi - zero.lo, std::numeric_limits<double>::min());
  // Nothing to show: [0, 1].
  EXPECT_EQ(PaddedAxisRange(kNaN, 1.0, 0.05, 1e-9).hi, 1.0);
  EXPECT_EQ(PaddedAxisRange(2.0, 1.0, 0.05, 1e-9).lo, 0.0);
}

TEST(AxisFractionTest, ARangeWiderThanTheDoublesMapsToFinitePixels) {
  EXPECT_EQ(AxisFraction(0.0, -1e308, 1e308), 0.5);
  EXPECT_EQ(AxisFraction(-1e308, -1e308, 1e308), 0.0);
  EXPECT_EQ(AxisFraction(1e308, -1e308, 1e308), 1.0);
  const PlotFrame frame{10.0, 20.0, 400.0, 200.0, -kMax, kMax, -kMax, kMax};
  const core::Vec2 centre = frame.ToPixel(0.0, 0.0);
  EXPECT_DOUBLE_EQ(centre.x(), 210.0);
  EXPECT_DOUBLE_EQ(centre.y(), 120.0);
  // An ordinary frame, by hand: x 25 of [0, 100] is a quarter across, y 75 a quarter down.
  const PlotFrame plain{0.0, 0.0, 400.0, 200.0, 0.0, 100.0, 0.0, 100.0};
  EXPECT_DOUBLE_EQ(plain.ToPixel(25.0, 75.0).x(), 100.0);
  EXPECT_DOUBLE_EQ(plain.ToPixel(25.0, 75.0).y(), 50.0);
}

TEST(FormatFixedTest, HugeValuesPrintShortlyAndSmallOnesWithTheirDecimals) {
  EXPECT_EQ(FormatFixed(0.34167, 3), "0.342");
  EXPECT_EQ(FormatFixed(-0.0001, 2), "0.00");
  EXPECT_EQ(FormatFixed(1e308, 0), "1e+308");  // "%.0f" would print 309 digits
  EXPECT_EQ(FormatFixed(-5e307, 0), "-5e+307");
}

}  // namespace
}  // namespace firetrack::plot
