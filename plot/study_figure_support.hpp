#pragma once
// Drawing pieces shared by the study figures (plot/study_figures.hpp) on top of
// plot/plot_canvas.hpp: their colours and layout, text measured and drawn in the figures'
// font, error bars, dashed lines, and a label placer that keeps point labels off each
// other, off the points and inside the plot.
//
// Internal to the io library (it includes cairo).

#include <cairo.h>

#include <string>
#include <utility>
#include <vector>

#include "core/types.hpp"
#include "plot/plot_canvas.hpp"

namespace firetrack::plot::study_plot {

// Layout shared with the other figures [px]: title, subtitle and legend above the plot.
inline constexpr double kTitleBaselinePx = 30.0;
inline constexpr double kLegendCentrePx = 80.0;
inline constexpr double kMarginTopPx = 104.0;
inline constexpr double kLabelFontPx = 13.0;   // point labels, notes in the plot
inline constexpr double kSmallFontPx = 12.0;   // line labels ("σ = μ*", "base")

// Colours (the palette of the time-series figures).
inline constexpr Rgba kBackground = Rgb8(255, 255, 255);
inline constexpr Rgba kGrid = Rgb8(232, 232, 232);
inline constexpr Rgba kInk = Rgb8(40, 40, 40);
inline constexpr Rgba kNote = Rgb8(110, 110, 110);
inline constexpr Rgba kBlue = Rgb8(31, 102, 200);
inline constexpr Rgba kOrange = Rgb8(245, 130, 20);
inline constexpr Rgba kPurple = Rgb8(148, 103, 189);
inline constexpr Rgba kMuted = Rgb8(160, 160, 160);
inline constexpr Rgba kNoiseBand = Rgb8(120, 120, 120, 0.14);
inline constexpr Rgba kNoiseLine = Rgb8(110, 110, 110);
inline constexpr Rgba kHalo = Rgb8(255, 255, 255, 0.9);

/// An axis-aligned box in pixels: top-left corner and size.
struct Box {
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;
  double right() const { return x + w; }
  double bottom() const { return y + h; }
};

/// The area two boxes share [px^2].
double OverlapArea(const Box& a, const Box& b);

enum class Align { kLeft, kCentre, kRight };

/// Width and ink height of `text` in the figures' font at `font_px` (measured on a scratch
/// surface, as cairo measures it when drawing).
double TextWidthPx(const std::string& text, double font_px, bool bold = false);
double FontAscentPx(double font_px);

/// `text` with its baseline at (x, baseline), aligned on x, rotated by `angle_rad`
/// (counter-clockwise on screen) about that point.
void DrawText(cairo_t* cr, const std::string& text, double x, double baseline, double font_px, const Rgba& colour,
              Align align = Align::kLeft, bool bold = false, double angle_rad = 0.0);

/// A filled disc with a thin white halo.
void DrawDot(cairo_t* cr, const core::Vec2& centre, double radius_px, const Rgba& fill);

/// A straight line, dashed with `dash_px` on and 0.6 x off when dash_px > 0.
void DrawLine(cairo_t* cr, const core::Vec2& from, const core::Vec2& to, const Rgba& colour, double width_px,
              double dash_px = 0.0);

/// An error bar from `from` to `to` with end caps `cap_px` long across it.
void DrawErrorBar(cairo_t* cr, const core::Vec2& from, const core::Vec2& to, const Rgba& colour, double cap_px);

/// Places text boxes near anchors, greedily, each where it overlaps the fewest obstacles
/// (points, bars, labels placed before, notes) and stays inside `bounds`; nearer places win
/// ties. A label placed away from its anchor gets a leader line.
class LabelPlacer {
 public:
  explicit LabelPlacer(const Box& bounds) : bounds_(bounds) {}

  void AddObstacle(const Box& box) { obstacles_.push_back(box); }
  /// The area of `box` covered by the obstacles so far [px^2].
  double CoveredArea(const Box& box) const;
  /// A disc of `radius_px` around `centre`.
  void AddPoint(const core::Vec2& centre, double radius_px);

  struct Placement {
    Box box;           // where the text goes (its ink box, padded)
    bool leader = false;  // far from the anchor: draw a line to it
  };
  /// Finds the place of a w x h box near `anchor` (a mark of `anchor_radius_px`), and
  /// records it as an obstacle for the labels after it.
  Placement Place(const core::Vec2& anchor, double w, double h, double anchor_radius_px);

 private:
  // The cost of a leader line from `anchor` to `end`: the marks and labels it runs over
  // and the leader lines it crosses.
  double LeaderCost(const core::Vec2& anchor, const core::Vec2& end, double anchor_radius_px) const;

  Box bounds_;
  std::vector<Box> obstacles_;                                // marks, notes and placed labels
  std::vector<std::pair<core::Vec2, core::Vec2>> leaders_;   // leader lines drawn so far
};

/// Draws `text` (label font) at a placement: a leader line from the anchor when needed,
/// then the text on a translucent white box.
void DrawPlacedLabel(cairo_t* cr, const std::string& text, const LabelPlacer::Placement& placement,
                     const core::Vec2& anchor, const Rgba& colour);

/// The padded box size DrawPlacedLabel needs for `text`.
Box LabelSize(const std::string& text);

/// The nice upper end of an axis from 0 showing `max_value` with a little room: the first
/// multiple of its tick step at or above max_value x (1 + margin); 1 when max_value <= 0
/// or is not finite.
double NiceAxisMax(double max_value, int max_intervals, double margin);

}  // namespace firetrack::plot::study_plot
