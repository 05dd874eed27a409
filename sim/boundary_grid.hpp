#pragma once
// A uniform grid over one step's boundary points (issue 13): the m nearest points to a
// position at the cost of the cells near it instead of all points, with exactly the answer
// of the all-pairs scan.

#include <cstddef>
#include <span>
#include <vector>

#include "core/boundary_point.hpp"

namespace firetrack::sim {

/// A boundary point as a candidate of a nearest-points query.
struct PointCandidate {
  double d2;  // squared horizontal distance to the query [m^2], as SquaredDistance computes it
  int index;  // boundary index
};

/// Candidate order of every nearest-points selection: nearer first, equal distances to the
/// lower boundary index (what a scan in boundary order keeping strictly nearer points gives).
inline bool Precedes(const PointCandidate& a, const PointCandidate& b) {
  return a.d2 < b.d2 || (a.d2 == b.d2 && a.index < b.index);
}

/// The squared horizontal distance from (ux, uy) to (x, y) as every association and coverage
/// pass computes it: two differences, two squares, one sum, no FMA (bit for bit the same in
/// every pass, so that a selection by one equals a selection by another).
inline double SquaredDistance(double x, double y, double ux, double uy) {
  const double dx = x - ux, dy = y - uy;
  return dx * dx + dy * dy;
}

/// Inserts `c` into best[0, count), kept sorted by Precedes and at most m long: the m
/// best of all candidates ever offered, in any order. (Inline: it is called per point.)
inline void OfferCandidate(PointCandidate* best, int& count, int m, PointCandidate c) {
  if (count == m && !Precedes(c, best[m - 1])) return;
  int i = count < m ? count++ : m - 1;
  // Shift the entries c precedes one place right.
  while (i > 0 && Precedes(c, best[i - 1])) {
    best[i] = best[i - 1];
    --i;
  }
  best[i] = c;
}

/// The min(m, points) points nearest (ux, uy) in Precedes order, into best[0, count); returns
/// count: every point offered in boundary order. `best` must hold m candidates. Cheaper than
/// building a BoundaryGrid for a few queries.
int NearestByScan(std::span<const double> x, std::span<const double> y, double ux, double uy, int m,
                  PointCandidate* best);

/// Points bucketed into a uniform grid of square cells over their bounding box, one cell per
/// 4 points. Each occupied cell keeps its points in boundary order and the bounding box of
/// their coordinates; the squared distance from a query to that box, computed with the
/// roundings of SquaredDistance, is at most that of every point in the cell (rounding is
/// monotonic), so a query skips a cell exactly when no point in it can be selected.
class BoundaryGrid {
 public:
  /// Rebuilds the grid over the points (x[i], y[i]) (boundary index i), reusing storage.
  void Build(std::span<const double> x, std::span<const double> y);

  /// Writes the min(m, points) points nearest (ux, uy) to best[0, count) in Precedes order and
  /// returns count: exactly what offering every point in boundary order would select.
  /// `best` must hold m candidates.
  int Nearest(double ux, double uy, int m, PointCandidate* best) const;

  std::size_t size() const { return index_.size(); }
  std::size_t occupied_cells() const { return box_x0_.size(); }

 private:
  // Squared distance from (ux, uy) to every occupied cell's box, into bound_.
  void BoxDistances(double ux, double uy) const;

  // Occupied cells, in cell order: points [begin_[c], begin_[c + 1]) and their box.
  std::vector<std::size_t> begin_;
  std::vector<double> box_x0_, box_x1_, box_y0_, box_y1_;
  // Points ordered by cell, boundary order inside each: coordinates and boundary index.
  std::vector<double> x_, y_;
  std::vector<int> index_;
  std::vector<int> cell_of_;        // build scratch: per point, its cell
  std::vector<std::size_t> count_;  // build scratch: per cell, its points (then offsets)
  mutable std::vector<double> bound_;  // query scratch: per occupied cell, its box distance
  mutable std::vector<char> done_;     // query scratch: per occupied cell, offered already
};

}  // namespace firetrack::sim
