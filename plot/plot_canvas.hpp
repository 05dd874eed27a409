#pragma once
// Drawing helpers shared by the figures of plot/ (final.png, front.png, tracking.png):
// a plot frame mapping data to pixels, axes with ticks and labels, a title block, a
// one-row legend, and the atomic save of one drawing as PNG and SVG.
//
// Internal to the io library: it includes cairo, which only io links.

#include <cairo.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace firetrack::plot {

/// A colour with straight (not premultiplied) alpha, components in [0, 1].
struct Rgba {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 1.0;
};

/// Rgba from 8-bit components, as colours are usually written.
constexpr Rgba Rgb8(int r, int g, int b, double a = 1.0) {
  return Rgba{r / 255.0, g / 255.0, b / 255.0, a};
}

/// The plot rectangle in device pixels and the data range it shows. Data y grows upwards
/// (as in the world frame), pixel y downwards.
struct PlotFrame {
  double left_px = 0.0;    // left edge of the plot rectangle [px]
  double top_px = 0.0;     // top edge [px]
  double width_px = 0.0;   // [px], > 0
  double height_px = 0.0;  // [px], > 0
  double x_min = 0.0;      // data x at the left edge
  double x_max = 1.0;      // data x at the right edge, > x_min
  double y_min = 0.0;      // data y at the bottom edge
  double y_max = 1.0;      // data y at the top edge, > y_min

  /// Pixel position (cairo user space, x right, y down) of data point (x, y). Finite for
  /// finite data even when a range is wider than the largest double (AxisFraction).
  core::Vec2 ToPixel(double x, double y) const;
};

/// Where `v` lies on the axis from `lo` to `hi` (finite, lo < hi): 0 at lo, 1 at hi. Computed
/// from halves when hi - lo overflows, so [-1e308, 1e308] maps 0 to 0.5 and not to NaN.
inline double AxisFraction(double v, double lo, double hi) {
  const double span = hi - lo;
  const double offset = v - lo;
  if (std::isfinite(span) && std::isfinite(offset)) return offset / span;
  return (0.5 * v - 0.5 * lo) / (0.5 * hi - 0.5 * lo);
}

inline core::Vec2 PlotFrame::ToPixel(double x, double y) const {
  // y runs downwards: the fraction of -y on [-y_max, -y_min] is (y_max - y) / (y_max - y_min).
  return {left_px + AxisFraction(x, x_min, x_max) * width_px, top_px + AxisFraction(-y, -y_max, -y_min) * height_px};
}

/// The ends of an axis.
struct AxisRange {
  double lo = 0.0;
  double hi = 1.0;
};

/// The axis showing the data range [lo, hi] (finite, lo <= hi): `margin` x (hi - lo) added on
/// each side, then widened about its centre to at least `min_relative_span` x the larger
/// magnitude of its ends (and at least the smallest normal double), so that a range one ulp
/// wide still gets ticks at distinct values. Nothing overflows: for any finite lo and hi the
/// ends are finite (clamped to +-DBL_MAX) even when hi - lo is not. {0, 1} for lo > hi or a
/// bound that is not finite.
AxisRange PaddedAxisRange(double lo, double hi, double margin, double min_relative_span);

/// The symbol drawn beside a legend label.
enum class LegendSymbol {
  kBox,          // filled square in `fill`, outlined in `stroke` when its alpha > 0
  kGradientBox,  // square filled left to right from `fill` to `stroke` (a colour ramp)
  kDot,          // filled disc in `fill`
  kCircle,       // circle stroked in `stroke`, filled in `fill`
  kLine,         // short horizontal line in `stroke`
  kCross,        // x-shaped cross in `stroke`
};

struct LegendEntry {
  LegendSymbol symbol = LegendSymbol::kBox;
  Rgba stroke;        // line colour (or the ramp's end for kGradientBox)
  Rgba fill;          // fill colour (or the ramp's start for kGradientBox)
  std::string label;  // text beside the symbol
};

/// Font sizes and line widths of the figures, in pixels.
struct PlotStyle {
  double title_font_px = 20.0;     // bold title line
  double subtitle_font_px = 14.0;  // second line
  double label_font_px = 15.0;     // axis labels ("x [m]")
  double tick_font_px = 13.0;      // tick numbers
  double legend_font_px = 13.0;    // legend labels
  double tick_length_px = 6.0;     // outward tick marks
  double frame_width_px = 1.0;     // plot frame
};

/// The text printed at a tick value, e.g. FormatTick or a FormatFixed with set decimals.
using TickFormatter = std::function<std::string(double)>;

/// Stateless drawing helpers on a cairo context for one PlotFrame. The context's state is
/// saved and restored around every call.
class PlotCanvas {
 public:
  PlotCanvas(cairo_t* cr, const PlotFrame& frame, PlotStyle style = {});

