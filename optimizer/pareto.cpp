#include "optimizer/pareto.hpp"

#include <algorithm>
#include <numeric>

#include <pagmo/types.hpp>
#include <pagmo/utils/hypervolume.hpp>

namespace firetrack::optimizer {

std::vector<std::size_t> NonDominated(const std::vector<CoverageEnergy>& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  // Sort by coverage descending, energy descending; sweep keeping the best energy so far.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (p[a].coverage != p[b].coverage) return p[a].coverage > p[b].coverage;
    return p[a].energy_remaining > p[b].energy_remaining;
  });
  std::vector<std::size_t> front;
  double best_energy = -1.0;
  double best_energy_coverage = 0.0;
  for (std::size_t i : order) {
    const double e = p[i].energy_remaining;
    // Dominated: some earlier point has coverage >= and energy > (or energy == with coverage >).
    const bool dominated =
        e < best_energy || (e == best_energy && p[i].coverage < best_energy_coverage);
    if (dominated) continue;
    front.push_back(i);
    if (e > best_energy) {
      best_energy = e;
      best_energy_coverage = p[i].coverage;
    }
  }
  std::stable_sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) {
    if (p[a].coverage != p[b].coverage) return p[a].coverage < p[b].coverage;
    return p[a].energy_remaining > p[b].energy_remaining;
  });
  return front;
}

double Hypervolume(const std::vector<CoverageEnergy>& points) {
  std::vector<pagmo::vector_double> minimised;
  for (const CoverageEnergy& c : points) {
    if (c.coverage > 0.0 && c.energy_remaining > 0.0) {
      minimised.push_back({1.0 - c.coverage, 1.0 - c.energy_remaining});
    }
  }
  if (minimised.empty()) return 0.0;
  const pagmo::hypervolume hv(minimised, true);
  return hv.compute({1.0, 1.0});
}

int BalancedIndex(const std::vector<CoverageEnergy>& front, double min_coverage) {
  int best = -1;
  bool best_reaches = false;
  for (int i = 0; i < static_cast<int>(front.size()); ++i) {
    const CoverageEnergy& c = front[i];
    const bool reaches = c.coverage >= min_coverage;
    if (best < 0) {
      best = i;
      best_reaches = reaches;
      continue;
    }
    const CoverageEnergy& b = front[best];
    bool better;
    if (reaches != best_reaches) {
      better = reaches;
    } else if (reaches) {
      better = c.energy_remaining > b.energy_remaining ||
               (c.energy_remaining == b.energy_remaining && c.coverage > b.coverage);
    } else {
      better = c.coverage > b.coverage ||
               (c.coverage == b.coverage && c.energy_remaining > b.energy_remaining);
    }
    if (better) {
      best = i;
      best_reaches = reaches;
    }
  }
  return best;
}

}  // namespace firetrack::optimizer
