#pragma once
// The observation of a fleet (docs/python.md, "Observation"): one row of numbers per UAV, in
// world frame and SI units, laid out as ObservationLayout says.
//
//   col  0- 2  p_WB                            position [m]
//   col  3- 5  v_WB                            velocity [m/s]
//   col  6     energy left / initial energy    [-] (the run's energy model)
//   col  7     live                            1, or 0 once crashed
//   col  8     tilt                            angle of z_B from +z_W [rad] (kinematic: 0)
//   col  9     targets present                 how many target slots hold a point
//   col 10     neighbours present              how many neighbour slots hold a UAV
//   then T target slots of (dx, dy, fim_value): the boundary points the UAV's association gives
//            it (sim::Association::targets), nearest first, relative to its position [m]
//            and their fire influence [kW/m x steps]; empty slots are 0
//   then K neighbour slots of (dx, dy, dz): its neighbours (other live UAVs within
//            control.neighbour_range_m), nearest first, relative [m]; empty slots are 0

#include <span>

#include "sim/simulation.hpp"

namespace firetrack::env {

struct ObservationLayout {
  static constexpr int kPosition = 0, kVelocity = 3, kEnergy = 6, kLive = 7, kTilt = 8;
  static constexpr int kTargetCount = 9, kNeighbourCount = 10, kFirstSlot = 11;
  static constexpr int kTargetWidth = 3, kNeighbourWidth = 3;

  int target_slots = 0;     // T: the scenario's control.boundary_points
  int neighbour_slots = 0;  // K

  int first_target() const { return kFirstSlot; }
  int first_neighbour() const { return kFirstSlot + kTargetWidth * target_slots; }
  int row_size() const { return first_neighbour() + kNeighbourWidth * neighbour_slots; }
};

/// Writes the observation of `state` (after sim::Associate) into `out`, uav_count rows of
/// layout.row_size() numbers, row-major. `scratch` holds one UAV's neighbours while they are sorted.
void Observe(const sim::RunModel& model, const sim::RunState& state, const ObservationLayout& layout,
             std::span<double> out, std::vector<std::pair<double, int>>& scratch);

}  // namespace firetrack::env
