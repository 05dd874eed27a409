#include "sim/boundary_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace firetrack::sim {

namespace {

// Grid cells per point over the bounding box. A boundary is a curve, so it occupies few of
// the cells: with one cell per 4 points, train-1's boundary (379 points a step on average)
// fills 38 cells, 10 points to a cell. A query costs about the occupied cells (their boxes)
// plus the points it offers; in the fleet scaling benchmark one cell per point (78 occupied)
// gave a 3 % higher ratio in one measurement, one per 2 points the same within the noise.
constexpr double kCellsPerPoint = 0.25;

// The squared distance from (ux, uy) to each of n boxes [x0, x1] x [y0, y1], into bound.
// For x in [x0, x1], fl(x0 - ux) <= |fl(x - ux)| when ux < x0 and fl(ux - x1) <= |fl(x - ux)|
// when ux > x1 (rounding is monotonic and symmetric); inside, 0. Squares and the sum are
// monotonic too, so a box's figure is at most SquaredDistance of any point in it. Branch-free
// so that it vectorises; the AVX2 clone enables no FMA, so every clone computes the same bits.
__attribute__((target_clones("avx2", "default")))
void SquaredBoxDistances(const double* __restrict x0, const double* __restrict x1, const double* __restrict y0,
                         const double* __restrict y1, std::size_t n, double ux, double uy, double* __restrict bound) {
  for (std::size_t c = 0; c < n; ++c) {
    const double dx = std::max(std::max(x0[c] - ux, ux - x1[c]), 0.0);
    const double dy = std::max(std::max(y0[c] - uy, uy - y1[c]), 0.0);
    bound[c] = dx * dx + dy * dy;
  }
}

// The cell cy * nx + cx of each point, cx = floor((x - x0) * inv_side) capped at nx - 1 (likewise
// cy): a pass of its own so that it vectorises (AVX2 clone; integer results, exact in any clone).
__attribute__((target_clones("avx2", "default")))
void CellIndices(const double* __restrict x, const double* __restrict y, std::size_t np, double x0, double y0,
                 double inv_side, int nx, int ny, int* __restrict cell) {
  for (std::size_t i = 0; i < np; ++i) {
    const int cx = std::min(nx - 1, static_cast<int>((x[i] - x0) * inv_side));
    const int cy = std::min(ny - 1, static_cast<int>((y[i] - y0) * inv_side));
    cell[i] = cy * nx + cx;
  }
}

}  // namespace

int NearestByScan(std::span<const double> x, std::span<const double> y, double ux, double uy, int m,
                  PointCandidate* best) {
  int count = 0;
  for (std::size_t i = 0; i < x.size() && m > 0; ++i) {
    const double d2 = SquaredDistance(x[i], y[i], ux, uy);
    if (count == m && !(d2 < best[m - 1].d2)) continue;  // what OfferCandidate would reject
    OfferCandidate(best, count, m, {d2, static_cast<int>(i)});
  }
  return count;
}

void BoundaryGrid::Build(std::span<const double> x, std::span<const double> y) {
  const std::size_t np = x.size();
  x_.resize(np);
  y_.resize(np);
  index_.resize(np);
  begin_.clear();
  box_x0_.clear();
  box_x1_.clear();
  box_y0_.clear();
  box_y1_.clear();
  if (np == 0) {
    begin_.push_back(0);
    return;
  }
  // Square cells over the points' box (four running extremes, one pass); a box of zero
  // extent is one cell.
  double x0 = x[0], x1 = x[0], y0 = y[0], y1 = y[0];
  for (std::size_t i = 1; i < np; ++i) {
    x0 = std::min(x0, x[i]);
    x1 = std::max(x1, x[i]);
    y0 = std::min(y0, y[i]);
    y1 = std::max(y1, y[i]);
  }
  const double extent = std::max(x1 - x0, y1 - y0);
  const int per_axis = static_cast<int>(std::ceil(std::sqrt(kCellsPerPoint * static_cast<double>(np))));
  const double inv_side = extent > 0.0 ? per_axis / extent : 0.0;  // [1/m]
  // The largest coordinate maps to per_axis (or just below): per_axis + 1 cells per axis.
  const int nx = std::min(per_axis, static_cast<int>((x1 - x0) * inv_side)) + 1;
  const int ny = std::min(per_axis, static_cast<int>((y1 - y0) * inv_side)) + 1;
  // Counting sort by cell, stable, so each cell keeps boundary order.
  cell_of_.resize(np);
  CellIndices(x.data(), y.data(), np, x0, y0, inv_side, nx, ny, cell_of_.data());
  count_.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
  for (std::size_t i = 0; i < np; ++i) ++count_[cell_of_[i] + 1];
  for (std::size_t c = 1; c < count_.size(); ++c) count_[c] += count_[c - 1];
  for (std::size_t i = 0; i < np; ++i) {
    const std::size_t slot = count_[cell_of_[i]]++;
    x_[slot] = x[i];
    y_[slot] = y[i];
    index_[slot] = static_cast<int>(i);
  }
  // count_[c] is now the end of cell c: the occupied cells and the boxes of their points.
  std::size_t begin = 0;
  for (std::size_t c = 0; c + 1 < count_.size(); ++c) {
    const std::size_t end = count_[c];
    if (end == begin) continue;
    double bx0 = x_[begin], bx1 = x_[begin], by0 = y_[begin], by1 = y_[begin];
    for (std::size_t i = begin + 1; i < end; ++i) {
      bx0 = std::min(bx0, x_[i]);
      bx1 = std::max(bx1, x_[i]);
      by0 = std::min(by0, y_[i]);
      by1 = std::max(by1, y_[i]);
    }
    begin_.push_back(begin);
    box_x0_.push_back(bx0);
    box_x1_.push_back(bx1);
    box_y0_.push_back(by0);
    box_y1_.push_back(by1);
    begin = end;
  }
  begin_.push_back(np);
}

void BoundaryGrid::BoxDistances(double ux, double uy) const {
  bound_.resize(box_x0_.size());
  SquaredBoxDistances(box_x0_.data(), box_x1_.data(), box_y0_.data(), box_y1_.data(), box_x0_.size(), ux, uy,
                      bound_.data());
}

int BoundaryGrid::Nearest(double ux, double uy, int m, PointCandidate* best) const {
  const std::size_t cells = box_x0_.size();
  if (cells == 0 || m <= 0) return 0;
  BoxDistances(ux, uy);
  constexpr double kTaken = std::numeric_limits<double>::infinity();
  int count = 0;
  const auto offer_cell = [&](std::size_t c) {
    for (std::size_t i = begin_[c]; i < begin_[c + 1]; ++i) {
      OfferCandidate(best, count, m, {SquaredDistance(x_[i], y_[i], ux, uy), index_[i]});
    }
    bound_[c] = kTaken;
  };
  // The nearest boxes first, until m candidates are held (or every cell is taken).
  for (std::size_t taken = 0; count < m && taken < cells; ++taken) {
    offer_cell(static_cast<std::size_t>(std::min_element(bound_.begin(), bound_.end()) - bound_.begin()));
  }
  if (count < m) return count;  // fewer points than m: all of them
  // A point nearer than (or as near as) the m-th held lies in a box no farther than it: the
  // other boxes hold only points that the selection would reject.
  for (std::size_t c = 0; c < cells; ++c) {
    if (bound_[c] <= best[m - 1].d2) offer_cell(c);
  }
  return count;
}

}  // namespace firetrack::sim
