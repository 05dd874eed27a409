#include "optimizer/calibration.hpp"

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"

namespace firetrack::optimizer {
namespace {

/// x is finite and the problem's predicate (if any) accepts it.
bool Feasible(const CalibrationProblem& problem, const std::vector<double>& x) {
  for (const double v : x) {
    if (!std::isfinite(v)) return false;
  }
  return !problem.feasible || problem.feasible(x);
}

/// Residuals of one stage as Eigen's Levenberg-Marquardt wants them: r(u) with u the
/// scaled unknowns, and a forward-difference Jacobian whose points are measured in one batch.
/// Every point evaluated is kept, so the Jacobian's base point (the last accepted trial) is
/// never measured twice.
class ScaledResiduals {
 public:
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  ScaledResiduals(const CalibrationProblem& problem, const BatchPowerFunction& powers, double fd_step)
      : problem_(problem), powers_(powers), fd_step_(fd_step) {}

  int inputs() const { return static_cast<int>(problem_.unknowns.size()); }
  int values() const { return static_cast<int>(problem_.targets_w.size()); }

  /// x_j = u_j x0_j.
  std::vector<double> Unscale(const Eigen::VectorXd& u) const {
    std::vector<double> x(u.size());
    for (Eigen::Index j = 0; j < u.size(); ++j) x[j] = u[j] * problem_.unknowns[j].start;
    return x;
  }

  bool InBounds(const Eigen::VectorXd& u) const { return Feasible(problem_, Unscale(u)); }

  int operator()(const Eigen::VectorXd& u, Eigen::VectorXd& r) {
    r = Evaluate(u);
    return 0;
  }

  int df(const Eigen::VectorXd& u, Eigen::MatrixXd& jacobian) {
    // The base point and one step along each unknown, forwards unless that leaves the
    // feasible set (at an upper bound: backwards), all measured in one batch.
    std::vector<Eigen::VectorXd> points{u};
    std::vector<double> steps;
    for (int j = 0; j < inputs(); ++j) {
      Eigen::VectorXd uj = u;
      uj[j] += fd_step_;
      double step = fd_step_;
      if (!InBounds(uj)) {
        uj[j] = u[j] - fd_step_;
        step = -fd_step_;
      }
      points.push_back(uj);
      steps.push_back(step);
    }
    Measure(points);
    const Eigen::VectorXd r0 = Evaluate(u);
    jacobian.resize(values(), inputs());
    for (int j = 0; j < inputs(); ++j) jacobian.col(j) = (Evaluate(points[j + 1]) - r0) / steps[j];
    return 0;
  }

  int evaluations() const { return evaluations_; }
  /// The powers measured at u (which must have been evaluated) [W].
  const std::vector<double>& PowersAt(const Eigen::VectorXd& u) const {
    for (const Point& p : points_) {
      if (p.u == u) return p.powers_w;
    }
    throw std::logic_error("FitCalibration: no powers at that point");
  }

 private:
  struct Point {
    Eigen::VectorXd u;
    Eigen::VectorXd r;
    std::vector<double> powers_w;
  };

  const Point* Find(const Eigen::VectorXd& u) const {
    for (const Point& p : points_) {
      if (p.u == u) return &p;
    }
    return nullptr;
  }

  // Measures, in one call of the power function, every feasible point not measured yet.
  void Measure(const std::vector<Eigen::VectorXd>& points) {
    std::vector<Eigen::VectorXd> todo;
    for (const Eigen::VectorXd& u : points) {
      const bool seen = Find(u) != nullptr || std::find(todo.begin(), todo.end(), u) != todo.end();
      if (!seen && InBounds(u)) todo.push_back(u);
    }
    if (todo.empty()) return;
    std::vector<std::vector<double>> xs;
    for (const Eigen::VectorXd& u : todo) xs.push_back(Unscale(u));
    std::vector<std::vector<double>> powers = powers_(xs);
    if (powers.size() != todo.size()) {
      throw std::invalid_argument("FitCalibration: the power function returned " + std::to_string(powers.size()) +
                                  " results for " + std::to_string(todo.size()) + " points");
    }
    for (std::size_t k = 0; k < todo.size(); ++k) Keep(todo[k], std::move(powers[k]));
  }

