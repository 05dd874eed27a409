// Cost of physical energy in a rigid-body run (all times are thread CPU times but the
// sampled observer calls of BM_EnergyShareInOneRun, on the steady clock) (issue target: the energy model's share of a
// rigid-body step <= 10 %; a prototype without warm start spent 45 % of the step in the
// power model's Newton solves):
//  - BM_EnergyShareOfRigidBodyRun: train-1 (15 UAVs, hand-tuned gains, first 500 s) under
//    rigid-body dynamics with idealised energy (A) and with physical energy (B), A B B A so
//    that clock and cache drift hit both alike, three rounds. Counters: ns per
//    UAV-physics-step of each, energy_share = (B - A) / B from the summed times with the
//    median, minimum and maximum of the rounds' shares, and the real-time factor with energy
//    on. /0: the rotor
//    power model at the default rigid_body.power_sample_hz (100 Hz, every 4th physics
//    step); /1: at every physics step;
//  - BM_EnergyShareInOneRun: the same share measured inside one physical run: the observer
//    (rotor power model) timed on a sample of its calls, the batteries replayed with the
//    run's loads, over the run's time; /0 and /1 as above. The figure to quote: comparing
//    two runs moves by +-5 % on this VM;
//  - BM_RotorPowerPerUavStep: the rotor power model alone (4 rotors, warm-started Glauert
//    solves) replaying 2 s of the states a real train-1 flight handed the observer;
//  - BM_BatteryPerUavStep: one CVODE battery fed one high-level step (1 s) of a power that
//    varies like a flight's; BM_BatteryBankPerUavStep: 15 of them stacked in one CVODE
//    integration, as a run has them, per UAV;
//  the component counters give the share a second way: (power per physics step + battery per
//  step / physics steps per step) / the /0 run's ns per UAV-physics-step (for the power
//  model at every physics step; quarter its share at the default 100 Hz).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <vector>

#include "bench/thread_cpu_clock.hpp"
#include "core/physics_observer.hpp"
#include "energy/battery_model.hpp"
#include "dynamics/rigid_body_fleet.hpp"
#include "energy/rotor_power.hpp"
#include "fire/fire_history.hpp"
#include "config/config_reader.hpp"
#include "sim/flight_model.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace firetrack;
using Clock = bench::ThreadCpuClock;  // thread CPU time (bench/thread_cpu_clock.hpp)

constexpr int kRunSteps = 500;  // high-level steps of the shortened train-1 [1 s each]
constexpr int kRounds = 3;       // A B B A rounds per measurement (this VM is noisy: report the median too)

sim::Scenario ShortTrain1() {
  sim::Scenario s = config::ReadScenario("train-1");
  s.steps = kRunSteps;
  return s;
}

// Physics steps of one UAV in a run of `s`.
double UavPhysicsSteps(const sim::Scenario& s) { return s.steps * s.dt_s * s.rigid_body.physics_hz; }

// Measured once and shared by the component benchmarks' share counter.
double g_physical_ns_per_uav_step = 0.0;

