#include "plot/front_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot/plot_canvas.hpp"

namespace firetrack::plot {
namespace {

// Layout [px]: a 900 x 700 image; margins around the plot rectangle.
constexpr int kWidthPx = 900;
constexpr int kHeightPx = 700;
constexpr double kMarginLeftPx = 95.0;    // y tick numbers ("0.3415") and the rotated label
constexpr double kMarginRightPx = 30.0;   // room for half of the last x tick number
constexpr double kMarginTopPx = 100.0;    // title, subtitle, legend
constexpr double kMarginBottomPx = 65.0;  // x tick numbers and "fire coverage FC"
constexpr double kTitleBaselinePx = 30.0;  // bold title line
constexpr double kLegendCentrePx = 80.0;   // legend row, below the subtitle
constexpr double kLegendRaisePx = 12.0;    // legend moves up this much without a subtitle

// Axis ranges (data units, FC and RE are fractions).
constexpr double kMarginFraction = 0.06;  // each side, of the data spread
constexpr double kEqualSpread = 1e-12;    // spreads below this (times max(1, |v|)) are zero
constexpr double kDefaultSpan = 0.01;     // span around a single value (or all equal ones)
constexpr double kMinSpread = 1e-6;       // smaller spreads widen to this (6-decimal ticks)
constexpr int kMaxIntervalsX = 8;         // at most this many tick steps across
constexpr int kMaxIntervalsY = 8;         // at most this many tick steps up
constexpr int kMinValueDecimals = 3;      // the balanced label shows FC and RE with this
                                          // many decimals, or one more than the ticks

// Marks [px].
constexpr double kPopulationRadiusPx = 3.5;
constexpr double kFrontRadiusPx = 4.5;
constexpr double kFrontLineWidthPx = 2.0;
constexpr double kHistoryRadiusPx = 2.5;
constexpr double kHistoryLineWidthPx = 1.2;
constexpr double kBalancedRadiusPx = 9.0;
constexpr double kBalancedRingWidthPx = 2.0;
constexpr double kHaloWidthPx = 1.0;      // white ring lifting dots off lines below them
constexpr double kCalloutGapPx = 14.0;    // balanced marker to its label box
constexpr double kHistoryLightOldest = 0.85;  // white mixed into the oldest history front
constexpr double kHistoryLightNewest = 0.55;  // white mixed into the newest history front

// Colours.
constexpr Rgba kBackground = Rgb8(255, 255, 255);
constexpr Rgba kGrid = Rgb8(232, 232, 232);
constexpr Rgba kPopulation = Rgb8(140, 140, 140, 0.8);
constexpr Rgba kFront = Rgb8(31, 102, 200);
constexpr Rgba kFrontLine = Rgb8(31, 102, 200, 0.75);
constexpr Rgba kBalanced = Rgb8(245, 130, 20);
constexpr Rgba kBalancedRing = Rgb8(120, 50, 0);
constexpr Rgba kHalo = Rgb8(255, 255, 255, 0.9);

bool Finite(const FrontPoint& p) {
  return std::isfinite(p.coverage) && std::isfinite(p.energy_remaining);
}

// `colour` mixed with white: t = 0 keeps it, t = 1 is white.
Rgba Lighten(const Rgba& colour, double t) {
  return {colour.r + t * (1.0 - colour.r), colour.g + t * (1.0 - colour.g),
          colour.b + t * (1.0 - colour.b), colour.a};
}

// The finite points of `points`, sorted by coverage (then by falling RE).
std::vector<FrontPoint> SortedFinite(const std::vector<FrontPoint>& points) {
  std::vector<FrontPoint> sorted;
  std::copy_if(points.begin(), points.end(), std::back_inserter(sorted), Finite);
  std::sort(sorted.begin(), sorted.end(), [](const FrontPoint& a, const FrontPoint& b) {
    return a.coverage != b.coverage ? a.coverage < b.coverage
                                    : a.energy_remaining > b.energy_remaining;
  });
  return sorted;
}

// Data range of one axis: the values' spread plus a margin each side, a default span
// around a single value, [0, 1] without values.
AxisRange MakeAxisRange(double lo, double hi) {
  if (!(lo <= hi)) return {};  // no finite values
  const double mid = 0.5 * (lo + hi);
  const double spread = hi - lo;
  if (spread <= kEqualSpread * std::max(1.0, std::abs(mid))) {
    return {mid - 0.5 * kDefaultSpan, mid + 0.5 * kDefaultSpan};
  }
  const double span = std::max(spread, kMinSpread) * (1.0 + 2.0 * kMarginFraction);
  return {mid - 0.5 * span, mid + 0.5 * span};
}

void Validate(const FrontFigure& fig) {
  if (fig.balanced < -1 || (fig.balanced >= 0 &&
                            static_cast<std::size_t>(fig.balanced) >= fig.front.size())) {
    throw std::invalid_argument("FrontFigure: balanced must be -1 or in [0, " +
                                std::to_string(fig.front.size()) + "), got " +
                                std::to_string(fig.balanced));
  }
}

// The balanced point, or nullptr when there is none (or it is not finite).
const FrontPoint* BalancedPoint(const FrontFigure& fig) {
  if (fig.balanced < 0 || static_cast<std::size_t>(fig.balanced) >= fig.front.size()) {
    return nullptr;
  }
  const FrontPoint& p = fig.front[static_cast<std::size_t>(fig.balanced)];
  return Finite(p) ? &p : nullptr;
}

// A sub-path of a disc of radius_px around c.
void Disc(cairo_t* cr, const core::Vec2& c, double radius_px) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x(), c.y(), radius_px, 0.0, 2.0 * std::numbers::pi);
}

