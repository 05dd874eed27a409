#pragma once
// The wind on a fleet of rigid-body UAVs (docs/model.md "Wind"): the mean wind, scaled with
// height by the shear law, plus Dryden turbulence (one stream per UAV) and the discrete
// gusts, every part in the world frame. Turbulence axes: u along the mean wind's direction
// (horizontal), v across it (to its left), w up.
//
// A UAV's airspeed through the frozen field is V = max(|mean(z) - v_WB|, 1 m/s), from its
// state at each sample; the gusts advance by V dt too.
//
// Streams: UAV i's turbulence is seeded from (seed, i) alone, so a fleet's wind does not
// depend on threads, ranks or the other UAVs. Independent streams treat UAVs as if they
// were farther apart than the turbulence's correlation length (L_u, 263 m at 100 m): closer
// UAVs would in reality feel partly the same gusts (docs/model.md says what this means).

#include <cstdint>
#include <vector>

#include "core/wind_source.hpp"
#include "wind/dryden.hpp"
#include "wind/wind_params.hpp"

namespace firetrack::wind {

struct WindFieldParams {
  core::Vec3 mean_W = core::Vec3::Zero();  // the mean wind at the shear's reference height
                                           // (everywhere without shear), world frame [m/s]
  double mean_direction_rad = 0.0;  // the direction it blows towards (sets the turbulence
                                    // axes, also when mean_W is zero) [rad]
  TurbulenceParams turbulence;
  ShearParams shear;
  std::vector<GustParams> gusts;
  std::uint64_t seed = 0;  // UAV i's stream: SplitMix64 of (seed, i)
};

/// The wind at one UAV, by part, world frame [m/s] (turbulence also in its own axes).
struct WindParts {
  core::Vec3 turbulence_uvw = core::Vec3::Zero();  // along, across, up
  core::Vec3 turbulence_W = core::Vec3::Zero();
  core::Vec3 gust_W = core::Vec3::Zero();
  core::Vec3 mean_W = core::Vec3::Zero();
  core::Vec3 total_W = core::Vec3::Zero();
};

class WindField final : public core::WindSource {
 public:
  /// Throws std::invalid_argument for a bad parameter (the tables' ranges and checks).
  WindField(const WindFieldParams& params, int uav_count);

  /// True when the wind is the same everywhere and always: no turbulence, gusts or shear.
  bool IsConstant() const;
  /// The mean wind at height z [m], world frame.
  core::Vec3 MeanAt_W(double z_m) const;
  /// The turbulence's scales at height z (zero sigmas without turbulence).
  DrydenScales ScalesAt(double z_m) const;
  double w20_mps() const { return w20_mps_; }

  void Reset(int uav) override;
  core::Vec3 Sample(int uav, const core::RigidBodyState& state, double t_s, double dt_s) override;
  /// Sample, by part, for a UAV at p_WB moving at v_WB.
  WindParts SampleParts(int uav, const core::Vec3& p_WB, const core::Vec3& v_WB, double t_s, double dt_s);

 private:
  WindFieldParams params_;
  double w20_mps_ = 0.0;
  core::Vec3 along_W_, across_W_;  // the turbulence axes u, v (w is z_W)
  std::vector<core::Vec3> gust_axes_;  // per gust: along, across (as Vec3 pairs, 2 per gust)
  std::vector<DrydenTurbulence> turbulence_;  // per UAV (empty without turbulence)
  std::vector<double> gust_distance_m_;       // per UAV x gust: distance carried past the UAV
};

}  // namespace firetrack::wind
