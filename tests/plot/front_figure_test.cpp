#include "plot/front_figure.hpp"

#include <cairo/cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "tests/plot/png_probe.hpp"
#include "tests/test_support.hpp"

namespace firetrack::plot {
namespace {

namespace fs = std::filesystem;
using test::Head;
using test::LoadPng;
using test::PixelAt;
using test::Rgb;
using test::Surface;
using test::TempDir;

// A front as the paper's energy model gives it: FC in 0.6..1.0, RE within 0.3415..0.3420
// (falling as FC rises), a population of 20 behind it, one earlier generation.
FrontFigure PaperLikeFigure() {
  FrontFigure fig;
  fig.front = {{0.60, 0.34200}, {0.70, 0.34192}, {0.80, 0.34181},
               {0.88, 0.34172}, {0.95, 0.34160}, {1.00, 0.34150}};
  fig.population = fig.front;
  for (int i = 0; i < 14; ++i) {
    fig.population.push_back({0.55 + 0.03 * i, 0.34195 - 0.00003 * i - 0.00002 * (i % 3)});
  }
  fig.balanced = 3;
  fig.history = {{{0.50, 0.34170}, {0.75, 0.34160}, {0.90, 0.34152}}};
  fig.title = "NSGA-II front, synthetic, generation 20";
  fig.subtitle = "20 individuals, 6 on the front";
  return fig;
}

// True when `step` is 1, 2 or 5 times a power of ten.
bool IsNiceStep(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  return std::abs(mantissa - 1.0) < 1e-6 || std::abs(mantissa - 2.0) < 1e-6 ||
         std::abs(mantissa - 5.0) < 1e-6;
}

// The tick labels of [lo, hi] at `step` with `decimals` ("%.*f", as the figure prints them).
std::set<std::string> TickLabels(double lo, double hi, double step, int decimals) {
  std::set<std::string> labels;
  for (double k = std::ceil(lo / step); k * step <= hi; k += 1.0) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, k * step);
    labels.insert(buffer);
  }
  return labels;
}

TEST(FrontFigureTest, RangesAdaptSoThatNearlyEqualEnergiesFillThePlot) {
  const FrontFigure fig = PaperLikeFigure();
  const FrontFigureLayout layout = MakeFrontFigureLayout(fig);
  EXPECT_EQ(layout.width_px, 900);
  EXPECT_EQ(layout.height_px, 700);

  // RE spans 0.3415..0.3420: the axis hugs it with a small margin, ticks every 1e-4.
  EXPECT_LT(layout.re_min, 0.3415);
  EXPECT_GT(layout.re_min, 0.3414);
  EXPECT_GT(layout.re_max, 0.3420);
  EXPECT_LT(layout.re_max, 0.3421);
  EXPECT_NEAR(layout.re_step, 1e-4, 1e-12);
  EXPECT_EQ(layout.re_decimals, 4);
  // FC spans 0.5..1.0 (history included): ticks every 0.1, one decimal.
  EXPECT_LT(layout.fc_min, 0.5);
  EXPECT_GT(layout.fc_max, 1.0);
  EXPECT_NEAR(layout.fc_step, 0.1, 1e-12);
  EXPECT_EQ(layout.fc_decimals, 1);

  // The highest and lowest RE lie most of the plot height apart, both inside it.
  const core::Vec2 top = layout.ToPixel(fig.front.front());
  const core::Vec2 bottom = layout.ToPixel(fig.front.back());
  EXPECT_GT(bottom.y() - top.y(), 0.8 * layout.plot_height_px);
  EXPECT_GT(top.y(), layout.plot_top_px);
  EXPECT_LT(bottom.y(), layout.plot_top_px + layout.plot_height_px);
  EXPECT_GT(bottom.x(), top.x()) << "higher coverage is further right";
}

TEST(FrontFigureTest, TickStepsAreNiceAndTheirLabelsTellTicksApart) {
  for (const auto& [lo, hi] : {std::pair{0.0, 1.0}, std::pair{0.3415, 0.3420},
                               std::pair{0.6, 1.0}, std::pair{0.123, 0.1234567}}) {
    FrontFigure fig;
    fig.population = {{lo, lo}, {hi, hi}};
    const FrontFigureLayout layout = MakeFrontFigureLayout(fig);
    EXPECT_TRUE(IsNiceStep(layout.fc_step)) << layout.fc_step;
    EXPECT_TRUE(IsNiceStep(layout.re_step)) << layout.re_step;
    const double ticks = (layout.re_max - layout.re_min) / layout.re_step;
    EXPECT_GE(ticks, 2.0) << lo << ".." << hi;
    EXPECT_LE(ticks, 8.0) << lo << ".." << hi;
    const std::set<std::string> labels =
        TickLabels(layout.re_min, layout.re_max, layout.re_step, layout.re_decimals);
    EXPECT_GE(labels.size(), static_cast<std::size_t>(std::floor(ticks)))
        << "every tick has its own label";
  }
  // FC 0.8..1.0: the span 0.224 takes steps of 0.05, printed with two decimals.
  FrontFigure fig;
  fig.front = {{0.8, 0.5}, {1.0, 0.4}};
  const FrontFigureLayout layout = MakeFrontFigureLayout(fig);
  EXPECT_NEAR(layout.fc_step, 0.05, 1e-12);
  EXPECT_EQ(layout.fc_decimals, 2);
}

