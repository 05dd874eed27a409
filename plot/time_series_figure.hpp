#pragma once
// Stacked time-series panels sharing one time axis, for tracking.png (setpoint against
// actual speed and altitude) and energy.png (fleet energy under two models).

#include <filesystem>
#include <string>
#include <vector>

namespace firetrack::plot {

/// One line of a panel. Points with a non-finite value are gaps.
struct TimeSeries {
  std::string label;      // legend text; empty: no legend entry (e.g. a setpoint twin)
  int colour = 0;         // index into the figure palette (blue, orange, green, red, purple, ...)
  bool dashed = false;    // dashed lines mark setpoints or references
  std::vector<double> t;  // x values (time) [s], ascending
  std::vector<double> y;  // same length as t
};

struct TimeSeriesPanel {
  std::string y_label;             // "speed [m/s]"
  std::vector<TimeSeries> series;  // drawn in order
};

struct TimeSeriesFigure {
  std::string title;                  // bold line
  std::string subtitle;               // second line, e.g. what the dashes mean
  std::string x_label = "time [s]";
  std::vector<TimeSeriesPanel> panels;  // top to bottom, 1 to 6
};

/// Renders `fig` (1000 px wide, 260 px per panel) to PNG and SVG, each atomically. The
/// legend lists the labelled series of the first panel that has any. Each panel's y range
/// covers its finite values with a 5 % margin. Throws std::invalid_argument for no
/// panels, more than 6, or a series whose t and y differ in length; core::RunError when a
/// file cannot be rendered or written.
void RenderTimeSeriesFigure(const TimeSeriesFigure& fig, const std::filesystem::path& png_path,
                            const std::filesystem::path& svg_path);

}  // namespace firetrack::plot
