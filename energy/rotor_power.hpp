#pragma once
// Physical rotor power (docs/design.md section 9): momentum theory with Glauert's forward-flight
// inflow, a vortex-ring fit in descent, blade profile drag, and motor/ESC efficiency.
// Pure functions plus RotorPowerModel, which keeps each rotor's last Glauert root to
// warm-start the next solve. No I/O; sees only core types.
//
// Notation, per rotor: thrust T [N], disc area A = pi R^2, air density rho, air velocity at
// the hub split into V_n (along the thrust axis z_B, positive when the hub climbs into the
// air) and V_t (magnitude in the disc plane); hover induced velocity v_h = sqrt(T / (2 rho A)).

#include <array>

#include "core/airframe_params.hpp"
#include "core/rigid_body_state.hpp"
#include "core/types.hpp"
#include "energy/rotor_power_params.hpp"

namespace firetrack::energy {

/// Induced velocity, the Glauert root behind it and the Newton steps it took.
struct InducedVelocitySolution {
  double v_i_mps = 0.0;           // induced velocity at the disc [m/s]
  double glauert_root_mps = 0.0;  // Glauert root solved for (v_i if x >= 0, v_glauert if x < 0): the next warm start [m/s]
  int newton_iterations = 0;      // Newton steps taken (tests, diagnostics, cost checks)
};

/// Induced velocity v_i by docs/design.md section 9, with x = V_n / v_h and mu = V_t / v_h:
/// - x >= 0: the root of v_i sqrt(V_t^2 + (V_n + v_i)^2) = v_h^2 by Newton from the guess
///   (from v_h when the guess is not finite, positive and <= v_h) until |dv| < 1e-9 v_h;
/// - x < 0: v_glauert + (1 - min(1, mu)) (v_ax - v_h (-x/2 + sqrt(x^2/4 + 1))), v_glauert the largest
///   Glauert root, v_ax Leishman's axial fit / 1.15 for -2 <= x < 0 and the windmill-brake
///   root -V_n/2 - sqrt(V_n^2/4 - v_h^2) below -2. v_glauert is found by Newton from -V_n + v_h,
///   above every root, or from the guess wherever that reaches the same root: a guess in
///   (-V_n, -V_n + v_h] when |x| mu < 1 (the largest root is then the only one above -V_n),
///   any guess in (0, -V_n + v_h) when x >= -1.5 (Glauert has a single root there).
/// `v_i_guess_mps` is the last step's glauert_root_mps (v_i itself also works). The rule is
/// continuous at V_n = 0 for every mu; see docs/model.md for where it is not (x < -1.75).
/// v_h <= 0 (no thrust) gives 0, and so does v_h < 1e-60 m/s (T below ~1e-120 N).
InducedVelocitySolution SolveInducedVelocity(double v_h_mps, double V_n_mps, double V_t_mps,
                                             double v_i_guess_mps);

/// SolveInducedVelocity(...).v_i_mps [m/s].
double InducedVelocity_mps(double v_h_mps, double V_n_mps, double V_t_mps, double v_i_guess_mps);

/// Power of one rotor [W], split into its terms.
struct RotorPowerSample {
  double v_i_mps = 0.0;    // induced velocity [m/s]
  double induced_w = 0.0;  // (1 + k) T v_i [W]; < 0 where DESIGN's rule gives v_i < 0 (x < -2.016, 0.17 < mu < 0.97)
  double climb_w = 0.0;    // T V_n: climb and, with a tilted disc, body-drag power [W]; < 0 in descent
  double profile_w = 0.0;  // P0 (1 + 3 V_t^2 / U_tip^2), P0 = (delta / 8) rho s A U_tip^3 [W]
  double shaft_w = 0.0;    // max(0, climb_w + induced_w + profile_w): no regeneration [W]
};

/// One rotor's shaft power at thrust T >= 0 and speed w (U_tip = |w| R); the profile term is
/// evaluated as (delta / 8) rho s A U_tip (U_tip^2 + 3 V_t^2), so w = 0 gives 0, not NaN.
RotorPowerSample RotorPower(const RotorPowerParams& params, double rho_kg_m3, double radius_m,
                            double thrust_n, double w_rad_s, double V_n_mps, double V_t_mps,
                            double v_i_guess_mps);

/// Battery-side power of the UAV: shaft_sum_w / eta + avionics [W].
double ElectricalPower_w(const RotorPowerParams& params, double shaft_sum_w);

/// Air velocity at the four rotor hubs, order FR, RL, FL, RR.
struct HubAirVelocity {
  core::Vec4 V_n_mps = core::Vec4::Zero();  // along z_B, positive when the hub moves up into the air [m/s]
  core::Vec4 V_t_mps = core::Vec4::Zero();  // magnitude of the (x_B, y_B) part, in the disc plane [m/s]
};

/// v_air_B = R_BW (v_WB - wind_W) + w_WB_B x r_i with r_i = airframe.RotorPosition_B(i);
/// V_n = z_B . v_air_B, V_t = |(x_B, y_B) . v_air_B|.
HubAirVelocity ComputeHubAirVelocity(const core::RigidBodyState& x, const core::Vec3& wind_W,
                                     const core::AirframeParams& airframe);

namespace detail {
/// Per-rotor constants of the power model, computed once from the params and the airframe.
struct RotorConstants {
  double inv_two_rho_area = 0.0;     // 1 / (2 rho A), so v_h^2 = T / (2 rho A) [m/kg]
  double profile_coefficient = 0.0;  // (delta / 8) rho s A, so profile power = this x U (U^2 + 3 V_t^2) [kg/m]
  double radius_m = 0.0;             // rotor radius R [m]
  double one_plus_k = 1.0;           // 1 + k [-]
};
}  // namespace detail

/// The rotor power model of one UAV. Update_w evaluates the four rotors at thrust k_f w_i^2
/// from the state's rotor speeds and remembers each rotor's Glauert root, which warm-starts
/// the next call (DESIGN: "from the last step's v_i"): 2 Newton steps per rotor in steady
/// flight at 400 Hz, 3 in brisk manoeuvres. Not thread-safe; use one per UAV.
class RotorPowerModel {
 public:
  /// Throws std::invalid_argument, naming the key, its range and the value, for a power key
  /// out of range (RotorPowerParamTable) or an invalid airframe (core::ValidateAirframeParams).
  RotorPowerModel(const RotorPowerParams& params, const core::AirframeParams& airframe);

