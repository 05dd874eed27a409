#pragma once
// Rigid-body quadrotors in Bullet (docs/design.md section 7): one btDiscreteDynamicsWorld per
// fleet, one btRigidBody per UAV, a fixed physics step, motor lag, rotor thrust and yaw
// torque, body drag against the air, a ground plane, contacts and crashes. Bullet types
// stay in rigid_body_fleet.cpp. The low-level controller is reached through
// core::FlightController every physics step.
//
// Each physics step h = dt_s / round(dt_s * physics_hz), for every live UAV: the state is
// handed to the controller, rotor speeds follow its commands through the exact first-order
// motor lag, thrust k_f w^2 along z_B and the reaction torques -+k_m w^2 are applied (as one
// central force and one torque), drag acts against v_WB - wind_W, then Bullet takes one
// semi-implicit Euler step. The wind is params.wind_W, or, with a core::WindSource set, the
// source's sample for each UAV, taken every round(physics_hz / wind_sample_hz) physics steps
// (at least every step) and held in between. After it:
//  - contacts come from Bullet's manifolds, which Bullet computes at the start of its step
//    (so they lag the positions by one physics step). A UAV pair comes into contact when
//    its spheres interpenetrate (a point at distance <= 0) and stays in contact while
//    Bullet keeps any contact point for it (up to its breaking threshold apart: 0.02 x
//    sqrt(3) x radius, 1.7 cm for 0.5 m spheres), so a resting contact counts once;
//  - a UAV whose sphere touches the ground plane z = 0 crashes (kGround); one whose z_B
//    points below the horizon (tilt > 90 degrees) crashes (kTilt). A crashed UAV leaves
//    the world and stays where it was, at rest, rotors stopped.
// Bodies have Bullet's default friction (0.5) and restitution (0), no damping, and never
// sleep; penetration is undone by position only (split impulse), so colliding UAVs do not
// bounce apart. Same inputs give bit-identical results; every Launch builds a fresh
// Bullet world, so a relaunched fleet repeats a new one exactly.

#include <memory>
#include <span>
#include <vector>

#include "core/airframe_params.hpp"
#include "core/flight_controller.hpp"
#include "core/physics_observer.hpp"
#include "core/rigid_body_state.hpp"
#include "core/wind_source.hpp"
#include "dynamics/fleet_model.hpp"

namespace firetrack::dynamics {

struct RigidBodyFleetParams {
  core::AirframeParams airframe;
  double physics_hz = 400.0;           // fixed physics rate [Hz], [50, 10000]; dt_s * physics_hz is rounded
  core::Vec3 wind_W = core::Vec3::Zero();  // air velocity relative to the ground, world frame [m/s]
                                           // (without a wind source)
  double wind_sample_hz = 40.0;  // with a wind source: its sample rate [Hz], [1, 10000]
};

class RigidBodyFleet final : public FleetModel {
 public:
  /// `controller` must outlive the fleet. Throws std::invalid_argument on a bad parameter.
  RigidBodyFleet(const RigidBodyFleetParams& params, core::FlightController& controller);
  ~RigidBodyFleet() override;
  RigidBodyFleet(const RigidBodyFleet&) = delete;
  RigidBodyFleet& operator=(const RigidBodyFleet&) = delete;

  /// Builds a new world with one body per UAV at p_WB, level, not rotating, rotors at
  /// hover speed, and calls controller.Reset for each. Unlike the interface's "at rest",
  /// a non-zero v_WB is honoured (tests launch UAVs moving). A UAV launched crashed gets
  /// no body and stays where it is.
  void Launch(std::span<const core::UavState> uavs) override;
  void Advance(std::span<const core::Vec3> v_sp_W, double dt_s,
               std::span<core::UavState> uavs) override;
  std::span<const UavPair> new_contacts() const override;
  /// The controller's shaped setpoint (core::FlightController::shaped_setpoint_W) for a UAV
  /// that flew in the last Advance, else the interface's.
  core::Vec3 tracked_setpoint_W(int uav) const override;

  /// Full state of UAV `uav` after the last physics step (a crashed UAV: where it
  /// stopped, zero velocities and rotor speeds). Throws std::out_of_range.
  const core::RigidBodyState& rigid_state(int uav) const;
  /// Shows every physics step of every live UAV to `observer` (nullptr: to no one), which
  /// must outlive the fleet or be replaced first. The observer sees the same states the
  /// forces are computed from, so watching does not change the flight.
  void set_observer(core::PhysicsObserver* observer);
  /// Takes each UAV's wind from `wind` (nullptr: params.wind_W), which must outlive the
  /// fleet or be replaced first; set it before Launch (Launch resets its streams).
  void set_wind_source(core::WindSource* wind);
  /// The air velocity at UAV `uav` during the last physics step, world frame [m/s]
  /// (params.wind_W before the first; a crashed UAV keeps its last). Throws std::out_of_range.
  const core::Vec3& wind_W(int uav) const;
  /// Physics steps taken since Launch (sum over Advance calls of round(dt_s * physics_hz)).
  long physics_steps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace firetrack::dynamics
