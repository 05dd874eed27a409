#include "energy/battery_model.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "core/error.hpp"
#include "core/param_table.hpp"

namespace firetrack::energy {
namespace {

constexpr double kSecondsPerHour = 3600.0;  // [s/h]: 1 Ah = 3600 C

// State vector layout.
constexpr int kSoc = 0;
constexpr int kV1 = 1;
constexpr int kEout = 2;
constexpr int kEloss = 3;
constexpr int kStates = 4;

// Root functions: SoC floor, cut-off voltage, undeliverable power.
constexpr int kRoots = 3;

// Tolerances: tight enough that E_out + E_loss + C1 V1^2 / 2 matches the drop in stored
// energy to far better than 1e-6 over a full discharge.
constexpr double kRelTol = 1e-10;
constexpr double kAbsTolSoc = 1e-13;        // [-]
constexpr double kAbsTolV1_v = 1e-11;       // [V]
constexpr double kAbsTolEnergy_j = 1e-7;    // E_out and E_loss [J]
constexpr long kMaxStepsPerCall = 100000;   // CVODE steps per call before it returns (we go on)
constexpr int kFixedPointAcceleration = 0;  // Anderson vectors of the fixed-point solver (none)
constexpr double kMinIntervalUlps = 8.0;    // shorter intervals (in units of eps x t) are skipped

enum class LoadKind { kPower, kCurrent };

struct Load {
  LoadKind kind = LoadKind::kPower;
  double value = 0.0;  // power [W] or current [A]
  bool operator==(const Load&) const = default;
};

// Owners of the SUNDIALS objects; declared in creation order so they are freed in reverse.
struct ContextFree {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct SolverFree {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
struct CvodeFree {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
using ContextPtr = std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextFree>;
using VectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using SolverPtr = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, SolverFree>;
using CvodePtr = std::unique_ptr<void, CvodeFree>;

// Circuit quantities at one state under one load.
struct Operating {
  double a_v;           // OCV - V1 [V]
  double current_a;     // pack current [A]
  double terminal_voltage_v;    // a - R0 I [V]
  double discriminant;  // a^2 - 4 R0 P [V^2] (power load; +1 for a current load)
};

}  // namespace

struct BatteryBank::Impl {
  Impl(const BatteryParams& p, int count);

  const std::vector<BatteryStepResult>& Run(LoadKind kind, std::span<const double> values, double dt_s);
  Operating Evaluate(const Load& load, double soc, double v1_v) const;
  void Check(int flag, const char* call) const;
  // Restarts CVODE's history at time t from y (the right-hand side jumped).
  void Restart(double t);
  // Copies battery i's part of y into its state, with its current and voltage under its load.
  void ReadState(int i, double t);
  // Takes the interval's loads; a battery whose event already holds under its load is empty
  // at the interval start. True when some battery is still live.
  bool TakeLoads(LoadKind kind, std::span<const double> values);
  // Freezes the batteries whose events CVODE found at t. True when some battery is still live.
  bool FreezeAtRoots(double t, double t_start, const std::vector<double>& e_out_before);

  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data);
  static int Roots(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data);
  static void OnError(int code, const char* module, const char* function, char* msg, void* data);

  BatteryParams params;
  int n = 0;
  double t_s = 0.0;                    // the bank's time [s]
  double cutoff_v = 0.0;               // pack cut-off voltage [V]
  std::vector<BatteryState> states;
  std::vector<Load> loads;             // of the interval being integrated (read by Rhs, Roots)
  std::vector<BatteryStepResult> results;
  bool history_valid = false;          // CVODE holds a history made under `loads` and the empty flags
  long steps_before_reinit = 0;        // CVODE steps of the histories before the current one
  std::string last_error;              // CVODE's last message (it prints nothing itself)

  ContextPtr context;
  VectorPtr y;
  VectorPtr abs_tol;
  SolverPtr solver;
  CvodePtr cvode;
};

BatteryBank::Impl::Impl(const BatteryParams& p, int count) : params(p), n(count) {
  ValidateBatteryParams(params);
  if (count < 1) throw std::invalid_argument("BatteryBank: count must be >= 1, got " + std::to_string(count));
  cutoff_v = params.series_cells * params.cutoff_cell_v;
  BatteryState full;
  full.soc = params.initial_soc;
  full.terminal_voltage_v = OpenCircuitVoltage_v(params, full.soc);
  states.assign(n, full);
  loads.assign(n, Load{});
  results.assign(n, BatteryStepResult{});

  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0 || ctx == nullptr)
    throw core::RunError("BatteryModel: SUNContext_Create failed");
  context.reset(ctx);
  y.reset(N_VNew_Serial(kStates * n, ctx));
  abs_tol.reset(N_VNew_Serial(kStates * n, ctx));
  if (!y || !abs_tol) throw core::RunError("BatteryModel: N_VNew_Serial failed");
  sunrealtype* yv = N_VGetArrayPointer(y.get());
  sunrealtype* tol = N_VGetArrayPointer(abs_tol.get());
  for (int i = 0; i < n; ++i) {
    sunrealtype* yi = yv + kStates * i;
    yi[kSoc] = full.soc;
    yi[kV1] = full.v1_v;
    yi[kEout] = full.e_out_j;
    yi[kEloss] = full.e_loss_j;
    sunrealtype* ti = tol + kStates * i;
    ti[kSoc] = kAbsTolSoc;
    ti[kV1] = kAbsTolV1_v;
    ti[kEout] = kAbsTolEnergy_j;
    ti[kEloss] = kAbsTolEnergy_j;
  }

