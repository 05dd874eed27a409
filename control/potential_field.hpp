#pragma once
// The paper's potential fields (eq. 5-10, docs/design.md section 6): five attractive/repulsive term
// pairs whose resultant, saturated and clamped, is a UAV's velocity setpoint.

#include <span>

#include "control/potential_field_params.hpp"
#include "core/boundary_point.hpp"
#include "core/gains.hpp"
#include "core/types.hpp"

namespace firetrack::control {

/// What UAV k sees at the start of a step.
struct PotentialFieldInput {
  core::Vec3 p_WB = core::Vec3::Zero();        // position of UAV k in W [m]
  std::span<const core::Vec3> neighbour_p_WB;  // neighbours within range, positions in W [m]
  std::span<const double> neighbour_nI;        // per neighbour: sum of fim_value it covers
  std::span<const core::BoundaryPoint> targets;  // boundary points used by k (m nearest, or
                                                 // one centroid point with its mean value)
  double target_weight = 1.0;                  // multiplicity of each target (m for centroid)
  // Optional, one per target (or empty: each target_weight): the weight of each target's
  // PF_fb and PF_fI terms (field_mode smooth's soft association, sim::SoftAssociation).
  std::span<const double> target_weights;
  // Optional, one per neighbour (or empty): PF_nd's magnitude of the pair and PF_nI's of the
  // neighbour, as NeighbourDistanceMagnitude and NeighbourIntensityMagnitude give them, for
  // a caller that computes each once for the fleet instead of once per UAV that uses it.
  // Resultant gives the same bits with them as without.
  std::span<const double> neighbour_nd_magnitude;
  std::span<const double> neighbour_nI_magnitude;
};

/// The field's derivative with respect to UAV k's own position, the other objects held
/// (neighbours, targets and their values as PotentialFieldInput gives them).
struct FieldJacobian {
  Eigen::Matrix2d xy = Eigen::Matrix2d::Zero();  // d F_xy / d p_xy [1/s]; symmetric in paper mode
  Eigen::Matrix2d xy_neighbours = Eigen::Matrix2d::Zero();  // the neighbour terms' share of xy [1/s]
  double z = 0.0;                                // d F_z / d z [1/s]
};

/// Evaluates the five terms for given gains. Immutable; cheap to copy.
class PotentialField {
 public:
  /// Throws std::invalid_argument, naming the key, its range and the value, if a gain or a
  /// parameter is outside its table's range (core::GainsParamTable, PotentialFieldParamTable)
  /// or the altitude band is empty.
  PotentialField(const PotentialFieldParams& params, const core::Gains& gains);

  /// The unsaturated resultant F = PF_nd + PF_nI + PF_fb + PF_fI + PF_alt [m/s].
  /// Each term is (c_a x^e_a - c_b x^e_b) times the unit vector from k towards the other
  /// object; positive attracts. May be non-finite for extreme inputs: the caller checks.
  /// Throws std::invalid_argument if a magnitude span is neither empty nor one per neighbour.
  core::Vec3 Resultant(const PotentialFieldInput& in) const;

  /// PF_nd's signed magnitude between UAVs at p_WB and q_WB, as Resultant computes it: of the
  /// horizontal distance clamped below at min_distance_m; 0 for an unused pair or closer than
  /// 1e-9 m. Symmetric: swapping p and q gives the same bits.
  double NeighbourDistanceMagnitude(const core::Vec3& p_WB, const core::Vec3& q_WB) const;
  /// PF_nI's signed magnitude for a neighbour covering nI (clamped below at min_intensity),
  /// as Resultant computes it; 0 for an unused pair.
  double NeighbourIntensityMagnitude(double nI) const;

  /// field_mode smooth: the weight of a neighbour term at horizontal distance d_m, 1 up to
  /// (1 - kNeighbourTaperBand) of neighbour_range_m, then a smoothstep down to 0 at the range,
  /// so that a UAV crossing another's range adds or drops its terms continuously; 1 under
  /// field_mode paper. `slope`, if given, receives dw/dd [1/m].
  double NeighbourTaper(double d_m, double* slope = nullptr) const;
  static constexpr double kNeighbourTaperBand = 0.1;  // share of the range over which a neighbour fades [-]

