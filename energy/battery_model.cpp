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
constexpr double kAbsTolV1_V = 1e-11;       // [V]
constexpr double kAbsTolEnergy_J = 1e-7;    // E_out and E_loss [J]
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
  double a_V;           // OCV - V1 [V]
  double current_A;     // pack current [A]
  double terminal_V;    // a - R0 I [V]
  double discriminant;  // a^2 - 4 R0 P [V^2] (power load; +1 for a current load)
};

}  // namespace

struct BatteryModel::Impl {
  explicit Impl(const BatteryParams& p);

  StepResult Run(const Load& load, double dt_s);
  Operating Evaluate(const Load& load, double soc, double v1_V) const;
  void Check(int flag, const char* call) const;

  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data);
  static int Roots(sunrealtype t, N_Vector y, sunrealtype* gout, void* user_data);
  static void OnError(int code, const char* module, const char* function, char* msg, void* data);

  BatteryParams params;
  BatteryState state;
  double cutoff_V;             // pack cut-off voltage [V]
  Load load;                   // load of the interval being integrated (read by Rhs, Roots)
  bool history_valid = false;  // CVODE holds a history made under `load`
  long steps_before_reinit = 0;  // CVODE steps of the histories before the current one
  std::string last_error;      // CVODE's last message (it prints nothing itself)

  ContextPtr context;
  VectorPtr y;
  VectorPtr abs_tol;
  SolverPtr solver;
  CvodePtr cvode;
};

BatteryModel::Impl::Impl(const BatteryParams& p) : params(p) {
  ValidateBatteryParams(params);
  cutoff_V = params.series_cells * params.cutoff_cell_V;
  state.soc = params.initial_soc;
  state.terminal_V = OpenCircuitVoltage_V(params, state.soc);

  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0 || ctx == nullptr)
    throw core::RunError("BatteryModel: SUNContext_Create failed");
  context.reset(ctx);
  y.reset(N_VNew_Serial(kStates, ctx));
  abs_tol.reset(N_VNew_Serial(kStates, ctx));
  if (!y || !abs_tol) throw core::RunError("BatteryModel: N_VNew_Serial failed");
  sunrealtype* yv = N_VGetArrayPointer(y.get());
  yv[kSoc] = state.soc;
  yv[kV1] = state.v1_V;
  yv[kEout] = state.e_out_J;
  yv[kEloss] = state.e_loss_J;
  sunrealtype* tol = N_VGetArrayPointer(abs_tol.get());
  tol[kSoc] = kAbsTolSoc;
  tol[kV1] = kAbsTolV1_V;
  tol[kEout] = kAbsTolEnergy_J;
  tol[kEloss] = kAbsTolEnergy_J;

  cvode.reset(CVodeCreate(CV_ADAMS, ctx));
  if (!cvode) throw core::RunError("BatteryModel: CVodeCreate failed");
  void* mem = cvode.get();
  Check(CVodeSetErrHandlerFn(mem, &Impl::OnError, this), "CVodeSetErrHandlerFn");
  Check(CVodeInit(mem, &Impl::Rhs, state.t_s, y.get()), "CVodeInit");
  Check(CVodeSVtolerances(mem, kRelTol, abs_tol.get()), "CVodeSVtolerances");
  Check(CVodeSetUserData(mem, this), "CVodeSetUserData");
  Check(CVodeSetMaxNumSteps(mem, kMaxStepsPerCall), "CVodeSetMaxNumSteps");
  // Adams needs a nonlinear solver attached: the fixed-point iteration (no Jacobian).
  solver.reset(SUNNonlinSol_FixedPoint(y.get(), kFixedPointAcceleration, ctx));
  if (!solver) throw core::RunError("BatteryModel: SUNNonlinSol_FixedPoint failed");
  Check(CVodeSetNonlinearSolver(mem, solver.get()), "CVodeSetNonlinearSolver");
  Check(CVodeRootInit(mem, kRoots, &Impl::Roots), "CVodeRootInit");
  std::array<int, kRoots> falling{-1, -1, -1};  // only crossings from above count
  Check(CVodeSetRootDirection(mem, falling.data()), "CVodeSetRootDirection");
}