  cairo_t* cr() const { return cr_; }
  const PlotFrame& frame() const { return frame_; }
  const PlotStyle& style() const { return style_; }

  /// Paints the whole surface in `colour`.
  void FillBackground(const Rgba& colour) const;
  /// Light grid lines at every multiple of the steps inside the plot.
  void DrawGrid(double x_step, double y_step, const Rgba& colour) const;
  /// Thin frame around the plot, outward ticks at every multiple of the steps, tick
  /// numbers ("%g") and the axis labels (y label rotated, left of the tick numbers).
  void DrawAxes(double x_step, double y_step, const std::string& x_label,
                const std::string& y_label) const;
  /// DrawAxes with the tick numbers printed by `x_format` and `y_format`.
  void DrawAxes(double x_step, double y_step, const std::string& x_label,
                const std::string& y_label, const TickFormatter& x_format,
                const TickFormatter& y_format) const;
  /// Bold title with its baseline at (x_px, baseline_px); the subtitle (if not empty) one
  /// line below in the regular face.
  void DrawTitle(const std::string& title, const std::string& subtitle, double x_px,
                 double baseline_px) const;
  /// One row of legend entries starting at x_px, vertically centred on centre_y_px.
  void DrawLegend(const std::vector<LegendEntry>& entries, double x_px, double centre_y_px) const;

  /// `text` in the label font on a white, slightly translucent box beside the point
  /// `anchor_px`, `gap_px` off it diagonally and inside the plot rectangle: up right, up
  /// left, down right or down left, whichever first hides the fewest `avoid_px` marks.
  void DrawCallout(const std::string& text, const core::Vec2& anchor_px, double gap_px,
                   const std::vector<core::Vec2>& avoid_px = {}) const;

  /// Restricts drawing to the plot rectangle until the matching PopClip.
  void PushClip() const;
  void PopClip() const;

 private:
  void SetFont(double size_px, bool bold) const;

  cairo_t* cr_;
  PlotFrame frame_;
  PlotStyle style_;
};

/// True when `cr` draws into a vector surface (SVG), false for an image surface (PNG).
bool IsVectorTarget(cairo_t* cr);
/// Sets the source colour of `cr`.
void SetColour(cairo_t* cr, const Rgba& colour);
/// Formats a tick value in the shortest "%g" form ("0", "500", "0.25", "1e+06").
std::string FormatTick(double value);
/// The smallest tick step of the form {1, 2, 5} x 10^k that splits `span` into at most
/// `max_intervals` intervals (0.2 for span 1.1 and 6; 1e-4 for span 5.6e-4 and 6). Returns
/// 1 unless span is positive and finite and max_intervals >= 1. Always positive and finite:
/// the largest double when the step would overflow, the smallest subnormal when it would
/// underflow.
double NiceTickStep(double span, int max_intervals);
/// NiceTickStep for the axis [lo, hi] (finite, lo < hi), also when hi - lo overflows.
double NiceTickStep(double lo, double hi, int max_intervals);

/// The most values TickValues returns. The figures ask NiceTickStep for at most 10
/// intervals (11 ticks); a step much finer than its range is the caller's mistake and
/// draws no ticks instead of millions.
inline constexpr int kMaxAxisTicks = 100;
/// The multiples of `step` inside [lo, hi], increasing and distinct, the end ticks kept up to
/// a relative slack of 1e-9 of the range and then clamped into it; never "-0". Empty when
/// lo, hi or step is not finite, step <= 0, hi <= lo, or when [lo, hi] holds more than
/// kMaxAxisTicks multiples of step. Multiples that round to one double (a step below the
/// ulp of the range) count once, so at most kMaxAxisTicks values in every case.
std::vector<double> TickValues(double lo, double hi, double step);
/// Decimals that print every multiple of `step` (a NiceTickStep) exactly and tell
/// neighbouring ticks apart: 0 for steps >= 1, 1 for 0.2 or 0.5, 2 for 0.05, 4 for 1e-4.
int TickDecimals(double step);
/// `value` with exactly `decimals` decimals ("%.*f": 0.34167 -> "0.342" for 3), never "-0.00";
/// a magnitude of 1e15 or more, which "%f" would print with hundreds of digits, in "%.6g".
std::string FormatFixed(double value, int decimals);

/// Draws `draw` twice, on a width x height ARGB image surface and on an SVG surface, and
/// writes both atomically (each rendered in memory, then WriteFileAtomic). Throws
/// core::RunError naming the file when cairo fails or the file cannot be written.
void SaveFigure(int width_px, int height_px, const std::function<void(cairo_t*)>& draw,
                const std::filesystem::path& png_path, const std::filesystem::path& svg_path);

}  // namespace firetrack::plot
