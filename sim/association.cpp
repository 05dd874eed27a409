#include "sim/association.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

namespace firetrack::sim {

namespace {

constexpr int kMaskBits = 64;  // UAVs per coverage bit mask
// UAVs without a point from which on the grid serves them: on a 380-point boundary its build
// cost 1.4-2 us against 0.66 us for a scan, a query 0.3 us (measured one by one).
constexpr int kGridQueries = 4;

// One UAV (ux, uy, coverage radius^2 r2, live index j) against all points: updates each
// point's nearest squared distance nd2 and nearest index nj (strictly nearer wins, so the
// lowest index keeps ties) and sets bit `bit` of mask[i] when the point lies in the coverage
// circle. Selections are arithmetic on 0/1 so that the loop has no branch and vectorises
// (exact: indices are small integers). The distance is SquaredDistance's expression.
// The AVX2 clone (chosen at load time) only widens the vectors: no FMA is enabled, so
// every clone computes the same bits.
__attribute__((target_clones("avx2", "default")))
void DistancePass(const double* __restrict x, const double* __restrict y, std::size_t np,
                  double ux, double uy, double r2, int j, int bit, double* __restrict nd2,
                  double* __restrict nj, std::uint64_t* __restrict mask) {
  const double jd = j;
  for (std::size_t i = 0; i < np; ++i) {
    const double dx = x[i] - ux, dy = y[i] - uy;
    const double d = dx * dx + dy * dy;
    const double best = nd2[i];
    const double nearer = d < best ? 1.0 : 0.0;
    nd2[i] = d < best ? d : best;
    nj[i] += (jd - nj[i]) * nearer;
    mask[i] |= static_cast<std::uint64_t>(d <= r2) << bit;
  }
}

// Bit j % 64 of words[j / 64] says whether live UAV j lies within horizontal range of
// (ax, ay): dx^2 + dy^2 <= range2 with dx = x[j] - ax. Branch-free so that it vectorises; the
// AVX2 clone enables no FMA either.
__attribute__((target_clones("avx2", "default")))
void RangeBits(const double* __restrict x, const double* __restrict y, int live, double ax, double ay,
               double range2, std::uint64_t* __restrict words) {
  for (int w = 0; w * kMaskBits < live; ++w) {
    const int first = w * kMaskBits, last = std::min(live, first + kMaskBits);
    std::uint64_t bits = 0;
    for (int j = first; j < last; ++j) {
      const double dx = x[j] - ax, dy = y[j] - ay;
      bits |= static_cast<std::uint64_t>(dx * dx + dy * dy <= range2) << (j - first);
    }
    words[w] = bits;
  }
}

}  // namespace

void Association::Compute(core::BoundaryView b, std::span<const core::UavState> uavs,
                          const control::PotentialFieldParams& params) {
  const int n = static_cast<int>(uavs.size());
  const int m = params.boundary_points;
  const bool centroid = params.boundary_target == control::BoundaryTarget::kCentroid;
  target_weight_ = centroid ? static_cast<double>(m) : 1.0;
  Reset(uavs, m);
  MeasureDistances(b);
  Associate(b, m);
  AssignUnassociated(b, m, centroid);
  CollectTargets(b, n, m, centroid);
  // The smooth field's neighbour terms fade out beyond the range (PotentialField::NeighbourTaper).
  const double taper = params.field_mode == control::FieldMode::kSmooth ? control::PotentialField::kNeighbourTaperBand : 0.0;
  FindNeighbours(uavs, params.neighbour_range_m * (1.0 + 0.5 * taper));
}

void Association::Reset(std::span<const core::UavState> uavs, int m) {
  const int n = static_cast<int>(uavs.size());
  live_.clear();
  ux_.clear();
  uy_.clear();
  ur2_.clear();
  for (int k = 0; k < n; ++k) {
    if (uavs[k].crashed) continue;
    live_.push_back(k);
    ux_.push_back(uavs[k].p_WB.x());
    uy_.push_back(uavs[k].p_WB.y());
    ur2_.push_back(uavs[k].p_WB.z() * uavs[k].p_WB.z());
  }
  best_.assign(static_cast<std::size_t>(n) * m, PointCandidate{0.0, 0});
  best_count_.assign(n, 0);
  cx_.assign(n, 0.0);
  cy_.assign(n, 0.0);
  cv_.assign(n, 0.0);
  covered_intensity_.assign(n, 0.0);
  associated_count_.assign(n, 0);
}

void Association::MeasureDistances(core::BoundaryView b) {
  // Distances, UAV by UAV over all points (structure of arrays, so the inner loop has no
  // branch and vectorises): each point's nearest live UAV and, 64 UAVs at a time, which
  // coverage circles hold each point.
  const int live = static_cast<int>(live_.size());
  const std::size_t np = b.size();
  px_.resize(np);
  py_.resize(np);
  mask_.resize(np);
  nearest_d2_.assign(np, std::numeric_limits<double>::infinity());
  nearest_j_.assign(np, 0.0);
  for (std::size_t i = 0; i < np; ++i) {
    px_[i] = b[i].x_m;
    py_[i] = b[i].y_m;
  }
  for (int first = 0; first < live; first += kMaskBits) {
    const int last = std::min(live, first + kMaskBits);
    std::fill(mask_.begin(), mask_.end(), 0);
    for (int j = first; j < last; ++j) {
      DistancePass(px_.data(), py_.data(), np, ux_[j], uy_[j], ur2_[j], j, j - first,
                   nearest_d2_.data(), nearest_j_.data(), mask_.data());
    }
    // nI: each UAV sums the points in its circle in boundary order.
    for (std::size_t i = 0; i < np; ++i) {
      for (std::uint64_t bits = mask_[i]; bits != 0; bits &= bits - 1) {
        covered_intensity_[live_[first + std::countr_zero(bits)]] += b[i].fim_value;
      }
    }
  }
}

void Association::Associate(core::BoundaryView b, int m) {
  // Per point, in boundary order: association, the m nearest, centroid sums.
  const std::size_t np = b.size();
  for (std::size_t i = 0; i < np && !live_.empty(); ++i) {
    const int k = live_[static_cast<int>(nearest_j_[i])];
    ++associated_count_[k];
    // Offered in boundary order: OfferCandidate keeps strictly nearer points.
    OfferCandidate(best_.data() + static_cast<std::size_t>(k) * m, best_count_[k], m,
                   PointCandidate{nearest_d2_[i], static_cast<int>(i)});
    cx_[k] += px_[i];
    cy_[k] += py_[i];
    cv_[k] += b[i].fim_value;
  }
}

void Association::AssignUnassociated(core::BoundaryView b, int m, bool centroid) {
  // UAVs that got no point use the m nearest overall: from the grid over the points when
  // enough of them ask, else by a scan of all points each. Both give exactly the all-pairs
  // selection; the grid costs the cells near the UAV.
  const int live = static_cast<int>(live_.size());
  int queries = 0;
  for (int j = 0; j < live; ++j) queries += associated_count_[live_[j]] == 0 ? 1 : 0;
  if (queries == 0 || b.empty()) return;
  const bool use_grid = queries >= kGridQueries;
  if (use_grid) grid_.Build(px_, py_);
  for (int j = 0; j < live; ++j) {
    const int k = live_[j];
    if (associated_count_[k] > 0) continue;
    const std::size_t begin = static_cast<std::size_t>(k) * m;
    PointCandidate* best = best_.data() + begin;
    best_count_[k] = use_grid ? grid_.Nearest(ux_[j], uy_[j], m, best)
                              : NearestByScan(px_, py_, ux_[j], uy_[j], m, best);
    if (centroid) {
      for (int t = 0; t < best_count_[k]; ++t) {
        const core::BoundaryPoint& p = b[best_[begin + t].index];
        cx_[k] += p.x_m;
        cy_[k] += p.y_m;
        cv_[k] += p.fim_value;
      }
    }
  }
}

void Association::CollectTargets(core::BoundaryView b, int n, int m, bool centroid) {
  targets_.clear();
  target_offset_.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) {
    target_offset_[k] = targets_.size();
    const int count = best_count_[k];
    if (count == 0) continue;
    if (centroid) {
      const double w = associated_count_[k] > 0 ? associated_count_[k] : count;
      targets_.push_back({static_cast<float>(cx_[k] / w), static_cast<float>(cy_[k] / w), cv_[k] / w});
    } else {
      const std::size_t begin = static_cast<std::size_t>(k) * m;
      for (int t = 0; t < count; ++t) targets_.push_back(b[best_[begin + t].index]);
    }
  }
  target_offset_[n] = targets_.size();
}

