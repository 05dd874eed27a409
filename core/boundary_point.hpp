#pragma once
// A point of the fire boundary B(k): the centre of a boundary cell and its accumulated value.

#include <span>

namespace firetrack::core {

/// One boundary cell. Cell centres on the grid are exact in float (k * cell + cell / 2).
struct BoundaryPoint {
  float x_m;         // cell centre, world x [m]
  float y_m;         // cell centre, world y [m]
  double fim_value;  // accumulated fire influence [kW/m x steps], > 0
};

/// A read-only view of one step's boundary, in the fixed order of docs/design.md section 4.
using BoundaryView = std::span<const BoundaryPoint>;

}  // namespace firetrack::core
