#pragma once
// Drawing helpers shared by the cairo figures of io/ (final.png, front.png, tracking.png):
// a plot frame mapping data to pixels, axes with ticks and labels, a title block, a
// one-row legend, and the atomic save of one drawing as PNG and SVG.
//
// Internal to the io library: it includes cairo, which only io links.

#include <cairo.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace firetrack::io {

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

  /// Pixel position (cairo user space, x right, y down) of data point (x, y).
  core::Vec2 ToPixel(double x, double y) const {
    return {left_px + (x - x_min) / (x_max - x_min) * width_px,
            top_px + (y_max - y) / (y_max - y_min) * height_px};
  }
};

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
/// 1 unless span is positive and finite and max_intervals >= 1.
double NiceTickStep(double span, int max_intervals);
/// Decimals that print every multiple of `step` (a NiceTickStep) exactly and tell
/// neighbouring ticks apart: 0 for steps >= 1, 1 for 0.2 or 0.5, 2 for 0.05, 4 for 1e-4.
int TickDecimals(double step);
/// `value` with exactly `decimals` decimals ("%.*f": 0.34167 -> "0.342" for 3), never "-0.00".
std::string FormatFixed(double value, int decimals);

/// Draws `draw` twice, on a width x height ARGB image surface and on an SVG surface, and
/// writes both atomically (each rendered in memory, then WriteFileAtomic). Throws
/// core::RunError naming the file when cairo fails or the file cannot be written.
void SaveFigure(int width_px, int height_px, const std::function<void(cairo_t*)>& draw,
                const std::filesystem::path& png_path, const std::filesystem::path& svg_path);

}  // namespace firetrack::io
