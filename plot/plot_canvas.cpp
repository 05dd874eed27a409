#include "plot/plot_canvas.hpp"

#include <cairo-svg.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "output/atomic_file.hpp"
#include "output/signal_cleanup.hpp"

namespace firetrack::plot {
namespace {

constexpr const char* kFontFamily = "DejaVu Sans";  // fonts-dejavu-core, always installed
constexpr double kTickEpsilon = 1e-9;    // relative slack so the end ticks are not lost
constexpr double kTickDecimalSlack = 1e-6;  // log10 rounding slack in TickDecimals
constexpr int kMaxTickDecimals = 15;        // about all the digits a double holds near 1
constexpr double kFixedLimit = 1e15;        // FormatFixed prints magnitudes from here in %g
constexpr double kTickLabelGapPx = 4.0;  // tick mark end to tick number
constexpr double kAxisLabelGapPx = 10.0;  // tick numbers to axis label
constexpr double kLegendSymbolPx = 14.0;  // legend symbol width and height
constexpr double kLegendTextGapPx = 6.0;  // symbol to its label
constexpr double kLegendEntryGapPx = 22.0;  // label to next symbol
constexpr double kSubtitleLeadingPx = 6.0;  // extra gap between title and subtitle lines
constexpr double kCalloutPaddingPx = 4.0;   // callout text to its box edge
constexpr double kCalloutClearancePx = 6.0;  // marks this close to a callout box count as hidden
constexpr int kCalloutHidesAnchorScore = 1000000;  // worse than hiding any number of marks

// RAII for cairo objects.
struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

// Saves the cairo state on construction and restores it on destruction.
class SavedState {
 public:
  explicit SavedState(cairo_t* cr) : cr_(cr) { cairo_save(cr_); }
  ~SavedState() { cairo_restore(cr_); }
  SavedState(const SavedState&) = delete;
  SavedState& operator=(const SavedState&) = delete;

 private:
  cairo_t* cr_;
};

// cairo write callback appending to a std::string.
cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// Throws RunError naming `path` when `status` is not success.
void Check(cairo_status_t status, const std::filesystem::path& path) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw core::RunError("cannot render '" + output::ShownPath(path).string() +
                         "': cairo: " + cairo_status_to_string(status));
  }
}

// The first of 1, 2, 5, 10 x its power of ten not below the raw step `raw` (> 0): the
// largest double when that overflows, the smallest subnormal when `raw` underflowed to 0.
double NiceStepOfRaw(double raw) {
  if (!(raw > 0.0)) return std::numeric_limits<double>::denorm_min();
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double mantissa : {1.0, 2.0, 5.0, 10.0}) {
    const double step = mantissa * decade;
    if (step >= raw * (1.0 - kTickEpsilon)) {
      return std::isfinite(step) ? step : std::numeric_limits<double>::max();
    }
  }
  return std::numeric_limits<double>::max();  // not reached: 10 x decade > raw
}

// Centre of the pixel column/row containing coordinate v, for crisp 1-px lines.
double Snap(double v) { return std::floor(v) + 0.5; }

}  // namespace

bool IsVectorTarget(cairo_t* cr) {
  return cairo_surface_get_type(cairo_get_target(cr)) != CAIRO_SURFACE_TYPE_IMAGE;
}

void SetColour(cairo_t* cr, const Rgba& colour) {
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, colour.a);
}

std::string FormatTick(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

AxisRange PaddedAxisRange(double lo, double hi, double margin, double min_relative_span) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return {};
  constexpr double kMax = std::numeric_limits<double>::max();
  // margin x (hi - lo), from the ends when hi - lo overflows; the ends clamped to the
  // finite doubles.
  const double span = hi - lo;
  const double pad = std::isfinite(span) ? margin * span : margin * hi - margin * lo;
  double a = std::max(lo - pad, -kMax);
  double b = std::min(hi + pad, kMax);
  // Widened about the centre to the least span (compared as halves: b - a may overflow).
  const double centre = 0.5 * a + 0.5 * b;
  const double least = std::max(min_relative_span * std::max(std::abs(a), std::abs(b)),
                                std::numeric_limits<double>::min());
  if (0.5 * b - 0.5 * a < 0.5 * least) {
    a = std::max(centre - 0.5 * least, -kMax);
    b = std::min(centre + 0.5 * least, kMax);
  }
  return {a, b};
}

