#pragma once
// AssociateBoundary and FindNeighbours (paper Algorithm 2, docs/design.md sections 3 and 6): per
// step, which boundary points each UAV uses, which UAVs are its neighbours, and how much
// fire each UAV sees under its coverage circle.

#include <cstdint>
#include <span>
#include <vector>

#include "control/potential_field.hpp"
#include "control/potential_field_params.hpp"
#include "core/boundary_point.hpp"
#include "core/uav_state.hpp"
#include "sim/boundary_grid.hpp"

namespace firetrack::sim {

/// Scratch-reusing association of one step. Crashed UAVs take part in nothing.
class Association {
 public:
  /// Recomputes everything for boundary `b` and the UAVs' current positions.
  void Compute(core::BoundaryView b, std::span<const core::UavState> uavs,
               const control::PotentialFieldParams& params);

  /// The boundary points UAV k uses: the m nearest of those associated with it (nearest
  /// first, ties to the lowest boundary index), or the m nearest overall when none is; in
  /// centroid mode one point, the centroid of those, with their mean value.
  std::span<const core::BoundaryPoint> targets(int k) const {
    return {targets_.data() + target_offset_[k], target_offset_[k + 1] - target_offset_[k]};
  }
  /// Multiplicity of each target of k (1, or m in centroid mode).
  double target_weight() const { return target_weight_; }
  /// Sum of fim_value of all points within UAV k's coverage radius (its altitude).
  double covered_intensity(int k) const { return covered_intensity_[k]; }
  /// Number of boundary points whose nearest UAV is k.
  int associated_count(int k) const { return associated_count_[k]; }
  /// Indices of k's neighbours: other live UAVs within neighbour_range_m (inclusive).
  std::span<const int> neighbours(int k) const {
    return {neighbours_.data() + neighbour_offset_[k], neighbour_offset_[k + 1] - neighbour_offset_[k]};
  }

  /// After Compute: PF_nd's and PF_nI's magnitude for every neighbour of every UAV (for
  /// PotentialFieldInput), each computed once: a pair's distance magnitude serves both UAVs
  /// (the relation and the distance are symmetric), a UAV's intensity magnitude every UAV
  /// that has it as a neighbour. `uavs` are the positions Compute was given.
  void ComputeNeighbourMagnitudes(const control::PotentialField& field, std::span<const core::UavState> uavs);
  /// Per neighbour of k, in neighbours(k) order, from ComputeNeighbourMagnitudes.
  std::span<const double> neighbour_nd_magnitude(int k) const {
    return {nd_magnitude_.data() + neighbour_offset_[k], neighbour_offset_[k + 1] - neighbour_offset_[k]};
  }
  std::span<const double> neighbour_nI_magnitude(int k) const {
    return {nI_magnitude_.data() + neighbour_offset_[k], neighbour_offset_[k + 1] - neighbour_offset_[k]};
  }

 private:
  // The phases of Compute, in order.
  void Reset(std::span<const core::UavState> uavs, int m);            // live UAVs, cleared sums
  void MeasureDistances(core::BoundaryView b);                         // distances, nearest UAV, nI
  void Associate(core::BoundaryView b, int m);                         // each point to its nearest UAV
  void AssignUnassociated(core::BoundaryView b, int m, bool centroid); // m nearest for UAVs with none
  void CollectTargets(core::BoundaryView b, int n, int m, bool centroid);
  void FindNeighbours(std::span<const core::UavState> uavs, double range_m);

  std::vector<double> ux_, uy_, ur2_;           // live UAVs: x, y, coverage radius^2
  std::vector<int> live_;                       // live UAV indices
  std::vector<double> px_, py_;                 // boundary points: x, y
  std::vector<std::uint64_t> mask_;             // per point: coverage circles holding it (64 UAVs)
  BoundaryGrid grid_;                           // over the points, for UAVs with none associated
  std::vector<double> nearest_d2_;              // per point: squared distance to its nearest UAV
  std::vector<double> nearest_j_;               // per point: that UAV's live index (as double,
                                                // so the selection vectorises with the distance)
  std::vector<PointCandidate> best_;            // n * m nearest candidates, UAV-major
  std::vector<int> best_count_;
  std::vector<double> cx_, cy_, cv_;            // centroid sums per UAV
  std::vector<double> covered_intensity_;
  std::vector<int> associated_count_;
  std::vector<core::BoundaryPoint> targets_;
  std::vector<std::size_t> target_offset_;
  std::vector<std::uint64_t> range_bits_;       // one UAV's neighbour test: a bit per live UAV
  std::vector<int> neighbours_;
  std::vector<std::size_t> neighbour_offset_;
  std::vector<double> nd_magnitude_, nI_magnitude_;  // per neighbour entry: PF_nd's, PF_nI's
  std::vector<double> uav_nI_magnitude_;             // per UAV: PF_nI's of its nI
  std::vector<std::size_t> pair_cursor_;             // per UAV: its next entry above it
  double target_weight_ = 1.0;
};

}  // namespace firetrack::sim
