#include "energy/rotor_power.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/param_table.hpp"

namespace firetrack::energy {

namespace {

constexpr double kNewtonTolerance = 1e-9;  // stop after a step |dv| < kNewtonTolerance v_h (DESIGN)
constexpr double kNewtonTolerance2 = kNewtonTolerance * kNewtonTolerance;
// Safety cap: warm starts take 1-3 steps, cold starts at most 15 (next to the fold at x = -1.76).
constexpr int kMaxNewtonIterations = 50;
constexpr double kMinHoverInducedVelocity = 1e-60;  // [m/s] below this (T < ~1e-120 N) v_i = 0, before v_h^4 underflows
// Leishman's vortex-ring fit v_i / v_h = kappa + k1 x + k2 x^2 + k3 x^3 + k4 x^4 (kappa = 1.15,
// k1..k4 = -1.125, -1.372, -1.718, -0.655) divided by kappa, so (1 + k) is not counted twice.
constexpr double kFit1 = -0.9783;
constexpr double kFit2 = -1.1930;
constexpr double kFit3 = -1.4939;
constexpr double kFit4 = -0.5696;
constexpr double kFitLowestX = -2.0;  // DESIGN: the fit for -2 <= x < 0; below it, the windmill brake
// ... except that at x = -2 the fit gives 1.0222 v_h and the windmill root 1 v_h: to keep v_i
// continuous there (the issue asks for it), the fit continues below -2 until it meets the
// windmill root at x = -2.0508 (both 0.7986 v_h), i.e. v_ax = max(fit, windmill) below -2.
// For x >= this, Glauert's relation has one positive root whatever mu: where F has a local
// maximum, it stays below 0.74 v_h^2 (it first reaches v_h^2 near x = -1.76).
constexpr double kSingleRootLowestX = -1.5;

struct Root {
  double v;        // the root [m/s, or units of v_h]
  int iterations;  // Newton steps taken
};

// Every solve works on Glauert's relation squared, H(v) = v^2 (V_t^2 + (V_n + v)^2) - v_h^4:
// for v > 0 it has the roots of F(v) = v sqrt(V_t^2 + (V_n + v)^2) = v_h^2 and rises and falls
// with F, and a Newton step costs one division and no square root: dv = -H / H' with
// H' = 2 v (V_t^2 + (V_n + v)^2 + v (V_n + v)).
//
// On v > max(0, -V_n) both F and H increase and are convex. Glauert's largest root lies there
// whenever F(-V_n) < v_h^2, i.e. always for V_n >= 0 and for V_n < 0 while V_n^2 V_t^2 < v_h^4
// (|x| mu < 1: every climb, and any descent that is not both fast and edgewise). Newton on that piece
// from any start in (lo, hi] = (max(0, -V_n), v_h + max(0, -V_n)] converges to it: from above
// the root it descends monotonically, from below it the first step lands above the root (a
// step beyond hi restarts from hi, which is above every root). hi is DESIGN's cold start
// (v_h for x >= 0, -V_n + v_h for x < 0); a warm start in (lo, hi] reaches the same root.

// Newton state of one rotor on the convex piece.
struct ConvexLane {
  double vn;       // V_n [m/s]
  double vt2;      // V_t^2 [m^2/s^2]
  double vh4;      // v_h^4 [m^4/s^4]
  double tol2;     // (1e-9 v_h)^2 [m^2/s^2]
  double hi;       // upper end of the piece [m/s]
  double v;        // iterate [m/s]
  int iterations;  // Newton steps so far
  bool active;     // still iterating
};

// SolveInduced's result for one rotor: InducedVelocitySolution without default member
// initialisers, so that the hot path's arrays of them are not zeroed first (GCC clears such
// arrays with `rep stos`, which cost a third of Update_w's time on this machine).
struct Induced {
  double v_i;         // [m/s]
  double root;        // Glauert root solved for [m/s]
  int iterations;     // Newton steps
};

// One Newton step; the lane stops after a step |dv| < 1e-9 v_h (or at the iteration cap).
inline void NewtonStep(ConvexLane& l) {
  ++l.iterations;
  const double s = l.vn + l.v;
  const double q = l.vt2 + s * s;
  const double dv = (l.vh4 - l.v * l.v * q) / (2.0 * l.v * (q + l.v * s));
  l.v += dv;
  if (dv * dv < l.tol2 || l.iterations >= kMaxNewtonIterations) {
    l.active = false;
  } else if (!(l.v <= l.hi)) {
    l.v = l.hi;  // a first step from far below the root (or a NaN step where H' = 0)
  }
}

// Safeguarded Newton on H in units of v_h (v_h = 1) from v in [lo, hi], where H has a single
// root and H(lo) <= 0 <= H(hi); steps that leave the bracket (or are NaN) bisect it.
Root SolveBracketed(double x, double mu2, double lo, double hi, double v) {
  int iterations = 0;
  while (iterations < kMaxNewtonIterations) {
    ++iterations;
    const double s = x + v;
    const double q = mu2 + s * s;
    const double h = v * v * q - 1.0;
    if (h < 0.0) {
      lo = v;
    } else {
      hi = v;
    }
    const double dv = -h / (2.0 * v * (q + v * s));
    if (dv * dv < kNewtonTolerance2) return {v + dv, iterations};
    double next = v + dv;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = next - v;
    v = next;
    if (step * step < kNewtonTolerance2) break;
  }
  return {v, iterations};
}

// Glauert's largest root in units of v_h for x < 0 with |x| mu >= 1 (the root lies at or below
// -x, off the convex piece), by Newton from 1 - x (= -V_n + v_h), above every root. For
// x >= kSingleRootLowestX the root is the only one, so a guess in (0, 1 - x) is taken instead
// (the same root in fewer steps). Below that, where F can have a local maximum and minimum
// (x^2 > 8 mu^2, at v = -x + (x -+ sqrt(x^2 - 8 mu^2)) / 4), the solve is confined to the
// increasing piece that holds the largest root: above the minimum if F dips below 1 there,
// else below the maximum.
Root LargestGlauertRootOffConvexPiece(double x, double mu2, double guess) {
  double lo = 0.0;
  double hi = 1.0 - x;
  if (x >= kSingleRootLowestX) {
    return SolveBracketed(x, mu2, lo, hi, guess > 0.0 && guess < hi ? guess : hi);
  }
  const double d = x * x - 8.0 * mu2;
  if (d > 0.0) {
    const double root_d = std::sqrt(d);
    const double s_min = 0.25 * (x + root_d);  // x + v at the local minimum
    const double v_min = s_min - x;
    if (v_min * v_min * (mu2 + s_min * s_min) > 1.0) {
      hi = 0.25 * (x - root_d) - x;  // the local maximum
    } else {
      lo = v_min;
    }
  }
  return SolveBracketed(x, mu2, lo, hi, hi);
}

// x < 0: v_i = v_glauert + (1 - min(1, mu)) (v_ax - v_h (-x/2 + sqrt(x^2/4 + 1))) [m/s]. The
// correction vanishes as x -> 0 (v_ax -> v_h, the momentum value -> v_h), so v_i meets the
// x >= 0 branch at V_n = 0 whatever mu.
double DescentInducedVelocity(double v_glauert, double v_h, double V_n, double Vt2) {
  const double inv_v_h = 1.0 / v_h;
  const double mu = std::sqrt(Vt2) * inv_v_h;
  if (mu >= 1.0) return v_glauert;
  const double x = V_n * inv_v_h;
  const double v_momentum = -0.5 * x + std::sqrt(0.25 * x * x + 1.0);
  const double v_fit = 1.0 + x * (kFit1 + x * (kFit2 + x * (kFit3 + x * kFit4)));
  const double v_axial = x >= kFitLowestX ? v_fit : std::max(v_fit, -0.5 * x - std::sqrt(0.25 * x * x - 1.0));
  return v_glauert + v_h * (1.0 - mu) * (v_axial - v_momentum);
}

// docs/design.md section 9's v_i for N rotors at once, from v_h^2, V_n, V_t^2 (the squares are what
// the hot path has) and each rotor's last Glauert root. The rotors' Newton steps are
// independent; running them in lockstep lets the CPU overlap their divisions.
template <int N>
void SolveInduced(const double* vh2, const double* V_n, const double* Vt2, const double* guess,
                  Induced* out) {
  std::array<ConvexLane, N> lanes;
  std::array<double, N> v_h;
  for (int r = 0; r < N; ++r) {
    if constexpr (N == 1) {
      lanes[r] = ConvexLane{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, false};
    } else {
      // Only what marks a lane unused: the rest is set below if it is used (clearing four
      // lanes whole costs a `rep stos` on the hot path).
      lanes[r].iterations = 0;
      lanes[r].active = false;
    }
    v_h[r] = 0.0;
    // No thrust, no induced flow (v_h below 1e-60 m/s counts as none: v_h^4 would underflow).
    if (!(vh2[r] > kMinHoverInducedVelocity * kMinHoverInducedVelocity)) {
      out[r] = {0.0, 0.0, 0};
      continue;
    }
    v_h[r] = std::sqrt(vh2[r]);
    if (V_n[r] < 0.0 && !(V_n[r] * V_n[r] * Vt2[r] < vh2[r] * vh2[r])) {
      // Descent with the largest root below -V_n: the bracketed solve, in units of v_h.
      const double inv_v_h = 1.0 / v_h[r];
      const Root g = LargestGlauertRootOffConvexPiece(V_n[r] * inv_v_h, Vt2[r] * inv_v_h * inv_v_h,
                                                      guess[r] * inv_v_h);
      const double v_glauert = g.v * v_h[r];
      out[r] = {DescentInducedVelocity(v_glauert, v_h[r], V_n[r], Vt2[r]), v_glauert, g.iterations};
      continue;
    }
    ConvexLane& l = lanes[r];
    const double lo = std::max(0.0, -V_n[r]);
    l.vn = V_n[r];
    l.vt2 = Vt2[r];
    l.vh4 = vh2[r] * vh2[r];
    l.tol2 = kNewtonTolerance2 * vh2[r];
    l.hi = v_h[r] + lo;
    l.v = guess[r] > lo && guess[r] <= l.hi ? guess[r] : l.hi;
    l.active = true;
  }
  // Newton in lockstep; each lane does exactly what it would do alone.
  for (bool any = true; any;) {
    any = false;
    for (int r = 0; r < N; ++r) {
      if (!lanes[r].active) continue;
      NewtonStep(lanes[r]);
      any = any || lanes[r].active;
    }
  }
  for (int r = 0; r < N; ++r) {
    const ConvexLane& l = lanes[r];
    if (l.iterations == 0) continue;  // solved above
    const double v_i = l.vn >= 0.0 ? l.v : DescentInducedVelocity(l.v, v_h[r], l.vn, l.vt2);
    out[r] = {v_i, l.v, l.iterations};
  }
}

// The power keys and the airframe (every key in range, the checks between its keys).
void Validate(const RotorPowerParams& p, const core::AirframeParams& a, const char* who) {
  core::ValidateAirframeParams(a, who);
  RotorPowerParamTable().Validate(p, who);
}

detail::RotorConstants MakeRotorConstants(const RotorPowerParams& p, double rho_kg_m3,
                                          double radius_m) {
  const double area_m2 = std::numbers::pi * radius_m * radius_m;
  detail::RotorConstants c;
  c.inv_two_rho_area = 1.0 / (2.0 * rho_kg_m3 * area_m2);
  c.profile_coefficient = p.profile_drag_coefficient / 8.0 * rho_kg_m3 * p.solidity * area_m2;
  c.radius_m = radius_m;
  c.one_plus_k = 1.0 + p.induced_power_factor;
  return c;
}

// v_h^2 = T / (2 rho A) [m^2/s^2]; 0 without thrust.
inline double HoverInducedVelocitySquared(const detail::RotorConstants& c, double thrust_n) {
  return thrust_n > 0.0 ? thrust_n * c.inv_two_rho_area : 0.0;
}

// The power terms of one rotor with its induced velocity solved; shared by RotorPower and
// RotorPowerModel (which agree to the bit for the same V_t^2).
RotorPowerSample RotorPowerTerms(const detail::RotorConstants& c, double thrust_n, double w_rad_s,
                                 double V_n_mps, double Vt2_m2_s2, double v_i_mps) {
  const double u_tip_mps = std::abs(w_rad_s) * c.radius_m;
  RotorPowerSample s;
  s.v_i_mps = v_i_mps;
  s.induced_w = c.one_plus_k * thrust_n * v_i_mps;
  s.climb_w = thrust_n * V_n_mps;
  // P0 (1 + 3 V_t^2 / U^2) with P0 = c' U^3, written without dividing by U.
  s.profile_w = c.profile_coefficient * u_tip_mps * (u_tip_mps * u_tip_mps + 3.0 * Vt2_m2_s2);
  s.shaft_w = std::max(0.0, s.climb_w + s.induced_w + s.profile_w);
  return s;
}

// V_n and V_t^2 at the hubs r_B (ComputeHubAirVelocity without the square roots).
void HubAirVelocitySquared(const core::RigidBodyState& x, const core::Vec3& wind_W,
                           const std::array<core::Vec3, 4>& r_B, core::Vec4& V_n_mps,
                           core::Vec4& Vt2_m2_s2) {
  // Air velocity of the centre of mass in body axes, plus each hub's velocity from rotation.
  // R_BW v = v - w t + u x t with t = 2 u x v, for q_WB = (w, u) (unit), written out.
  const double qw = x.q_WB.w(), ux = x.q_WB.x(), uy = x.q_WB.y(), uz = x.q_WB.z();
  const double ax = x.v_WB.x() - wind_W.x(), ay = x.v_WB.y() - wind_W.y(), az = x.v_WB.z() - wind_W.z();
  const double tx = 2.0 * (uy * az - uz * ay), ty = 2.0 * (uz * ax - ux * az), tz = 2.0 * (ux * ay - uy * ax);
  const double bx = ax - qw * tx + (uy * tz - uz * ty);
  const double by = ay - qw * ty + (uz * tx - ux * tz);
  const double bz = az - qw * tz + (ux * ty - uy * tx);
  const double wx = x.w_WB_B.x(), wy = x.w_WB_B.y(), wz = x.w_WB_B.z();
  for (int i = 0; i < 4; ++i) {
    // v_air_B + w_WB_B x r_i, component by component.
    const double rx = r_B[i].x(), ry = r_B[i].y(), rz = r_B[i].z();
    const double vx = bx + wy * rz - wz * ry;
    const double vy = by + wz * rx - wx * rz;
    V_n_mps[i] = bz + wx * ry - wy * rx;
    Vt2_m2_s2[i] = vx * vx + vy * vy;
  }
}

}  // namespace

InducedVelocitySolution SolveInducedVelocity(double v_h_mps, double V_n_mps, double V_t_mps,
                                             double v_i_guess_mps) {
  if (!(v_h_mps > 0.0)) return {0.0, 0.0, 0};
  const double vh2 = v_h_mps * v_h_mps;
  const double Vt2 = V_t_mps * V_t_mps;
  Induced out;
  SolveInduced<1>(&vh2, &V_n_mps, &Vt2, &v_i_guess_mps, &out);
  return {out.v_i, out.root, out.iterations};
}

double InducedVelocity_mps(double v_h_mps, double V_n_mps, double V_t_mps, double v_i_guess_mps) {
  return SolveInducedVelocity(v_h_mps, V_n_mps, V_t_mps, v_i_guess_mps).v_i_mps;
}

RotorPowerSample RotorPower(const RotorPowerParams& params, double rho_kg_m3, double radius_m,
                            double thrust_n, double w_rad_s, double V_n_mps, double V_t_mps,
                            double v_i_guess_mps) {
  const detail::RotorConstants c = MakeRotorConstants(params, rho_kg_m3, radius_m);
  const double vh2 = HoverInducedVelocitySquared(c, thrust_n);
  const double Vt2 = V_t_mps * V_t_mps;
  Induced induced;
  SolveInduced<1>(&vh2, &V_n_mps, &Vt2, &v_i_guess_mps, &induced);
  return RotorPowerTerms(c, thrust_n, w_rad_s, V_n_mps, Vt2, induced.v_i);
}

double ElectricalPower_w(const RotorPowerParams& params, double shaft_sum_w) {
  return shaft_sum_w / params.electrical_efficiency + params.avionics_power_w;
}

HubAirVelocity ComputeHubAirVelocity(const core::RigidBodyState& x, const core::Vec3& wind_W,
                                     const core::AirframeParams& airframe) {
  const std::array<core::Vec3, 4> r_B{airframe.RotorPosition_B(0), airframe.RotorPosition_B(1),
                                      airframe.RotorPosition_B(2), airframe.RotorPosition_B(3)};
  HubAirVelocity hub;
  core::Vec4 Vt2;
  HubAirVelocitySquared(x, wind_W, r_B, hub.V_n_mps, Vt2);
  hub.V_t_mps = Vt2.cwiseSqrt();
  return hub;
}

RotorPowerModel::RotorPowerModel(const RotorPowerParams& params,
                                 const core::AirframeParams& airframe)
    : params_(params) {
  Validate(params, airframe, "RotorPowerModel");
  rotor_ = MakeRotorConstants(params, airframe.air_density_kg_m3, airframe.rotor_radius_m);
  thrust_coefficient_ = airframe.thrust_coefficient;
  for (int i = 0; i < 4; ++i) r_B_[i] = airframe.RotorPosition_B(i);
}

double RotorPowerModel::Update_w(const core::RigidBodyState& x, const core::Vec3& wind_W) {
  core::Vec4 V_n, Vt2;
  HubAirVelocitySquared(x, wind_W, r_B_, V_n, Vt2);
  // Thrust from the rotor speeds; the last step's Glauert roots are the warm starts.
  std::array<double, 4> thrust_n, vh2;
  for (int i = 0; i < 4; ++i) {
    thrust_n[i] = thrust_coefficient_ * x.w_rotor_rad_s[i] * x.w_rotor_rad_s[i];
    vh2[i] = HoverInducedVelocitySquared(rotor_, thrust_n[i]);
  }
  std::array<Induced, 4> induced;
  SolveInduced<4>(vh2.data(), V_n.data(), Vt2.data(), glauert_root_mps_.data(), induced.data());
  double shaft_sum_w = 0.0;
  for (int i = 0; i < 4; ++i) {
    samples_[i] = RotorPowerTerms(rotor_, thrust_n[i], x.w_rotor_rad_s[i], V_n[i], Vt2[i],
                                  induced[i].v_i);
    glauert_root_mps_[i] = induced[i].root;
    newton_iterations_[i] = induced[i].iterations;
    shaft_sum_w += samples_[i].shaft_w;
  }
  electrical_power_w_ = ElectricalPower_w(params_, shaft_sum_w);
  return electrical_power_w_;
}

void RotorPowerModel::Reset() {
  samples_ = {};
  glauert_root_mps_ = {};
  newton_iterations_ = {};
  electrical_power_w_ = 0.0;
}

SteadyFlight SolveSteadyFlight(const RotorPowerParams& params, const core::AirframeParams& airframe,
                               double climb_rate_mps, double forward_speed_mps) {
  constexpr const char* kWho = "SolveSteadyFlight";
  Validate(params, airframe, kWho);
  if (!std::isfinite(climb_rate_mps) || !std::isfinite(forward_speed_mps)) {
    throw std::invalid_argument("SolveSteadyFlight: climb_rate_mps and forward_speed_mps must be finite");
  }

  // Thrust balances the weight plus the body drag (the air pushes with -drag_W).
  const core::Vec3 v_W(forward_speed_mps, 0.0, climb_rate_mps);
  const double q = 0.5 * airframe.air_density_kg_m3 * v_W.norm();
  const core::Vec3 drag_W(q * airframe.drag_area_side_m2 * v_W.x(),
                          q * airframe.drag_area_side_m2 * v_W.y(),
                          q * airframe.drag_area_top_m2 * v_W.z());
  const core::Vec3 thrust_W = core::Vec3(0.0, 0.0, airframe.mass_kg * core::kGravity) + drag_W;
  const double thrust_total_n = thrust_W.norm();
  // The discs tilt with the thrust axis z_B; the airspeed splits along and across it.
  const core::Vec3 z_B = thrust_total_n > 0.0 ? core::Vec3(thrust_W / thrust_total_n) : core::Vec3::UnitZ();

  SteadyFlight s;
  s.thrust_per_rotor_n = 0.25 * thrust_total_n;
  s.tilt_rad = std::atan2(z_B.head<2>().norm(), z_B.z());
  s.rotor_speed_rad_s = airframe.RotorSpeedFor_rad_s(s.thrust_per_rotor_n);
  s.V_n_mps = v_W.dot(z_B);
  s.V_t_mps = (v_W - s.V_n_mps * z_B).norm();
  s.rotor = RotorPower(params, airframe.air_density_kg_m3, airframe.rotor_radius_m,
                       s.thrust_per_rotor_n, s.rotor_speed_rad_s, s.V_n_mps, s.V_t_mps, 0.0);
  s.electrical_power_w = ElectricalPower_w(params, 4.0 * s.rotor.shaft_w);
  return s;
}

double SteadyPower_w(const RotorPowerParams& params, const core::AirframeParams& airframe,
                     double climb_rate_mps, double forward_speed_mps) {
  return SolveSteadyFlight(params, airframe, climb_rate_mps, forward_speed_mps).electrical_power_w;
}

}  // namespace firetrack::energy