double NiceTickStep(double span, int max_intervals) {
  if (!(span > 0.0) || !std::isfinite(span) || max_intervals < 1) return 1.0;
  return NiceStepOfRaw(span / max_intervals);
}

double NiceTickStep(double lo, double hi, int max_intervals) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || max_intervals < 1) return 1.0;
  const double span = hi - lo;
  if (std::isfinite(span)) return NiceTickStep(span, max_intervals);
  // The raw step span / max_intervals from the half span; only one interval overflows.
  const double raw = 2.0 * ((0.5 * hi - 0.5 * lo) / max_intervals);
  return std::isfinite(raw) ? NiceStepOfRaw(raw) : std::numeric_limits<double>::max();
}

std::vector<double> TickValues(double lo, double hi, double step) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(step) || !(step > 0.0) || !(hi > lo)) {
    return ticks;
  }
  // The multiples k x step with k in [first, last]: counted before any is made, so that a
  // step the range cannot resolve (or k beyond 2^53, where k + 1 == k) cannot loop.
  constexpr double kMax = std::numeric_limits<double>::max();
  const double slack = kTickEpsilon * hi - kTickEpsilon * lo;  // kTickEpsilon x (hi - lo)
  const double first = std::ceil(std::max(lo - slack, -kMax) / step);
  const double last = std::floor(std::min(hi + slack, kMax) / step);
  if (!std::isfinite(first) || !std::isfinite(last) || !(last - first < kMaxAxisTicks)) return ticks;
  const int count = static_cast<int>(last - first) + 1;
  for (int i = 0; i < count; ++i) {
    double v = std::clamp((first + i) * step, lo, hi);
    if (v == 0.0) v = 0.0;  // no "-0"
    if (ticks.empty() || v > ticks.back()) ticks.push_back(v);
  }
  return ticks;
}

int TickDecimals(double step) {
  if (!(step > 0.0) || !std::isfinite(step) || step >= 1.0) return 0;
  // 0.2 -> 0.70 -> 1; 0.05 -> 1.30 -> 2; 1e-4 -> 4 (the slack absorbs log10 rounding).
  const double digits = std::ceil(-std::log10(step) - kTickDecimalSlack);
  return std::clamp(static_cast<int>(digits), 0, kMaxTickDecimals);
}

std::string FormatFixed(double value, int decimals) {
  char buffer[64];
  if (std::abs(value) >= kFixedLimit) {
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
  }
  const int d = std::clamp(decimals, 0, kMaxTickDecimals);
  // Values that round to zero print unsigned ("0.00", not "-0.00").
  const double scale = std::pow(10.0, d);
  const double shown = std::round(value * scale) == 0.0 ? 0.0 : value;
  std::snprintf(buffer, sizeof buffer, "%.*f", d, shown);
  return buffer;
}

PlotCanvas::PlotCanvas(cairo_t* cr, const PlotFrame& frame, PlotStyle style)
    : cr_(cr), frame_(frame), style_(style) {}

void PlotCanvas::SetFont(double size_px, bool bold) const {
  cairo_select_font_face(cr_, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size_px);
}

void PlotCanvas::FillBackground(const Rgba& colour) const {
  SavedState saved(cr_);
  SetColour(cr_, colour);
  cairo_paint(cr_);
}

void PlotCanvas::PushClip() const {
  cairo_save(cr_);
  cairo_rectangle(cr_, frame_.left_px, frame_.top_px, frame_.width_px, frame_.height_px);
  cairo_clip(cr_);
}

void PlotCanvas::PopClip() const { cairo_restore(cr_); }

void PlotCanvas::DrawGrid(double x_step, double y_step, const Rgba& colour) const {
  SavedState saved(cr_);
  SetColour(cr_, colour);
  cairo_set_line_width(cr_, 1.0);
  const double bottom = frame_.top_px + frame_.height_px;
  const double right = frame_.left_px + frame_.width_px;
  for (const double x : TickValues(frame_.x_min, frame_.x_max, x_step)) {
    const double px = Snap(frame_.ToPixel(x, frame_.y_min).x());
    cairo_move_to(cr_, px, frame_.top_px);
    cairo_line_to(cr_, px, bottom);
  }
  for (const double y : TickValues(frame_.y_min, frame_.y_max, y_step)) {
    const double py = Snap(frame_.ToPixel(frame_.x_min, y).y());
    cairo_move_to(cr_, frame_.left_px, py);
    cairo_line_to(cr_, right, py);
  }
  cairo_stroke(cr_);
}

