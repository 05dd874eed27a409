#pragma once
// Incremental boundary extraction (docs/design.md section 4): per row and per column the first and
// last burnt cell. Cells only ever ignite, so the extremes only widen.

#include <cstdint>
#include <vector>

#include "core/boundary_point.hpp"
#include "fire/fire_influence_map.hpp"

namespace firetrack::fire {

class BoundaryTracker {
 public:
  BoundaryTracker(int nx, int ny);

  /// Records that a cell became burnt. O(1).
  void OnIgnite(Cell cell);

  /// Appends B(k) to `out` in the fixed order: rows ascending (first, last), then columns
  /// ascending (first, last), duplicates dropped; values read from `map`. O(nx + ny).
  void Extract(const FireInfluenceMap& map, std::vector<core::BoundaryPoint>& out);

 private:
  int nx_;
  int ny_;
  std::vector<int> row_first_, row_last_;  // per row iy: first / last burnt ix (last < 0: none)
  std::vector<int> col_first_, col_last_;  // per column ix: first / last burnt iy
  std::vector<std::uint32_t> emitted_;     // per cell: extraction stamp, to drop duplicates
  std::uint32_t stamp_ = 0;
};

}  // namespace firetrack::fire