TEST(FrontFigureTest, RendersPngAndSvgWithTheBalancedMarkerAtItsPoint) {
  TempDir dir;
  const fs::path png = dir.path() / "front.png";
  const fs::path svg = dir.path() / "front.svg";
  const FrontFigure fig = PaperLikeFigure();
  RenderFrontFigure(fig, png, svg);

  // Both files exist, nothing else (no temporary files left behind).
  ASSERT_TRUE(fs::exists(png));
  ASSERT_TRUE(fs::exists(svg));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
  const std::string svg_head = Head(svg, 5);
  EXPECT_TRUE(svg_head == "<?xml" || svg_head.rfind("<svg", 0) == 0) << svg_head;

  // The PNG reads back at the layout's size.
  const FrontFigureLayout layout = MakeFrontFigureLayout(fig);
  const Surface image = LoadPng(png);
  ASSERT_EQ(cairo_surface_status(image.get()), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(image.get()), layout.width_px);
  EXPECT_EQ(cairo_image_surface_get_height(image.get()), layout.height_px);

  // The balanced point is the orange marker.
  const Rgb balanced = PixelAt(image.get(), layout.ToPixel(fig.front[3]));
  EXPECT_GT(balanced.r, 220);
  EXPECT_GT(balanced.g, 100);
  EXPECT_LT(balanced.g, 160);
  EXPECT_LT(balanced.b, 60);

  // Another front point is a blue dot.
  const Rgb front = PixelAt(image.get(), layout.ToPixel(fig.front[0]));
  EXPECT_GT(front.b, front.r + 80);
  EXPECT_GT(front.b, front.g + 40);

  // A population point off the front is grey.
  const Rgb grey = PixelAt(image.get(), layout.ToPixel(fig.population.back()));
  EXPECT_LT(std::abs(grey.r - grey.g), 8);
  EXPECT_LT(std::abs(grey.g - grey.b), 8);
  EXPECT_LT(grey.r, 200);

  // The empty upper right corner of the plot is white.
  const Rgb empty = PixelAt(image.get(), layout.ToPixel({0.98, 0.34198}));
  EXPECT_GE(empty.r, 250);
  EXPECT_GE(empty.g, 250);
  EXPECT_GE(empty.b, 250);
}

TEST(FrontFigureTest, DegenerateInputsRender) {
  TempDir dir;
  FrontFigure single;
  single.population = {{0.8, 0.3417}};
  single.front = single.population;
  single.balanced = 0;
  FrontFigure equal;
  equal.population.assign(5, FrontPoint{0.9, 0.3417});
  equal.front = {{0.9, 0.3417}};
  equal.balanced = 0;
  equal.history = {{{0.9, 0.3417}}, {}};
  FrontFigure empty;
  empty.title = "no individuals";
  FrontFigure non_finite;
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  non_finite.population = {{kNan, 0.5}, {0.5, std::numeric_limits<double>::infinity()}};
  non_finite.front = {{kNan, kNan}};
  non_finite.balanced = 0;

  int n = 0;
  for (const FrontFigure* fig : {&single, &equal, &empty, &non_finite}) {
    const fs::path png = dir.path() / ("f" + std::to_string(n) + ".png");
    const fs::path svg = dir.path() / ("f" + std::to_string(n) + ".svg");
    ++n;
    EXPECT_NO_THROW(RenderFrontFigure(*fig, png, svg)) << n;
    EXPECT_TRUE(fs::exists(png)) << n;
    EXPECT_TRUE(fs::exists(svg)) << n;
    const FrontFigureLayout layout = MakeFrontFigureLayout(*fig);
    EXPECT_TRUE(std::isfinite(layout.fc_min) && std::isfinite(layout.re_max)) << n;
    EXPECT_GT(layout.fc_max, layout.fc_min) << n;
    EXPECT_GT(layout.re_max, layout.re_min) << n;
  }

  // A single value (or all equal) sits mid-plot in a small default span.
  const FrontFigureLayout layout = MakeFrontFigureLayout(single);
  EXPECT_NEAR(layout.re_max - layout.re_min, 0.01, 1e-12);
  const core::Vec2 c = layout.ToPixel(single.front[0]);
  EXPECT_NEAR(c.x(), layout.plot_left_px + 0.5 * layout.plot_width_px, 1e-6);
  EXPECT_NEAR(c.y(), layout.plot_top_px + 0.5 * layout.plot_height_px, 1e-6);
  const Surface image = LoadPng(dir.path() / "f0.png");
  ASSERT_EQ(cairo_surface_status(image.get()), CAIRO_STATUS_SUCCESS);
  EXPECT_GT(PixelAt(image.get(), c).r, 220) << "the balanced marker";

  // Without values the axes show [0, 1].
  const FrontFigureLayout none = MakeFrontFigureLayout(empty);
  EXPECT_DOUBLE_EQ(none.fc_min, 0.0);
  EXPECT_DOUBLE_EQ(none.fc_max, 1.0);
  EXPECT_DOUBLE_EQ(none.re_min, 0.0);
  EXPECT_DOUBLE_EQ(none.re_max, 1.0);
}

TEST(FrontFigureTest, InconsistentBalancedIndexIsRejectedBeforeAnyFileIsWritten) {
  TempDir dir;
  FrontFigure fig = PaperLikeFigure();
  fig.balanced = static_cast<int>(fig.front.size());
  EXPECT_THROW(RenderFrontFigure(fig, dir.path() / "a.png", dir.path() / "a.svg"),
               std::invalid_argument);
  fig.balanced = -2;
  EXPECT_THROW(RenderFrontFigure(fig, dir.path() / "a.png", dir.path() / "a.svg"),
               std::invalid_argument);
  fig.front.clear();
  fig.balanced = 0;
  EXPECT_THROW(RenderFrontFigure(fig, dir.path() / "a.png", dir.path() / "a.svg"),
               std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
}  // namespace firetrack::plot
