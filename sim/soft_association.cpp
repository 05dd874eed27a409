#include "sim/soft_association.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/boundary_grid.hpp"

namespace firetrack::sim {

namespace {
double Distance(const core::BoundaryPoint& q, const core::Vec2& p_W) {
  const double dx = q.x_m - p_W.x(), dy = q.y_m - p_W.y();
  return std::sqrt(dx * dx + dy * dy);
}
}  // namespace

void SoftAssociation::Compute(core::BoundaryView b, std::span<const core::UavState> uavs,
                              const control::PotentialFieldParams& params) {
  const int n = static_cast<int>(uavs.size());
  const std::size_t np = b.size();
  boundary_ = b;
  m_ = params.boundary_points;
  live_.clear();
  ux_.clear();
  uy_.clear();
  for (int k = 0; k < n; ++k) {
    if (uavs[k].crashed) continue;
    live_.push_back(k);
    ux_.push_back(uavs[k].p_WB.x());
    uy_.push_back(uavs[k].p_WB.y());
  }
  const int live = static_cast<int>(live_.size());
  // Every UAV-point distance once (UAV-major, squared and not), then per point the nearest
  // and second nearest live UAV, for d_other.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  pair_d2_.resize(static_cast<std::size_t>(live) * np);
  pair_d_.resize(pair_d2_.size());
  d1_.assign(np, kInf);
  d2_.assign(np, kInf);
  j1_.assign(np, -1);
  for (std::size_t i = 0; i < np; ++i) {
    for (int j = 0; j < live; ++j) {
      const double dx = b[i].x_m - ux_[j], dy = b[i].y_m - uy_[j];
      const std::size_t at = static_cast<std::size_t>(j) * np + i;
      pair_d2_[at] = dx * dx + dy * dy;
      pair_d_[at] = std::sqrt(pair_d2_[at]);
      const double d = pair_d_[at];
      if (d < d1_[i]) {
        d2_[i] = d1_[i];
        d1_[i] = d;
        j1_[i] = j;
      } else if (d < d2_[i]) {
        d2_[i] = d;
      }
    }
  }
  // Per UAV: the points it can own from within kReach_m, and its nearest overall.
  const int spare = m_ + kSpareNearest;
  candidates_.clear();
  offset_.assign(n + 1, 0);
  nearest_.assign(static_cast<std::size_t>(n) * spare, 0);
  nearest_count_.assign(n, 0);
  best_.resize(spare);
  int j = 0;
  for (int k = 0; k < n; ++k) {
    offset_[k] = candidates_.size();
    if (j >= live || live_[j] != k) continue;  // crashed: nothing
    int count = 0;
    const double* d_j = pair_d_.data() + static_cast<std::size_t>(j) * np;
    const double* d2_j = pair_d2_.data() + static_cast<std::size_t>(j) * np;
    for (std::size_t i = 0; i < np; ++i) {
      const double d_other = j1_[i] == j ? d2_[i] : d1_[i];
      if (d_j[i] - kReach_m < d_other + 0.5 * kOwnershipBand_m + kReach_m) {
        candidates_.push_back({static_cast<int>(i), d_other});
      }
      OfferCandidate(best_.data(), count, spare, PointCandidate{d2_j[i], static_cast<int>(i)});
    }
    for (int t = 0; t < count; ++t) nearest_[static_cast<std::size_t>(k) * spare + t] = best_[t].index;
    nearest_count_[k] = count;
    ++j;
  }
  offset_[n] = candidates_.size();
}

void SoftAssociation::SoftNearest(std::span<const double> d, std::span<double> weights, double m) const {
  // S(tau) = sum a_j clamp((tau - d_j) / h + 1/2, 0, 1) is piecewise linear and rises from 0
  // to sum a_j: sweep its breakpoints (d_j -+ h/2) in order to the tau where it reaches m.
  double total = 0.0;
  for (double a : weights) total += a;
  if (total <= m) return;  // every owned point counts whole
  const double h = kRankBand_m;
  breaks_.clear();
  for (std::size_t j = 0; j < d.size(); ++j) {
    if (weights[j] <= 0.0) continue;
    breaks_.push_back({d[j] - 0.5 * h, weights[j] / h});   // its ramp starts: slope up
    breaks_.push_back({d[j] + 0.5 * h, -weights[j] / h});  // and ends
  }
  std::sort(breaks_.begin(), breaks_.end());
  double value = 0.0, slope = 0.0, tau = breaks_.front().first;
  for (const auto& [at, change] : breaks_) {
    const double next = value + slope * (at - tau);
    if (next >= m && slope > 0.0) {
      tau += (m - value) / slope;
      break;
    }
    value = next;
    tau = at;
    slope += change;
  }
  for (std::size_t j = 0; j < d.size(); ++j) weights[j] *= std::clamp((tau - d[j]) / h + 0.5, 0.0, 1.0);
}

void SoftAssociation::TargetsAt(int k, const core::Vec2& p_W, std::vector<core::BoundaryPoint>& targets,
                                std::vector<double>& weights) const {
  targets.clear();
  weights.clear();
  const double m = m_;
  // Owned points: ownership, then the soft m nearest of them.
  d_.clear();
  a_.clear();
  double owned = 0.0;
  for (std::size_t c = offset_[k]; c < offset_[k + 1]; ++c) {
    const core::BoundaryPoint& q = boundary_[candidates_[c].index];
    const double d = Distance(q, p_W);
    const double a = std::clamp(0.5 + (candidates_[c].d_other_m - d) / kOwnershipBand_m, 0.0, 1.0);
    d_.push_back(d);
    a_.push_back(a);
    owned += a;
  }
  SoftNearest(d_, a_, m);
  for (std::size_t c = 0; c < d_.size(); ++c) {
    if (a_[c] <= 0.0) continue;
    targets.push_back(boundary_[candidates_[offset_[k] + c].index]);
    weights.push_back(a_[c]);
  }
  // Fewer than m points owned: the nearest overall make up the rest (soft_association.hpp).
  if (owned >= m) return;
  const int spare = m_ + kSpareNearest;
  const int* nearest = nearest_.data() + static_cast<std::size_t>(k) * spare;
  d_.clear();
  a_.clear();
  for (int t = 0; t < nearest_count_[k]; ++t) {
    const core::BoundaryPoint& q = boundary_[nearest[t]];
    d_.push_back(Distance(q, p_W));
    a_.push_back(1.0);
  }
  SoftNearest(d_, a_, m - owned);
  for (int t = 0; t < nearest_count_[k]; ++t) {
    if (a_[t] <= 0.0) continue;
    targets.push_back(boundary_[nearest[t]]);
    weights.push_back(a_[t]);
  }
}

core::Vec3 SmoothFieldStep(const control::PotentialField& field, const SoftAssociation& soft, int k,
                           control::PotentialFieldInput in, double dt_s, const core::Aoi& aoi,
                           std::vector<core::BoundaryPoint>& targets,
                           std::vector<double>& weights) {
  const core::Vec2 p = in.p_WB.head<2>();
  // The targets' terms alone at p +- h along x and y: their stiffness, weights' slopes included.
  control::FieldJacobian stiffness;
  for (int axis = 0; axis < 2; ++axis) {
    core::Vec3 f[2];
    for (int side = 0; side < 2; ++side) {
      control::PotentialFieldInput moved;
      moved.p_WB = in.p_WB;
      moved.p_WB[axis] += side == 0 ? kFiniteStep_m : -kFiniteStep_m;
      soft.TargetsAt(k, moved.p_WB.head<2>(), targets, weights);
      moved.targets = targets;
      moved.target_weights = weights;
      f[side] = field.Resultant(moved);  // PF_alt is the same on both sides: it cancels
    }
    stiffness.xy.col(axis) = (f[0] - f[1]).head<2>() / (2.0 * kFiniteStep_m);
  }
  soft.TargetsAt(k, p, targets, weights);
  in.targets = targets;
  in.target_weights = weights;
  in.target_weight = 1.0;
  const control::FieldJacobian analytic = field.Jacobian(in);
  stiffness.xy += 2.0 * analytic.xy_neighbours;
  stiffness.z = analytic.z;
  return control::PotentialField::ImplicitStep(field.Resultant(in), stiffness, dt_s, in.p_WB, aoi);
}

}  // namespace firetrack::sim