  // Records the powers measured at u and their residuals.
  void Keep(const Eigen::VectorXd& u, std::vector<double> powers) {
    ++evaluations_;
    if (powers.size() != problem_.targets_w.size()) {
      throw std::invalid_argument("FitCalibration: the power function returned " + std::to_string(powers.size()) +
                                  " powers for " + std::to_string(problem_.targets_w.size()) + " targets");
    }
    Eigen::VectorXd r(values());
    for (int i = 0; i < values(); ++i) {
      if (!std::isfinite(powers[i])) {
        throw core::RunError("calibration: the " + problem_.regimes[i] + " power is not finite");
      }
      r[i] = (powers[i] - problem_.targets_w[i]) / problem_.targets_w[i];
    }
    points_.push_back({u, r, std::move(powers)});
  }

  Eigen::VectorXd Evaluate(const Eigen::VectorXd& u) {
    if (const Point* p = Find(u)) return p->r;
    if (!InBounds(u)) {
      points_.push_back({u, Eigen::VectorXd::Constant(values(), kOutOfBoundsResidual), {}});
      return points_.back().r;
    }
    Measure({u});
    return Find(u)->r;
  }

  const CalibrationProblem& problem_;
  const BatchPowerFunction& powers_;
  double fd_step_;
  int evaluations_ = 0;
  std::vector<Point> points_;
};

bool Converged(const Eigen::VectorXd& r, double tolerance) { return r.cwiseAbs().maxCoeff() < tolerance; }

std::string Describe(const CalibrationProblem& problem, const std::vector<double>& x,
                     const Eigen::VectorXd& r) {
  std::ostringstream out;
  out.precision(6);
  for (std::size_t i = 0; i < problem.regimes.size(); ++i) {
    out << (i ? ", " : "") << problem.regimes[i] << " " << std::showpos << r[static_cast<Eigen::Index>(i)]
        << std::noshowpos;
  }
  out << " at ";
  for (std::size_t j = 0; j < x.size(); ++j) out << (j ? ", " : "") << problem.unknowns[j].name << " = " << x[j];
  return out.str();
}

struct StageResult {
  std::vector<double> x;
  std::vector<double> powers_w;
  Eigen::VectorXd residuals;
  int iterations = 0;
  int evaluations = 0;
};

/// Levenberg-Marquardt on `powers` from x_start until every |r_i| < tolerance.
StageResult RunStage(const CalibrationProblem& problem, const BatchPowerFunction& powers,
                     const std::vector<double>& x_start, double tolerance, const CalibrationOptions& options,
                     const std::string& stage) {
  ScaledResiduals functor(problem, powers, options.fd_step);
  Eigen::VectorXd u(static_cast<Eigen::Index>(x_start.size()));
  for (std::size_t j = 0; j < x_start.size(); ++j) u[j] = x_start[j] / problem.unknowns[j].start;
  Eigen::LevenbergMarquardt<ScaledResiduals> lm(functor);
  lm.parameters.maxfev = 100 * options.max_iterations;  // only the trial points count here
  Eigen::LevenbergMarquardtSpace::Status status = lm.minimizeInit(u);
  int iteration = 0;
  const auto report = [&] {
    if (options.progress) {
      options.progress({stage, iteration, functor.evaluations(), functor.Unscale(u),
                        std::vector<double>(lm.fvec.data(), lm.fvec.data() + lm.fvec.size())});
    }
  };
  report();
  while (!Converged(lm.fvec, tolerance)) {
    if (iteration >= options.max_iterations ||
        (iteration > 0 && status != Eigen::LevenbergMarquardtSpace::Running) ||
        status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters) {
      std::ostringstream tol;
      tol << tolerance;
      throw core::RunError("calibration did not converge (" + stage + " stage, " + std::to_string(iteration) +
                           " iterations, Levenberg-Marquardt status " + std::to_string(static_cast<int>(status)) +
                           "): residuals " + Describe(problem, functor.Unscale(u), lm.fvec) +
                           "; need every |residual| < " + tol.str() +
                           (stage == "model" && iteration > 0 && status != Eigen::LevenbergMarquardtSpace::Running
                                ? " (the model's least-squares minimum is not zero: these free parameters cannot "
                                  "meet all targets together)"
                                : ""));
    }
    status = lm.minimizeOneStep(u);
    ++iteration;
    report();
  }
  return {functor.Unscale(u), functor.PowersAt(u), lm.fvec, iteration, functor.evaluations()};
}

void Validate(const CalibrationProblem& p, const CalibrationOptions& o) {
  const auto fail = [](const std::string& m) { throw std::invalid_argument("FitCalibration: " + m); };
  if (p.targets_w.empty() || p.regimes.size() != p.targets_w.size()) fail("need one regime name per target");
  if (p.unknowns.empty() || p.unknowns.size() > p.targets_w.size()) {
    fail("need 1 to " + std::to_string(p.targets_w.size()) + " unknowns, got " + std::to_string(p.unknowns.size()));
  }
  for (const double t : p.targets_w) {
    if (!(t > 0.0) || !std::isfinite(t)) fail("targets must be finite and > 0");
  }
  std::vector<double> start;
  for (const CalibrationUnknown& k : p.unknowns) {
    if (!(k.start != 0.0) || !std::isfinite(k.start)) {
      fail("the start of " + k.name + " must be finite and non-zero, got " + std::to_string(k.start));
    }
    start.push_back(k.start);
  }
  if (!Feasible(p, start)) fail("the start point is not feasible");
  if (!p.measure) fail("no measure function");
  if (!(o.tolerance > 0.0 && o.tolerance <= 0.01)) fail("tolerance must be in (0, 0.01]");
  if (!(o.model_tolerance > 0.0)) fail("model_tolerance must be > 0");
  if (!(o.fd_step > 0.0 && o.fd_step < 0.1)) fail("fd_step must be in (0, 0.1)");
  if (o.max_iterations < 1) fail("max_iterations must be >= 1");
}

}  // namespace

BatchPowerFunction PointByPoint(PowerFunction f) {
  return [f = std::move(f)](const std::vector<std::vector<double>>& points) {
    std::vector<std::vector<double>> out;
    out.reserve(points.size());
    for (const std::vector<double>& x : points) out.push_back(f(x));
    return out;
  };
}

CalibrationFit FitCalibration(const CalibrationProblem& problem, const CalibrationOptions& options) {
  Validate(problem, options);
  CalibrationFit fit;
  for (const CalibrationUnknown& k : problem.unknowns) fit.start.push_back(k.start);
  fit.model_fit = fit.start;
  if (problem.model) {
    const BatchPowerFunction model_batch = PointByPoint(problem.model);
    const StageResult model = RunStage(problem, model_batch, fit.start, options.model_tolerance, options, "model");
    fit.model_fit = model.x;
    fit.model_iterations = model.iterations;
    fit.model_evaluations = model.evaluations;
  }
  const StageResult flights = RunStage(problem, problem.measure, fit.model_fit, options.tolerance, options, "flights");
  fit.fitted = flights.x;
  fit.achieved_w = flights.powers_w;
  fit.residuals.assign(flights.residuals.data(), flights.residuals.data() + flights.residuals.size());
  fit.iterations = flights.iterations;
  fit.measurements = flights.evaluations;
  if (problem.model) fit.model_achieved_w = problem.model(fit.fitted);
  return fit;
}

}  // namespace firetrack::optimizer
