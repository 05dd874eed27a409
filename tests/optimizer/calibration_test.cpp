// The airframe calibration fit (optimizer/calibration): Levenberg-Marquardt on a model, then
// on the measurements, on analytic problems with known roots and on Bullet flights.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "exec/thread_executor.hpp"
#include "config/config_reader.hpp"
#include "sim/calibration_flights.hpp"
#include "optimizer/calibration.hpp"
#include "sim/parameter_paths.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::optimizer {
namespace {

// Powers p_i(x) with the known root x* = (2, 0.5): hover-like x0^1.5 / x1, and a climb-like
// sum; the "measurement" differs from the "model" by 0.3 % and a shift, as Bullet differs
// from the analytic model by a few 1e-3 at most.
std::vector<double> ToyModel(const std::vector<double>& x) {
  return {100.0 * std::pow(x[0], 1.5) / (x[1] * 2.0 * std::sqrt(2.0)) + 10.0, 50.0 * x[0] + 80.0 * x[1] * x[1]};
}
std::vector<double> ToyMeasure(const std::vector<double>& x) {
  const std::vector<double> p = ToyModel(x);
  return {1.003 * p[0] + 0.1, 0.998 * p[1] - 0.2};
}

CalibrationProblem Toy() {
  CalibrationProblem p;
  p.regimes = {"a", "b"};
  p.targets_w = ToyModel({2.0, 0.5});
  p.unknowns = {{"x0", 1.5}, {"x1", 0.8}};
  p.feasible = [](const std::vector<double>& x) { return x[0] > 0.0 && x[0] <= 10.0 && x[1] > 0.0 && x[1] <= 10.0; };
  p.model = ToyModel;
  p.measure = PointByPoint(ToyMeasure);
  return p;
}

TEST(CalibrationFitTest, TheModelStageFindsTheModelsRootAndTheFlightsStageTheMeasurements) {
  const CalibrationProblem p = Toy();
  CalibrationOptions o;
  o.tolerance = 1e-9;
  const CalibrationFit fit = FitCalibration(p, o);
  EXPECT_NEAR(fit.model_fit[0], 2.0, 1e-8);
  EXPECT_NEAR(fit.model_fit[1], 0.5, 1e-8);
  const std::vector<double> measured = ToyMeasure(fit.fitted);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(measured[i], p.targets_w[i], 1e-9 * p.targets_w[i]);
    EXPECT_EQ(fit.achieved_w[i], measured[i]);
    EXPECT_LT(std::abs(fit.residuals[i]), 1e-9);
  }
  EXPECT_GT(fit.iterations, 0);
  EXPECT_LE(fit.iterations, 5);  // from a start 0.3 % off, Gauss-Newton-like convergence
  // One base point plus one extra measurement per unknown per iteration, plus trials.
  EXPECT_GE(fit.measurements, 1 + 3 * fit.iterations);
}

TEST(CalibrationFitTest, AnUnreachableTargetIsARunErrorNamingTheResiduals) {
  // p(x) = x^2 + 10 >= 10 for every x: a target of 5 cannot be met.
  CalibrationProblem p;
  p.regimes = {"a"};
  p.targets_w = {5.0};
  p.unknowns = {{"x0", 1.5}};
  p.feasible = [](const std::vector<double>& x) { return x[0] > -10.0 && x[0] <= 10.0; };
  p.measure = PointByPoint([](const std::vector<double>& x) { return std::vector<double>{x[0] * x[0] + 10.0}; });
  try {
    FitCalibration(p, CalibrationOptions{});
    FAIL() << "no error";
  } catch (const core::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x0 = "), std::string::npos) << e.what();
  }
}

TEST(CalibrationFitTest, InfeasibleStepsAreRejectedNotEvaluated) {
  // The root x0 = 2 lies inside (0, 2.5]; a start at 2.4 near the upper bound, a model
  // that throws outside the feasible set.
  CalibrationProblem p = Toy();
  p.unknowns = {{"x0", 2.4}, {"x1", 0.8}};
  p.feasible = [](const std::vector<double>& x) { return x[0] > 0.0 && x[0] <= 2.5 && x[1] > 0.0 && x[1] <= 10.0; };
  p.model = [](const std::vector<double>& x) {
    if (!(x[0] > 0.0 && x[0] <= 2.5)) throw std::logic_error("evaluated outside the bounds");
    return ToyModel(x);
  };
  const CalibrationFit fit = FitCalibration(p, CalibrationOptions{});
  EXPECT_NEAR(fit.model_fit[0], 2.0, 1e-6);
}

TEST(CalibrationFitTest, IllFormedProblemsAreRejected) {
  CalibrationProblem p = Toy();
  p.unknowns.push_back({"x2", 1.0});  // three unknowns, two targets
  EXPECT_THROW(FitCalibration(p, {}), std::invalid_argument);
  p = Toy();
  p.unknowns[0].start = 20.0;  // outside (0, 10]: an infeasible start
  EXPECT_THROW(FitCalibration(p, {}), std::invalid_argument);
  p = Toy();
  p.unknowns[0].start = 0.0;  // the unknowns are scaled by their starts
  EXPECT_THROW(FitCalibration(p, {}), std::invalid_argument);
  p = Toy();
  p.targets_w[1] = 0.0;
  EXPECT_THROW(FitCalibration(p, {}), std::invalid_argument);
}