void Association::FindNeighbours(std::span<const core::UavState> uavs, double range_m) {
  // Neighbours within range, horizontal distance, inclusive, in index order: a bit per live
  // UAV from one vectorised pass, then the set bits.
  const int n = static_cast<int>(uavs.size());
  const int live = static_cast<int>(live_.size());
  const double range2 = range_m * range_m;
  range_bits_.resize(static_cast<std::size_t>((live + kMaskBits - 1) / kMaskBits));
  neighbours_.clear();
  neighbour_offset_.assign(n + 1, 0);
  for (int a = 0; a < n; ++a) {
    neighbour_offset_[a] = neighbours_.size();
    if (uavs[a].crashed) continue;
    RangeBits(ux_.data(), uy_.data(), live, uavs[a].p_WB.x(), uavs[a].p_WB.y(), range2, range_bits_.data());
    for (std::size_t w = 0; w < range_bits_.size(); ++w) {
      for (std::uint64_t bits = range_bits_[w]; bits != 0; bits &= bits - 1) {
        const int c = live_[static_cast<int>(w) * kMaskBits + std::countr_zero(bits)];
        if (c != a) neighbours_.push_back(c);
      }
    }
  }
  neighbour_offset_[n] = neighbours_.size();
}

void Association::ComputeNeighbourMagnitudes(const control::PotentialField& field,
                                             std::span<const core::UavState> uavs) {
  const int n = static_cast<int>(uavs.size());
  nd_magnitude_.resize(neighbours_.size());
  nI_magnitude_.resize(neighbours_.size());
  uav_nI_magnitude_.resize(n);
  for (int k = 0; k < n; ++k) uav_nI_magnitude_[k] = field.NeighbourIntensityMagnitude(covered_intensity_[k]);
  // Lists ascend, so the entries of c above c are the UAVs a > c that list c, in the order
  // a is reached: a pair's magnitude is computed in the lower UAV's list and read back, via
  // the cursor, in the higher one's.
  pair_cursor_.assign(n, 0);
  for (int a = 0; a < n; ++a) {
    const std::size_t begin = neighbour_offset_[a], end = neighbour_offset_[a + 1];
    pair_cursor_[a] = end;
    for (std::size_t t = begin; t < end; ++t) {
      const int c = neighbours_[t];
      nI_magnitude_[t] = uav_nI_magnitude_[c];
      if (c > a) {
        pair_cursor_[a] = std::min(pair_cursor_[a], t);
        nd_magnitude_[t] = field.NeighbourDistanceMagnitude(uavs[a].p_WB, uavs[c].p_WB);
        continue;
      }
      std::size_t& mirror = pair_cursor_[c];
      const bool found = mirror < neighbour_offset_[c + 1] && neighbours_[mirror] == a;
      nd_magnitude_[t] = found ? nd_magnitude_[mirror++] : field.NeighbourDistanceMagnitude(uavs[a].p_WB, uavs[c].p_WB);
    }
  }
}

}  // namespace firetrack::sim
