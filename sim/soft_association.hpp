#pragma once
// field_mode smooth's association (docs/design.md section 19, docs/model.md "Field modes"): the
// paper's targets (the m nearest of the points whose nearest UAV is k, or the m nearest
// overall for a UAV with none) as weights that change continuously with the UAVs'
// positions, and the smooth field's step built on them.
//
// The paper's association switches: a point passes from one UAV to another, a point enters
// the m nearest and another leaves, a UAV that loses its last point takes the m nearest
// overall. Each switch moves the resultant by up to hundreds of m/s (it balances a ~129 m/s
// repulsion), and the UAV dithers across the switching surface at full speed. Here:
// - ownership of point j by UAV k: a = clamp(1/2 + (d_other - d_k) / kOwnershipBand_m, 0, 1),
//   d_other the distance from j to the nearest other live UAV: 1 well inside k's Voronoi
//   cell, 1/2 on its edge, 0 beyond it;
// - the m nearest, softly: weight a sigma_j with sigma_j = clamp((tau - d_j) / kRankBand_m
//   + 1/2, 0, 1) and tau such that the weights sum to m (all sigma = 1 when the ownership
//   sums to at most m);
// - a UAV owning fewer than m points in all, A < m, makes up the rest with the soft m - A
//   nearest overall (ownership disregarded), so its weights always sum to m. Here smooth
//   departs from the paper, which takes the m nearest overall only for a UAV owning none: one
//   owning a single point is pulled by that point alone, a fifth of the pull, and such UAVs
//   settled 150-200 m off the fire, held there by their neighbours' repulsion (6 of 15 in
//   train-1's launch-jitter replicates covered nothing; FC 0.987 against the paper's 0.999,
//   docs/model.md "Field modes").
// Every weight is then a continuous function of the positions; where the paper's association
// is unambiguous (m or more points owned outright, ranks more than a band apart) the weights
// are the paper's 1 and 0. Cost: two passes over points x live UAVs per step, and five evaluations
// of a UAV's target terms.

#include <span>
#include <vector>

#include "control/potential_field.hpp"
#include "core/boundary_point.hpp"
#include "core/types.hpp"
#include "core/uav_state.hpp"
#include "sim/association.hpp"
#include "sim/boundary_grid.hpp"

namespace firetrack::sim {

class SoftAssociation {
 public:
  static constexpr double kOwnershipBand_m = 10.0;  // a point passes between two UAVs over this difference of distance [m]
  static constexpr double kRankBand_m = 2.0;        // a point enters or leaves the m nearest over this much distance [m]
  static constexpr double kReach_m = 1.0;           // TargetsAt serves positions this far from Compute's [m]
  static constexpr int kSpareNearest = 8;           // nearest-overall candidates kept beyond m [-]

  /// Recomputes every UAV's candidates for boundary `b` and the live UAVs' positions.
  void Compute(core::BoundaryView b, std::span<const core::UavState> uavs, const control::PotentialFieldParams& params);

  /// UAV k's targets and their weights were it at horizontal position p_W (the others where
  /// Compute saw them), p_W within kReach_m of its position then. Targets of zero weight are
  /// left out; a point may appear twice (owned, and among the nearest overall).
  void TargetsAt(int k, const core::Vec2& p_W, std::vector<core::BoundaryPoint>& targets,
                 std::vector<double>& weights) const;

 private:
  struct Candidate {
    int index;         // boundary index
    double d_other_m;  // distance to the nearest other live UAV [m] (infinite if none)
  };
  // Soft top-m: scales weights[first..] (ownership a_j at distances d[first..]) by sigma_j.
  void SoftNearest(std::span<const double> d, std::span<double> weights, double m) const;

  core::BoundaryView boundary_;
  int m_ = 0;
  std::vector<Candidate> candidates_;     // per UAV, CSR: points it may own
  std::vector<std::size_t> offset_;
  std::vector<int> nearest_;              // per UAV: its m + kSpareNearest nearest points overall
  std::vector<int> nearest_count_;
  std::vector<double> ux_, uy_;           // live UAVs' positions
  std::vector<int> live_;
  std::vector<double> pair_d2_, pair_d_;  // scratch of Compute: live UAV x point distances, UAV-major [m^2], [m]
  std::vector<double> d1_, d2_;           // per point: distance to its nearest and second nearest live UAV [m]
  std::vector<int> j1_;                   // per point: the nearest one's live index
  std::vector<PointCandidate> best_;      // one UAV's nearest-overall candidates
  mutable std::vector<double> d_, a_;     // scratch of TargetsAt
  mutable std::vector<std::pair<double, double>> breaks_;  // scratch of SoftNearest
};

/// field_mode smooth's velocity step of UAV k (before Setpoint's saturation and clamps): the
/// resultant over `soft`'s weighted targets and the neighbours of `in`, divided along its
/// attracting directions as PotentialField::ImplicitStep does (the AOI's walls held), with the stiffness of the
/// targets' terms from central differences of TargetsAt (+-kFiniteStep_m: the weights'
/// own slopes included) and the neighbours' analytic, counted twice (a neighbour moves too:
/// a symmetric pair's separation changes at twice the rate of either UAV). `in` is k's
/// input with its neighbours; its targets are replaced. Non-finite for extreme gains: the
/// caller checks.
inline constexpr double kFiniteStep_m = 0.25;

/// field_mode smooth: each step's setpoint moves this share of the way from the last one to
/// the field's (a first-order filter with time constant -dt / ln(1 - share), 1.96 s at 1 s
/// steps): it damps what the continuous field still passes on from the other UAVs' motion
/// and the boundary's growth (docs/model.md, "Field modes").
inline constexpr double kSmoothSetpointFilter = 0.4;
core::Vec3 SmoothFieldStep(const control::PotentialField& field, const SoftAssociation& soft, int k,
                           control::PotentialFieldInput in, double dt_s, const core::Aoi& aoi,
                           std::vector<core::BoundaryPoint>& targets, std::vector<double>& weights);

}  // namespace firetrack::sim