// The real thing: the shipped airframe perturbed in its free parameters (2.1 kg, 0.17 m
// rotors, 1.5 m/s) is fitted back with Bullet flights, through the batch seam on `threads`
// threads as firetrack calibrate flies them.
struct PerturbedShipped {
  PerturbedShipped(const sim::SteadyFlightSettings& settings, std::vector<std::string> free = {},
                   unsigned threads = 2)
      : base(Perturbed(std::move(free))), executor(threads), flights(base, base.calibration.free, settings, executor) {
    for (int i = 0; i < sim::kCalibrationRegimes; ++i) {
      const auto regime = static_cast<sim::CalibrationRegime>(i);
      problem.regimes.emplace_back(sim::RegimeName(regime));
      problem.targets_w.push_back(sim::RegimeTarget_w(base, regime));
    }
    for (const std::string& path : base.calibration.free) {
      problem.unknowns.push_back({path, sim::AirframeValue(base, path)});
    }
    problem.feasible = [this](const std::vector<double>& x) { return flights.Feasible(x); };
    problem.model = [this](const std::vector<double>& x) { return sim::ModelCalibrationPowers_w(flights.With(x)); };
    problem.measure = [this](const std::vector<std::vector<double>>& xs) { return flights.MeanPowers(xs); };
  }
  PerturbedShipped(const PerturbedShipped&) = delete;

  static sim::Airframe Perturbed(std::vector<std::string> free) {
    sim::Airframe a = config::ReadAirframe("paper-quad");
    if (!free.empty()) a.calibration.free = std::move(free);
    a.physics.mass_kg = 2.1;
    a.physics.rotor_radius_m = 0.17;
    a.calibration.climb_rate_mps = 1.5;
    return a;
  }

  const sim::Airframe base;
  exec::ThreadExecutor executor;
  const sim::CalibrationFlights flights;
  CalibrationProblem problem;
};

TEST(CalibrationFitTest, APerturbedAirframeIsFittedBackToTheTargetsInBullet) {
  const PerturbedShipped shipped_problem(sim::SteadyFlightSettings{});
  const CalibrationProblem& p = shipped_problem.problem;
  ASSERT_EQ(p.unknowns.size(), 3u);
  const CalibrationFit fit = FitCalibration(p, CalibrationOptions{});
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(fit.achieved_w[i], p.targets_w[i], 1e-5 * p.targets_w[i]) << p.regimes[i];
  // Back where the shipped file's own calibration put them: the problem has one root.
  const sim::Airframe shipped = config::ReadAirframe("paper-quad");
  EXPECT_NEAR(fit.fitted[0], shipped.physics.mass_kg, 1e-6 * shipped.physics.mass_kg);
  EXPECT_NEAR(fit.fitted[1], shipped.physics.rotor_radius_m, 1e-4 * shipped.physics.rotor_radius_m);
  EXPECT_NEAR(fit.fitted[2], shipped.calibration.climb_rate_mps, 1e-4 * shipped.calibration.climb_rate_mps);
  EXPECT_LE(fit.iterations, 2);
}

TEST(CalibrationFitTest, MassRadiusAndClimbRateCannotMeetAllThreeTargetsWithTheDefaultPowerModel) {
  // docs/model.md, "Calibration": along the (mass, radius) pairs that hover at 138.24 W the
  // level/hover ratio stays >= 0.803 > 109.44 / 138.24 = 0.792 with the first estimate of
  // the side drag area (0.04 m^2), so that airframe (1.9 kg, 0.19 m) fitted on mass, radius
  // and climb rate stalls at a non-zero least-squares minimum (about -0.7 % hover, +0.6 %
  // level): why the shipped airframe has 0.018 m^2.
  sim::Airframe a = config::ReadAirframe("paper-quad");
  a.physics.mass_kg = 1.9;
  a.physics.rotor_radius_m = 0.19;
  a.physics.drag_area_side_m2 = 0.04;
  a.calibration.climb_rate_mps = 2.12;
  const std::vector<std::string> names{"body.mass_kg", "rotors.radius_m", "calibration.climb_rate_mps"};
  exec::ThreadExecutor one(1);
  const sim::CalibrationFlights flights(a, names, sim::SteadyFlightSettings{}, one);
  CalibrationProblem p;
  p.regimes = {"hover", "climb", "level"};
  p.targets_w = {138.24, 164.16, 109.44};
  for (const std::string& path : names) p.unknowns.push_back({path, sim::AirframeValue(a, path)});
  p.feasible = [&flights](const std::vector<double>& x) { return flights.Feasible(x); };
  p.model = [&flights](const std::vector<double>& x) { return sim::ModelCalibrationPowers_w(flights.With(x)); };
  p.measure = PointByPoint(p.model);
  try {
    FitCalibration(p, CalibrationOptions{});
    FAIL() << "the fit converged";
  } catch (const core::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot meet all targets"), std::string::npos) << e.what();
  }
}

TEST(CalibrationFitTest, TheSameInputsGiveTheSameFittedBitsOnOneAndTwoThreads) {
  // Short flights (settle 2 s, average 1 s: not steady, but deterministic) and a tight
  // tolerance, so that the flights stage has to iterate. The unsteady powers put the
  // level/hover ratio out of reach of mass and radius (docs/model.md, "Calibration"), so
  // this fits the well-conditioned set mass, side drag area, climb rate.
  sim::SteadyFlightSettings settings;
  settings.settle_s = 2.0;
  settings.window_s = 1.0;
  const std::vector<std::string> free{"body.mass_kg", "body.drag_area_side_m2", "calibration.climb_rate_mps"};
  const PerturbedShipped one(settings, free, 1), two(settings, free, 2);
  CalibrationOptions o;
  o.tolerance = 1e-9;
  const CalibrationFit a = FitCalibration(one.problem, o);
  const CalibrationFit b = FitCalibration(two.problem, o);
  EXPECT_GT(a.iterations, 0);
  EXPECT_EQ(a.fitted, b.fitted);
  EXPECT_EQ(a.achieved_w, b.achieved_w);
  EXPECT_EQ(a.measurements, b.measurements);
}

}  // namespace
}  // namespace firetrack::optimizer
