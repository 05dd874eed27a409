#include "control/potential_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/param_table.hpp"

namespace firetrack::control {

namespace {
// Index of the first coefficient of each term pair in the chromosome (0-based).
constexpr int kNeighbourDistance = 0;   // c1, c2
constexpr int kNeighbourIntensity = 2;  // c3, c4
constexpr int kBoundaryDistance = 4;    // c5, c6
constexpr int kBoundaryIntensity = 6;   // c7, c8
constexpr int kAltitude = 8;            // c9, c10
constexpr double kNoDirection_m = 1e-9; // closer than this, a term has no direction
}  // namespace

PotentialField::PotentialField(const PotentialFieldParams& params, const core::Gains& gains)
    : params_(params), gains_(gains) {
  core::GainsParamTable().Validate(gains, "PotentialField");
  PotentialFieldParamTable().Validate(params, "PotentialField");
}

double PotentialField::PairMagnitude(int pair, double x) const {
  const double ca = gains_.c[pair], cb = gains_.c[pair + 1];
  const double ea = gains_.e[pair], eb = gains_.e[pair + 1];
  if (ca == 0.0 && cb == 0.0) return 0.0;  // an unused pair (common in hand-made gains)
  // x > 0 always (clamped by the caller); one log serves both powers.
  const double log_x = std::log(x);
  double m = 0.0;
  if (ca != 0.0) m += ca * std::exp(ea * log_x);
  if (cb != 0.0) m -= cb * std::exp(eb * log_x);
  return m;
}

void PotentialField::AddDistanceTerm(int pair, const core::Vec2& from, const core::Vec2& to,
                                     double weight, core::Vec2& sum) const {
  if (!Active(pair)) return;  // adds exactly nothing: skip the distance too
  const core::Vec2 r = to - from;
  const double d = r.norm();
  if (d < kNoDirection_m) return;
  const double magnitude = PairMagnitude(pair, std::max(d, params_.min_distance_m));
  sum += (weight * magnitude / d) * r;
}

double PotentialField::NeighbourDistanceMagnitude(const core::Vec3& p_WB, const core::Vec3& q_WB) const {
  if (!Active(kNeighbourDistance)) return 0.0;
  const double d = (q_WB.head<2>() - p_WB.head<2>()).norm();
  return d < kNoDirection_m ? 0.0 : PairMagnitude(kNeighbourDistance, std::max(d, params_.min_distance_m));
}

double PotentialField::NeighbourIntensityMagnitude(double nI) const {
  if (!Active(kNeighbourIntensity)) return 0.0;
  return PairMagnitude(kNeighbourIntensity, std::max(nI, params_.min_intensity));
}

core::Vec3 PotentialField::Resultant(const PotentialFieldInput& in) const {
  const std::size_t neighbours = in.neighbour_p_WB.size();
  for (const std::span<const double> given : {in.neighbour_nd_magnitude, in.neighbour_nI_magnitude}) {
    if (!given.empty() && given.size() != neighbours) {
      throw std::invalid_argument("PotentialField::Resultant: " + std::to_string(given.size()) +
                                  " neighbour magnitudes for " + std::to_string(neighbours) + " neighbours");
    }
  }
  const bool nd = Active(kNeighbourDistance), nI = Active(kNeighbourIntensity);
  const core::Vec2 p = in.p_WB.head<2>();
  core::Vec2 horizontal = core::Vec2::Zero();
  for (std::size_t j = 0; j < neighbours && (nd || nI); ++j) {
    const core::Vec2 r = in.neighbour_p_WB[j].head<2>() - p;
    const double d = r.norm();
    if (d < kNoDirection_m) continue;  // no direction: neither term contributes
    // PF_nd: distance to neighbour j (a given magnitude is the same number).
    if (nd) {
      const double magnitude = in.neighbour_nd_magnitude.empty()
                                   ? PairMagnitude(kNeighbourDistance, std::max(d, params_.min_distance_m))
                                   : in.neighbour_nd_magnitude[j];
      horizontal += (magnitude / d) * r;
    }
    // PF_nI: neighbour j's covered intensity, along the direction to j.
    if (nI) {
      const double magnitude = in.neighbour_nI_magnitude.empty()
                                   ? NeighbourIntensityMagnitude(in.neighbour_nI[j])
                                   : in.neighbour_nI_magnitude[j];
      horizontal += (magnitude / d) * r;
    }
  }
  for (const core::BoundaryPoint& b : in.targets) {
    const core::Vec2 q(b.x_m, b.y_m);
    // PF_fb: distance to the boundary point.
    AddDistanceTerm(kBoundaryDistance, p, q, in.target_weight, horizontal);
    // PF_fI: the point's value, along the direction to it.
    if (!Active(kBoundaryIntensity)) continue;
    const core::Vec2 r = q - p;
    const double d = r.norm();
    if (d >= kNoDirection_m) {
      const double fI = std::max(b.fim_value, params_.min_intensity);
      horizontal += (in.target_weight * PairMagnitude(kBoundaryIntensity, fI) / d) * r;
    }
  }
  // PF_alt: along +z, from the altitude above flat ground.
  const double h = std::max(in.p_WB.z(), params_.min_distance_m);
  const double vertical = PairMagnitude(kAltitude, h);
  return {horizontal.x(), horizontal.y(), vertical};
}

core::Vec3 PotentialField::Setpoint(const core::Vec3& resultant, const core::Vec3& p_WB,
                                    const core::Aoi& aoi, double dt_s) const {
  core::Vec2 v = resultant.head<2>();
  const double speed = v.norm();
  if (speed > params_.max_speed_mps) v *= params_.max_speed_mps / speed;
  double vz = std::clamp(resultant.z(), -params_.max_climb_rate_mps, params_.max_climb_rate_mps);
  // Stay inside the altitude band and the AOI over one step.
  vz = std::clamp(vz, (params_.min_altitude_m - p_WB.z()) / dt_s,
                  (params_.max_altitude_m - p_WB.z()) / dt_s);
  const core::Vec2 v_saturated = v;
  v.x() = std::clamp(v.x(), -p_WB.x() / dt_s, (aoi.size_x_m - p_WB.x()) / dt_s);
  v.y() = std::clamp(v.y(), -p_WB.y() / dt_s, (aoi.size_y_m - p_WB.y()) / dt_s);
  // Saturate again: a UAV a gust carried out of the box returns at the limits, not at
  // (x - limit) / dt. Inside the box every clamp bound lies on the far side of zero, so the
  // clamps only shrink components; only a clamp that made the setpoint faster than the
  // first saturation left it is rescaled, and a kinematic setpoint keeps its bits.
  vz = std::clamp(vz, -params_.max_climb_rate_mps, params_.max_climb_rate_mps);
  if (std::abs(v.x()) > std::abs(v_saturated.x()) || std::abs(v.y()) > std::abs(v_saturated.y())) {
    const double clamped_speed = v.norm();
    if (clamped_speed > params_.max_speed_mps && clamped_speed > v_saturated.norm()) {
      v *= params_.max_speed_mps / clamped_speed;
    }
  }
  return {v.x(), v.y(), vz};
}

}  // namespace firetrack::control
