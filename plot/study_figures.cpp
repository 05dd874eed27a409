#include "plot/study_figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "plot/plot_canvas.hpp"
#include "plot/study_figure_support.hpp"
#include "output/study_indices.hpp"

namespace firetrack::plot {
namespace {

using namespace study_plot;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Morris layout [px]: a 900 x 720 image, margins around the plot; both axes share one scale
// of the data, so the diagonal sigma = mu_star runs corner to corner.
constexpr int kMorrisWidthPx = 900;
constexpr int kMorrisHeightPx = 720;
constexpr double kMorrisLeftPx = 95.0;
constexpr double kMorrisRightPx = 30.0;
constexpr double kMorrisBottomPx = 65.0;
constexpr int kMorrisIntervals = 8;         // tick steps at most, per axis
constexpr double kMorrisMargin = 0.08;      // room above the largest value, of it
constexpr double kDotRadiusPx = 5.0;
constexpr double kCapPx = 7.0;              // error bar caps
constexpr double kDiagonalDashPx = 7.0;
constexpr double kNoiseDashPx = 4.0;
// Where along the diagonal its label may sit, in order of preference, and its gap off it [px].
constexpr std::array<double, 7> kDiagonalLabelAt{0.88, 0.78, 0.94, 0.68, 0.58, 0.48, 0.38};
constexpr double kDiagonalLabelGapPx = 4.0;
constexpr double kAxisBelowZero = 0.02;     // the axes start this share of their span below 0
constexpr double kNotePaddingPx = 8.0;      // region notes to the plot edge
constexpr double kMaxConfidencePct = 100.0;

// The study name and the interval's confidence, for titles.
std::string StudyName(const output::StudyOutcome& outcome) {
  return outcome.config != nullptr ? outcome.config->name : std::string("study");
}
std::string ConfidencePct(const output::StudyOutcome& outcome) {
  const double c = outcome.config != nullptr ? outcome.config->bootstrap.confidence : 0.95;
  return output::FormatSignificant(std::clamp(c * kMaxConfidencePct, 0.0, kMaxConfidencePct), 3) + " %";
}
double At(const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : kNaN; }

// ---- Morris ----------------------------------------------------------------------------

struct MorrisPoint {
  std::string name;
  double mu_star = 0.0, sigma = 0.0, conf = 0.0, mu = 0.0;
  bool below = false;
  bool none = false;  // no effect: mu_star exactly 0, the output never changed
};

// The finite points, most important first.
std::vector<MorrisPoint> MorrisPoints(const output::StudyOutcome& outcome, std::size_t output) {
  const sensitivity::MorrisIndices& m = output::OutputIndices(outcome, output).morris;
  std::vector<MorrisPoint> points;
  for (const std::size_t i : output::ImportanceOrder(outcome, output)) {
    MorrisPoint p{output::FigureName(outcome, i), At(m.mu_star, i), At(m.sigma, i), At(m.mu_star_conf, i), At(m.mu, i),
                  output::BelowNoise(outcome, output, i), output::NoEffect(outcome, output, i)};
    if (!std::isfinite(p.mu_star) || !std::isfinite(p.sigma)) continue;
    if (!std::isfinite(p.conf)) p.conf = 0.0;
    points.push_back(p);
  }
  return points;
}

// What a dot's colour says: the sign of the effect, that it is lost in the noise, or that
// there is none (every elementary effect exactly 0: not noise, nothing).
enum class MorrisDot { kRises, kFalls, kMixed, kBelowNoise, kNoEffect };

MorrisDot DotKind(const MorrisPoint& p) {
  if (p.none) return MorrisDot::kNoEffect;
  if (p.below) return MorrisDot::kBelowNoise;
  switch (output::MorrisDirection(p.mu, p.mu_star)) {
    case output::EffectDirection::kRises: return MorrisDot::kRises;
    case output::EffectDirection::kFalls: return MorrisDot::kFalls;
    case output::EffectDirection::kMixed: return MorrisDot::kMixed;
    case output::EffectDirection::kNone: break;
  }
  return MorrisDot::kBelowNoise;
}

Rgba DotColour(MorrisDot kind) {
  switch (kind) {
    case MorrisDot::kRises: return kBlue;
    case MorrisDot::kFalls: return kOrange;
    case MorrisDot::kMixed: return kPurple;
    case MorrisDot::kNoEffect: return kInk;
    case MorrisDot::kBelowNoise: break;
  }
  return kMuted;
}

// The legend: the dot kinds present and the noise floor (the diagonal is labelled where it
// is drawn, the bars in the subtitle).
std::vector<LegendEntry> MorrisLegend(const std::vector<MorrisPoint>& points, bool noise_known) {
  const auto present = [&points](MorrisDot kind) {
    return std::any_of(points.begin(), points.end(), [kind](const MorrisPoint& p) { return DotKind(p) == kind; });
  };
  const std::pair<MorrisDot, const char*> kinds[] = {{MorrisDot::kRises, "μ > 0: output rises"},
                                                     {MorrisDot::kFalls, "μ < 0: output falls"},
                                                     {MorrisDot::kMixed, "sign changes"},
                                                     {MorrisDot::kBelowNoise, "below noise"},
                                                     {MorrisDot::kNoEffect, "no effect: never changed"}};
  std::vector<LegendEntry> legend;
  for (const auto& [kind, label] : kinds) {
    if (present(kind)) legend.push_back({LegendSymbol::kDot, DotColour(kind), DotColour(kind), label});
  }
  if (noise_known) legend.push_back({LegendSymbol::kBox, Rgba{0, 0, 0, 0}, kNoiseBand, "noise floor"});
  return legend;
}

// The dashed diagonal sigma = mu_star, and the notes naming the two sides of it, which
// become obstacles for the point labels.
void DrawMorrisGuides(cairo_t* cr, const PlotFrame& frame, double axis_max, double note_left_px,
                      LabelPlacer& placer) {
  DrawLine(cr, frame.ToPixel(0.0, 0.0), frame.ToPixel(axis_max, axis_max), kNoiseLine, 1.4, kDiagonalDashPx);
  const double left = note_left_px + kNotePaddingPx, top = frame.top_px + kNotePaddingPx + kSmallFontPx;
  const std::string above = "above the line: nonlinear or interacting";
  DrawText(cr, above, left, top, kSmallFontPx, kNote);
  placer.AddObstacle({left, top - kSmallFontPx, TextWidthPx(above, kSmallFontPx), kSmallFontPx + 4.0});
  const double right = frame.left_px + frame.width_px - kNotePaddingPx;
  const double bottom = frame.top_px + frame.height_px - kNotePaddingPx;
  const std::string below = "below the line: nearly linear, additive";
  const double below_w = TextWidthPx(below, kSmallFontPx);
  DrawText(cr, below, right, bottom, kSmallFontPx, kNote, Align::kRight);
  placer.AddObstacle({right - below_w, bottom - kSmallFontPx, below_w, kSmallFontPx + 4.0});
}

// The diagonal's label, along it on its upper side, where it covers the fewest marks.
void DrawDiagonalLabel(cairo_t* cr, const PlotFrame& frame, double axis_max, LabelPlacer& placer) {
  const core::Vec2 origin = frame.ToPixel(0.0, 0.0);
  const core::Vec2 corner = frame.ToPixel(axis_max, axis_max);
  const double angle = std::atan2(origin.y() - corner.y(), corner.x() - origin.x());
  const core::Vec2 normal(-std::sin(angle), -std::cos(angle));  // screen, towards the upper left
  const std::string text = "σ = μ*";
  const double w = TextWidthPx(text, kSmallFontPx), h = kSmallFontPx;
  const double box_w = w * std::cos(angle) + h * std::sin(angle), box_h = w * std::sin(angle) + h * std::cos(angle);
  core::Vec2 best_at = origin;
  Box best_box;
  double best_cover = std::numeric_limits<double>::infinity();
  for (const double t : kDiagonalLabelAt) {
    const core::Vec2 at = origin + t * (corner - origin) + kDiagonalLabelGapPx * normal;
    const core::Vec2 centre = at + 0.5 * h * normal;
    const Box box{centre.x() - box_w / 2.0, centre.y() - box_h / 2.0, box_w, box_h};
    const double cover = placer.CoveredArea(box);
    if (cover < best_cover) {
      best_cover = cover;
      best_at = at;
      best_box = box;
    }
  }
  DrawText(cr, text, best_at.x(), best_at.y(), kSmallFontPx, kNoiseLine, Align::kCentre, false, angle);
  placer.AddObstacle(best_box);
}

// The noise floor: a band from 0 to the floor and a dashed line at it, labelled along it
// from the top. Returns the pixel x right of the label.
double DrawMorrisNoise(cairo_t* cr, const PlotFrame& frame, double floor, LabelPlacer& placer) {
  const core::Vec2 top = frame.ToPixel(floor, frame.y_max);
  const core::Vec2 bottom = frame.ToPixel(floor, frame.y_min);
  cairo_save(cr);
  SetColour(cr, kNoiseBand);
  const double zero = frame.ToPixel(0.0, 0.0).x();
  cairo_rectangle(cr, zero, frame.top_px, top.x() - zero, frame.height_px);
  cairo_fill(cr);
  cairo_restore(cr);
  DrawLine(cr, top, bottom, kNoiseLine, 1.2, kNoiseDashPx);
  const std::string label = "noise floor " + output::FormatSignificant(floor, 3);
  const double w = TextWidthPx(label, kSmallFontPx);
  // Right of the line, reading downwards from the top: the glyphs lie left of the baseline.
  const double x = top.x() + 4.0;
  const double y = top.y() + kNotePaddingPx;
  DrawText(cr, label, x, y, kSmallFontPx, kNoiseLine, Align::kLeft, false, -std::numbers::pi / 2.0);
  placer.AddObstacle({x - 2.0, y, kSmallFontPx + 4.0, w});
  return x + kSmallFontPx;
}

void DrawMorrisFigure(cairo_t* cr, const output::StudyOutcome& outcome, std::size_t output,
                      const std::vector<MorrisPoint>& points, double axis_max) {
  const double floor = output::OutputIndices(outcome, output).noise_floor;
  // Both axes from a little below 0, so that marks at 0 are not hidden by the frame.
  const double axis_min = -kAxisBelowZero * axis_max;
  const PlotFrame frame{kMorrisLeftPx, kMarginTopPx, kMorrisWidthPx - kMorrisLeftPx - kMorrisRightPx,
                        kMorrisHeightPx - kMarginTopPx - kMorrisBottomPx, axis_min, axis_max, axis_min, axis_max};
  const PlotCanvas canvas(cr, frame);
  canvas.FillBackground(kBackground);
  const double step = NiceTickStep(axis_max, kMorrisIntervals);
  LabelPlacer placer({frame.left_px, frame.top_px, frame.width_px, frame.height_px});
  canvas.PushClip();
  canvas.DrawGrid(step, step, kGrid);
  const double note_left = std::isfinite(floor) ? DrawMorrisNoise(cr, frame, floor, placer) : frame.left_px;
  DrawMorrisGuides(cr, frame, axis_max, note_left, placer);
  // Intervals, then dots on top; every dot and bar keeps labels off.
  for (const MorrisPoint& p : points) {
    const core::Vec2 lo = frame.ToPixel(std::max(0.0, p.mu_star - p.conf), p.sigma);
    const core::Vec2 hi = frame.ToPixel(p.mu_star + p.conf, p.sigma);
    if (p.conf > 0.0) DrawErrorBar(cr, lo, hi, kInk, kCapPx);
    placer.AddObstacle({lo.x(), lo.y() - kCapPx / 2.0, hi.x() - lo.x(), kCapPx});
  }
  for (const MorrisPoint& p : points) {
    const core::Vec2 c = frame.ToPixel(p.mu_star, p.sigma);
    DrawDot(cr, c, kDotRadiusPx, DotColour(DotKind(p)));
    placer.AddPoint(c, kDotRadiusPx);
  }
  DrawDiagonalLabel(cr, frame, axis_max, placer);
  // Labels, most important first so they get the nearest places.
  for (const MorrisPoint& p : points) {
    const core::Vec2 c = frame.ToPixel(p.mu_star, p.sigma);
    const Box size = LabelSize(p.name);
    DrawPlacedLabel(cr, p.name, placer.Place(c, size.w, size.h, kDotRadiusPx), c, p.below ? kNote : kInk);
  }
  canvas.PopClip();
  const int decimals = TickDecimals(step);
  const std::string& name = outcome.outputs[output];
  canvas.DrawAxes(step, step, "μ* of " + name + ": mean |elementary effect| over the whole range",
                  "σ of " + name + ": spread of the effects",
                  [decimals](double v) { return FormatFixed(v, decimals); },
                  [decimals](double v) { return FormatFixed(v, decimals); });
  std::string subtitle = "one dot per parameter; bars: " + ConfidencePct(outcome) + " interval of μ*; ";
  subtitle += std::isfinite(floor) ? "grey band: below the noise floor (replicate noise alone)"
                                   : "no replicates, so the noise floor is unknown";
  canvas.DrawTitle("Morris screening of " + name + " (" + StudyName(outcome) + ")", subtitle, kMorrisLeftPx,
                   kTitleBaselinePx);
  canvas.DrawLegend(MorrisLegend(points, std::isfinite(floor)), kMorrisLeftPx, kLegendCentrePx);
}

// ---- Sobol -----------------------------------------------------------------------------

// Sobol layout [px].
constexpr double kSobolMinWidthPx = 900.0;
constexpr double kSobolLeftPx = 95.0;
constexpr double kSobolRightPx = 30.0;
constexpr double kSobolPlotHeightPx = 440.0;
constexpr double kSobolGroupMinPx = 30.0;   // width per parameter at least (wider images for many)
constexpr double kSobolBarShare = 0.34;     // one bar's width, of its group
constexpr double kSobolBarMaxPx = 56.0;     // and at most
constexpr double kSobolNameGapPx = 10.0;    // plot bottom to the parameter names
constexpr double kSobolAxisLabelPx = 34.0;  // the names to the x label's baseline
constexpr double kSobolBottomPadPx = 14.0;
constexpr double kSobolSlant = std::numbers::pi / 4.0;  // names that do not fit lie at 45 degrees
constexpr double kSobolNegativeFloor = -0.2;  // S1 below this is clipped (estimation noise)
constexpr int kSobolIntervals = 8;
constexpr double kBelowNoiseAlpha = 0.4;    // bars of effects below the noise floor
constexpr double kFigureEdgePx = 10.0;      // text kept this far from the image's left edge

struct SobolLayout {
  std::vector<std::size_t> order;  // parameters, most important first
  double left_px = kSobolLeftPx;   // the plot's left edge: room for the y axis and slanted names
  double group_px = 0.0, width_px = 0.0, height_px = 0.0, names_px = 0.0;
  bool slanted = false;
  double y_min = 0.0, y_max = 1.0, step = 0.1;
};

SobolLayout MakeSobolLayout(const output::StudyOutcome& outcome, std::size_t output) {
  const sensitivity::SobolIndices& s = output::OutputIndices(outcome, output).sobol;
  SobolLayout layout;
  layout.order = output::ImportanceOrder(outcome, output);
  const double k = std::max<double>(1.0, static_cast<double>(layout.order.size()));
  double widest = 0.0, first = 0.0;
  for (std::size_t i = 0; i < outcome.factors.size(); ++i) {
    widest = std::max(widest, TextWidthPx(output::FigureName(outcome, i), kLabelFontPx));
  }
  if (!layout.order.empty()) first = TextWidthPx(output::FigureName(outcome, layout.order[0]), kLabelFontPx);
  const double room = kSobolMinWidthPx - kSobolLeftPx - kSobolRightPx;
  layout.group_px = std::max(room / k, kSobolGroupMinPx);
  layout.slanted = widest > layout.group_px - 6.0;
  // A slanted first name reaches left of its group by its width x cos(45 degrees).
  if (layout.slanted) {
    layout.left_px = std::max(kSobolLeftPx, first * std::cos(kSobolSlant) - 0.5 * layout.group_px + kFigureEdgePx);
  }
  layout.width_px = layout.left_px + kSobolRightPx + k * layout.group_px;
  layout.names_px = layout.slanted ? widest * std::sin(kSobolSlant) + kLabelFontPx : kLabelFontPx;
  layout.height_px = kMarginTopPx + kSobolPlotHeightPx + kSobolNameGapPx + layout.names_px + kSobolAxisLabelPx +
                     kSobolBottomPadPx;
  // y from the lowest interval (not below kSobolNegativeFloor) or 0, to max(1, highest).
  double lo = 0.0, hi = 1.0;
  for (std::size_t i = 0; i < outcome.factors.size(); ++i) {
    for (const auto& [v, c] : {std::pair{At(s.s1, i), At(s.s1_conf, i)}, std::pair{At(s.st, i), At(s.st_conf, i)}}) {
      if (!std::isfinite(v)) continue;
      const double half = std::isfinite(c) ? c : 0.0;
      lo = std::min(lo, v - half);
      hi = std::max(hi, v + half);
    }
  }
  lo = std::max(lo, kSobolNegativeFloor);
  layout.step = NiceTickStep(lo, hi, kSobolIntervals);
  const double half_step = 0.5 * layout.step;
  layout.y_min = lo < 0.0 ? std::floor(lo / half_step) * half_step : 0.0;
  layout.y_max = std::ceil(hi / layout.step - 1e-9) * layout.step;
  return layout;
}

// A bar from 0 to `value` in group slot centre x_px, with its interval.
void DrawSobolBar(cairo_t* cr, const PlotFrame& frame, double x_px, double w_px, double value, double conf,
                  Rgba colour) {
  if (!std::isfinite(value)) return;
  const double y0 = frame.ToPixel(0.0, 0.0).y();
  const double y1 = frame.ToPixel(0.0, value).y();
  cairo_save(cr);
  SetColour(cr, colour);
  cairo_rectangle(cr, x_px - w_px / 2.0, std::min(y0, y1), w_px, std::abs(y1 - y0));
  cairo_fill(cr);
  cairo_restore(cr);
  if (std::isfinite(conf) && conf > 0.0) {
    DrawErrorBar(cr, {x_px, frame.ToPixel(0.0, value - conf).y()}, {x_px, frame.ToPixel(0.0, value + conf).y()},
                 kInk, 0.5 * w_px);
  }
}

// The parameter names under their groups, level or slanted, and the x label below them.
void DrawSobolNames(cairo_t* cr, const output::StudyOutcome& outcome, std::size_t output, const SobolLayout& layout,
                    const PlotFrame& frame) {
  const double top = frame.top_px + frame.height_px + kSobolNameGapPx;
  for (std::size_t g = 0; g < layout.order.size(); ++g) {
    const std::size_t i = layout.order[g];
    const double x = frame.left_px + (static_cast<double>(g) + 0.5) * layout.group_px;
    const Rgba colour = output::BelowNoise(outcome, output, i) ? kNote : kInk;
    if (layout.slanted) {
      DrawText(cr, output::FigureName(outcome, i), x + 4.0, top + kLabelFontPx * 0.6, kLabelFontPx, colour, Align::kRight,
               false, kSobolSlant);
    } else {
      DrawText(cr, output::FigureName(outcome, i), x, top + kLabelFontPx, kLabelFontPx, colour, Align::kCentre);
    }
  }
  DrawText(cr, "parameter, most important (largest ST) first", frame.left_px + frame.width_px / 2.0,
           top + layout.names_px + kSobolAxisLabelPx - 10.0, PlotStyle{}.label_font_px, kInk, Align::kCentre);
}

double SumOfS1(const sensitivity::SobolIndices& s) {
  double sum = 0.0;
  for (const double v : s.s1) sum += std::isfinite(v) ? v : 0.0;
  return sum;
}

void DrawSobolFigure(cairo_t* cr, const output::StudyOutcome& outcome, std::size_t output, const SobolLayout& layout) {
  const output::StudyOutputIndices& ix = OutputIndices(outcome, output);
  const double plot_w = layout.group_px * static_cast<double>(std::max<std::size_t>(layout.order.size(), 1));
  const PlotFrame frame{layout.left_px, kMarginTopPx, plot_w, kSobolPlotHeightPx,
                        0.0,          std::max<double>(1.0, static_cast<double>(layout.order.size())),
                        layout.y_min, layout.y_max};
  const PlotCanvas canvas(cr, frame);
  canvas.FillBackground(kBackground);
  canvas.PushClip();
  canvas.DrawGrid(1.0, layout.step, kGrid);
  const bool noise_known = std::isfinite(ix.noise_floor);
  if (noise_known) {
    const double y = frame.ToPixel(0.0, ix.noise_floor).y();
    cairo_save(cr);
    SetColour(cr, kNoiseBand);
    cairo_rectangle(cr, frame.left_px, y, frame.width_px, frame.ToPixel(0.0, 0.0).y() - y);
    cairo_fill(cr);
    cairo_restore(cr);
    DrawLine(cr, {frame.left_px, y}, {frame.left_px + frame.width_px, y}, kNoiseLine, 1.2, kNoiseDashPx);
  }
  DrawLine(cr, frame.ToPixel(0.0, 0.0), frame.ToPixel(frame.x_max, 0.0), kInk, 1.0);
  const double bar_w = std::min(kSobolBarShare * layout.group_px, kSobolBarMaxPx);
  for (std::size_t g = 0; g < layout.order.size(); ++g) {
    const std::size_t i = layout.order[g];
    const double centre = frame.left_px + (static_cast<double>(g) + 0.5) * layout.group_px;
    const double alpha = output::BelowNoise(outcome, output, i) ? kBelowNoiseAlpha : 1.0;
    DrawSobolBar(cr, frame, centre - 0.5 * bar_w, bar_w, At(ix.sobol.s1, i), At(ix.sobol.s1_conf, i),
                 {kBlue.r, kBlue.g, kBlue.b, alpha});
    DrawSobolBar(cr, frame, centre + 0.5 * bar_w, bar_w, At(ix.sobol.st, i), At(ix.sobol.st_conf, i),
                 {kOrange.r, kOrange.g, kOrange.b, alpha});
    // ST exactly 0 draws no bar: say why, not noise but nothing.
    if (output::NoEffect(outcome, output, i)) {
      DrawText(cr, "no effect", centre, frame.ToPixel(0.0, 0.0).y() - 6.0, kSmallFontPx, kNote, Align::kCentre);
    }
  }
  canvas.PopClip();
  const int decimals = TickDecimals(layout.step);
  const std::string& name = outcome.outputs[output];
  canvas.DrawAxes(1.0, layout.step, "", "share of the variance of " + name, [](double) { return std::string(); },
                  [decimals](double v) { return FormatFixed(v, decimals); });
  DrawSobolNames(cr, outcome, output, layout, frame);
  std::string subtitle = "S1: the parameter alone; ST: with all its interactions; bars: " + ConfidencePct(outcome);
  subtitle += " intervals; sum of S1 = " + output::FormatSignificant(SumOfS1(ix.sobol), 3);
  canvas.DrawTitle("Sobol indices of " + name + " (" + StudyName(outcome) + ")", subtitle, layout.left_px,
                   kTitleBaselinePx);
  std::vector<LegendEntry> legend{{LegendSymbol::kBox, kBlue, kBlue, "S1 (first order)"},
                                  {LegendSymbol::kBox, kOrange, kOrange, "ST (total)"},
                                  {LegendSymbol::kLine, kInk, kInk, "interval"}};
  if (noise_known) {
    legend.push_back({LegendSymbol::kBox, kNoiseLine, kNoiseBand, "noise floor of ST: " + output::FormatSignificant(ix.noise_floor, 3)});
  }
  bool any_below = false;
  for (std::size_t i = 0; i < outcome.factors.size(); ++i) any_below |= output::BelowNoise(outcome, output, i);
  if (any_below) legend.push_back({LegendSymbol::kBox, kMuted, {kMuted.r, kMuted.g, kMuted.b, 0.4}, "pale: below noise"});
  canvas.DrawLegend(legend, layout.left_px, kLegendCentrePx);
}

}  // namespace

std::string StudyFigureStem(const output::StudyOutcome& outcome, std::size_t output) {
  std::string stem = config::StudyMethodName(output::OutcomeMethod(outcome));
  stem += '_';
  stem += output::FileSafeName(output < outcome.outputs.size() ? outcome.outputs[output] : std::to_string(output));
  return stem;
}

void RenderMorrisFigure(const output::StudyOutcome& outcome, std::size_t output, const std::filesystem::path& png_path,
                        const std::filesystem::path& svg_path) {
  const std::vector<MorrisPoint> points = MorrisPoints(outcome, output);
  double largest = output::OutputIndices(outcome, output).noise_floor;
  if (!std::isfinite(largest)) largest = 0.0;
  for (const MorrisPoint& p : points) largest = std::max({largest, p.mu_star + p.conf, p.sigma});
  const double axis_max = NiceAxisMax(largest, kMorrisIntervals, kMorrisMargin);
  SaveFigure(
      kMorrisWidthPx, kMorrisHeightPx,
      [&](cairo_t* cr) { DrawMorrisFigure(cr, outcome, output, points, axis_max); }, png_path, svg_path);
}

void RenderSobolFigure(const output::StudyOutcome& outcome, std::size_t output, const std::filesystem::path& png_path,
                       const std::filesystem::path& svg_path) {
  const SobolLayout layout = MakeSobolLayout(outcome, output);
  SaveFigure(
      static_cast<int>(std::ceil(layout.width_px)), static_cast<int>(std::ceil(layout.height_px)),
      [&](cairo_t* cr) { DrawSobolFigure(cr, outcome, output, layout); }, png_path, svg_path);
}

std::vector<std::string> RenderStudyFigures(const std::filesystem::path& dir, const output::StudyOutcome& outcome) {
  std::vector<std::string> stems;
  const config::StudyMethod method = OutcomeMethod(outcome);
  const std::size_t outputs = std::min(outcome.outputs.size(), outcome.indices.size());
  for (std::size_t o = 0; o < outputs; ++o) {
    const std::string stem = StudyFigureStem(outcome, o);
    const std::filesystem::path png = dir / (stem + ".png"), svg = dir / (stem + ".svg");
    switch (method) {
      case config::StudyMethod::kMorris: RenderMorrisFigure(outcome, o, png, svg); break;
      case config::StudyMethod::kSobol: RenderSobolFigure(outcome, o, png, svg); break;
      case config::StudyMethod::kOat: RenderOatFigure(outcome, o, png, svg); break;
    }
    stems.push_back(stem);
  }
  return stems;
}

}  // namespace firetrack::plot
