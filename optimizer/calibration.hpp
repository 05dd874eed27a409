#pragma once
// The airframe calibration fit (docs/design.md sections 2 and 9): find the free parameters that
// make measured powers hit their targets. Like the rest of the optimizer it sees the
// simulation only through functions, here "parameter values -> powers of the regimes";
// sim/steady_flight provides the analytic steady-flight model, sim/calibration_flights the
// Bullet flights as batches through the batch seam, and app/calibrate_command wires them.
//
// Method. The unknowns are scaled, u_j = x_j / x0_j, so every column of the Jacobian has
// the same order whatever the unit; residuals r_i = (P_i(x) - target_i) / target_i.
//  1. Levenberg-Marquardt (Eigen's unsupported MINPACK port, LevenbergMarquardt with a
//     forward-difference Jacobian) on the analytic model, from the given start, to
//     |r_i| < model_tolerance: microseconds per evaluation, and it lands within the
//     model's disagreement with the flights (a few 1e-3) of the answer.
//  2. The same Levenberg-Marquardt on the measured powers, from there, until every
//     |r_i| < tolerance. Each Jacobian costs one measurement per unknown (the flights are
//     deterministic, so forward differences of relative step fd_step are clean), all of
//     them one batch, so the flights of its points run in parallel.
// A point the problem's feasibility predicate rejects (a value outside its range, a broken
// check between keys) is not evaluated: its residuals are reported as kOutOfBoundsResidual
// each, so Levenberg-Marquardt rejects the step and shortens it.
// Deterministic: the same problem gives the same bits.

#include <functional>
#include <string>
#include <vector>

namespace firetrack::optimizer {

/// Powers of the regimes [W], one per target, at the parameter values x (problem order).
using PowerFunction = std::function<std::vector<double>(const std::vector<double>& x)>;

/// The powers at each of several points, result k for point k: the measured powers come in
/// batches (a Jacobian's points are measured at once, through the batch seam).
using BatchPowerFunction =
    std::function<std::vector<std::vector<double>>(const std::vector<std::vector<double>>& points)>;

/// A batch power function that calls `f` at each point in turn.
BatchPowerFunction PointByPoint(PowerFunction f);

/// True when the power functions may be evaluated at x (problem order).
using FeasibleFunction = std::function<bool(const std::vector<double>& x)>;

struct CalibrationUnknown {
  std::string name;    // e.g. "body.mass_kg" (for messages and reports)
  double start = 0.0;  // starting value, != 0; the start point must be feasible
};

struct CalibrationProblem {
  std::vector<std::string> regimes;        // names of the regimes ("hover", ...), one per target
  std::vector<double> targets_w;           // target powers [W], > 0
  std::vector<CalibrationUnknown> unknowns;  // 1 to targets_w.size() of them
  PowerFunction model;                     // cheap analytic powers; empty: skip stage 1
  BatchPowerFunction measure;              // the measured powers the fit must hit
  FeasibleFunction feasible;               // where model and measure may be evaluated; empty: every finite x
};

/// One accepted or tried point, for progress output.
struct CalibrationProgress {
  std::string stage;               // "model" or "flights"
  int iteration = 0;               // Levenberg-Marquardt iteration of that stage (0: the start)
  int evaluations = 0;             // calls of that stage's PowerFunction so far
  std::vector<double> x;           // parameter values
  std::vector<double> residuals;   // (P - target) / target
};

struct CalibrationOptions {
  double tolerance = 1e-5;        // stop when every |measured residual| < this [-], (0, 0.01]
  double model_tolerance = 1e-10; // stage 1 stops when every |model residual| < this [-]
  double fd_step = 1e-4;          // forward-difference step in the scaled unknowns [-]
  int max_iterations = 20;        // Levenberg-Marquardt iterations per stage
  std::function<void(const CalibrationProgress&)> progress;  // called after each iteration; may be empty
};

struct CalibrationFit {
  std::vector<double> start;          // the given start values
  std::vector<double> model_fit;      // stage 1's solution (== start when there is no model)
  std::vector<double> fitted;         // the final values
  std::vector<double> model_achieved_w;  // the model's powers at `fitted` [W] (empty without a model)
  std::vector<double> achieved_w;     // measured powers at `fitted` [W]
  std::vector<double> residuals;      // (achieved - target) / target
  int model_iterations = 0;           // stage 1 iterations
  int model_evaluations = 0;          // stage 1 model calls
  int iterations = 0;                 // stage 2 iterations
  int measurements = 0;               // stage 2 measure calls (each one flight per regime)
};

/// Residual reported for an infeasible point [-].
inline constexpr double kOutOfBoundsResidual = 1e3;

/// Runs the fit. Throws std::invalid_argument for an ill-formed problem (sizes, a zero or
/// infeasible start, a target <= 0) and core::RunError, with the residuals reached, when
/// a stage does not converge within max_iterations.
CalibrationFit FitCalibration(const CalibrationProblem& problem, const CalibrationOptions& options);

}  // namespace firetrack::optimizer