// The attainment staircase of a front sorted by coverage: from each point down to the next
// one's RE, then right to it (the edge of the region the front dominates).
void Staircase(cairo_t* cr, const FrontFigureLayout& layout, const std::vector<FrontPoint>& sorted) {
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const core::Vec2 c = layout.ToPixel(sorted[i]);
    if (i == 0) {
      cairo_move_to(cr, c.x(), c.y());
    } else {
      cairo_line_to(cr, layout.ToPixel(sorted[i - 1]).x(), c.y());
      cairo_line_to(cr, c.x(), c.y());
    }
  }
}

// Earlier fronts, oldest first so newer ones lie on top, lighter as older.
void DrawHistory(cairo_t* cr, const FrontFigure& fig, const FrontFigureLayout& layout) {
  const std::size_t generations = fig.history.size();
  for (std::size_t g = 0; g < generations; ++g) {
    const double age = generations > 1 ? static_cast<double>(g) / (generations - 1) : 1.0;
    const Rgba colour = Lighten(kFront, kHistoryLightOldest + age * (kHistoryLightNewest - kHistoryLightOldest));
    const std::vector<FrontPoint> sorted = SortedFinite(fig.history[g]);
    SetColour(cr, colour);
    cairo_set_line_width(cr, kHistoryLineWidthPx);
    Staircase(cr, layout, sorted);
    cairo_stroke(cr);
    for (const FrontPoint& p : sorted) Disc(cr, layout.ToPixel(p), kHistoryRadiusPx);
    cairo_fill(cr);
  }
}

// The population as grey dots, translucent so that stacked individuals darken; then the
// front: its staircase and haloed dots.
void DrawPopulationAndFront(cairo_t* cr, const FrontFigure& fig, const FrontFigureLayout& layout,
                            const std::vector<FrontPoint>& front) {
  SetColour(cr, kPopulation);
  for (const FrontPoint& p : fig.population) {
    if (Finite(p)) {
      Disc(cr, layout.ToPixel(p), kPopulationRadiusPx);
      cairo_fill(cr);
    }
  }
  SetColour(cr, kFrontLine);
  cairo_set_line_width(cr, kFrontLineWidthPx);
  Staircase(cr, layout, front);
  cairo_stroke(cr);
  for (const FrontPoint& p : front) Disc(cr, layout.ToPixel(p), kFrontRadiusPx + kHaloWidthPx);
  SetColour(cr, kHalo);
  cairo_fill(cr);
  for (const FrontPoint& p : front) Disc(cr, layout.ToPixel(p), kFrontRadiusPx);
  SetColour(cr, kFront);
  cairo_fill(cr);
}

// The balanced solution: a large orange disc with a dark ring and a white halo.
void DrawBalanced(cairo_t* cr, const FrontFigureLayout& layout, const FrontPoint& balanced) {
  const core::Vec2 c = layout.ToPixel(balanced);
  Disc(cr, c, kBalancedRadiusPx + kHaloWidthPx);
  SetColour(cr, kHalo);
  cairo_fill(cr);
  Disc(cr, c, kBalancedRadiusPx - 0.5 * kBalancedRingWidthPx);
  SetColour(cr, kBalanced);
  cairo_fill_preserve(cr);
  SetColour(cr, kBalancedRing);
  cairo_set_line_width(cr, kBalancedRingWidthPx);
  cairo_stroke(cr);
}

// The balanced solution's values beside its marker, where they hide the fewest dots and
// staircase corners.
void DrawBalancedCallout(const PlotCanvas& canvas, const FrontFigure& fig, const FrontFigureLayout& layout,
                         const std::vector<FrontPoint>& front, const FrontPoint& balanced) {
  const std::string label =
      "balanced (FC " + FormatFixed(balanced.coverage, std::max(kMinValueDecimals, layout.fc_decimals + 1)) +
      ", RE " + FormatFixed(balanced.energy_remaining, std::max(kMinValueDecimals, layout.re_decimals + 1)) + ")";
  std::vector<core::Vec2> marks_px;
  for (const FrontPoint& p : fig.population) {
    if (Finite(p)) marks_px.push_back(layout.ToPixel(p));
  }
  for (std::size_t i = 0; i < front.size(); ++i) {
    marks_px.push_back(layout.ToPixel(front[i]));
    if (i > 0) marks_px.push_back(layout.ToPixel({front[i - 1].coverage, front[i].energy_remaining}));
  }
  canvas.DrawCallout(label, layout.ToPixel(balanced), kCalloutGapPx, marks_px);
}

