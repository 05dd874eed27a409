#pragma once
// Fronts in (coverage, remaining energy) space, both maximised (docs/design.md sections 10-11).

#include <cstddef>
#include <vector>

namespace firetrack::optimizer {

/// One solution's averaged objectives: FC and RE, both in [0, 1], both maximised.
struct CoverageEnergy {
  double coverage = 0.0;
  double energy_remaining = 0.0;
};

/// Indices of the non-dominated points (no other point is >= in both and > in one), in
/// ascending coverage, ties by descending energy, then by index. Duplicates are all kept.
std::vector<std::size_t> NonDominated(const std::vector<CoverageEnergy>& points);

/// Hypervolume of the points against (0, 0) in (FC, RE), i.e. pagmo's hypervolume of the
/// minimised (1 - FC, 1 - RE) against (1, 1). Points with FC <= 0 or RE <= 0 add nothing.
double Hypervolume(const std::vector<CoverageEnergy>& points);

/// The balanced solution of a front: among points with FC >= min_coverage the highest RE
/// (ties: higher FC, then lower index); if none reaches it, the highest FC (ties: higher RE,
/// then lower index). -1 for an empty front.
int BalancedIndex(const std::vector<CoverageEnergy>& front, double min_coverage = 0.99);

}  // namespace firetrack::optimizer
