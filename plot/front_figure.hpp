#pragma once
// The Pareto-front figure of `firetrack evolve` (front.png / front.svg): fire coverage FC
// against remaining energy RE for the last generation (grey), its non-dominated front
// (blue dots on a step line), the balanced solution (a large orange marker with its
// values) and, optionally, the fronts of earlier generations (faint, lighter as older).

#include <filesystem>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace firetrack::plot {

/// One individual's objectives, both maximised.
struct FrontPoint {
  double coverage = 0.0;          // fire coverage FC, in [0, 1]
  double energy_remaining = 0.0;  // remaining energy RE, in [0, 1]
};

/// Everything one front figure shows. Non-finite points are skipped.
struct FrontFigure {
  std::vector<FrontPoint> population;  // every individual of the last generation (grey dots)
  std::vector<FrontPoint> front;       // its non-dominated points, sorted by coverage
                                       // (coloured dots joined by a step line)
  int balanced = -1;                   // index into `front` of the balanced solution, or -1
                                       // for none (a large marker with its FC and RE)
  std::vector<std::vector<FrontPoint>> history;  // fronts of earlier generations, oldest
                                                 // first; drawn faint, lighter as older
  std::string title;     // bold line, e.g. "NSGA-II front, paper experiment, generation 20"
  std::string subtitle;  // optional second line
};

/// Where the plot sits in the image and the data range it shows.
struct FrontFigureLayout {
  int width_px = 0;             // whole image
  int height_px = 0;            // whole image
  double plot_left_px = 0.0;    // plot rectangle, left edge
  double plot_top_px = 0.0;     // plot rectangle, top edge
  double plot_width_px = 0.0;   // plot rectangle width, > 0
  double plot_height_px = 0.0;  // plot rectangle height, > 0
  double fc_min = 0.0;          // coverage at the left edge
  double fc_max = 1.0;          // coverage at the right edge, > fc_min
  double re_min = 0.0;          // remaining energy at the bottom edge
  double re_max = 1.0;          // remaining energy at the top edge, > re_min
  double fc_step = 0.2;         // tick and grid step along x, {1, 2, 5} x 10^k
  double re_step = 0.2;         // tick and grid step along y, {1, 2, 5} x 10^k
  int fc_decimals = 1;          // decimals of the x tick numbers
  int re_decimals = 1;          // decimals of the y tick numbers

  /// Image position (x right, y down, continuous; pixel (i, j) spans [i, i+1) x [j, j+1))
  /// of `p`; higher RE is higher in the image.
  core::Vec2 ToPixel(const FrontPoint& p) const {
    return {plot_left_px + (p.coverage - fc_min) / (fc_max - fc_min) * plot_width_px,
            plot_top_px + (re_max - p.energy_remaining) / (re_max - re_min) * plot_height_px};
  }
};

/// The layout RenderFrontFigure uses for `fig` (900 x 700 px). Each axis spans the finite
/// values of population, front and history plus a margin of 6 % of their spread on either
/// side, so that RE values within 0.3415..0.3420 fill the height; when all values of an
/// axis are equal (or there are none), a default span around them (0.01; [0, 1] for
/// none). Ticks at about six nice steps.
FrontFigureLayout MakeFrontFigureLayout(const FrontFigure& fig);

/// Renders `fig` to a PNG and an SVG, each written atomically (rendered in memory, then
/// written to a temporary file and renamed). Throws std::invalid_argument before writing
/// anything when `balanced` is neither -1 nor an index into `front`, and core::RunError
/// when a file cannot be rendered or written.
void RenderFrontFigure(const FrontFigure& fig, const std::filesystem::path& png_path,
                       const std::filesystem::path& svg_path);

}  // namespace firetrack::plot
