#pragma once
// Dryden turbulence, MIL-F-8785C low altitude (docs/model.md "Wind"): its scales from the
// height and W20, and the exact discretisation of its three shaping filters.
//
// Scales (h and L in feet, h clamped to [10, 1000] ft): L_w = h, L_u = L_v = h / (0.177 +
// 0.000823 h)^1.2, sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4.
// Above 1000 ft MIL-F-8785C blends towards its medium-altitude model; we keep the 1000 ft
// values there (L = 1000 ft, isotropic), which is where the two models meet.
//
// Filters, at airspeed V through the frozen field, a = V / L:
//  - u (along the mean wind): first order, autocorrelation sigma_u^2 exp(-a tau); exactly
//    u <- phi u + sigma_u sqrt(1 - phi^2) eta with phi = exp(-a dt);
//  - v (across) and w (up): the second-order Dryden filter sigma sqrt(L / (pi V)) (1 +
//    sqrt(3) (L / V) s) / (1 + (L / V) s)^2, autocorrelation sigma^2 (1 - a tau / 2)
//    exp(-a tau). Realised in states xi whose stationary covariance does not depend on a,
//      d xi1 = a (-xi1 + xi2) dt,  d xi2 = -a xi2 dt + sqrt(a) dW,  y = sigma ((1 - sqrt 3) xi1 + sqrt 3 xi2),
//    stationary covariance [[1/4, 1/4], [1/4, 1/2]] (so var y = sigma^2); its exact step over
//    dt (x = a dt) is xi <- exp(-x) [[1, x], [0, 1]] xi + chol(Q) eta with
//      Q = int_0^x exp(-2 t) [[t^2, t], [t, 1]] dt,
//    the integrals in closed form for 2x >= 1 and by their series below (where the closed
//    form cancels: at 400 Hz, 2x is about 1e-4).
// Because the states are normalised, a change of V or h between steps changes the
// coefficients, never the variance: the process stays at its stationary variance at any
// rate and any airspeed.

#include "core/rng.hpp"
#include "core/types.hpp"

namespace firetrack::wind {

inline constexpr double kDrydenMinHeight_m = 10.0 * 0.3048;    // 10 ft
inline constexpr double kDrydenMaxHeight_m = 1000.0 * 0.3048;  // 1000 ft
inline constexpr double kMinAirspeed_mps = 1.0;                // V's floor through the frozen field

/// The airspeed V through the frozen field of a UAV moving at v_WB in the mean wind mean_W:
/// max(|mean_W - v_WB|, kMinAirspeed_mps) [m/s].
inline double FrozenFieldAirspeed(const core::Vec3& mean_W, const core::Vec3& v_WB) {
  const double v = (mean_W - v_WB).norm();
  return v > kMinAirspeed_mps ? v : kMinAirspeed_mps;
}

struct DrydenScales {
  double length_u_m = 0.0;   // L_u = L_v [m]
  double length_w_m = 0.0;   // L_w [m]
  double sigma_u_mps = 0.0;  // sigma_u = sigma_v [m/s]
  double sigma_w_mps = 0.0;  // [m/s]
};

/// The scales at height z [m] (clamped to [10, 1000] ft) for W20 [m/s] >= 0.
DrydenScales DrydenLowAltitude(double w20_mps, double z_m);

/// u's exact step: u <- phi u + noise eta (unit-variance u), for x = V dt / L > 0.
struct FirstOrderStep {
  double phi = 0.0;
  double noise = 0.0;
};
FirstOrderStep LongitudinalStep(double x);

/// v's and w's exact step in the normalised states: xi <- decay [[1, x], [0, 1]] xi + L eta,
/// L = [[l11, 0], [l21, l22]] the Cholesky factor of Q, for x = V dt / L > 0.
struct SecondOrderStep {
  double decay = 0.0;  // exp(-x)
  double x = 0.0;
  double l11 = 0.0, l21 = 0.0, l22 = 0.0;
};
SecondOrderStep TransverseStep(double x);
/// Q's entries (q11, q12, q22) for x (exposed for tests).
core::Vec3 TransverseNoiseCovariance(double x);

/// The weights of y = sigma (c1 xi1 + c2 xi2).
inline constexpr double kTransverseC1 = 1.0 - 1.7320508075688772;  // 1 - sqrt(3)
inline constexpr double kTransverseC2 = 1.7320508075688772;        // sqrt(3)

/// One UAV's turbulence: three independent filters driven by one seeded stream.
class DrydenTurbulence {
 public:
  explicit DrydenTurbulence(std::uint64_t seed) : seed_(seed), rng_(seed) { Reset(); }

  /// Back to the stream's start, the states drawn from their stationary distribution.
  void Reset();
  /// (u, v, w) now for these scales [m/s].
  core::Vec3 Value(const DrydenScales& scales) const;
  /// Advances the states by dt_s > 0 at airspeed V >= kMinAirspeed_mps.
  void Advance(const DrydenScales& scales, double airspeed_mps, double dt_s);

 private:
  std::uint64_t seed_;
  core::StreamRng rng_;
  double u_ = 0.0;                 // unit variance
  double v1_ = 0.0, v2_ = 0.0;     // normalised states of v
  double w1_ = 0.0, w2_ = 0.0;     // of w
};

}  // namespace firetrack::wind