void PlotCanvas::DrawAxes(double x_step, double y_step, const std::string& x_label,
                          const std::string& y_label) const {
  DrawAxes(x_step, y_step, x_label, y_label, FormatTick, FormatTick);
}

void PlotCanvas::DrawAxes(double x_step, double y_step, const std::string& x_label,
                          const std::string& y_label, const TickFormatter& x_format,
                          const TickFormatter& y_format) const {
  SavedState saved(cr_);
  const Rgba ink = Rgb8(40, 40, 40);
  const double left = frame_.left_px;
  const double top = frame_.top_px;
  const double right = left + frame_.width_px;
  const double bottom = top + frame_.height_px;
  const double tick = style_.tick_length_px;

  // Frame: a 1-px line just outside the plot rectangle.
  SetColour(cr_, ink);
  cairo_set_line_width(cr_, style_.frame_width_px);
  cairo_rectangle(cr_, left - 0.5, top - 0.5, frame_.width_px + 1.0, frame_.height_px + 1.0);
  cairo_stroke(cr_);

  // Tick marks (outward) and their numbers.
  SetFont(style_.tick_font_px, false);
  cairo_text_extents_t ext;
  for (const double x : TickValues(frame_.x_min, frame_.x_max, x_step)) {
    const double px = Snap(frame_.ToPixel(x, frame_.y_min).x());
    cairo_move_to(cr_, px, bottom + 0.5);
    cairo_line_to(cr_, px, bottom + tick);
    cairo_stroke(cr_);
    const std::string text = x_format(x);
    cairo_text_extents(cr_, text.c_str(), &ext);
    cairo_move_to(cr_, px - ext.x_bearing - ext.width / 2.0,
                  bottom + tick + kTickLabelGapPx - ext.y_bearing);
    cairo_show_text(cr_, text.c_str());
  }
  double widest_y_tick = 0.0;
  for (const double y : TickValues(frame_.y_min, frame_.y_max, y_step)) {
    const double py = Snap(frame_.ToPixel(frame_.x_min, y).y());
    cairo_move_to(cr_, left - 0.5, py);
    cairo_line_to(cr_, left - tick, py);
    cairo_stroke(cr_);
    const std::string text = y_format(y);
    cairo_text_extents(cr_, text.c_str(), &ext);
    widest_y_tick = std::max(widest_y_tick, ext.width);
    cairo_move_to(cr_, left - tick - kTickLabelGapPx - ext.x_bearing - ext.width,
                  py - ext.y_bearing - ext.height / 2.0);
    cairo_show_text(cr_, text.c_str());
  }

  // Axis labels: x centred below the tick numbers, y rotated left of them.
  cairo_font_extents_t font;
  cairo_font_extents(cr_, &font);
  const double tick_text_height = font.ascent;
  SetFont(style_.label_font_px, false);
  if (!x_label.empty()) {
    cairo_text_extents(cr_, x_label.c_str(), &ext);
    cairo_move_to(cr_, (left + right) / 2.0 - ext.x_bearing - ext.width / 2.0,
                  bottom + tick + kTickLabelGapPx + tick_text_height + kAxisLabelGapPx -
                      ext.y_bearing);
    cairo_show_text(cr_, x_label.c_str());
  }
  if (!y_label.empty()) {
    cairo_text_extents(cr_, y_label.c_str(), &ext);
    const double x_px = left - tick - kTickLabelGapPx - widest_y_tick - kAxisLabelGapPx;
    SavedState rotated(cr_);
    cairo_translate(cr_, x_px, (top + bottom) / 2.0);
    cairo_rotate(cr_, -std::numbers::pi / 2.0);
    // In the rotated frame the text runs upwards; its baseline sits at x_px.
    cairo_move_to(cr_, -ext.x_bearing - ext.width / 2.0, 0.0);
    cairo_show_text(cr_, y_label.c_str());
  }
}

