#include "plot/time_series_figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plot/plot_canvas.hpp"

namespace firetrack::plot {
namespace {

// Layout [px].
constexpr int kWidthPx = 1000;
constexpr double kPanelHeightPx = 260.0;   // per panel, plot and its gap
constexpr double kPanelGapPx = 40.0;       // between panels (x tick numbers of the upper one)
constexpr double kMarginLeftPx = 90.0;
constexpr double kMarginRightPx = 30.0;
constexpr double kMarginTopPx = 100.0;     // title, subtitle, legend
constexpr double kMarginBottomPx = 60.0;   // last x tick numbers and the x label
constexpr double kTitleBaselinePx = 30.0;
constexpr double kLegendCentrePx = 80.0;
constexpr double kLineWidthPx = 1.6;
constexpr double kDashPx = 6.0;
constexpr int kMaxPanels = 6;
constexpr int kMaxIntervalsX = 10;
constexpr int kMaxIntervalsY = 5;
constexpr double kMarginFraction = 0.05;   // y range margin, each side, of the spread
constexpr double kDefaultSpan = 1.0;       // y span around a constant series
constexpr double kFlatShare = 1e-12;       // a spread below this share of |value| is constant

constexpr Rgba kBackground = Rgb8(255, 255, 255);
constexpr Rgba kGrid = Rgb8(232, 232, 232);
// Tableau-like palette, distinguishable in print.
constexpr std::array<Rgba, 8> kPalette{Rgb8(31, 102, 200),  Rgb8(245, 130, 20), Rgb8(44, 160, 44),
                                       Rgb8(214, 39, 40),   Rgb8(148, 103, 189), Rgb8(140, 86, 75),
                                       Rgb8(227, 119, 194), Rgb8(90, 90, 90)};

Rgba PaletteColour(int i) {
  const int n = static_cast<int>(kPalette.size());
  return kPalette[static_cast<std::size_t>(((i % n) + n) % n)];
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

// The y range of a panel, with a margin; a default span for constant or missing data. Never
// empty or wider than the doubles (PaddedAxisRange): values near 1e20 or 1e308 still get an
// axis with ticks.
Range PaddedRange(Range r) {
  if (r.empty()) return {0.0, 1.0};
  const double half_spread = 0.5 * r.hi - 0.5 * r.lo;
  const bool flat = half_spread <= 0.5 * kFlatShare * std::max(1.0, std::abs(r.lo));
  const AxisRange a = flat ? PaddedAxisRange(r.lo - 0.5 * kDefaultSpan, r.hi + 0.5 * kDefaultSpan, 0.0, kFlatShare)
                           : PaddedAxisRange(r.lo, r.hi, kMarginFraction, kFlatShare);
  return {a.lo, a.hi};
}

void Validate(const TimeSeriesFigure& fig) {
  if (fig.panels.empty() || static_cast<int>(fig.panels.size()) > kMaxPanels) {
    throw std::invalid_argument("TimeSeriesFigure: needs 1 to 6 panels, got " +
                                std::to_string(fig.panels.size()));
  }
  for (const TimeSeriesPanel& p : fig.panels) {
    for (const TimeSeries& s : p.series) {
      if (s.t.size() != s.y.size()) {
        throw std::invalid_argument("TimeSeriesFigure: series '" + s.label + "' has " +
                                    std::to_string(s.t.size()) + " times and " +
                                    std::to_string(s.y.size()) + " values");
      }
    }
  }
}

void DrawSeries(cairo_t* cr, const PlotFrame& frame, const TimeSeries& s) {
  SetColour(cr, PaletteColour(s.colour));
  cairo_set_line_width(cr, kLineWidthPx);
  if (s.dashed) {
    const double dash[] = {kDashPx, 0.6 * kDashPx};
    cairo_set_dash(cr, dash, 2, 0.0);
  } else {
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  bool pen_down = false;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (!std::isfinite(s.t[i]) || !std::isfinite(s.y[i])) {
      pen_down = false;
      continue;
    }
    const core::Vec2 p = frame.ToPixel(s.t[i], s.y[i]);
    if (pen_down) {
      cairo_line_to(cr, p.x(), p.y());
    } else {
      cairo_move_to(cr, p.x(), p.y());
      pen_down = true;
    }
  }
  cairo_stroke(cr);
}

}  // namespace

void RenderTimeSeriesFigure(const TimeSeriesFigure& fig, const std::filesystem::path& png_path,
                            const std::filesystem::path& svg_path) {
  Validate(fig);
  Range t_range;
  for (const TimeSeriesPanel& p : fig.panels) {
    for (const TimeSeries& s : p.series) {
      for (double t : s.t) t_range.Add(t);
    }
  }
  if (t_range.empty() || t_range.hi <= t_range.lo) t_range = {0.0, 1.0};
  const int n = static_cast<int>(fig.panels.size());
  const int height_px = static_cast<int>(kMarginTopPx + n * kPanelHeightPx - kPanelGapPx + kMarginBottomPx);
  const double plot_height = kPanelHeightPx - kPanelGapPx;
  const double plot_width = kWidthPx - kMarginLeftPx - kMarginRightPx;
  const double t_step = NiceTickStep(t_range.lo, t_range.hi, kMaxIntervalsX);

  std::vector<LegendEntry> legend;
  for (const TimeSeriesPanel& p : fig.panels) {
    for (const TimeSeries& s : p.series) {
      if (!s.label.empty()) legend.push_back({LegendSymbol::kLine, PaletteColour(s.colour), {}, s.label});
    }
    if (!legend.empty()) break;
  }

  SaveFigure(kWidthPx, height_px, [&](cairo_t* cr) {
    for (int k = 0; k < n; ++k) {
      const TimeSeriesPanel& panel = fig.panels[static_cast<std::size_t>(k)];
      Range y;
      for (const TimeSeries& s : panel.series) {
        for (double v : s.y) y.Add(v);
      }
      y = PaddedRange(y);
      const PlotFrame frame{kMarginLeftPx, kMarginTopPx + k * kPanelHeightPx, plot_width, plot_height,
                            t_range.lo,    t_range.hi,                      y.lo,       y.hi};
      const PlotCanvas canvas(cr, frame);
      if (k == 0) {
        canvas.FillBackground(kBackground);
        canvas.DrawTitle(fig.title, fig.subtitle, kMarginLeftPx, kTitleBaselinePx);
        canvas.DrawLegend(legend, kMarginLeftPx, kLegendCentrePx);
      }
      const double y_step = NiceTickStep(y.lo, y.hi, kMaxIntervalsY);
      canvas.PushClip();
      canvas.DrawGrid(t_step, y_step, kGrid);
      cairo_save(cr);
      cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
      for (const TimeSeries& s : panel.series) DrawSeries(cr, frame, s);
      cairo_restore(cr);
      canvas.PopClip();
      const int y_decimals = TickDecimals(y_step);
      canvas.DrawAxes(t_step, y_step, k == n - 1 ? fig.x_label : "", panel.y_label, FormatTick,
                      [y_decimals](double v) { return FormatFixed(v, y_decimals); });
    }
  }, png_path, svg_path);
}

}  // namespace firetrack::plot