  /// The analytic derivative of Resultant(in) with respect to in.p_WB (docs/design.md section 19),
  /// the targets' weights held: per term g(d) u, with u the unit vector towards the object,
  /// -(g'(d) u u^T + g(d)/d (I - u u^T)); g' = 0 where the distance (altitude) is clamped.
  /// The magnitude spans of `in` are not used (they hold at the unmoved position only).
  FieldJacobian Jacobian(const PotentialFieldInput& in) const;

  /// field_mode smooth: the step velocity of a linearly implicit Euler step of dp/dt = F(p)
  /// over dt_s, v = (I - dt_s J_-)^-1 F, with J = stiffness.xy (horizontal) and J_- its
  /// symmetric part with the positive eigenvalues set to 0 (vertical: min(stiffness.z, 0);
  /// stiffness.xy_neighbours is not read). On an attracting direction of stiffness K the
  /// step is F / (1 + K dt_s): it approaches the equilibrium without passing it, whatever
  /// K; elsewhere it is the paper's F. Not saturated: Setpoint does that.
  static core::Vec3 ImplicitStep(const core::Vec3& resultant, const FieldJacobian& stiffness, double dt_s);
  /// As ImplicitStep, for a UAV at p_WB that the AOI's walls stop: where the step would
  /// carry it over one wall (along x or y alone), that axis moves only to the wall, as
  /// Setpoint's clamp will have it, and the other axis is solved with it held there,
  /// v_f = (F_f + dt_s S_fb v_b) / (1 + dt_s max(-S_ff, 0)), S the symmetric part of
  /// stiffness.xy. The unconstrained 2x2 step would assume the blocked axis moves and let the
  /// free axis overshoot: a UAV pressed against a wall then cycles along it.
  static core::Vec3 ImplicitStep(const core::Vec3& resultant, const FieldJacobian& stiffness, double dt_s,
                                 const core::Vec3& p_WB, const core::Aoi& aoi);

  /// The velocity setpoint from a resultant: horizontal part saturated to max_speed_mps,
  /// vertical to max_climb_rate_mps, then clamped so that one step of dt_s keeps the UAV
  /// inside [min_altitude_m, max_altitude_m] and inside the AOI, then saturated again (v_z
  /// to +-max_climb_rate_mps, the horizontal part to max_speed_mps where a clamp made it
  /// faster), so a UAV outside the box returns at the limits. Inside the box the second
  /// saturation changes no bit.
  core::Vec3 Setpoint(const core::Vec3& resultant, const core::Vec3& p_WB, const core::Aoi& aoi,
                      double dt_s) const;

  const PotentialFieldParams& params() const { return params_; }
  const core::Gains& gains() const { return gains_; }

 private:
  // Whether the pair starting at coefficient index `pair` has a non-zero coefficient.
  bool Active(int pair) const { return gains_.c[pair] != 0.0 || gains_.c[pair + 1] != 0.0; }
  // c_a x^e_a - c_b x^e_b for the pair starting at coefficient index `pair` (0-based c index).
  double PairMagnitude(int pair, double x) const;
  // d/dx of PairMagnitude (0 for an unused pair).
  double PairSlope(int pair, double x) const;
  // Adds the derivative of G(d) u towards `to` to `j`, for a magnitude G of slope dG/dd:
  // -(G' u u^T + (G / d)(I - u u^T)).
  static void AddCentralJacobian(double magnitude, double slope, const core::Vec2& from, const core::Vec2& to,
                                 Eigen::Matrix2d& j);
  // The derivative of one target's two terms (PF_fb, PF_fI) of the given weight.
  void AddTargetJacobian(const core::Vec2& p, const core::BoundaryPoint& b, double weight, Eigen::Matrix2d& j) const;
  // Weight of target t of `in`: in.target_weights[t], or in.target_weight.
  static double TargetWeight(const PotentialFieldInput& in, std::size_t t) {
    return in.target_weights.empty() ? in.target_weight : in.target_weights[t];
  }
  bool smooth() const { return params_.field_mode == FieldMode::kSmooth; }
  // Adds weight * magnitude(d) * u towards `to` for a horizontal distance term.
  void AddDistanceTerm(int pair, const core::Vec2& from, const core::Vec2& to, double weight,
                       core::Vec2& sum) const;

  PotentialFieldParams params_;
  core::Gains gains_;
};

}  // namespace firetrack::control