// Frame, ticks, labels, title and legend.
void DrawDecorations(const PlotCanvas& canvas, const FrontFigure& fig, const FrontFigureLayout& layout,
                     bool has_balanced) {
  const int fc_decimals = layout.fc_decimals;
  const int re_decimals = layout.re_decimals;
  canvas.DrawAxes(
      layout.fc_step, layout.re_step, "fire coverage FC", "remaining energy RE",
      [fc_decimals](double v) { return FormatFixed(v, fc_decimals); },
      [re_decimals](double v) { return FormatFixed(v, re_decimals); });
  canvas.DrawTitle(fig.title, fig.subtitle, layout.plot_left_px, kTitleBaselinePx);
  std::vector<LegendEntry> legend = {
      {LegendSymbol::kDot, kPopulation, kPopulation, "population"},
      {LegendSymbol::kDot, kFront, kFront, "front"},
  };
  if (has_balanced) legend.push_back({LegendSymbol::kCircle, kBalancedRing, kBalanced, "balanced"});
  if (!fig.history.empty()) {
    legend.push_back({LegendSymbol::kLine, Lighten(kFront, kHistoryLightNewest),
                      Lighten(kFront, kHistoryLightNewest), "earlier fronts"});
  }
  const double legend_y = fig.subtitle.empty() ? kLegendCentrePx - kLegendRaisePx : kLegendCentrePx;
  canvas.DrawLegend(legend, layout.plot_left_px, legend_y);
}

// Draws the whole figure on `cr`, back to front.
void DrawFrontFigure(cairo_t* cr, const FrontFigure& fig, const FrontFigureLayout& layout) {
  const PlotFrame frame{layout.plot_left_px, layout.plot_top_px, layout.plot_width_px,
                        layout.plot_height_px, layout.fc_min,      layout.fc_max,
                        layout.re_min,       layout.re_max};
  const PlotCanvas canvas(cr, frame);
  canvas.FillBackground(kBackground);
  canvas.PushClip();
  canvas.DrawGrid(layout.fc_step, layout.re_step, kGrid);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  DrawHistory(cr, fig, layout);
  const std::vector<FrontPoint> front = SortedFinite(fig.front);
  DrawPopulationAndFront(cr, fig, layout, front);
  const FrontPoint* balanced = BalancedPoint(fig);
  if (balanced != nullptr) DrawBalanced(cr, layout, *balanced);
  canvas.PopClip();
  DrawDecorations(canvas, fig, layout, balanced != nullptr);
  if (balanced != nullptr) DrawBalancedCallout(canvas, fig, layout, front, *balanced);
}

}  // namespace

FrontFigureLayout MakeFrontFigureLayout(const FrontFigure& fig) {
  // The finite extent of everything drawn.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double fc_lo = kInf, fc_hi = -kInf, re_lo = kInf, re_hi = -kInf;
  const auto extend = [&](const std::vector<FrontPoint>& points) {
    for (const FrontPoint& p : points) {
      if (!Finite(p)) continue;
      fc_lo = std::min(fc_lo, p.coverage);
      fc_hi = std::max(fc_hi, p.coverage);
      re_lo = std::min(re_lo, p.energy_remaining);
      re_hi = std::max(re_hi, p.energy_remaining);
    }
  };
  extend(fig.population);
  extend(fig.front);
  for (const auto& generation : fig.history) extend(generation);

  FrontFigureLayout layout;
  layout.width_px = kWidthPx;
  layout.height_px = kHeightPx;
  layout.plot_left_px = kMarginLeftPx;
  layout.plot_top_px = kMarginTopPx;
  layout.plot_width_px = kWidthPx - kMarginLeftPx - kMarginRightPx;
  layout.plot_height_px = kHeightPx - kMarginTopPx - kMarginBottomPx;
  const AxisRange fc = MakeAxisRange(fc_lo, fc_hi);
  const AxisRange re = MakeAxisRange(re_lo, re_hi);
  layout.fc_min = fc.lo;
  layout.fc_max = fc.hi;
  layout.re_min = re.lo;
  layout.re_max = re.hi;
  layout.fc_step = NiceTickStep(fc.hi - fc.lo, kMaxIntervalsX);
  layout.re_step = NiceTickStep(re.hi - re.lo, kMaxIntervalsY);
  layout.fc_decimals = TickDecimals(layout.fc_step);
  layout.re_decimals = TickDecimals(layout.re_step);
  return layout;
}

void RenderFrontFigure(const FrontFigure& fig, const std::filesystem::path& png_path,
                       const std::filesystem::path& svg_path) {
  Validate(fig);
  const FrontFigureLayout layout = MakeFrontFigureLayout(fig);
  SaveFigure(
      layout.width_px, layout.height_px,
      [&](cairo_t* cr) { DrawFrontFigure(cr, fig, layout); }, png_path, svg_path);
}

}  // namespace firetrack::plot
