#include "energy/battery_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "energy/battery_params.hpp"

namespace firetrack::energy {
namespace {

constexpr double kSecondsPerHour = 3600.0;  // [s/h]

// A pack whose cell OCV is `cell_v` at every SoC, with no RC pair.
BatteryParams FlatPack(double cell_v, double r0_ohm) {
  BatteryParams p;
  p.capacity_ah = 2.0;
  p.r0_ohm = r0_ohm;
  p.r1_ohm = 0.0;
  p.ocv_curve = {{0.0, cell_v}, {1.0, cell_v}};
  p.soc_floor = 0.2;
  p.cutoff_cell_v = 1.0;
  return p;
}

// A pack whose cell OCV rises linearly from 3.0 V (SoC 0) to 4.2 V (SoC 1), no RC pair.
constexpr double kLinearOcv0_v = 3.0;     // cell OCV at SoC 0 [V]
constexpr double kLinearOcvSlope_v = 1.2;  // cell OCV rise from SoC 0 to 1 [V]
BatteryParams LinearPack(double r0_ohm, double cutoff_cell_v) {
  BatteryParams p;
  p.capacity_ah = 2.0;
  p.r0_ohm = r0_ohm;
  p.r1_ohm = 0.0;
  p.ocv_curve = {{0.0, kLinearOcv0_v}, {1.0, kLinearOcv0_v + kLinearOcvSlope_v}};
  p.soc_floor = 0.0;
  p.cutoff_cell_v = cutoff_cell_v;
  return p;
}

// SoC of LinearPack at which the pack OCV is a_v.
double LinearPackSoc(const BatteryParams& p, double a_v) {
  return (a_v / p.series_cells - kLinearOcv0_v) / kLinearOcvSlope_v;
}

// Time LinearPack (full, R1 = 0) takes under constant power P to fall to pack OCV a_end_v.
// With a = OCV(SoC), da/dt = -k I / (3600 Q), k = cells x slope, and
// 1 / I = (a + sqrt(a^2 - c)) / (2 P), c = 4 R0 P, so
// t = 3600 Q / (2 P k) [ (a_1^2 - a_end^2) / 2 + F(a_1) - F(a_end) ],
// F(a) = (a sqrt(a^2 - c) - c ln(a + sqrt(a^2 - c))) / 2.
double LinearPackTimeToOcv_s(const BatteryParams& p, double power_w, double a_end_v) {
  const double k = p.series_cells * kLinearOcvSlope_v;
  const double c = 4.0 * p.r0_ohm * power_w;
  const auto f = [c](double a) {
    const double root = std::sqrt(std::max(0.0, a * a - c));
    return 0.5 * (a * root - c * std::log(a + root));
  };
  const double a_1 = OpenCircuitVoltage_v(p, 1.0);
  return kSecondsPerHour * p.capacity_ah / (2.0 * power_w * k) *
         (0.5 * (a_1 * a_1 - a_end_v * a_end_v) + f(a_1) - f(a_end_v));
}

// Advances `battery` in 1 s steps at `power_w` until it is empty (at most 1000 steps):
// the time it delivered and the last step's result.
std::pair<double, BatteryModel::StepResult> DischargeUntilEmpty(BatteryModel& battery, double power_w) {
  double elapsed_s = 0.0;
  BatteryModel::StepResult last;
  for (int k = 0; k < 1000 && !battery.empty(); ++k) {
    last = battery.Advance(power_w, 1.0);
    elapsed_s += last.active_s;
  }
  return {elapsed_s, last};
}

// A varying, deterministic power profile around 200 W [W].
double ProfilePower_w(int step) {
  return 200.0 + 80.0 * std::sin(step / 37.0) + ((step % 17) < 3 ? 150.0 : 0.0);
}

// Steps `battery` through the profile until it is empty or `steps` have passed; returns the
// power requested times the time it was delivered [J].
double RunProfile(BatteryModel& battery, int first_step, int steps) {
  double requested_j = 0.0;
  for (int k = first_step; k < first_step + steps && !battery.empty(); ++k) {
    const double p = ProfilePower_w(k);
    requested_j += p * battery.Advance(p, 1.0).active_s;
  }
  return requested_j;
}

TEST(BatteryParamsTest, DefaultPackStoresOneMegajouleAndItsOcvTableIsMonotonic) {
  const BatteryParams p;
  EXPECT_NO_THROW(ValidateBatteryParams(p));
  EXPECT_NEAR(StoredEnergy_j(p), 1e6, 1e-9 * 1e6);
  for (std::size_t k = 1; k < p.ocv_curve.size(); ++k) {
    EXPECT_GT(p.ocv_curve[k].soc, p.ocv_curve[k - 1].soc) << "point " << k;
    EXPECT_GT(p.ocv_curve[k].cell_v, p.ocv_curve[k - 1].cell_v) << "point " << k;
  }
  // The pack OCV interpolates the cell table linearly and holds its ends outside [0, 1].
  EXPECT_DOUBLE_EQ(OpenCircuitVoltage_v(p, 1.0), 6 * 4.20);
  EXPECT_DOUBLE_EQ(OpenCircuitVoltage_v(p, 0.025), 6 * 0.5 * (3.27 + 3.61));
  EXPECT_DOUBLE_EQ(OpenCircuitVoltage_v(p, -0.1), 6 * 3.27);
  // A partial integral: half of the first segment, a trapezoid from 3.27 V to 3.44 V.
  EXPECT_NEAR(StoredEnergy_j(p, 0.025), 3600.0 * p.capacity_ah * 6 * 0.025 * 0.5 * (3.27 + 3.44),
              1e-9);
}

TEST(BatteryParamsTest, ValidationNamesTheFieldOutOfRange) {
  BatteryParams p;
  p.c1_f = 0.0;
  EXPECT_THROW(ValidateBatteryParams(p), std::invalid_argument);
  p = BatteryParams{};
  p.ocv_curve[3].cell_v = 3.0;  // falls below the point before it
  EXPECT_THROW(ValidateBatteryParams(p), std::invalid_argument);
  p = BatteryParams{};
  p.soc_floor = 1.0;
  EXPECT_THROW(BatteryModel{p}, std::invalid_argument);
  try {
    p = BatteryParams{};
    p.cutoff_cell_v = -1.0;
    ValidateBatteryParams(p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cutoff_cell_v"), std::string::npos) << e.what();
  }
}

TEST(BatteryModelTest, RejectsNegativeOrNonFiniteInputs) {
  BatteryModel battery{BatteryParams{}};
  EXPECT_THROW(battery.Advance(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(battery.Advance(100.0, -1.0), std::invalid_argument);
  EXPECT_THROW(battery.Advance(std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(battery.AdvanceAtCurrent(-1.0, 1.0), std::invalid_argument);
  EXPECT_EQ(battery.state().t_s, 0.0);
}

TEST(BatteryModelTest, AnIntervalTooShortToResolveDeliversNothing) {
  BatteryModel battery{BatteryParams{}};
  battery.Advance(100.0, 1000.0);
  const double e_j = battery.energy_delivered_j();
  for (const double dt_s : {0.0, 1e-14}) {  // 1e-14 s < 8 eps x 1000 s
    const auto r = battery.Advance(300.0, dt_s);
    EXPECT_EQ(r.delivered_j, 0.0);
    EXPECT_EQ(r.active_s, 0.0);
  }
  EXPECT_EQ(battery.energy_delivered_j(), e_j);
  EXPECT_EQ(battery.state().t_s, 1000.0);
  // A short interval it can resolve delivers P dt.
  const auto r = battery.Advance(300.0, 1e-6);
  EXPECT_NEAR(r.delivered_j, 300.0 * 1e-6, 1e-12);
}

// Constant current I from V1 = 0: V1(t) = I R1 (1 - exp(-t / tau)), SoC(t) = 1 - I t / (3600 Q),
// and E_out(t) = [E(1) - E(SoC(t))] - R0 I^2 t - I^2 R1 (t - tau (1 - exp(-t / tau))), with
// E(s) = StoredEnergy_j(params, s). 400 s at 20 A crosses three kinks of the OCV table.
TEST(BatteryModelTest, ConstantCurrentDischargeFollowsTheClosedForm) {
  const BatteryParams p;
  const double i = 20.0;                   // [A]
  const double tau = p.r1_ohm * p.c1_f;    // [s]
  const double charge_c = kSecondsPerHour * p.capacity_ah;
  BatteryModel battery{p};
  double worst_soc = 0.0, worst_v1 = 0.0, worst_e = 0.0;
  for (int k = 1; k <= 400; ++k) {
    const auto r = battery.AdvanceAtCurrent(i, 1.0);
    ASSERT_FALSE(r.became_empty);
    ASSERT_EQ(r.active_s, 1.0);
    const double t = k;
    const double soc = 1.0 - i * t / charge_c;
    const double v1 = i * p.r1_ohm * (1.0 - std::exp(-t / tau));
    const double e_out = StoredEnergy_j(p) - StoredEnergy_j(p, soc) - p.r0_ohm * i * i * t -
                         i * i * p.r1_ohm * (t - tau * (1.0 - std::exp(-t / tau)));
    worst_soc = std::max(worst_soc, std::abs(battery.soc() - soc));
    worst_v1 = std::max(worst_v1, std::abs(battery.state().v1_v - v1));
    worst_e = std::max(worst_e, std::abs(battery.energy_delivered_j() - e_out) / e_out);
  }
  EXPECT_EQ(battery.state().t_s, 400.0);
  EXPECT_EQ(battery.current_a(), i);
  // Measured: 2e-14, 4e-12 V and 9e-10 (E_out takes ~1e-4 J at each kink of the table).
  EXPECT_LT(worst_soc, 1e-12);  // SoC, absolute
  EXPECT_LT(worst_v1, 1e-10);   // [V], absolute; V1 reaches 0.24 V x 0.9999
  EXPECT_LT(worst_e, 1e-8);     // E_out, relative
  // The terminal voltage is the OCV less both drops.
  EXPECT_NEAR(battery.TerminalVoltage_v(),
              OpenCircuitVoltage_v(p, battery.soc()) - battery.state().v1_v - p.r0_ohm * i, 1e-12);
}

// E_out + E_loss + C1 V1^2 / 2 = E(1) - E(SoC) over a whole varying-power discharge of the
// default 1 MJ pack (about 4330 intervals of 1 s, ending at the SoC floor).
TEST(BatteryModelTest, DeliveredEnergyPlusLossesEqualsTheDropInStoredEnergy) {
  const BatteryParams p;
  BatteryModel battery{p};
  const auto balance_error = [&] {
    const BatteryState& s = battery.state();
    const double drop_j = StoredEnergy_j(p) - StoredEnergy_j(p, s.soc);
    const double sinks_j = s.e_out_j + s.e_loss_j + 0.5 * p.c1_f * s.v1_v * s.v1_v;
    return std::abs(sinks_j - drop_j) / drop_j;
  };
  double requested_j = 0.0;
  for (int chunk = 0; chunk < 10 && !battery.empty(); ++chunk) {
    requested_j += RunProfile(battery, chunk * 600, 600);
    EXPECT_LT(balance_error(), 1e-6) << "after " << battery.state().t_s << " s";
  }
  ASSERT_TRUE(battery.empty());
  EXPECT_EQ(battery.state().empty_cause, BatteryEmptyCause::kSocFloor);
  EXPECT_EQ(battery.soc(), p.soc_floor);  // put exactly on the floor at the event
  // The load got what it asked for until the event: E_out = sum of P x active time.
  EXPECT_NEAR(battery.energy_delivered_j(), requested_j, 1e-9 * requested_j);
  // Losses are small but not negligible: between 0.5 % and 3 % of the 1 MJ.
  EXPECT_GT(battery.losses_j(), 5e3);
  EXPECT_LT(battery.losses_j(), 3e4);
}

// Flat OCV V, no RC pair: the current is constant, I = 2 P / (V + sqrt(V^2 - 4 R0 P)) (P / V
// for R0 = 0), and the floor is reached at t = (SoC0 - floor) 3600 Q / I.
TEST(BatteryModelTest, SocFloorEventFiresWhenTheClosedFormPredicts) {
  for (const double r0 : {0.0, 0.05}) {
    const BatteryParams p = FlatPack(3.7, r0);
    const double power_w = 200.0;
    const double v = OpenCircuitVoltage_v(p, 0.5);
    const double i = 2.0 * power_w / (v + std::sqrt(v * v - 4.0 * r0 * power_w));
    const double t_empty = (p.initial_soc - p.soc_floor) * kSecondsPerHour * p.capacity_ah / i;
    BatteryModel battery{p};
    double elapsed_s = 0.0;
    BatteryModel::StepResult last;
    for (int k = 0; k < 10000 && !battery.empty(); ++k) {
      last = battery.Advance(power_w, 1.0);
      elapsed_s += last.active_s;
    }
    ASSERT_TRUE(last.became_empty) << "R0 " << r0;
    EXPECT_EQ(last.cause, BatteryEmptyCause::kSocFloor);
    EXPECT_GT(last.active_s, 0.0);
    EXPECT_LT(last.active_s, 1.0);
    EXPECT_NEAR(elapsed_s, t_empty, 1e-6 * t_empty) << "R0 " << r0;
    EXPECT_NEAR(battery.energy_delivered_j(), power_w * t_empty, 1e-6 * power_w * t_empty);
    EXPECT_NEAR(battery.losses_j(), r0 * i * i * t_empty, 1e-6 * power_w * t_empty);
  }
}

// Linear OCV, R0 = 0.1 ohm, cut-off 3.5 V per cell: V = 21 V is reached when I = P / 21 V and
// a = 21 V + R0 I, at the SoC and time the linear table gives.
TEST(BatteryModelTest, CutOffVoltageEventFiresAndStopsDelivery) {
  const BatteryParams p = LinearPack(0.1, 3.5);
  const double power_w = 400.0;
  const double cutoff_v = p.series_cells * p.cutoff_cell_v;
  const double a_event_v = cutoff_v + p.r0_ohm * power_w / cutoff_v;
  const double t_event = LinearPackTimeToOcv_s(p, power_w, a_event_v);
  BatteryModel battery{p};
  const auto [elapsed_s, last] = DischargeUntilEmpty(battery, power_w);
  ASSERT_TRUE(last.became_empty);
  EXPECT_EQ(last.cause, BatteryEmptyCause::kCutOffVoltage);
  EXPECT_NEAR(elapsed_s, t_event, 1e-6 * t_event);
  EXPECT_NEAR(battery.TerminalVoltage_v(), cutoff_v, 1e-6);
  EXPECT_NEAR(battery.soc(), LinearPackSoc(p, a_event_v), 1e-8);
  EXPECT_NEAR(last.delivered_j, power_w * last.active_s, 1e-6);
  // Empty for good: nothing more is delivered, the state stays where it was.
  const BatteryState frozen = battery.state();
  const auto after = battery.Advance(10.0, 1.0);
  EXPECT_EQ(after.delivered_j, 0.0);
  EXPECT_EQ(after.active_s, 0.0);
  EXPECT_FALSE(after.became_empty);
  EXPECT_EQ(battery.state().t_s, frozen.t_s);
  EXPECT_EQ(battery.energy_delivered_j(), frozen.e_out_j);
  EXPECT_EQ(battery.soc(), frozen.soc);
}

// Linear OCV, R0 = 0.5 ohm, a low cut-off: the pack's maximum power a^2 / (4 R0) falls to
// P = 250 W at a = sqrt(4 R0 P) (where V = a / 2 = 11.2 V is still above the 6 V cut-off).
TEST(BatteryModelTest, UndeliverablePowerEventFiresAndStopsDelivery) {
  const BatteryParams p = LinearPack(0.5, 1.0);
  const double power_w = 250.0;
  const double a_event_v = std::sqrt(4.0 * p.r0_ohm * power_w);
  const double t_event = LinearPackTimeToOcv_s(p, power_w, a_event_v);
  BatteryModel battery{p};
  const auto [elapsed_s, last] = DischargeUntilEmpty(battery, power_w);
  ASSERT_TRUE(last.became_empty);
  EXPECT_EQ(last.cause, BatteryEmptyCause::kPowerUndeliverable);
  EXPECT_NEAR(elapsed_s, t_event, 1e-6 * t_event);
  EXPECT_NEAR(battery.soc(), LinearPackSoc(p, a_event_v), 1e-8);
  EXPECT_NEAR(battery.TerminalVoltage_v(), 0.5 * a_event_v, 1e-3);  // sqrt-sensitive at the root
  EXPECT_EQ(battery.Advance(1.0, 1.0).delivered_j, 0.0);
  EXPECT_EQ(battery.state().empty_cause, BatteryEmptyCause::kPowerUndeliverable);
}

TEST(BatteryModelTest, PowerAboveTheMaximumAtTheStartEmptiesTheBatteryAtOnce) {
  const BatteryParams p = LinearPack(0.5, 1.0);
  const double a_v = OpenCircuitVoltage_v(p, 1.0);
  BatteryModel battery{p};
  const auto r = battery.Advance(1.01 * a_v * a_v / (4.0 * p.r0_ohm), 1.0);
  EXPECT_TRUE(r.became_empty);
  EXPECT_EQ(r.cause, BatteryEmptyCause::kPowerUndeliverable);
  EXPECT_EQ(r.active_s, 0.0);
  EXPECT_EQ(r.delivered_j, 0.0);
  EXPECT_EQ(battery.soc(), 1.0);
}

TEST(BatteryModelTest, SameInputsGiveTheSameBitsEvenAfterAMove) {
  const auto bits = [](const BatteryState& s) {
    return std::vector<std::uint64_t>{std::bit_cast<std::uint64_t>(s.t_s),
                                      std::bit_cast<std::uint64_t>(s.soc),
                                      std::bit_cast<std::uint64_t>(s.v1_v),
                                      std::bit_cast<std::uint64_t>(s.e_out_j),
                                      std::bit_cast<std::uint64_t>(s.e_loss_j),
                                      std::bit_cast<std::uint64_t>(s.current_a),
                                      std::bit_cast<std::uint64_t>(s.terminal_voltage_v)};
  };
  BatteryModel a{BatteryParams{}};
  BatteryModel b{BatteryParams{}};
  RunProfile(a, 0, 1500);
  RunProfile(b, 0, 700);
  BatteryModel moved = std::move(b);
  RunProfile(moved, 700, 800);
  EXPECT_EQ(bits(a.state()), bits(moved.state()));
  EXPECT_EQ(a.solver_steps(), moved.solver_steps());
  EXPECT_GT(a.energy_delivered_j(), 0.0);
}

// A bank of three default packs under different, varying loads matches three single
// batteries to 1e-7 relative (CVODE's norm spans the bank, so the last digits may differ).
TEST(BatteryBankTest, EachBatteryOfABankMatchesASingleBatteryUnderItsOwnLoad) {
  const BatteryParams p;
  BatteryBank bank(p, 3);
  std::vector<BatteryModel> singles;
  for (int i = 0; i < 3; ++i) singles.emplace_back(p);
  std::vector<double> power(3);
  for (int k = 0; k < 300; ++k) {
    for (int i = 0; i < 3; ++i) power[i] = 100.0 + 60.0 * i + 20.0 * std::sin(0.3 * k + i);
    const std::vector<BatteryStepResult>& r = bank.Advance(power, 1.0);
    for (int i = 0; i < 3; ++i) {
      const BatteryStepResult s = singles[i].Advance(power[i], 1.0);
      EXPECT_NEAR(r[i].delivered_j, s.delivered_j, 1e-7 * s.delivered_j);
    }
  }
  for (int i = 0; i < 3; ++i) {
    const BatteryState& b = bank.state(i);
    const BatteryState& s = singles[i].state();
    EXPECT_NEAR(b.soc, s.soc, 1e-9);
    EXPECT_NEAR(b.v1_v, s.v1_v, 1e-7 * s.v1_v);
    EXPECT_NEAR(b.e_out_j, s.e_out_j, 1e-9 * s.e_out_j);
    EXPECT_NEAR(b.e_loss_j, s.e_loss_j, 1e-7 * s.e_loss_j);
    EXPECT_NEAR(b.terminal_voltage_v, s.terminal_voltage_v, 1e-9 * s.terminal_voltage_v);
  }
}

// One battery of a bank reaching its event mid-interval stops there, at the closed-form
// time; the others go on to the end of the interval and keep delivering afterwards.
TEST(BatteryBankTest, OneBatteryGoingEmptyStopsAloneAtItsEventTime) {
  const BatteryParams p = LinearPack(0.1, 3.5);
  const double heavy_w = 400.0, light_w = 40.0;
  const double cutoff_v = p.series_cells * p.cutoff_cell_v;
  const double t_event = LinearPackTimeToOcv_s(p, heavy_w, cutoff_v + p.r0_ohm * heavy_w / cutoff_v);
  BatteryBank bank(p, 3);
  const std::vector<double> power{light_w, heavy_w, light_w};
  double heavy_active_s = 0.0;
  int steps = 0;
  for (; steps < 1000 && !bank.state(1).empty; ++steps) {
    const std::vector<BatteryStepResult>& r = bank.Advance(power, 1.0);
    heavy_active_s += r[1].active_s;
    EXPECT_EQ(r[0].active_s, 1.0);
    EXPECT_EQ(r[2].active_s, 1.0);
    if (r[1].became_empty) {
      EXPECT_EQ(r[1].cause, BatteryEmptyCause::kCutOffVoltage);
    }
  }
  ASSERT_TRUE(bank.state(1).empty);
  EXPECT_NEAR(heavy_active_s, t_event, 1e-6 * t_event);
  EXPECT_NEAR(bank.state(1).terminal_voltage_v, cutoff_v, 1e-6);
  EXPECT_FALSE(bank.state(0).empty);
  EXPECT_FALSE(bank.state(2).empty);
  // The light ones have delivered light_w x the whole time; the empty one nothing more.
  const double frozen_out_j = bank.state(1).e_out_j;
  const std::vector<BatteryStepResult>& after = bank.Advance(power, 1.0);
  EXPECT_EQ(after[1].delivered_j, 0.0);
  EXPECT_EQ(bank.state(1).e_out_j, frozen_out_j);
  EXPECT_NEAR(bank.state(0).e_out_j, light_w * (steps + 1), 1e-6 * light_w * (steps + 1));
  EXPECT_EQ(bank.state(0).e_out_j, bank.state(2).e_out_j);  // the same load, the same bits
}

TEST(BatteryBankTest, RejectsAWrongNumberOfLoadsAndAnEmptyBank) {
  BatteryBank bank(BatteryParams{}, 2);
  const std::vector<double> one{10.0};
  EXPECT_THROW(bank.Advance(one, 1.0), std::invalid_argument);
  EXPECT_THROW(BatteryBank(BatteryParams{}, 0), std::invalid_argument);
  EXPECT_THROW(bank.state(2), std::out_of_range);
}

}  // namespace
}  // namespace firetrack::energy
