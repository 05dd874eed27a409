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
      horizontal += ((smooth() ? NeighbourTaper(d) * magnitude : magnitude) / d) * r;
    }
    // PF_nI: neighbour j's covered intensity, along the direction to j.
    if (nI) {
      const double magnitude = in.neighbour_nI_magnitude.empty()
                                   ? NeighbourIntensityMagnitude(in.neighbour_nI[j])
                                   : in.neighbour_nI_magnitude[j];
      horizontal += ((smooth() ? NeighbourTaper(d) * magnitude : magnitude) / d) * r;
    }
  }
  if (!in.target_weights.empty() && in.target_weights.size() != in.targets.size()) {
    throw std::invalid_argument("PotentialField::Resultant: " + std::to_string(in.target_weights.size()) +
                                " target weights for " + std::to_string(in.targets.size()) + " targets");
  }
  for (std::size_t t = 0; t < in.targets.size(); ++t) {
    const core::BoundaryPoint& b = in.targets[t];
    const core::Vec2 q(b.x_m, b.y_m);
    const double weight = TargetWeight(in, t);
    // PF_fb: distance to the boundary point.
    AddDistanceTerm(kBoundaryDistance, p, q, weight, horizontal);
    // PF_fI: the point's value, along the direction to it.
    if (!Active(kBoundaryIntensity)) continue;
    const core::Vec2 r = q - p;
    const double d = r.norm();
    if (d >= kNoDirection_m) {
      const double fI = std::max(b.fim_value, params_.min_intensity);
      horizontal += (weight * PairMagnitude(kBoundaryIntensity, fI) / d) * r;
    }
  }
  // PF_alt: along +z, from the altitude above flat ground.
  const double h = std::max(in.p_WB.z(), params_.min_distance_m);
  const double vertical = PairMagnitude(kAltitude, h);
  return {horizontal.x(), horizontal.y(), vertical};
}

double PotentialField::PairSlope(int pair, double x) const {
  const double ca = gains_.c[pair], cb = gains_.c[pair + 1];
  const double ea = gains_.e[pair], eb = gains_.e[pair + 1];
  double s = 0.0;
  if (ca != 0.0) s += ca * ea * std::pow(x, ea - 1.0);
  if (cb != 0.0) s -= cb * eb * std::pow(x, eb - 1.0);
  return s;
}

