#include "plot/study_figure_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

namespace firetrack::plot::study_plot {
namespace {

constexpr const char* kFontFamily = "DejaVu Sans";  // the font of plot/plot_canvas.cpp
constexpr double kLabelPaddingPx = 2.5;             // label text to its box edge
constexpr double kLabelGapPx = 2.0;                 // kept free around a placed label
constexpr double kHaloPx = 1.2;                     // white ring around a dot
constexpr double kErrorBarWidthPx = 1.4;
constexpr double kDashGapShare = 0.6;               // dash gap, of the dash length
// The label placer: distances tried from the mark's edge [px], and the cost of a
// candidate: per px^2 it covers of marks and labels, per px^2 outside the plot, per px away,
// per rank of its direction at the same distance, per px of its leader line over marks or
// labels, per leader line it crosses.
constexpr std::array<double, 12> kRingsPx{3.0, 10.0, 20.0, 34.0, 52.0, 76.0, 104.0, 136.0, 172.0, 212.0, 256.0, 304.0};
constexpr int kLeaderFromRing = 2;
constexpr double kOverlapCost = 20.0;
constexpr double kOutsideCost = 400.0;
constexpr double kDistanceCost = 1.0;
constexpr double kDirectionCost = 0.5;
constexpr double kLeaderCoverCost = 30.0;
constexpr double kLeaderCrossCost = 400.0;
constexpr double kLeaderSamplePx = 3.0;  // the leader is tested at points this far apart
constexpr double kDiagonal = 0.7071;  // a diagonal step's share along each axis

// Whether segments a-b and c-d cross (proper intersection).
bool SegmentsCross(const core::Vec2& a, const core::Vec2& b, const core::Vec2& c, const core::Vec2& d) {
  const auto side = [](const core::Vec2& p, const core::Vec2& q, const core::Vec2& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > 0.0) != (d2 > 0.0)) && ((d3 > 0.0) != (d4 > 0.0)) && d1 != 0.0 && d2 != 0.0 && d3 != 0.0 &&
         d4 != 0.0;
}

bool Inside(const Box& b, const core::Vec2& p) {
  return p.x() > b.x && p.x() < b.right() && p.y() > b.y && p.y() < b.bottom();
}

// The point of `box` nearest to `p`: where a leader line from p ends.
core::Vec2 NearestOnBox(const Box& box, const core::Vec2& p) {
  return {std::clamp(p.x(), box.x, box.right()), std::clamp(p.y(), box.y, box.bottom())};
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
};

// A 1 x 1 image surface context for measuring text, made once per thread.
cairo_t* ScratchContext() {
  thread_local std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
  thread_local std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
  return cr.get();
}

void SetFont(cairo_t* cr, double font_px, bool bold) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, font_px);
}

}  // namespace

