#include "plot/fire_figure.hpp"

#include <cairo/cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <string>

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

constexpr double kCellM = 10.0;  // synthetic grid cell [m]
constexpr int kCells = 200;      // 200 x 200 cells of 10 m = the 2000 m AOI

// A burnt rectangle [800, 1200] x [800, 1100] m with values growing along x, its four
// corner cells as boundary points, a UAV over the fire's south edge and one far away.
FireFigure SyntheticFigure() {
  FireFigure fig;
  fig.cell_m = kCellM;
  fig.nx = kCells;
  fig.ny = kCells;
  fig.fim_value.assign(static_cast<std::size_t>(kCells) * kCells, 0.0);
  for (int iy = 80; iy < 110; ++iy) {
    for (int ix = 80; ix < 120; ++ix) {
      fig.fim_value[static_cast<std::size_t>(iy) * kCells + ix] = std::exp(0.1 * (ix - 80));
    }
  }
  fig.boundary = {{805.0f, 805.0f, 1.0}, {1195.0f, 805.0f, 50.0}, {1195.0f, 1095.0f, 50.0},
                  {805.0f, 1095.0f, 1.0}};
  fig.uav_p_W = {core::Vec3(1000.0, 800.0, 150.0), core::Vec3(400.0, 1600.0, 120.0)};
  fig.tracks = {{core::Vec2(100.0, 100.0), core::Vec2(1000.0, 800.0)},
                {core::Vec2(100.0, 100.0), core::Vec2(400.0, 1600.0)}};
  fig.title = "synthetic  FC 1.000  RE 0.500";
  fig.subtitle = "2 UAVs, 4 boundary points";
  return fig;
}

TEST(FireFigureTest, LayoutPutsTheAoiCornersOnTheSquareMapCorners) {
  const FigureLayout layout = MakeFireFigureLayout(core::Aoi{});
  EXPECT_DOUBLE_EQ(layout.plot_width_px, layout.plot_height_px);
  EXPECT_NEAR(layout.plot_width_px, 900.0, 1e-9);
  EXPECT_GT(layout.width_px, layout.plot_left_px + layout.plot_width_px);
  EXPECT_GT(layout.height_px, layout.plot_top_px + layout.plot_height_px);
  // World y up is image y down: (0, 0) is the bottom-left corner of the map.
  const core::Vec2 origin = layout.ToPixel(core::Vec2(0.0, 0.0));
  EXPECT_DOUBLE_EQ(origin.x(), layout.plot_left_px);
  EXPECT_DOUBLE_EQ(origin.y(), layout.plot_top_px + layout.plot_height_px);
  const core::Vec2 far = layout.ToPixel(core::Vec2(2000.0, 2000.0));
  EXPECT_DOUBLE_EQ(far.x(), layout.plot_left_px + layout.plot_width_px);
  EXPECT_DOUBLE_EQ(far.y(), layout.plot_top_px);
}

TEST(FireFigureTest, RendersPngAndSvgWithBoundaryRedCoverageGreenAndWhiteBackground) {
  TempDir dir;
  const fs::path png = dir.path() / "final.png";
  const fs::path svg = dir.path() / "final.svg";
  const FireFigure fig = SyntheticFigure();
  RenderFireFigure(fig, png, svg);

  // Both files exist, nothing else (no temporary files left behind).
  ASSERT_TRUE(fs::exists(png));
  ASSERT_TRUE(fs::exists(svg));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
  const std::string svg_head = Head(svg, 5);
  EXPECT_TRUE(svg_head == "<?xml" || svg_head.rfind("<svg", 0) == 0) << svg_head;

  // The PNG reads back at the layout's size.
  const FigureLayout layout = MakeFireFigureLayout(fig.aoi);
  const Surface image = LoadPng(png);
  ASSERT_EQ(cairo_surface_status(image.get()), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(image.get()), layout.width_px);
  EXPECT_EQ(cairo_image_surface_get_height(image.get()), layout.height_px);

  // A boundary point is a red dot.
  const Rgb boundary = PixelAt(image.get(), layout.ToPixel(core::Vec2(805.0, 805.0)));
  EXPECT_GT(boundary.r, 150);
  EXPECT_GT(boundary.r, boundary.g + 80);
  EXPECT_GT(boundary.r, boundary.b + 80);

  // Inside the far UAV's coverage circle, 60 m east of its centre (radius 120 m): green tint.
  const Rgb coverage = PixelAt(image.get(), layout.ToPixel(core::Vec2(460.0, 1600.0)));
  EXPECT_GT(coverage.g, coverage.r + 10);
  EXPECT_GT(coverage.g, coverage.b + 10);
  EXPECT_GT(coverage.g, 150) << "the fill is light";

  // A burnt cell away from dots and circles is warm: red > green > blue.
  const Rgb burnt = PixelAt(image.get(), layout.ToPixel(core::Vec2(1100.0, 1050.0)));
  EXPECT_GT(burnt.r, burnt.g);
  EXPECT_GT(burnt.g, burnt.b);

  // Far from everything: white.
  const Rgb empty = PixelAt(image.get(), layout.ToPixel(core::Vec2(1800.0, 300.0)));
  EXPECT_GE(empty.r, 250);
  EXPECT_GE(empty.g, 250);
  EXPECT_GE(empty.b, 250);
}

TEST(FireFigureTest, CrashedUavDrawsABlackCrossAndNoCoverage) {
  TempDir dir;
  const fs::path png = dir.path() / "final.png";
  FireFigure fig = SyntheticFigure();
  fig.uav_crashed = {false, true};
  RenderFireFigure(fig, png, dir.path() / "final.svg");

  const FigureLayout layout = MakeFireFigureLayout(fig.aoi);
  const Surface image = LoadPng(png);
  ASSERT_EQ(cairo_surface_status(image.get()), CAIRO_STATUS_SUCCESS);
  const Rgb centre = PixelAt(image.get(), layout.ToPixel(core::Vec2(400.0, 1600.0)));
  EXPECT_LT(centre.r + centre.g + centre.b, 150) << "a dark cross at the crashed UAV";
  const Rgb inside = PixelAt(image.get(), layout.ToPixel(core::Vec2(460.0, 1600.0)));
  EXPECT_GE(inside.r, 250) << "no coverage fill for a crashed UAV";
  EXPECT_GE(inside.g, 250);
}

TEST(FireFigureTest, InconsistentFigureIsRejectedBeforeAnyFileIsWritten) {
  TempDir dir;
  FireFigure fig = SyntheticFigure();
  fig.fim_value.pop_back();
  EXPECT_THROW(RenderFireFigure(fig, dir.path() / "a.png", dir.path() / "a.svg"),
               std::invalid_argument);
  fig = SyntheticFigure();
  fig.uav_crashed = {true};
  EXPECT_THROW(RenderFireFigure(fig, dir.path() / "a.png", dir.path() / "a.svg"),
               std::invalid_argument);
  fig = SyntheticFigure();
  fig.cell_m = 0.0;
  EXPECT_THROW(RenderFireFigure(fig, dir.path() / "a.png", dir.path() / "a.svg"),
               std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(FireFigureTest, AnEmptyFigureStillRenders) {
  TempDir dir;
  FireFigure fig;  // no cells, no boundary, no UAVs
  EXPECT_NO_THROW(RenderFireFigure(fig, dir.path() / "e.png", dir.path() / "e.svg"));
  EXPECT_TRUE(fs::exists(dir.path() / "e.png"));
  EXPECT_TRUE(fs::exists(dir.path() / "e.svg"));
}

}  // namespace
}  // namespace firetrack::plot
