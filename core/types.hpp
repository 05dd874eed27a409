#pragma once
// Plain vector types and the area of interest, shared by every library.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/param_table_fwd.hpp"

namespace firetrack::core {

using Vec2 = Eigen::Vector2d;  // horizontal vector in world frame W (x east, y north) [m or m/s]
using Vec3 = Eigen::Vector3d;  // vector in world frame W (ENU) or body frame B (FLU); see its name
using Vec4 = Eigen::Vector4d;  // per-rotor quantities of a quadrotor, order FR, RL, FL, RR
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  // rotation; q_WB maps B (FLU) vectors into W (ENU)

constexpr double kGravity = 9.81;  // [m/s^2]

/// The rectangular Area of Interest [0, size_x_m] x [0, size_y_m] in W.
struct Aoi {
  double size_x_m = 2000.0;  // extent along +x [m], (0, 1e5]; a multiple of fire.cell_m
  double size_y_m = 2000.0;  // extent along +y [m], (0, 1e5]; a multiple of fire.cell_m

  bool Contains(const Vec2& p) const {
    return p.x() >= 0.0 && p.x() <= size_x_m && p.y() >= 0.0 && p.y() <= size_y_m;
  }
};

/// The scenario file's `aoi` keys (core/types.cpp).
const ParamTable<Aoi>& AoiParamTable();

}  // namespace firetrack::core