void PlotCanvas::DrawTitle(const std::string& title, const std::string& subtitle, double x_px,
                           double baseline_px) const {
  SavedState saved(cr_);
  SetColour(cr_, Rgb8(20, 20, 20));
  if (!title.empty()) {
    SetFont(style_.title_font_px, true);
    cairo_move_to(cr_, x_px, baseline_px);
    cairo_show_text(cr_, title.c_str());
  }
  if (!subtitle.empty()) {
    SetColour(cr_, Rgb8(70, 70, 70));
    SetFont(style_.subtitle_font_px, false);
    cairo_move_to(cr_, x_px, baseline_px + style_.subtitle_font_px + kSubtitleLeadingPx);
    cairo_show_text(cr_, subtitle.c_str());
  }
}

void PlotCanvas::DrawLegend(const std::vector<LegendEntry>& entries, double x_px,
                            double centre_y_px) const {
  SavedState saved(cr_);
  SetFont(style_.legend_font_px, false);
  const double s = kLegendSymbolPx;
  const double top = centre_y_px - s / 2.0;
  double x = x_px;
  for (const LegendEntry& entry : entries) {
    // The symbol in an s x s box at (x, top).
    const double cx = x + s / 2.0;
    switch (entry.symbol) {
      case LegendSymbol::kBox:
        SetColour(cr_, entry.fill);
        cairo_rectangle(cr_, x, top, s, s);
        cairo_fill_preserve(cr_);
        SetColour(cr_, entry.stroke);
        cairo_set_line_width(cr_, 1.0);
        cairo_stroke(cr_);
        break;
      case LegendSymbol::kGradientBox: {
        cairo_pattern_t* ramp = cairo_pattern_create_linear(x, 0.0, x + s, 0.0);
        cairo_pattern_add_color_stop_rgba(ramp, 0.0, entry.fill.r, entry.fill.g, entry.fill.b,
                                          entry.fill.a);
        cairo_pattern_add_color_stop_rgba(ramp, 1.0, entry.stroke.r, entry.stroke.g,
                                          entry.stroke.b, entry.stroke.a);
        cairo_set_source(cr_, ramp);
        cairo_rectangle(cr_, x, top, s, s);
        cairo_fill(cr_);
        cairo_pattern_destroy(ramp);
        break;
      }
      case LegendSymbol::kDot:
        SetColour(cr_, entry.fill);
        cairo_arc(cr_, cx, centre_y_px, s * 0.25, 0.0, 2.0 * std::numbers::pi);
        cairo_fill(cr_);
        break;
      case LegendSymbol::kCircle:
        cairo_new_sub_path(cr_);
        cairo_arc(cr_, cx, centre_y_px, s / 2.0 - 0.75, 0.0, 2.0 * std::numbers::pi);
        SetColour(cr_, entry.fill);
        cairo_fill_preserve(cr_);
        SetColour(cr_, entry.stroke);
        cairo_set_line_width(cr_, 1.5);
        cairo_stroke(cr_);
        break;
      case LegendSymbol::kLine:
        SetColour(cr_, entry.stroke);
        cairo_set_line_width(cr_, 2.0);
        cairo_move_to(cr_, x, centre_y_px);
        cairo_line_to(cr_, x + s, centre_y_px);
        cairo_stroke(cr_);
        break;
      case LegendSymbol::kCross: {
        const double h = s * 0.3;
        SetColour(cr_, entry.stroke);
        cairo_set_line_width(cr_, 2.0);
        cairo_move_to(cr_, cx - h, centre_y_px - h);
        cairo_line_to(cr_, cx + h, centre_y_px + h);
        cairo_move_to(cr_, cx - h, centre_y_px + h);
        cairo_line_to(cr_, cx + h, centre_y_px - h);
        cairo_stroke(cr_);
        break;
      }
    }
    // The label, vertically centred on the symbol.
    cairo_text_extents_t ext;
    cairo_text_extents(cr_, entry.label.c_str(), &ext);
    const double text_x = x + s + kLegendTextGapPx;
    SetColour(cr_, Rgb8(40, 40, 40));
    cairo_font_extents_t font;
    cairo_font_extents(cr_, &font);
    cairo_move_to(cr_, text_x, centre_y_px + (font.ascent - font.descent) / 2.0);
    cairo_show_text(cr_, entry.label.c_str());
    x = text_x + ext.x_advance + kLegendEntryGapPx;
  }
}