double PotentialField::NeighbourTaper(double d_m, double* slope) const {
  if (slope != nullptr) *slope = 0.0;
  if (!smooth()) return 1.0;
  const double band_m = kNeighbourTaperBand * params_.neighbour_range_m;
  const double t = (d_m - (params_.neighbour_range_m - 0.5 * band_m)) / band_m;
  if (!(t > 0.0)) return 1.0;  // also a zero range (band 0): nothing to fade
  if (t >= 1.0) return 0.0;
  if (slope != nullptr) *slope = -6.0 * t * (1.0 - t) / band_m;
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

void PotentialField::AddCentralJacobian(double magnitude, double slope, const core::Vec2& from,
                                        const core::Vec2& to, Eigen::Matrix2d& j) {
  const core::Vec2 r = to - from;
  const double d = r.norm();
  if (d < kNoDirection_m) return;
  const core::Vec2 u = r / d;
  // F = G(d) u with d = |to - from|: dF/dfrom = -(G' u u^T + (G / d)(I - u u^T)).
  const Eigen::Matrix2d uu = u * u.transpose();
  j -= slope * uu + (magnitude / d) * (Eigen::Matrix2d::Identity() - uu);
}

void PotentialField::AddTargetJacobian(const core::Vec2& p, const core::BoundaryPoint& b, double weight,
                                       Eigen::Matrix2d& j) const {
  const core::Vec2 q(b.x_m, b.y_m);
  const double d = (q - p).norm();
  if (d < kNoDirection_m) return;
  // The point's two magnitudes (PF_fb of the distance, PF_fI of the value) and their slopes.
  double g = 0.0, g_slope = 0.0;
  if (Active(kBoundaryDistance)) {
    const double x = std::max(d, params_.min_distance_m);
    g += PairMagnitude(kBoundaryDistance, x);
    g_slope += d > params_.min_distance_m ? PairSlope(kBoundaryDistance, x) : 0.0;  // clamped: constant
  }
  if (Active(kBoundaryIntensity)) g += PairMagnitude(kBoundaryIntensity, std::max(b.fim_value, params_.min_intensity));
  AddCentralJacobian(weight * g, weight * g_slope, p, q, j);
}

FieldJacobian PotentialField::Jacobian(const PotentialFieldInput& in) const {
  FieldJacobian jac;
  const core::Vec2 p = in.p_WB.head<2>();
  for (std::size_t k = 0; k < in.neighbour_p_WB.size(); ++k) {
    const core::Vec2 q = in.neighbour_p_WB[k].head<2>();
    const double d = (q - p).norm();
    if (d < kNoDirection_m) continue;
    double g = 0.0, g_slope = 0.0;  // PF_nd + PF_nI's magnitudes and slopes along d
    if (Active(kNeighbourDistance)) {
      const double x = std::max(d, params_.min_distance_m);
      g += PairMagnitude(kNeighbourDistance, x);
      g_slope += d > params_.min_distance_m ? PairSlope(kNeighbourDistance, x) : 0.0;
    }
    if (Active(kNeighbourIntensity)) g += NeighbourIntensityMagnitude(in.neighbour_nI[k]);
    double taper_slope = 0.0;
    const double taper = NeighbourTaper(d, &taper_slope);
    AddCentralJacobian(taper * g, taper * g_slope + taper_slope * g, p, q, jac.xy_neighbours);
  }
  jac.xy = jac.xy_neighbours;
  for (std::size_t t = 0; t < in.targets.size(); ++t) AddTargetJacobian(p, in.targets[t], TargetWeight(in, t), jac.xy);
  // PF_alt along +z of h = max(z, min_distance): dF_z/dz = g'(h), 0 where h is clamped.
  if (Active(kAltitude) && in.p_WB.z() > params_.min_distance_m) jac.z = PairSlope(kAltitude, in.p_WB.z());
  return jac;
}

core::Vec3 PotentialField::ImplicitStep(const core::Vec3& resultant, const FieldJacobian& stiffness,
                                        double dt_s) {
  // The attracting part of the horizontal derivative: the symmetric part's negative
  // eigenvalues (a 2x2 symmetric eigenproblem in closed form).
  const Eigen::Matrix2d s = 0.5 * (stiffness.xy + stiffness.xy.transpose());
  const double mean = 0.5 * (s(0, 0) + s(1, 1));
  const double half_gap = std::hypot(0.5 * (s(0, 0) - s(1, 1)), s(0, 1));
  const double l1 = mean + half_gap, l2 = mean - half_gap;  // l1 >= l2
  // Eigenvector of l1: (s01, l1 - s00), or (l1 - s11, s10); the better conditioned one.
  core::Vec2 e1(s(0, 1), l1 - s(0, 0));
  const core::Vec2 e1b(l1 - s(1, 1), s(1, 0));
  if (e1b.squaredNorm() > e1.squaredNorm()) e1 = e1b;
  if (e1.squaredNorm() == 0.0) e1 = core::Vec2::UnitX();  // s is a multiple of I: any basis
  e1.normalize();
  const core::Vec2 e2(-e1.y(), e1.x());
  // v = (I - dt J_-)^-1 F: along each eigenvector, F's component over 1 + dt max(-l, 0).
  const core::Vec2 f = resultant.head<2>();
  const core::Vec2 v = (e1.dot(f) / (1.0 + dt_s * std::max(-l1, 0.0))) * e1 +
                       (e2.dot(f) / (1.0 + dt_s * std::max(-l2, 0.0))) * e2;
  const double vz = resultant.z() / (1.0 + dt_s * std::max(-stiffness.z, 0.0));
  return {v.x(), v.y(), vz};
}

core::Vec3 PotentialField::ImplicitStep(const core::Vec3& resultant, const FieldJacobian& stiffness, double dt_s,
                                        const core::Vec3& p_WB, const core::Aoi& aoi) {
  core::Vec3 v = ImplicitStep(resultant, stiffness, dt_s);
  const double size[2] = {aoi.size_x_m, aoi.size_y_m};
  bool blocked[2];
  for (int a = 0; a < 2; ++a) {
    const double end = p_WB[a] + dt_s * v[a];
    blocked[a] = end < 0.0 || end > size[a];
  }
  if (blocked[0] == blocked[1]) return v;  // free, or in a corner: Setpoint clamps both
  const int b = blocked[0] ? 0 : 1, f = 1 - b;
  const Eigen::Matrix2d s = 0.5 * (stiffness.xy + stiffness.xy.transpose());
  v[b] = std::clamp(v[b], -p_WB[b] / dt_s, (size[b] - p_WB[b]) / dt_s);
  v[f] = (resultant[f] + dt_s * s(f, b) * v[b]) / (1.0 + dt_s * std::max(-s(f, f), 0.0));
  return v;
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
