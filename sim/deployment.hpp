#pragma once
// Initial deployment (docs/design.md section 5): the centres of a hexagonal packing of
// non-overlapping coverage circles around the launch centre.

#include <vector>

#include "core/types.hpp"

namespace firetrack::sim {

/// The n lattice points nearest `centre` of the hexagonal lattice with a point at the centre
/// and basis (2r, 0), (r, r sqrt 3), ordered by distance (rounded to 1e-6 m), ties by angle
/// counter-clockwise from +x in [0, 2 pi). Throws std::invalid_argument for n < 1 or r <= 0.
std::vector<core::Vec2> HexagonalPacking(int n, double radius_m, const core::Vec2& centre);

}  // namespace firetrack::sim