void PlotCanvas::DrawCallout(const std::string& text, const core::Vec2& anchor_px,
                             double gap_px, const std::vector<core::Vec2>& avoid_px) const {
  SavedState saved(cr_);
  SetFont(style_.label_font_px, false);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, text.c_str(), &ext);
  cairo_font_extents_t font;
  cairo_font_extents(cr_, &font);
  const double pad = kCalloutPaddingPx;
  const double box_w = ext.x_advance + 2.0 * pad;
  const double box_h = font.ascent + font.descent + 2.0 * pad;
  const double left = frame_.left_px;
  const double top = frame_.top_px;
  const double right = left + frame_.width_px;
  const double bottom = top + frame_.height_px;

  // Four places diagonal to the anchor, each kept inside the plot; the first that covers
  // the fewest `avoid_px` points wins, and one covering the anchor itself loses.
  const std::array<core::Vec2, 4> candidates = {
      core::Vec2(anchor_px.x() + gap_px, anchor_px.y() - gap_px - box_h),  // up right
      core::Vec2(anchor_px.x() - gap_px - box_w, anchor_px.y() - gap_px - box_h),  // up left
      core::Vec2(anchor_px.x() + gap_px, anchor_px.y() + gap_px),          // down right
      core::Vec2(anchor_px.x() - gap_px - box_w, anchor_px.y() + gap_px),  // down left
  };
  const auto covers = [&](const core::Vec2& corner, const core::Vec2& p, double clearance) {
    return p.x() > corner.x() - clearance && p.x() < corner.x() + box_w + clearance &&
           p.y() > corner.y() - clearance && p.y() < corner.y() + box_h + clearance;
  };
  core::Vec2 box = candidates.front();
  int best_score = std::numeric_limits<int>::max();
  for (const core::Vec2& candidate : candidates) {
    const core::Vec2 corner(std::clamp(candidate.x(), left, std::max(left, right - box_w)),
                            std::clamp(candidate.y(), top, std::max(top, bottom - box_h)));
    int score = covers(corner, anchor_px, 0.5 * gap_px) ? kCalloutHidesAnchorScore : 0;
    for (const core::Vec2& p : avoid_px) {
      if (covers(corner, p, kCalloutClearancePx)) ++score;
    }
    if (score < best_score) {
      best_score = score;
      box = corner;
    }
  }
  const double box_x = box.x();
  const double box_y = box.y();

  SetColour(cr_, Rgb8(255, 255, 255, 0.85));
  cairo_rectangle(cr_, box_x, box_y, box_w, box_h);
  cairo_fill_preserve(cr_);
  SetColour(cr_, Rgb8(150, 150, 150));
  cairo_set_line_width(cr_, 1.0);
  cairo_stroke(cr_);
  SetColour(cr_, Rgb8(20, 20, 20));
  cairo_move_to(cr_, box_x + pad, box_y + pad + font.ascent);
  cairo_show_text(cr_, text.c_str());
}

void SaveFigure(int width_px, int height_px, const std::function<void(cairo_t*)>& draw,
                const std::filesystem::path& png_path, const std::filesystem::path& svg_path) {
  // PNG: draw on an image surface, encode into memory, write atomically.
  {
    SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px, height_px));
    Check(cairo_surface_status(surface.get()), png_path);
    ContextPtr cr(cairo_create(surface.get()));
    draw(cr.get());
    Check(cairo_status(cr.get()), png_path);
    cairo_surface_flush(surface.get());
    std::string png;
    Check(cairo_surface_write_to_png_stream(surface.get(), AppendToString, &png), png_path);
    output::WriteFileAtomic(png_path, png);
  }
  // SVG: the same drawing on a stream SVG surface in pixel units.
  {
    std::string svg;
    SurfacePtr surface(
        cairo_svg_surface_create_for_stream(AppendToString, &svg, width_px, height_px));
    Check(cairo_surface_status(surface.get()), svg_path);
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
    ContextPtr cr(cairo_create(surface.get()));
    draw(cr.get());
    Check(cairo_status(cr.get()), svg_path);
    cr.reset();
    cairo_surface_finish(surface.get());
    Check(cairo_surface_status(surface.get()), svg_path);
    output::WriteFileAtomic(svg_path, svg);
  }
}

}  // namespace firetrack::plot