  /// Electrical power of the UAV in state x with wind wind_W [W]; stores the per-rotor samples.
  double Update_w(const core::RigidBodyState& x, const core::Vec3& wind_W);

  /// Forgets the warm start (the next Update_w starts every rotor from v_h) and the samples.
  void Reset();

  const RotorPowerParams& params() const { return params_; }
  /// The last Update_w's rotor samples, order FR, RL, FL, RR (zero before the first call).
  const std::array<RotorPowerSample, 4>& samples() const { return samples_; }
  /// Newton steps each rotor took in the last Update_w, order FR, RL, FL, RR.
  const std::array<int, 4>& newton_iterations() const { return newton_iterations_; }
  /// The last Update_w's result [W] (0 before the first call).
  double electrical_power_w() const { return electrical_power_w_; }

 private:
  RotorPowerParams params_;
  detail::RotorConstants rotor_;          // the same for all four rotors
  double thrust_coefficient_ = 0.0;       // k_f [N s^2/rad^2]
  std::array<core::Vec3, 4> r_B_;         // hub positions in B [m], order FR, RL, FL, RR
  std::array<RotorPowerSample, 4> samples_{};
  std::array<double, 4> glauert_root_mps_{};  // warm starts: each rotor's last Glauert root [m/s]
  std::array<int, 4> newton_iterations_{};
  double electrical_power_w_ = 0.0;
};

/// A steady, still-air flight of the whole UAV and the power it draws.
struct SteadyFlight {
  double thrust_per_rotor_n = 0.0;  // T of each of the four equal rotors [N]
  double tilt_rad = 0.0;            // angle of the thrust axis from vertical [rad]
  double rotor_speed_rad_s = 0.0;   // w = sqrt(T / k_f), not clamped to the airframe's limits [rad/s]
  double V_n_mps = 0.0;             // airspeed along the thrust axis [m/s]
  double V_t_mps = 0.0;             // airspeed in the disc plane [m/s]
  RotorPowerSample rotor;           // one rotor's power
  double electrical_power_w = 0.0;  // ElectricalPower_w(4 x rotor.shaft_w) [W]
};

/// Steady flight at velocity v = (forward_speed_mps, 0, climb_rate_mps) in still air: the
/// thrust of the four equal rotors balances the weight plus the body drag
/// 0.5 rho |v| diag(S_side, S_side, S_top) v, the discs tilt with it, and V_n, V_t are v
/// along and across the thrust axis. Throws std::invalid_argument like RotorPowerModel, and
/// for non-finite speeds.
SteadyFlight SolveSteadyFlight(const RotorPowerParams& params, const core::AirframeParams& airframe,
                               double climb_rate_mps, double forward_speed_mps);

/// SolveSteadyFlight(...).electrical_power_w [W].
double SteadyPower_w(const RotorPowerParams& params, const core::AirframeParams& airframe,
                     double climb_rate_mps, double forward_speed_mps);

}  // namespace firetrack::energy
