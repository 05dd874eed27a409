#pragma once
// The paper's potential fields (eq. 5-10, DESIGN section 6): five attractive/repulsive term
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
  // Optional, one per neighbour (or empty): PF_nd's magnitude of the pair and PF_nI's of the
  // neighbour, as NeighbourDistanceMagnitude and NeighbourIntensityMagnitude give them, for
  // a caller that computes each once for the fleet instead of once per UAV that uses it.
  // Resultant gives the same bits with them as without.
  std::span<const double> neighbour_nd_magnitude;
  std::span<const double> neighbour_nI_magnitude;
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
  // Adds weight * magnitude(d) * u towards `to` for a horizontal distance term.
  void AddDistanceTerm(int pair, const core::Vec2& from, const core::Vec2& to, double weight,
                       core::Vec2& sum) const;

  PotentialFieldParams params_;
  core::Gains gains_;
};

}  // namespace firetrack::control