void BM_EnergyShareOfRigidBodyRun(benchmark::State& state) {
  sim::Scenario s = ShortTrain1();
  // Argument 1: the rotor power model at every physics step instead of the default rate.
  if (state.range(0) == 1) s.rigid_body.power_sample_hz = s.rigid_body.physics_hz;
  const core::Gains gains = config::ReadGains("hand-tuned");
  const sim::Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const sim::FlightModel ideal{sim::Dynamics::kRigidBody, &airframe, sim::EnergyModel::kIdealised};
  const sim::FlightModel physical{sim::Dynamics::kRigidBody, &airframe, sim::EnergyModel::kPhysical};
  const double uav_steps = 2.0 * UavPhysicsSteps(s) * s.fleet.uav_count;  // per A or B of one round
  Clock::duration a{}, b{};
  std::vector<double> shares;
  sim::RunMetrics m;
  for (auto _ : state) {
    for (int round = 0; round < kRounds; ++round) {
      auto t0 = Clock::now();
      sim::Fly(s, gains, history, ideal);
      auto t1 = Clock::now();
      m = sim::Fly(s, gains, history, physical).metrics;
      m = sim::Fly(s, gains, history, physical).metrics;
      auto t2 = Clock::now();
      sim::Fly(s, gains, history, ideal);
      auto t3 = Clock::now();
      const Clock::duration ra = (t1 - t0) + (t3 - t2), rb = t2 - t1;
      a += ra;
      b += rb;
      shares.push_back(1.0 - std::chrono::duration<double>(ra).count() / std::chrono::duration<double>(rb).count());
      benchmark::DoNotOptimize(m.per_uav.data());
      benchmark::ClobberMemory();
    }
  }
  const double rounds = static_cast<double>(state.iterations()) * kRounds;
  const double a_ns = std::chrono::duration<double, std::nano>(a).count() / (rounds * uav_steps);
  const double b_ns = std::chrono::duration<double, std::nano>(b).count() / (rounds * uav_steps);
  std::sort(shares.begin(), shares.end());
  if (state.range(0) == 0) g_physical_ns_per_uav_step = b_ns;
  state.counters["power_sample_hz"] = s.rigid_body.power_sample_hz;
  state.counters["idealised_ns_per_uav_step"] = a_ns;
  state.counters["physical_ns_per_uav_step"] = b_ns;
  state.counters["energy_share"] = (b_ns - a_ns) / b_ns;  // from the summed times
  state.counters["energy_share_median"] = shares[shares.size() / 2];
  state.counters["energy_share_min"] = shares.front();
  state.counters["energy_share_max"] = shares.back();
  state.counters["real_time_factor_physical"] = 1e9 / (b_ns * s.rigid_body.physics_hz * s.fleet.uav_count);
  state.counters["mean_power_w"] = m.mean_power_w;
}