double OverlapArea(const Box& a, const Box& b) {
  const double w = std::min(a.right(), b.right()) - std::max(a.x, b.x);
  const double h = std::min(a.bottom(), b.bottom()) - std::max(a.y, b.y);
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

double TextWidthPx(const std::string& text, double font_px, bool bold) {
  cairo_t* cr = ScratchContext();
  SetFont(cr, font_px, bold);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  return ext.x_advance;
}

double FontAscentPx(double font_px) {
  cairo_t* cr = ScratchContext();
  SetFont(cr, font_px, false);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  return font.ascent;
}

void DrawText(cairo_t* cr, const std::string& text, double x, double baseline, double font_px, const Rgba& colour,
              Align align, bool bold, double angle_rad) {
  cairo_save(cr);
  SetFont(cr, font_px, bold);
  SetColour(cr, colour);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  const double shift = align == Align::kLeft ? 0.0 : align == Align::kCentre ? ext.x_advance / 2.0 : ext.x_advance;
  cairo_translate(cr, x, baseline);
  cairo_rotate(cr, -angle_rad);
  cairo_move_to(cr, -shift, 0.0);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

void DrawDot(cairo_t* cr, const core::Vec2& centre, double radius_px, const Rgba& fill) {
  cairo_save(cr);
  cairo_new_sub_path(cr);
  cairo_arc(cr, centre.x(), centre.y(), radius_px + kHaloPx, 0.0, 2.0 * std::numbers::pi);
  SetColour(cr, kHalo);
  cairo_fill(cr);
  cairo_new_sub_path(cr);
  cairo_arc(cr, centre.x(), centre.y(), radius_px, 0.0, 2.0 * std::numbers::pi);
  SetColour(cr, fill);
  cairo_fill(cr);
  cairo_restore(cr);
}

void DrawLine(cairo_t* cr, const core::Vec2& from, const core::Vec2& to, const Rgba& colour, double width_px,
              double dash_px) {
  cairo_save(cr);
  SetColour(cr, colour);
  cairo_set_line_width(cr, width_px);
  if (dash_px > 0.0) {
    const double dash[] = {dash_px, kDashGapShare * dash_px};
    cairo_set_dash(cr, dash, 2, 0.0);
  }
  cairo_move_to(cr, from.x(), from.y());
  cairo_line_to(cr, to.x(), to.y());
  cairo_stroke(cr);
  cairo_restore(cr);
}

void DrawErrorBar(cairo_t* cr, const core::Vec2& from, const core::Vec2& to, const Rgba& colour, double cap_px) {
  const core::Vec2 along = to - from;
  const double length = along.norm();
  DrawLine(cr, from, to, colour, kErrorBarWidthPx);
  if (!(length > 0.0)) return;
  // Caps across the bar, at both ends.
  const core::Vec2 across = core::Vec2(-along.y(), along.x()) / length * (cap_px / 2.0);
  DrawLine(cr, from - across, from + across, colour, kErrorBarWidthPx);
  DrawLine(cr, to - across, to + across, colour, kErrorBarWidthPx);
}

void LabelPlacer::AddPoint(const core::Vec2& centre, double radius_px) {
  obstacles_.push_back({centre.x() - radius_px, centre.y() - radius_px, 2.0 * radius_px, 2.0 * radius_px});
}

double LabelPlacer::CoveredArea(const Box& box) const {
  double covered = 0.0;
  for (const Box& o : obstacles_) covered += OverlapArea(box, o);
  return covered;
}

double LabelPlacer::LeaderCost(const core::Vec2& anchor, const core::Vec2& end, double anchor_radius_px) const {
  double cost = 0.0;
  const core::Vec2 along = end - anchor;
  const double length = along.norm();
  // A mark off every finite pixel gets no leader (the loop below needs a finite length).
  if (!std::isfinite(length)) return std::numeric_limits<double>::infinity();
  // Samples beyond the anchor's own mark, over marks or labels.
  for (double t = anchor_radius_px + kLeaderSamplePx; t < length; t += kLeaderSamplePx) {
    const core::Vec2 p = anchor + along * (t / length);
    for (const Box& o : obstacles_) {
      if (Inside(o, p)) cost += kLeaderCoverCost * kLeaderSamplePx;
    }
  }
  for (const auto& [a, b] : leaders_) {
    if (SegmentsCross(anchor, end, a, b)) cost += kLeaderCrossCost;
  }
  return cost;
}

LabelPlacer::Placement LabelPlacer::Place(const core::Vec2& anchor, double w, double h, double anchor_radius_px) {
  // Directions in order of preference: right, up right, down right, left, up left, down
  // left, up, down; (dx, dy) is the box corner's offset per px of distance.
  struct Direction {
    double dx, dy;  // from the anchor, per px of distance
    double fx, fy;  // the box's offset, in box widths and heights
  };
  constexpr std::array<Direction, 8> kDirections{{{1.0, 0.0, 0.0, -0.5},
                                                  {kDiagonal, -kDiagonal, 0.0, -1.0},
                                                  {kDiagonal, kDiagonal, 0.0, 0.0},
                                                  {-1.0, 0.0, -1.0, -0.5},
                                                  {-kDiagonal, -kDiagonal, -1.0, -1.0},
                                                  {-kDiagonal, kDiagonal, -1.0, 0.0},
                                                  {0.0, -1.0, -0.5, -1.0},
                                                  {0.0, 1.0, -0.5, 0.0}}};
  Placement best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t ring = 0; ring < kRingsPx.size(); ++ring) {
    const double d = anchor_radius_px + kRingsPx[ring];
    for (std::size_t k = 0; k < kDirections.size(); ++k) {
      const Direction& dir = kDirections[k];
      const Box box{anchor.x() + dir.dx * d + dir.fx * w, anchor.y() + dir.dy * d + dir.fy * h, w, h};
      const double covered = CoveredArea(box);
      const double outside = w * h - OverlapArea(box, bounds_);
      const bool leader = static_cast<int>(ring) >= kLeaderFromRing;
      double cost = kOverlapCost * covered + kOutsideCost * outside + kDistanceCost * kRingsPx[ring] +
                    kDirectionCost * static_cast<double>(k);
      if (leader && cost < best_cost) cost += LeaderCost(anchor, NearestOnBox(box, anchor), anchor_radius_px);
      // A box that covers another leader line is as bad as a leader crossing it.
      for (const auto& [a, b] : leaders_) {
        if (Inside(box, a) || Inside(box, b) || Inside(box, 0.5 * (a + b))) cost += kLeaderCrossCost;
      }
      if (cost < best_cost) {
        best_cost = cost;
        best = {box, leader};
      }
    }
  }
  if (best.leader) leaders_.emplace_back(anchor, NearestOnBox(best.box, anchor));
  obstacles_.push_back({best.box.x - kLabelGapPx, best.box.y - kLabelGapPx, best.box.w + 2.0 * kLabelGapPx,
                        best.box.h + 2.0 * kLabelGapPx});
  return best;
}

Box LabelSize(const std::string& text) {
  cairo_t* cr = ScratchContext();
  SetFont(cr, kLabelFontPx, false);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  return {0.0, 0.0, ext.x_advance + 2.0 * kLabelPaddingPx, font.ascent + font.descent + 2.0 * kLabelPaddingPx};
}

void DrawPlacedLabel(cairo_t* cr, const std::string& text, const LabelPlacer::Placement& placement,
                     const core::Vec2& anchor, const Rgba& colour) {
  const Box& b = placement.box;
  if (placement.leader) {
    // From the anchor to the nearest point of the box.
    DrawLine(cr, anchor, NearestOnBox(b, anchor), kMuted, 1.0);
  }
  cairo_save(cr);
  SetColour(cr, Rgb8(255, 255, 255, 0.8));
  cairo_rectangle(cr, b.x, b.y, b.w, b.h);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_save(cr);
  SetFont(cr, kLabelFontPx, false);
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  cairo_restore(cr);
  DrawText(cr, text, b.x + kLabelPaddingPx, b.y + kLabelPaddingPx + font.ascent, kLabelFontPx, colour);
}

double NiceAxisMax(double max_value, int max_intervals, double margin) {
  if (!(max_value > 0.0) || !std::isfinite(max_value)) return 1.0;
  const double target = max_value * (1.0 + margin);
  const double step = NiceTickStep(target, max_intervals);
  return std::ceil(target / step - 1e-9) * step;
}

}  // namespace firetrack::plot::study_plot