  cvode.reset(CVodeCreate(CV_ADAMS, ctx));
  if (!cvode) throw core::RunError("BatteryModel: CVodeCreate failed");
  void* mem = cvode.get();
  Check(CVodeSetErrHandlerFn(mem, &Impl::OnError, this), "CVodeSetErrHandlerFn");
  Check(CVodeInit(mem, &Impl::Rhs, t_s, y.get()), "CVodeInit");
  Check(CVodeSVtolerances(mem, kRelTol, abs_tol.get()), "CVodeSVtolerances");
  Check(CVodeSetUserData(mem, this), "CVodeSetUserData");
  Check(CVodeSetMaxNumSteps(mem, kMaxStepsPerCall), "CVodeSetMaxNumSteps");
  // Adams needs a nonlinear solver attached: the fixed-point iteration (no Jacobian).
  solver.reset(SUNNonlinSol_FixedPoint(y.get(), kFixedPointAcceleration, ctx));
  if (!solver) throw core::RunError("BatteryModel: SUNNonlinSol_FixedPoint failed");
  Check(CVodeSetNonlinearSolver(mem, solver.get()), "CVodeSetNonlinearSolver");
  Check(CVodeRootInit(mem, kRoots * n, &Impl::Roots), "CVodeRootInit");
  std::vector<int> falling(static_cast<std::size_t>(kRoots) * n, -1);  // only crossings from above count
  Check(CVodeSetRootDirection(mem, falling.data()), "CVodeSetRootDirection");
}

void BatteryBank::Impl::Check(int flag, const char* call) const {
  if (flag >= 0) return;
  std::string message = "BatteryModel: ";
  message += call;
  message += " failed with flag ";
  message += std::to_string(flag);
  if (!last_error.empty()) {
    message += ": ";
    message += last_error;
  }
  throw core::RunError(message);
}

void BatteryBank::Impl::OnError(int /*code*/, const char* /*module*/, const char* function,
                                char* msg, void* data) {
  auto* self = static_cast<Impl*>(data);
  self->last_error = function != nullptr ? function : "";
  self->last_error += ": ";
  self->last_error += msg != nullptr ? msg : "";
}

Operating BatteryBank::Impl::Evaluate(const Load& l, double soc, double v1_v) const {
  const double r0 = params.r0_ohm;
  Operating op{};
  op.a_v = OpenCircuitVoltage_v(params, soc) - v1_v;
  if (l.kind == LoadKind::kCurrent) {
    op.current_a = l.value;
    op.discriminant = 1.0;
  } else {
    const double p = l.value;
    op.discriminant = op.a_v * op.a_v - 4.0 * r0 * p;
    if (p == 0.0 || op.a_v <= 0.0) {
      // No load, or outside the physical region (only trial states past an event get here).
      op.current_a = 0.0;
    } else if (op.discriminant <= 0.0) {
      // Past the maximum-power point: hold its current a / (2 R0), continuous at the root.
      op.current_a = op.a_v / (2.0 * r0);
    } else {
      op.current_a = 2.0 * p / (op.a_v + std::sqrt(op.discriminant));
    }
  }
  op.terminal_voltage_v = op.a_v - r0 * op.current_a;
  return op;
}

int BatteryBank::Impl::Rhs(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* self = static_cast<const Impl*>(user_data);
  const BatteryParams& p = self->params;
  const bool has_rc = p.r1_ohm > 0.0;
  const sunrealtype* x = N_VGetArrayPointer(y);
  sunrealtype* dx = N_VGetArrayPointer(ydot);
  for (int b = 0; b < self->n; ++b) {
    const sunrealtype* xb = x + kStates * b;
    sunrealtype* db = dx + kStates * b;
    if (self->states[b].empty) {  // frozen at its event
      db[kSoc] = db[kV1] = db[kEout] = db[kEloss] = 0.0;
      continue;
    }
    const Operating op = self->Evaluate(self->loads[b], xb[kSoc], xb[kV1]);
    const double i = op.current_a;
    const double v1 = xb[kV1];
    db[kSoc] = -i / (kSecondsPerHour * p.capacity_ah);
    db[kV1] = has_rc ? (i - v1 / p.r1_ohm) / p.c1_f : 0.0;
    db[kEout] = op.terminal_voltage_v * i;
    db[kEloss] = p.r0_ohm * i * i + (has_rc ? v1 * v1 / p.r1_ohm : 0.0);
  }
  return 0;
}

int BatteryBank::Impl::Roots(sunrealtype /*t*/, N_Vector y, sunrealtype* gout, void* user_data) {
  const auto* self = static_cast<const Impl*>(user_data);
  const sunrealtype* x = N_VGetArrayPointer(y);
  for (int b = 0; b < self->n; ++b) {
    sunrealtype* g = gout + kRoots * b;
    if (self->states[b].empty) {  // no more events
      g[0] = g[1] = g[2] = 1.0;
      continue;
    }
    const sunrealtype* xb = x + kStates * b;
    const Operating op = self->Evaluate(self->loads[b], xb[kSoc], xb[kV1]);
    g[0] = xb[kSoc] - self->params.soc_floor;
    g[1] = op.terminal_voltage_v - self->cutoff_v;
    g[2] = op.discriminant;
  }
  return 0;
}

void BatteryBank::Impl::Restart(double t) {
  void* mem = cvode.get();
  long steps = 0;
  Check(CVodeGetNumSteps(mem, &steps), "CVodeGetNumSteps");
  steps_before_reinit += steps;
  Check(CVodeReInit(mem, t, y.get()), "CVodeReInit");
  history_valid = true;
}

void BatteryBank::Impl::ReadState(int i, double t) {
  const sunrealtype* x = N_VGetArrayPointer(y.get()) + kStates * i;
  BatteryState& s = states[i];
  s.t_s = t;
  s.soc = x[kSoc];
  s.v1_v = x[kV1];
  s.e_out_j = x[kEout];
  s.e_loss_j = x[kEloss];
  const Operating end = Evaluate(loads[i], s.soc, s.v1_v);
  s.current_a = end.current_a;
  s.terminal_voltage_v = end.terminal_voltage_v;
}

const std::vector<BatteryStepResult>& BatteryBank::Impl::Run(LoadKind kind, std::span<const double> values,
                                                             double dt_s) {
  results.assign(n, BatteryStepResult{});
  // Nothing to do for an interval below CVODE's time resolution at t_s (it would refuse it;
  // the energy skipped is below P x 1e-15 t_s).
  const double resolvable_s = kMinIntervalUlps * std::numeric_limits<double>::epsilon() *
                              std::max(1.0, std::abs(t_s));
  if (dt_s <= resolvable_s) return results;

  const bool any_live = TakeLoads(kind, values);
  const double t_start = t_s;
  const double t_end = t_start + dt_s;
  if (!any_live) {
    t_s = t_end;
    return results;
  }

  void* mem = cvode.get();
  std::vector<double> e_out_before(n);
  for (int i = 0; i < n; ++i) e_out_before[i] = states[i].e_out_j;
  if (!history_valid) Restart(t_start);
  sunrealtype t = t_start;
  while (true) {
    // Set the stop time every time: 6.4 has no CVodeClearStopTime, and whether a reached
    // stop time stays set differs between SUNDIALS versions.
    Check(CVodeSetStopTime(mem, t_end), "CVodeSetStopTime");
    int flag = CV_SUCCESS;
    do {
      flag = CVode(mem, t_end, y.get(), &t, CV_NORMAL);
    } while (flag == CV_TOO_MUCH_WORK);
    Check(flag, "CVode");
    if (flag != CV_ROOT_RETURN) break;
    if (!FreezeAtRoots(t, t_start, e_out_before) || t >= t_end) break;
    Restart(t);  // the frozen batteries' right-hand sides jumped to zero
  }
  for (int i = 0; i < n; ++i) {
    if (states[i].empty) continue;
    ReadState(i, t);
    results[i].delivered_j = states[i].e_out_j - e_out_before[i];
    results[i].active_s = t - t_start;
  }
  t_s = t_end;
  return results;
}

bool BatteryBank::Impl::TakeLoads(LoadKind kind, std::span<const double> values) {
  // The new loads; an event that already holds under its load ends a battery's discharge at
  // the interval start (root finding only sees crossings inside the interval).
  bool any_live = false;
  for (int i = 0; i < n; ++i) {
    BatteryState& s = states[i];
    if (s.empty) continue;
    const Load l{kind, values[i]};
    if (!(l == loads[i])) history_valid = false;  // the right-hand side jumps here
    loads[i] = l;
    const Operating start = Evaluate(l, s.soc, s.v1_v);
    BatteryEmptyCause at_start = BatteryEmptyCause::kNone;
    if (s.soc <= params.soc_floor) {
      at_start = BatteryEmptyCause::kSocFloor;
    } else if (start.discriminant <= 0.0) {
      at_start = BatteryEmptyCause::kPowerUndeliverable;
    } else if (start.terminal_voltage_v <= cutoff_v) {
      at_start = BatteryEmptyCause::kCutOffVoltage;
    }
    if (at_start != BatteryEmptyCause::kNone) {
      s.current_a = start.current_a;
      s.terminal_voltage_v = start.terminal_voltage_v;
      s.empty = true;
      s.empty_cause = at_start;
      results[i].became_empty = true;
      results[i].cause = at_start;
      history_valid = false;
      continue;
    }
    any_live = true;
  }
  return any_live;
}

bool BatteryBank::Impl::FreezeAtRoots(double t, double t_start, const std::vector<double>& e_out_before) {
  // Some batteries reached an event at t: freeze them there.
  std::vector<int> found(static_cast<std::size_t>(kRoots) * n, 0);
  Check(CVodeGetRootInfo(cvode.get(), found.data()), "CVodeGetRootInfo");
  bool still_live = false;
  for (int i = 0; i < n; ++i) {
    BatteryState& s = states[i];
    if (s.empty) continue;
    const int* f = found.data() + kRoots * i;
    if (f[0] == 0 && f[1] == 0 && f[2] == 0) {
      still_live = true;
      continue;
    }
    const BatteryEmptyCause cause = f[0] != 0   ? BatteryEmptyCause::kSocFloor
                                    : f[1] != 0 ? BatteryEmptyCause::kCutOffVoltage
                                                : BatteryEmptyCause::kPowerUndeliverable;
    ReadState(i, t);
    // The root lies within CVODE's root tolerance: put SoC exactly on the floor.
    if (cause == BatteryEmptyCause::kSocFloor) {
      s.soc = params.soc_floor;
      N_VGetArrayPointer(y.get())[kStates * i + kSoc] = s.soc;
    }
    s.empty = true;
    s.empty_cause = cause;
    results[i].became_empty = true;
    results[i].cause = cause;
    results[i].delivered_j = s.e_out_j - e_out_before[i];
    results[i].active_s = t - t_start;
  }
  return still_live;
}

BatteryBank::BatteryBank(const BatteryParams& params, int count)
    : impl_(std::make_unique<Impl>(params, count)) {}
BatteryBank::~BatteryBank() = default;
BatteryBank::BatteryBank(BatteryBank&&) noexcept = default;
BatteryBank& BatteryBank::operator=(BatteryBank&&) noexcept = default;

namespace {
void CheckInterval(const char* what, std::span<const double> values, int n, double dt_s) {
  if (values.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument(std::string("BatteryModel: ") + what + " has " + std::to_string(values.size()) +
                                " values for " + std::to_string(n) + " batteries");
  }
  for (double value : values) {
    if (!std::isfinite(value) || value < 0.0)
      throw std::invalid_argument(std::string("BatteryModel: ") + what + " must be finite and >= 0, got " +
                                  core::FormatNumber(value));
  }
  if (!std::isfinite(dt_s) || dt_s < 0.0)
    throw std::invalid_argument("BatteryModel: dt_s must be finite and >= 0, got " + core::FormatNumber(dt_s));
}
}  // namespace

const std::vector<BatteryStepResult>& BatteryBank::Advance(std::span<const double> power_w, double dt_s) {
  CheckInterval("power_w", power_w, impl_->n, dt_s);
  return impl_->Run(LoadKind::kPower, power_w, dt_s);
}

const std::vector<BatteryStepResult>& BatteryBank::AdvanceAtCurrent(std::span<const double> current_a,
                                                                    double dt_s) {
  CheckInterval("current_a", current_a, impl_->n, dt_s);
  return impl_->Run(LoadKind::kCurrent, current_a, dt_s);
}

int BatteryBank::size() const { return impl_->n; }
const BatteryParams& BatteryBank::params() const { return impl_->params; }

const BatteryState& BatteryBank::state(int i) const {
  if (i < 0 || i >= impl_->n) {
    throw std::out_of_range("BatteryBank: no battery " + std::to_string(i) + " of " + std::to_string(impl_->n));
  }
  return impl_->states[i];
}

long BatteryBank::solver_steps() const {
  long steps = 0;
  impl_->Check(CVodeGetNumSteps(impl_->cvode.get(), &steps), "CVodeGetNumSteps");
  return impl_->steps_before_reinit + steps;
}

}  // namespace firetrack::energy