// Times every 17th call of the observer it wraps (17 is prime to the fleet size, so every
// UAV is sampled at every phase of the power model's sampling), with the steady clock's own
// cost measured and taken off.
class TimedObserver final : public core::PhysicsObserver {
 public:
  explicit TimedObserver(core::PhysicsObserver& inner) : inner_(inner) {
    using C = std::chrono::steady_clock;
    constexpr int kProbes = 100000;
    const auto start = C::now();
    for (int k = 0; k < kProbes; ++k) {
      const auto t0 = C::now();
      benchmark::DoNotOptimize(&t0);
      const auto t1 = C::now();
      benchmark::DoNotOptimize(&t1);
    }
    clock_ns_ = std::chrono::duration<double, std::nano>(C::now() - start).count() / kProbes;
  }
  void OnPhysicsStep(int uav, const core::RigidBodyState& x, const core::Vec3& wind_W, double h_s) override {
    if (++calls_ % kEvery != 0) {
      inner_.OnPhysicsStep(uav, x, wind_W, h_s);
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    inner_.OnPhysicsStep(uav, x, wind_W, h_s);
    const auto t1 = std::chrono::steady_clock::now();
    timed_ns_ += std::chrono::duration<double, std::nano>(t1 - t0).count();
    ++timed_;
  }
  /// Estimated time of all calls [ns]: the sampled mean, less the clock's, times the calls.
  double total_ns() const { return timed_ > 0 ? (timed_ns_ / timed_ - clock_ns_ / 2.0) * calls_ : 0.0; }
  double clock_ns() const { return clock_ns_; }
  long calls() const { return calls_; }

 private:
  static constexpr long kEvery = 17;
  core::PhysicsObserver& inner_;
  long calls_ = 0, timed_ = 0;
  double timed_ns_ = 0.0, clock_ns_ = 0.0;
};

// In one physical run: the rotor power model's time inside the co-simulation (sampled, see
// TimedObserver) plus the batteries' (a bank fed the run's mean powers, one step per
// high-level step, timed after the run), over the run's time. Robust where comparing two
// runs is not: this VM moves one run's time by +-5 % against another's.
void BM_EnergyShareInOneRun(benchmark::State& state) {
  sim::Scenario s = ShortTrain1();
  if (state.range(0) == 1) s.rigid_body.power_sample_hz = s.rigid_body.physics_hz;
  const core::Gains gains = config::ReadGains("hand-tuned");
  const sim::Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  double run_ns = 0.0, observer_ns = 0.0, battery_ns = 0.0, clock_ns = 0.0;
  for (auto _ : state) {
    // The run as Fly does it, step by step, with the timing observer put between the fleet
    // and its physical energy model.
    const sim::RunModel model(s, gains, history, {sim::Dynamics::kRigidBody, &airframe, sim::EnergyModel::kPhysical});
    sim::RunState run(model);
    TimedObserver timed(*run.fleet.physical_energy());
    dynamic_cast<dynamics::RigidBodyFleet&>(run.fleet.model()).set_observer(&timed);
    const auto t0 = Clock::now();
    while (run.step < s.steps) sim::Step(model, run);
    const sim::RunResult r = sim::Finish(model, run);
    run_ns += std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    observer_ns += timed.total_ns();
    clock_ns = timed.clock_ns();
    benchmark::DoNotOptimize(r.metrics.per_uav.data());
    // The batteries: the same loads again, one bank step per high-level step.
    energy::BatteryBank bank(airframe.battery, s.fleet.uav_count);
    std::vector<double> power(s.fleet.uav_count);
    const auto b0 = Clock::now();
    for (int k = 0; k < s.steps; ++k) {
      for (int i = 0; i < s.fleet.uav_count; ++i) power[i] = r.metrics.per_uav[i].mean_power_w;
      power[k % s.fleet.uav_count] *= 1.0 + 1e-3 * (k % 7);  // a changing load: CVODE restarts
      bank.Advance(power, s.dt_s);
    }
    battery_ns += std::chrono::duration<double, std::nano>(Clock::now() - b0).count();
    benchmark::DoNotOptimize(&bank);
  }
  state.counters["power_sample_hz"] = s.rigid_body.power_sample_hz;
  state.counters["rotor_power_share"] = observer_ns / run_ns;
  state.counters["battery_share"] = battery_ns / run_ns;
  state.counters["energy_share"] = (observer_ns + battery_ns) / run_ns;
  state.counters["clock_ns"] = clock_ns;
}

// Keeps the states a fleet of `uavs` showed its observer in physics steps [first, last).
class Recorder final : public core::PhysicsObserver {
 public:
  Recorder(int uavs, long first, long last) : uavs_(uavs), first_(first), last_(last) {}
  void OnPhysicsStep(int, const core::RigidBodyState& x, const core::Vec3&, double) override {
    const long step = calls_++ / uavs_;
    if (step >= first_ && step < last_) states.push_back(x);
  }
  std::vector<core::RigidBodyState> states;

 private:
  int uavs_;
  long first_, last_;
  long calls_ = 0;
};

// The observer's inputs of train-1's 15 UAVs from 100 s to 102 s (800 physics steps, 1.6 MB:
// cache-resident, as in a run), in the order it saw them.
const std::vector<core::RigidBodyState>& RecordedStates(const sim::Airframe& airframe) {
  static const std::vector<core::RigidBodyState> states = [&] {
    sim::Scenario s = ShortTrain1();
    s.steps = 102;
    const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
    const core::Gains gains = config::ReadGains("hand-tuned");
    const sim::RunModel model(s, gains, history, {sim::Dynamics::kRigidBody, &airframe, sim::EnergyModel::kIdealised});
    sim::RunState run(model);
    const long hz = std::lround(s.rigid_body.physics_hz);
    Recorder recorder(s.fleet.uav_count, 100 * hz, 102 * hz);
    dynamic_cast<dynamics::RigidBodyFleet&>(run.fleet.model()).set_observer(&recorder);
    while (run.step < s.steps) sim::Step(model, run);
    return recorder.states;
  }();
  return states;
}

void BM_RotorPowerPerUavStep(benchmark::State& state) {
  const sim::Airframe airframe = config::ReadAirframe("paper-quad");
  const std::vector<core::RigidBodyState>& states = RecordedStates(airframe);
  constexpr int kUavs = 15;
  std::vector<energy::RotorPowerModel> models(kUavs, energy::RotorPowerModel(airframe.power, airframe.physics));
  const core::Vec3 wind = sim::WindOnUavs_W(config::ReadScenario("train-1"));
  double sum_w = 0.0;
  Clock::duration elapsed{};
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < states.size(); ++k) sum_w += models[k % kUavs].Update_w(states[k], wind);
    elapsed += Clock::now() - t0;
    benchmark::DoNotOptimize(&sum_w);
    benchmark::ClobberMemory();
  }
  const double ns = std::chrono::duration<double, std::nano>(elapsed).count() /
                    (static_cast<double>(state.iterations()) * static_cast<double>(states.size()));
  state.counters["ns_per_uav_step"] = ns;
  if (g_physical_ns_per_uav_step > 0.0) state.counters["share_of_physical_step"] = ns / g_physical_ns_per_uav_step;
}

