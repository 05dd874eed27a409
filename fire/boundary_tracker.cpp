#include "fire/boundary_tracker.hpp"

#include <algorithm>

namespace firetrack::fire {

BoundaryTracker::BoundaryTracker(int nx, int ny)
    : nx_(nx),
      ny_(ny),
      row_first_(ny, nx),
      row_last_(ny, -1),
      col_first_(nx, ny),
      col_last_(nx, -1),
      emitted_(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0) {}

void BoundaryTracker::OnIgnite(Cell cell) {
  row_first_[cell.iy] = std::min(row_first_[cell.iy], cell.ix);
  row_last_[cell.iy] = std::max(row_last_[cell.iy], cell.ix);
  col_first_[cell.ix] = std::min(col_first_[cell.ix], cell.iy);
  col_last_[cell.ix] = std::max(col_last_[cell.ix], cell.iy);
}

void BoundaryTracker::Extract(const FireInfluenceMap& map, std::vector<core::BoundaryPoint>& out) {
  ++stamp_;
  auto emit = [&](int ix, int iy) {
    std::uint32_t& s = emitted_[static_cast<std::size_t>(iy) * nx_ + ix];
    if (s == stamp_) return;
    s = stamp_;
    const core::Vec2 c = map.CellCentre(ix, iy);
    out.push_back({static_cast<float>(c.x()), static_cast<float>(c.y()), map.value(ix, iy)});
  };
  for (int iy = 0; iy < ny_; ++iy) {
    if (row_last_[iy] < 0) continue;
    emit(row_first_[iy], iy);
    emit(row_last_[iy], iy);
  }
  for (int ix = 0; ix < nx_; ++ix) {
    if (col_last_[ix] < 0) continue;
    emit(ix, col_first_[ix]);
    emit(ix, col_last_[ix]);
  }
}

}  // namespace firetrack::fire