void BatteryModel::Impl::Check(int flag, const char* call) const {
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

void BatteryModel::Impl::OnError(int /*code*/, const char* /*module*/, const char* function,
                                 char* msg, void* data) {
  auto* self = static_cast<Impl*>(data);
  self->last_error = function != nullptr ? function : "";
  self->last_error += ": ";
  self->last_error += msg != nullptr ? msg : "";
}

Operating BatteryModel::Impl::Evaluate(const Load& l, double soc, double v1_V) const {
  const double r0 = params.r0_ohm;
  Operating op{};
  op.a_V = OpenCircuitVoltage_V(params, soc) - v1_V;
  if (l.kind == LoadKind::kCurrent) {
    op.current_A = l.value;
    op.discriminant = 1.0;
  } else {
    const double p = l.value;
    op.discriminant = op.a_V * op.a_V - 4.0 * r0 * p;
    if (p == 0.0 || op.a_V <= 0.0) {
      // No load, or outside the physical region (only trial states past an event get here).
      op.current_A = 0.0;
    } else if (op.discriminant <= 0.0) {
      // Past the maximum-power point: hold its current a / (2 R0), continuous at the root.
      op.current_A = op.a_V / (2.0 * r0);
    } else {
      op.current_A = 2.0 * p / (op.a_V + std::sqrt(op.discriminant));
    }
  }
  op.terminal_V = op.a_V - r0 * op.current_A;
  return op;
}

int BatteryModel::Impl::Rhs(sunrealtype /*t*/, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* self = static_cast<const Impl*>(user_data);
  const BatteryParams& p = self->params;
  const sunrealtype* x = N_VGetArrayPointer(y);
  sunrealtype* dx = N_VGetArrayPointer(ydot);
  const Operating op = self->Evaluate(self->load, x[kSoc], x[kV1]);
  const double i = op.current_A;
  const double v1 = x[kV1];
  const bool has_rc = p.r1_ohm > 0.0;
  dx[kSoc] = -i / (kSecondsPerHour * p.capacity_Ah);
  dx[kV1] = has_rc ? (i - v1 / p.r1_ohm) / p.c1_F : 0.0;
  dx[kEout] = op.terminal_V * i;
  dx[kEloss] = p.r0_ohm * i * i + (has_rc ? v1 * v1 / p.r1_ohm : 0.0);
  return 0;
}

int BatteryModel::Impl::Roots(sunrealtype /*t*/, N_Vector y, sunrealtype* gout, void* user_data) {
  const auto* self = static_cast<const Impl*>(user_data);
  const sunrealtype* x = N_VGetArrayPointer(y);
  const Operating op = self->Evaluate(self->load, x[kSoc], x[kV1]);
  gout[0] = x[kSoc] - self->params.soc_floor;
  gout[1] = op.terminal_V - self->cutoff_V;
  gout[2] = op.discriminant;
  return 0;
}

BatteryModel::StepResult BatteryModel::Impl::Run(const Load& l, double dt_s) {
  StepResult result;
  // Nothing to do when empty, or for an interval below CVODE's time resolution at t_s
  // (it would refuse it; the energy skipped is below P x 1e-15 t_s).
  const double resolvable_s = kMinIntervalUlps * std::numeric_limits<double>::epsilon() *
                              std::max(1.0, std::abs(state.t_s));
  if (state.empty || dt_s <= resolvable_s) return result;

  // An event that already holds under this load ends the discharge at the interval start
  // (root finding only sees crossings inside the interval).
  const Operating start = Evaluate(l, state.soc, state.v1_V);
  BatteryEmptyCause at_start = BatteryEmptyCause::kNone;
  if (state.soc <= params.soc_floor) {
    at_start = BatteryEmptyCause::kSocFloor;
  } else if (start.discriminant <= 0.0) {
    at_start = BatteryEmptyCause::kPowerUndeliverable;
  } else if (start.terminal_V <= cutoff_V) {
    at_start = BatteryEmptyCause::kCutOffVoltage;
  }
  if (at_start != BatteryEmptyCause::kNone) {
    state.current_A = start.current_A;
    state.terminal_V = start.terminal_V;
    state.empty = true;
    state.empty_cause = at_start;
    result.became_empty = true;
    result.cause = at_start;
    return result;
  }

  void* mem = cvode.get();
  // The right-hand side jumps when the load changes: restart the multistep history there.
  if (!history_valid || l != load) {
    load = l;
    long steps = 0;
    Check(CVodeGetNumSteps(mem, &steps), "CVodeGetNumSteps");
    steps_before_reinit += steps;
    Check(CVodeReInit(mem, state.t_s, y.get()), "CVodeReInit");
    history_valid = true;
  }
  const double t_start = state.t_s;
  const double t_end = t_start + dt_s;
  // Set the stop time every interval: 6.4 has no CVodeClearStopTime, and whether a reached
  // stop time stays set differs between SUNDIALS versions.
  Check(CVodeSetStopTime(mem, t_end), "CVodeSetStopTime");
  sunrealtype t = t_start;
  int flag = CV_SUCCESS;
  do {
    flag = CVode(mem, t_end, y.get(), &t, CV_NORMAL);
  } while (flag == CV_TOO_MUCH_WORK);
  Check(flag, "CVode");

  const sunrealtype* x = N_VGetArrayPointer(y.get());
  const double e_out_before = state.e_out_J;
  state.t_s = t;
  state.soc = x[kSoc];
  state.v1_V = x[kV1];
  state.e_out_J = x[kEout];
  state.e_loss_J = x[kEloss];
  const Operating end = Evaluate(l, state.soc, state.v1_V);
  state.current_A = end.current_A;
  state.terminal_V = end.terminal_V;
  result.delivered_J = state.e_out_J - e_out_before;
  result.active_s = t - t_start;

  if (flag == CV_ROOT_RETURN) {
    std::array<int, kRoots> found{};
    Check(CVodeGetRootInfo(mem, found.data()), "CVodeGetRootInfo");
    const BatteryEmptyCause cause = found[0] != 0   ? BatteryEmptyCause::kSocFloor
                                    : found[1] != 0 ? BatteryEmptyCause::kCutOffVoltage
                                                    : BatteryEmptyCause::kPowerUndeliverable;
    // The root lies within CVODE's root tolerance: put SoC exactly on the floor.
    if (cause == BatteryEmptyCause::kSocFloor) state.soc = params.soc_floor;
    state.empty = true;
    state.empty_cause = cause;
    result.became_empty = true;
    result.cause = cause;
  }
  return result;
}

BatteryModel::BatteryModel(const BatteryParams& params) : impl_(std::make_unique<Impl>(params)) {}
BatteryModel::~BatteryModel() = default;
BatteryModel::BatteryModel(BatteryModel&&) noexcept = default;
BatteryModel& BatteryModel::operator=(BatteryModel&&) noexcept = default;

namespace {
void CheckInterval(const char* what, double value, double dt_s) {
  if (!std::isfinite(value) || value < 0.0)
    throw std::invalid_argument(std::string("BatteryModel: ") + what + " must be finite and >= 0, got " +
                                std::to_string(value));
  if (!std::isfinite(dt_s) || dt_s < 0.0)
    throw std::invalid_argument("BatteryModel: dt_s must be finite and >= 0, got " +
                                std::to_string(dt_s));
}
}  // namespace

BatteryModel::StepResult BatteryModel::Advance(double power_W, double dt_s) {
  CheckInterval("power_W", power_W, dt_s);
  return impl_->Run(Load{LoadKind::kPower, power_W}, dt_s);
}

BatteryModel::StepResult BatteryModel::AdvanceAtCurrent(double current_A, double dt_s) {
  CheckInterval("current_A", current_A, dt_s);
  return impl_->Run(Load{LoadKind::kCurrent, current_A}, dt_s);
}

const BatteryParams& BatteryModel::params() const { return impl_->params; }
const BatteryState& BatteryModel::state() const { return impl_->state; }

long BatteryModel::solver_steps() const {
  long steps = 0;
  impl_->Check(CVodeGetNumSteps(impl_->cvode.get(), &steps), "CVodeGetNumSteps");
  return impl_->steps_before_reinit + steps;
}

}  // namespace firetrack::energy