void BM_BatteryPerUavStep(benchmark::State& state) {
  const sim::Airframe airframe = config::ReadAirframe("paper-quad");
  energy::BatteryModel battery(airframe.battery);
  constexpr int kSteps = 600;  // 10 minutes of 1 s steps, well within the pack
  Clock::duration elapsed{};
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    battery = energy::BatteryModel(airframe.battery);
    state.ResumeTiming();
    const auto t0 = Clock::now();
    for (int k = 0; k < kSteps; ++k) battery.Advance(140.0 + 25.0 * std::sin(0.37 * k), 1.0);
    elapsed += Clock::now() - t0;
    steps += kSteps;
    benchmark::DoNotOptimize(&battery);
    benchmark::ClobberMemory();
  }
  const double ns = std::chrono::duration<double, std::nano>(elapsed).count() / static_cast<double>(steps);
  state.counters["ns_per_uav_step_of_1s"] = ns;
  state.counters["cvode_steps_per_1s"] = static_cast<double>(battery.solver_steps()) / kSteps;
  const sim::Scenario defaults;
  const double physics_steps_per_step = defaults.rigid_body.physics_hz * defaults.dt_s;  // 400 x 1 s
  if (g_physical_ns_per_uav_step > 0.0) {
    state.counters["share_of_physical_step"] = ns / physics_steps_per_step / g_physical_ns_per_uav_step;
  }
}

// The same for a fleet's batteries in one stacked CVODE integration (what a run uses).
void BM_BatteryBankPerUavStep(benchmark::State& state) {
  const sim::Airframe airframe = config::ReadAirframe("paper-quad");
  constexpr int kUavs = 15;
  constexpr int kSteps = 600;
  energy::BatteryBank bank(airframe.battery, kUavs);
  std::vector<double> power(kUavs);
  Clock::duration elapsed{};
  long uav_steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    bank = energy::BatteryBank(airframe.battery, kUavs);
    state.ResumeTiming();
    const auto t0 = Clock::now();
    for (int k = 0; k < kSteps; ++k) {
      for (int i = 0; i < kUavs; ++i) power[i] = 140.0 + 25.0 * std::sin(0.37 * k + 0.5 * i);
      bank.Advance(power, 1.0);
    }
    elapsed += Clock::now() - t0;
    uav_steps += static_cast<long>(kSteps) * kUavs;
    benchmark::DoNotOptimize(&bank);
    benchmark::ClobberMemory();
  }
  const double ns = std::chrono::duration<double, std::nano>(elapsed).count() / static_cast<double>(uav_steps);
  state.counters["ns_per_uav_step_of_1s"] = ns;
  state.counters["cvode_steps_per_1s"] = static_cast<double>(bank.solver_steps()) / kSteps;
  const sim::Scenario defaults;
  if (g_physical_ns_per_uav_step > 0.0) {
    state.counters["share_of_physical_step"] =
        ns / (defaults.rigid_body.physics_hz * defaults.dt_s) / g_physical_ns_per_uav_step;
  }
}

}  // namespace

BENCHMARK(BM_EnergyShareOfRigidBodyRun)->Unit(benchmark::kSecond)->Iterations(1)->Arg(0)->Arg(1);
BENCHMARK(BM_EnergyShareInOneRun)->Unit(benchmark::kSecond)->Iterations(1)->Arg(0)->Arg(1);
BENCHMARK(BM_RotorPowerPerUavStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatteryPerUavStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatteryBankPerUavStep)->Unit(benchmark::kMillisecond);
