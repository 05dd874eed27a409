// oat_<output>.png/.svg (plot/study_figures.hpp): a grid of panels, one per parameter, most
// important first, sharing one y scale so that a flat panel reads as "no effect".

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "plot/plot_canvas.hpp"
#include "plot/study_figure_support.hpp"
#include "plot/study_figures.hpp"
#include "output/study_indices.hpp"

namespace firetrack::plot {
namespace {

using namespace study_plot;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxDouble = std::numeric_limits<double>::max();

// Layout [px]: panels in a grid of cells, each a heading, the plot, ticks and x label.
constexpr double kMinWidthPx = 900.0;
constexpr double kCellMinWidthPx = 440.0;
constexpr double kCellHeightPx = 318.0;
constexpr double kCellLeftPx = 88.0;     // y tick numbers and the rotated y label
constexpr double kCellRightPx = 22.0;
constexpr double kCellHeadingPx = 50.0;  // the panel's two heading lines above its plot
constexpr double kCellBottomPx = 62.0;   // x tick numbers and the x label
constexpr double kHeadingFontPx = 14.0;
constexpr double kHeadingMinFontPx = 10.0;  // a long name shrinks down to this to fit its panel
constexpr double kFigurePadPx = 10.0;    // right and bottom edge of the image
constexpr int kMaxColumns = 3;
constexpr int kMaxIntervalsX = 5;
constexpr int kMaxIntervalsY = 5;
constexpr int kMaxLogTicks = 7;          // more 1-2-5 ticks than this: decades only
constexpr int kMinLogTicks = 3;          // fewer: every 1..9 x 10^k
constexpr double kXMargin = 0.05;        // each side, of the parameter's range
constexpr double kYMargin = 0.08;        // each side, of the values' spread
constexpr double kFlatSpan = 0.02;       // a constant output: this share of |value| around it
constexpr double kMinSpan = 1e-9;
constexpr double kMinRelativeSpan = 1e-9;  // an axis spans at least this share of its ends' magnitude
constexpr double kDotRadiusPx = 3.5;
constexpr double kLineWidthPx = 2.0;
constexpr double kBaseDashPx = 2.0;
constexpr Rgba kBand = Rgb8(31, 102, 200, 0.18);

struct OatPanel {
  std::size_t factor = 0;
  int rank = 0;                         // 1: largest range
  std::vector<double> x, mean, std;     // the sweep, x physical
  double base = kNaN;                   // the base point's value
  bool log = false;                     // log scale: the x axis is too
  bool below = false;                   // range below the noise floor
  bool none = false;                    // no effect: range exactly 0, the output never changed
  double range = kNaN;
};

// Where on the x axis a physical value goes: itself, or its log10 on a log scale.
double AxisX(const OatPanel& p, double x) { return p.log ? (x > 0.0 ? std::log10(x) : kNaN) : x; }

std::vector<OatPanel> MakePanels(const output::StudyOutcome& outcome, std::size_t output) {
  const int points = output::OatPoints(outcome);
  const std::vector<std::size_t> order = output::ImportanceOrder(outcome, output);
  const sensitivity::OatIndices& oat = output::OutputIndices(outcome, output).oat;
  std::vector<OatPanel> panels;
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    const std::size_t f = order[rank];
    OatPanel p;
    p.factor = f;
    p.rank = static_cast<int>(rank) + 1;
    p.log = outcome.factors[f].scale == sensitivity::Scale::kLog;
    p.below = output::BelowNoise(outcome, output, f);
    p.none = output::NoEffect(outcome, output, f);
    p.range = f < oat.range.size() ? oat.range[f] : kNaN;
    p.base = f < outcome.oat_base.size() ? outcome.oat_base[f] : kNaN;
    for (int j = 0; j < points; ++j) {
      const auto row = static_cast<Eigen::Index>(f) * points + j;
      if (row >= outcome.samples.rows() || static_cast<std::size_t>(row) >= outcome.mean.size()) break;
      const auto r = static_cast<std::size_t>(row);
      p.x.push_back(outcome.samples(row, static_cast<Eigen::Index>(f)));
      p.mean.push_back(output < outcome.mean[r].size() ? outcome.mean[r][output] : kNaN);
      p.std.push_back(r < outcome.std.size() && output < outcome.std[r].size() ? outcome.std[r][output] : kNaN);
    }
    panels.push_back(std::move(p));
  }
  return panels;
}

bool AnyFiniteStd(const std::vector<OatPanel>& panels) {
  for (const OatPanel& p : panels) {
    if (std::any_of(p.std.begin(), p.std.end(), [](double s) { return std::isfinite(s); })) return true;
  }
  return false;
}

// One y range for every panel: the means and their bands, with a margin.
std::pair<double, double> SharedYRange(const std::vector<OatPanel>& panels) {
  double lo = kInf, hi = -kInf;
  for (const OatPanel& p : panels) {
    for (std::size_t j = 0; j < p.mean.size(); ++j) {
      if (!std::isfinite(p.mean[j])) continue;
      const double s = std::isfinite(p.std[j]) ? p.std[j] : 0.0;
      lo = std::min(lo, p.mean[j] - s);
      hi = std::max(hi, p.mean[j] + s);
    }
  }
  if (!(lo <= hi)) return {0.0, 1.0};
  lo = std::max(lo, -kMaxDouble);  // a band beyond the doubles
  hi = std::min(hi, kMaxDouble);
  // Halves, so that values near +-DBL_MAX do not overflow the spread (PaddedAxisRange).
  const double half_spread = 0.5 * hi - 0.5 * lo;
  if (half_spread <= 0.5 * kMinSpan * std::max(1.0, std::abs(hi))) {
    const double half = std::max(kFlatSpan * std::abs(hi), kMinSpan) + half_spread;
    const double sum = lo + hi;
    const double centre = std::isfinite(sum) ? 0.5 * sum : 0.5 * lo + 0.5 * hi;
    return {std::max(centre - half, -kMaxDouble), std::min(centre + half, kMaxDouble)};
  }
  const AxisRange r = PaddedAxisRange(lo, hi, kYMargin, kMinRelativeSpan);
  return {r.lo, r.hi};
}

// The panel's x range on its axis (log10 for a log scale), from the parameter's bounds; a
// range too narrow for distinct ticks (bounds one ulp apart) is widened about its centre.
std::pair<double, double> PanelXRange(const OatPanel& p, const sensitivity::Factor& f) {
  const AxisRange r = PaddedAxisRange(AxisX(p, f.lo), AxisX(p, f.hi), kXMargin, kMinRelativeSpan);
  return {r.lo, r.hi};
}

// The ticks of a log axis (log10 units) at 1, 2, 5 x 10^k, or decades only when those are
// many, or every digit when they are few; over more than kMaxLogTicks decades, every
// NiceTickStep-th decade. A log10 axis of doubles spans at most ~640 decades, so the loops
// are bounded; a frame whose range is not finite gets no ticks.
std::vector<double> LogTicks(const PlotFrame& frame) {
  std::vector<double> ticks;
  if (!std::isfinite(frame.x_min) || !std::isfinite(frame.x_max) || !(frame.x_max > frame.x_min)) return ticks;
  const auto collect = [&](std::initializer_list<int> mantissas) {
    ticks.clear();
    for (double e = std::floor(frame.x_min) - 1.0; e <= std::ceil(frame.x_max); e += 1.0) {
      for (const int m : mantissas) {
        const double v = std::log10(m) + e;
        if (v >= frame.x_min && v <= frame.x_max) ticks.push_back(v);
      }
    }
  };
  collect({1, 2, 5});
  if (static_cast<int>(ticks.size()) > kMaxLogTicks) collect({1});
  if (static_cast<int>(ticks.size()) > kMaxLogTicks) {
    const double decades = std::ceil(NiceTickStep(frame.x_max - frame.x_min, kMaxLogTicks - 1));
    return TickValues(frame.x_min, frame.x_max, decades);
  }
  if (static_cast<int>(ticks.size()) < kMinLogTicks) collect({1, 2, 3, 4, 5, 6, 7, 8, 9});
  return ticks;
}

// A frame with the same pixels but an x range holding no multiple of 1: PlotCanvas draws
// no x ticks or vertical grid lines on it (a log axis draws its own).
PlotFrame WithoutXTicks(PlotFrame frame) {
  frame.x_min = 0.25;
  frame.x_max = 0.75;
  return frame;
}

void DrawLogGrid(cairo_t* cr, const PlotFrame& frame) {
  for (const double v : LogTicks(frame)) {
    const double x = std::floor(frame.ToPixel(v, frame.y_min).x()) + 0.5;
    DrawLine(cr, {x, frame.top_px}, {x, frame.top_px + frame.height_px}, kGrid, 1.0);
  }
}

void DrawLogTicks(cairo_t* cr, const PlotFrame& frame) {
  const PlotStyle style;
  const double bottom = frame.top_px + frame.height_px;
  for (const double v : LogTicks(frame)) {
    const double x = std::floor(frame.ToPixel(v, frame.y_min).x()) + 0.5;
    DrawLine(cr, {x, bottom + 0.5}, {x, bottom + style.tick_length_px}, kInk, style.frame_width_px);
    DrawText(cr, output::FormatSignificant(std::pow(10.0, v), 3), x,
             bottom + style.tick_length_px + 4.0 + FontAscentPx(style.tick_font_px), style.tick_font_px, kInk,
             Align::kCentre);
  }
}

// The band of +-1 replicate std, in pieces between points whose std is not finite.
void DrawBand(cairo_t* cr, const PlotFrame& frame, const OatPanel& p) {
  std::size_t j = 0;
  while (j < p.x.size()) {
    std::size_t end = j;
    while (end < p.x.size() && std::isfinite(p.std[end]) && std::isfinite(p.mean[end])) ++end;
    if (end - j >= 2) {
      cairo_save(cr);
      for (std::size_t q = j; q < end; ++q) {
        const core::Vec2 c = frame.ToPixel(AxisX(p, p.x[q]), p.mean[q] + p.std[q]);
        q == j ? cairo_move_to(cr, c.x(), c.y()) : cairo_line_to(cr, c.x(), c.y());
      }
      for (std::size_t q = end; q-- > j;) {
        const core::Vec2 c = frame.ToPixel(AxisX(p, p.x[q]), p.mean[q] - p.std[q]);
        cairo_line_to(cr, c.x(), c.y());
      }
      cairo_close_path(cr);
      SetColour(cr, kBand);
      cairo_fill(cr);
      cairo_restore(cr);
    }
    j = end + 1;
  }
}

// The mean curve and its points; the base value as a dotted vertical line.
void DrawCurve(cairo_t* cr, const PlotFrame& frame, const OatPanel& p) {
  if (std::isfinite(p.base)) {
    const double bx = AxisX(p, p.base);
    DrawLine(cr, frame.ToPixel(bx, frame.y_min), frame.ToPixel(bx, frame.y_max), kInk, 1.2, kBaseDashPx);
    DrawText(cr, "base", frame.ToPixel(bx, frame.y_max).x() + 4.0, frame.top_px + kSmallFontPx + 2.0, kSmallFontPx,
             kNote);
  }
  const Rgba colour = p.below ? kMuted : kBlue;
  cairo_save(cr);
  SetColour(cr, colour);
  cairo_set_line_width(cr, kLineWidthPx);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  bool pen = false;
  for (std::size_t j = 0; j < p.x.size(); ++j) {
    const core::Vec2 c = frame.ToPixel(AxisX(p, p.x[j]), p.mean[j]);
    if (!std::isfinite(c.x()) || !std::isfinite(c.y())) {
      pen = false;
      continue;
    }
    pen ? cairo_line_to(cr, c.x(), c.y()) : cairo_move_to(cr, c.x(), c.y());
    pen = true;
  }
  cairo_stroke(cr);
  cairo_restore(cr);
  for (std::size_t j = 0; j < p.x.size(); ++j) {
    const core::Vec2 c = frame.ToPixel(AxisX(p, p.x[j]), p.mean[j]);
    if (std::isfinite(c.x()) && std::isfinite(c.y())) DrawDot(cr, c, kDotRadiusPx, colour);
  }
}

struct OatGrid {
  int columns = 1, rows = 1;
  double cell_w = kCellMinWidthPx, width_px = kMinWidthPx, height_px = 0.0;
  double y_min = 0.0, y_max = 1.0;
};

OatGrid MakeGrid(const std::vector<OatPanel>& panels) {
  OatGrid g;
  const int k = std::max<int>(1, static_cast<int>(panels.size()));
  g.columns = k == 1 ? 1 : k <= 4 ? 2 : kMaxColumns;
  g.rows = (k + g.columns - 1) / g.columns;
  g.cell_w = std::max(kCellMinWidthPx, (kMinWidthPx - kFigurePadPx) / g.columns);
  g.width_px = g.columns * g.cell_w + kFigurePadPx;
  g.height_px = kMarginTopPx + g.rows * kCellHeightPx + kFigurePadPx;
  std::tie(g.y_min, g.y_max) = SharedYRange(panels);
  return g;
}

void DrawPanel(cairo_t* cr, const output::StudyOutcome& outcome, std::size_t output, const OatGrid& grid,
               const OatPanel& p, int cell) {
  const double cell_x = (cell % grid.columns) * grid.cell_w;
  const double cell_y = kMarginTopPx + (cell / grid.columns) * kCellHeightPx;
  const sensitivity::Factor& f = outcome.factors[p.factor];
  const auto [x_min, x_max] = PanelXRange(p, f);
  const PlotFrame frame{cell_x + kCellLeftPx, cell_y + kCellHeadingPx, grid.cell_w - kCellLeftPx - kCellRightPx,
                        kCellHeightPx - kCellHeadingPx - kCellBottomPx, x_min, x_max, grid.y_min, grid.y_max};
  const PlotCanvas canvas(cr, frame);
  const double x_step = NiceTickStep(x_min, x_max, kMaxIntervalsX);
  const double y_step = NiceTickStep(grid.y_min, grid.y_max, kMaxIntervalsY);
  canvas.PushClip();
  if (p.log) {
    PlotCanvas(cr, WithoutXTicks(frame)).DrawGrid(1.0, y_step, kGrid);
    DrawLogGrid(cr, frame);
  } else {
    canvas.DrawGrid(x_step, y_step, kGrid);
  }
  DrawBand(cr, frame, p);
  DrawCurve(cr, frame, p);
  canvas.PopClip();
  const int x_decimals = TickDecimals(x_step), y_decimals = TickDecimals(y_step);
  const auto y_format = [y_decimals](double v) { return FormatFixed(v, y_decimals); };
  const std::string y_label = cell % grid.columns == 0 ? outcome.outputs[output] : "";
  const std::string x_label = p.log ? f.name + " (log scale)" : f.name;
  if (p.log) {
    PlotCanvas(cr, WithoutXTicks(frame)).DrawAxes(1.0, y_step, x_label, y_label, FormatTick, y_format);
    DrawLogTicks(cr, frame);
  } else {
    canvas.DrawAxes(x_step, y_step, x_label, y_label, [x_decimals](double v) { return FormatFixed(v, x_decimals); },
                    y_format);
  }
  // Heading: rank and name (shrunk to fit the panel), then the range, greyed when below noise.
  const std::string heading = std::to_string(p.rank) + ". " + f.name;
  double font = kHeadingFontPx;
  while (font > kHeadingMinFontPx && TextWidthPx(heading, font, true) > frame.width_px) font -= 0.5;
  DrawText(cr, heading, frame.left_px, cell_y + kCellHeadingPx - 28.0, font, kInk, Align::kLeft, true);
  std::string note = "range of the mean " + output::FormatSignificant(p.range, 3);
  if (p.below) note += ": below the noise floor";
  if (p.none) note = "no effect: the output never changed";
  DrawText(cr, note, frame.left_px, cell_y + kCellHeadingPx - 9.0, kSmallFontPx, p.below || p.none ? kNote : kInk);
}

void DrawOatFigure(cairo_t* cr, const output::StudyOutcome& outcome, std::size_t output, const std::vector<OatPanel>& panels,
                   const OatGrid& grid) {
  const PlotFrame whole{kCellLeftPx, kMarginTopPx, grid.cell_w - kCellLeftPx - kCellRightPx, 1.0, 0.0, 1.0, 0.0, 1.0};
  const PlotCanvas canvas(cr, whole);
  canvas.FillBackground(kBackground);
  for (std::size_t i = 0; i < panels.size(); ++i) DrawPanel(cr, outcome, output, grid, panels[i], static_cast<int>(i));
  const bool band = AnyFiniteStd(panels);
  std::string subtitle = "each parameter swept over its bounds, the others at the base point; largest range first; ";
  subtitle += "one y scale";
  if (!band) subtitle += "; one replicate: no band";
  const std::string study = outcome.config != nullptr ? outcome.config->name : std::string("study");
  canvas.DrawTitle("One-at-a-time sweeps of " + outcome.outputs[output] + " (" + study + ")", subtitle, kCellLeftPx,
                   kTitleBaselinePx);
  std::vector<LegendEntry> legend{{LegendSymbol::kLine, kBlue, kBlue, "mean over the runs"}};
  if (band) legend.push_back({LegendSymbol::kBox, Rgba{0, 0, 0, 0}, kBand, "±1 replicate std"});
  legend.push_back({LegendSymbol::kLine, kInk, kInk, "base value (dotted)"});
  if (std::any_of(panels.begin(), panels.end(), [](const OatPanel& p) { return p.below; })) {
    legend.push_back({LegendSymbol::kLine, kMuted, kMuted, "range below noise"});
  }
  canvas.DrawLegend(legend, kCellLeftPx, kLegendCentrePx);
}

}  // namespace

void RenderOatFigure(const output::StudyOutcome& outcome, std::size_t output, const std::filesystem::path& png_path,
                     const std::filesystem::path& svg_path) {
  const std::vector<OatPanel> panels = MakePanels(outcome, output);
  const OatGrid grid = MakeGrid(panels);
  SaveFigure(
      static_cast<int>(std::ceil(grid.width_px)), static_cast<int>(std::ceil(grid.height_px)),
      [&](cairo_t* cr) { DrawOatFigure(cr, outcome, output, panels, grid); }, png_path, svg_path);
}

}  // namespace firetrack::plot
