#pragma once
// Battery equivalent-circuit model on SUNDIALS CVODE (docs/design.md section 9). CVODE types stay
// in battery_model.cpp.
//
// Circuit: pack OCV(SoC) (series_cells x the cell curve), series resistance R0, one RC pair
// (R1 || C1) with voltage V1, and the load at the terminals. With a = OCV(SoC) - V1 the
// current drawn by a constant-power load P is the smaller root of R0 I^2 - a I + P = 0,
//   I = (a - sqrt(a^2 - 4 R0 P)) / (2 R0) = 2 P / (a + sqrt(a^2 - 4 R0 P))
// (the second form, used here, has no cancellation and gives I = P / a for R0 = 0), and
// the terminal voltage is V = a - R0 I. States and their rates:
//   dSoC/dt   = -I / (3600 Q)
//   dV1/dt    = (I - V1 / R1) / C1           (V1 stays 0 without an RC pair, R1 = 0)
//   dE_out/dt = V I = (a - R0 I) I           (= P while P can be delivered)
//   dE_loss/dt = R0 I^2 + V1^2 / R1          (heat in R0 and R1)
// Energy balance: OCV I = V I + R0 I^2 + V1^2 / R1 + d/dt (C1 V1^2 / 2), so over any span
// E_out + E_loss + C1 V1^2 / 2 grows by the drop of StoredEnergy_j(params, SoC).
//
// Integration: CVODE, Adams with the fixed-point solver, relative tolerance 1e-10, one
// instance per BatteryBank (one stacked vector for a fleet's batteries, or one battery),
// re-initialised only when a load changes (the right-hand side
// jumps there) and stopped exactly at the end of every interval. Three root functions
// end the discharge: SoC reaching soc_floor, V reaching series_cells x cutoff_cell_v, and
// a^2 - 4 R0 P reaching 0 (the load asks for more than the pack's maximum power
// a^2 / (4 R0)). At such an event, or when one already holds at the start of an interval,
// the battery is empty for good: the state stays as it was at the event and later calls
// deliver nothing. Same inputs give bit-identical results.

#include <memory>
#include <span>
#include <vector>

#include "energy/battery_params.hpp"

namespace firetrack::energy {

/// Why the battery stopped delivering.
enum class BatteryEmptyCause { kNone, kSocFloor, kCutOffVoltage, kPowerUndeliverable };

/// "none", "soc_floor", "cutoff_voltage", "power_undeliverable".
constexpr const char* BatteryEmptyCauseName(BatteryEmptyCause c) {
  switch (c) {
    case BatteryEmptyCause::kSocFloor: return "soc_floor";
    case BatteryEmptyCause::kCutOffVoltage: return "cutoff_voltage";
    case BatteryEmptyCause::kPowerUndeliverable: return "power_undeliverable";
    case BatteryEmptyCause::kNone: break;
  }
  return "none";
}

struct BatteryState {
  double t_s = 0.0;         // time integrated since construction [s]
  double soc = 1.0;         // state of charge [-], in [soc_floor, 1]
  double v1_v = 0.0;        // voltage across the RC pair [V], >= 0 while discharging
  double e_out_j = 0.0;     // energy delivered to the load since construction [J]
  double e_loss_j = 0.0;    // energy turned into heat in R0 and R1 since construction [J]
  double current_a = 0.0;   // pack current at t_s under the last interval's load [A]; 0 at first
  double terminal_voltage_v = 0.0;  // terminal voltage at t_s under that load [V]; the OCV at first
  bool empty = false;       // no more energy: the state is frozen at the event
  BatteryEmptyCause empty_cause = BatteryEmptyCause::kNone;
};

/// What one interval did to one battery.
struct BatteryStepResult {
  double delivered_j = 0.0;   // energy delivered to the load in this interval [J]
  double active_s = 0.0;      // time the battery delivered in it [s]: dt_s, or the event time
  bool became_empty = false;  // the battery went empty in this interval, at active_s
  BatteryEmptyCause cause = BatteryEmptyCause::kNone;  // why, if it did
};

/// `count` batteries of the same parameters integrated together: one CVODE instance over the
/// stacked state vector (DESIGN: "one instance per UAV or one stacked vector"), so that a
/// fleet pays CVODE's per-step and per-restart overhead once, not once per UAV. Each battery
/// has its own load and its own three events; one going empty stops the integration at its
/// event, freezes it, and the others go on to the end of the interval. CVODE's error norm
/// spans the whole vector, so a battery's last digits depend on its neighbours (far below the
/// tolerances above); same inputs still give the same bits.
class BatteryBank {
 public:
  /// `count` >= 1 full batteries. Throws std::invalid_argument on a bad parameter.
  BatteryBank(const BatteryParams& params, int count);
  ~BatteryBank();
  BatteryBank(BatteryBank&&) noexcept;  // a moved-from bank may only be destroyed or assigned
  BatteryBank& operator=(BatteryBank&&) noexcept;
  BatteryBank(const BatteryBank&) = delete;
  BatteryBank& operator=(const BatteryBank&) = delete;

  /// Integrates [t, t + dt_s] with battery i under a constant-power load power_w[i] (one
  /// value per battery, finite and >= 0; dt_s finite and >= 0, else std::invalid_argument);
  /// returns what the interval did to each. A CVODE failure throws core::RunError.
  const std::vector<BatteryStepResult>& Advance(std::span<const double> power_w, double dt_s);
  /// The same with constant-current loads [A] (no power event applies).
  const std::vector<BatteryStepResult>& AdvanceAtCurrent(std::span<const double> current_a, double dt_s);

  int size() const;
  const BatteryParams& params() const;
  const BatteryState& state(int i) const;
  /// Internal CVODE steps taken so far (for cost measurements).
  long solver_steps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One battery: a BatteryBank of one.
class BatteryModel {
 public:
  using StepResult = BatteryStepResult;

  /// A full battery at params.initial_soc with V1 = 0. Throws std::invalid_argument on a
  /// bad parameter (ValidateBatteryParams).
  explicit BatteryModel(const BatteryParams& params) : bank_(params, 1) {}

  /// Integrates [t, t + dt_s] with a constant-power load of power_w (the mean electrical
  /// power over the interval), stopping early at an event. power_w >= 0 and dt_s >= 0,
  /// both finite, else std::invalid_argument; a CVODE failure throws core::RunError.
  StepResult Advance(double power_w, double dt_s) { return bank_.Advance({&power_w, 1}, dt_s)[0]; }
  /// The same with a constant-current load of current_a >= 0 (no power event applies).
  StepResult AdvanceAtCurrent(double current_a, double dt_s) {
    return bank_.AdvanceAtCurrent({&current_a, 1}, dt_s)[0];
  }

  const BatteryParams& params() const { return bank_.params(); }
  const BatteryState& state() const { return bank_.state(0); }
  double soc() const { return state().soc; }
  /// Terminal voltage at the end of the last interval under its load [V].
  double TerminalVoltage_v() const { return state().terminal_voltage_v; }
  double current_a() const { return state().current_a; }
  double energy_delivered_j() const { return state().e_out_j; }
  /// Heat in R0 and R1 so far [J].
  double losses_j() const { return state().e_loss_j; }
  bool empty() const { return state().empty; }
  /// Internal CVODE steps taken so far (for cost measurements).
  long solver_steps() const { return bank_.solver_steps(); }

 private:
  BatteryBank bank_;
};

}  // namespace firetrack::energy
