// Cost of the rigid-body fleet against bare Bullet (docs/design.md section 7 measured about 0.3 us
// per body-step in bare Bullet at 400 Hz; issue 2's target: the co-simulation step <= 1.5x
// the bare Bullet step for the same 15 bodies; issue 13's: <= 1.45x the still world and
// <= 1.25x the spinning one in BM_RigidBodyRun):
//  - BM_BareBulletStep: 15 spheres with the airframe's mass and inertia at 100 m, 30 m
//    apart, over a ground plane, never sleeping, carried by a constant central force equal
//    to their weight, stepped at 400 Hz with Bullet directly (the world RigidBodyFleet
//    builds, its broadphase velocity prediction included, which still bodies never use);
//  - BM_RigidBodyFleetHover: RigidBodyFleet with the same bodies and a controller that
//    always commands hover speeds, Advance(1 s) per iteration;
//  - BM_RigidBodyFleetVsBareBullet: both, alternating A B B A within each iteration so that
//    clock and cache drift hit both alike; reports both figures and their ratio;
//  - BM_RigidBodyRun: the issues' figure: the whole 15-UAV, 6000 s co-simulation of train-1
//    with the hand-tuned gains under rigid-body dynamics (fire history prebuilt; potential
//    field, the shipped paper-quad's cascade (velocity loop 100 Hz, attitude loop 200 Hz,
//    rate loop and mixer every physics step), rotor forces, drag, contacts, physical energy
//    (the rotor power model at rigid_body.power_sample_hz, 100 Hz: every 4th physics step;
//    the CVODE batteries every 1 s step), coverage), in slices of 50 steps, each timed
//    between halves of bare Bullet runs of as many body-steps (B/2 C/2 A C/2 B/2, so that
//    the VM's load, which drifts over seconds, hits all three alike), B with still bodies (the issue's
//    baseline: constant forces), C with the same bodies spinning at about 0.1 rad/s: Bullet
//    integrates a rotating body with sin and cos (a non-rotating one with a Taylor series),
//    so C is Bullet's own floor for a fleet that rotates as real quadrotors do. Neither
//    floor translates, so neither pays the broadphase updates of moving bodies.
//  - BM_TurbulenceCost/0 and /400: issue 24's "turbulence on costs at most 3 % of a
//    rigid-body step (side by side)": the run of BM_RigidBodyRun shortened to 600 steps, flown
//    twice in one process, turbulence off (the scenario as shipped: no wind source, the
//    constant-wind path) and on (rigid_body.turbulence.level moderate, one Dryden stream
//    per UAV sampled at rigid_body.wind_sample_hz: /0 the default, 40 Hz, every 10th physics
//    step; /400 every physics step, to show what the default saves), in slices of 25 steps
//    A B B A (off, on, on, off). The turbulent UAVs fly other paths, so the difference also
//    holds what their controllers and contacts do differently, not the wind model alone.
// All times are thread CPU times (a descheduled thread does not count; the real-time factor
// is simulated time per CPU second). The ratios still move with the load of this shared
// 2-core VM (a neighbour's build competes for caches and memory): compare builds side by
// side, in alternating processes (docs/model.md, "Leaner physics step").
// Counters: ns_per_body_step and body_steps_per_s; for the A B B A run
// bare_ns_per_body_step, fleet_ns_per_body_step and ratio (fleet / bare); for
// BM_RigidBodyRun cosim_ns_per_body_step, bare_ns_per_body_step,
// bare_spinning_ns_per_body_step, ratio (cosim / still) and ratio_to_spinning; for
// BM_TurbulenceCost off_ns_per_body_step, on_ns_per_body_step, ratio (on / off) and
// wind_sample_hz.

#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <vector>

#include "bench/thread_cpu_clock.hpp"
#include "core/airframe_params.hpp"
#include "core/flight_controller.hpp"
#include "core/uav_state.hpp"
#include "dynamics/rigid_body_fleet.hpp"
#include "fire/fire_history.hpp"
#include "config/config_reader.hpp"
#include "sim/flight_model.hpp"
#include "sim/simulation.hpp"
#include "wind/wind_params.hpp"

namespace {

using namespace firetrack;

constexpr int kBodies = 15;
constexpr double kPhysicsHz = 400.0;    // [Hz]
constexpr double kAltitude_m = 100.0;   // [m]
constexpr double kSpacing_m = 30.0;     // [m]
constexpr double kAdvance_s = 1.0;      // simulated time per iteration [s]
constexpr int kStepsPerAdvance = static_cast<int>(kAdvance_s * kPhysicsHz);
constexpr double kBroadphasePrediction = 2.0;  // as dynamics/rigid_body_fleet.cpp sets it [-]

core::Vec3 StartPosition(int i) { return {kSpacing_m * i, 0.0, kAltitude_m}; }

// The bare Bullet world: what RigidBodyFleet builds, without rotors, drag or controller.
class BareWorld {
 public:
  /// spin_WB_B: the bodies' initial angular velocity (0: they never rotate).
  explicit BareWorld(const core::AirframeParams& a, const btVector3& spin = btVector3(0.0, 0.0, 0.0))
      : dispatcher_(&config_),
        world_(&dispatcher_, &broadphase_, &solver_, &config_),
        ground_shape_(btVector3(0.0, 0.0, 1.0), 0.0),
        sphere_(a.collision_radius_m),
        ground_(0.0, nullptr, &ground_shape_),
        weight_(0.0, 0.0, a.mass_kg * core::kGravity) {
    world_.setGravity(btVector3(0.0, 0.0, -core::kGravity));
    broadphase_.setVelocityPrediction(kBroadphasePrediction);
    world_.addRigidBody(&ground_);
    const btVector3 inertia(a.inertia_kg_m2.x(), a.inertia_kg_m2.y(), a.inertia_kg_m2.z());
    for (int i = 0; i < kBodies; ++i) {
      btRigidBody::btRigidBodyConstructionInfo info(a.mass_kg, nullptr, &sphere_, inertia);
      const core::Vec3 p = StartPosition(i);
      info.m_startWorldTransform.setIdentity();
      info.m_startWorldTransform.setOrigin(btVector3(p.x(), p.y(), p.z()));
      bodies_.push_back(std::make_unique<btRigidBody>(info));
      bodies_.back()->setActivationState(DISABLE_DEACTIVATION);
      bodies_.back()->setAngularVelocity(spin);
      world_.addRigidBody(bodies_.back().get());
    }
  }
  ~BareWorld() {
    for (auto& b : bodies_) world_.removeRigidBody(b.get());
    world_.removeRigidBody(&ground_);
  }
  BareWorld(const BareWorld&) = delete;
  BareWorld& operator=(const BareWorld&) = delete;

  void Step(int steps) {
    const double h = 1.0 / kPhysicsHz;
    for (int k = 0; k < steps; ++k) {
      for (auto& b : bodies_) b->applyCentralForce(weight_);
      world_.stepSimulation(h, 0);
    }
  }
  const btRigidBody& body(int i) const { return *bodies_[i]; }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  btStaticPlaneShape ground_shape_;
  btSphereShape sphere_;
  btRigidBody ground_;
  btVector3 weight_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
};

// Always commands the hover speed: the cheapest controller there is.
class HoverController final : public core::FlightController {
 public:
  explicit HoverController(const core::AirframeParams& a)
      : w_(core::Vec4::Constant(a.HoverRotorSpeed_rad_s())) {}
  void Reset(int, const core::RigidBodyState&) override {}
  core::Vec4 Update(int, const core::RigidBodyState&, const core::Vec3&, double) override { return w_; }

 private:
  core::Vec4 w_;
};

// The fleet with its controller, inputs and state, launched.
struct HoverFleet {
  explicit HoverFleet(const core::AirframeParams& a)
      : controller(a), fleet(Params(a), controller), uavs(kBodies), v_sp(kBodies, core::Vec3::Zero()) {
    for (int i = 0; i < kBodies; ++i) uavs[i].p_WB = StartPosition(i);
    fleet.Launch(uavs);
  }
  static dynamics::RigidBodyFleetParams Params(const core::AirframeParams& a) {
    dynamics::RigidBodyFleetParams p;
    p.airframe = a;
    p.physics_hz = kPhysicsHz;
    return p;
  }
  void Advance() { fleet.Advance(v_sp, kAdvance_s, uavs); }

  HoverController controller;
  dynamics::RigidBodyFleet fleet;
  std::vector<core::UavState> uavs;
  std::vector<core::Vec3> v_sp;
};

using Clock = bench::ThreadCpuClock;  // thread CPU time (bench/thread_cpu_clock.hpp)

double BodySteps(double advances) { return advances * kStepsPerAdvance * kBodies; }

// ns_per_body_step from the thread CPU time measured around the work alone;
// body_steps_per_s from benchmark's own clock.
void SetCounters(benchmark::State& state, Clock::duration elapsed) {
  const double body_steps = BodySteps(static_cast<double>(state.iterations()));
  state.counters["ns_per_body_step"] = std::chrono::duration<double, std::nano>(elapsed).count() / body_steps;
  state.counters["body_steps_per_s"] = benchmark::Counter(body_steps, benchmark::Counter::kIsRate);
}

void BM_BareBulletStep(benchmark::State& state) {
  const core::AirframeParams a;
  BareWorld world(a);
  Clock::duration elapsed{};
  for (auto _ : state) {
    const auto t0 = Clock::now();
    world.Step(kStepsPerAdvance);
    elapsed += Clock::now() - t0;
    // (Debian's benchmark 1.7 DoNotOptimize corrupts doubles: pass it the body, not a value.)
    benchmark::DoNotOptimize(&world.body(0));
    benchmark::ClobberMemory();
  }
  SetCounters(state, elapsed);
}

void BM_RigidBodyFleetHover(benchmark::State& state) {
  const core::AirframeParams a;
  HoverFleet f(a);
  Clock::duration elapsed{};
  for (auto _ : state) {
    const auto t0 = Clock::now();
    f.Advance();
    elapsed += Clock::now() - t0;
    benchmark::DoNotOptimize(f.uavs.data());
    benchmark::ClobberMemory();
  }
  SetCounters(state, elapsed);
}

void BM_RigidBodyFleetVsBareBullet(benchmark::State& state) {
  const core::AirframeParams a;
  BareWorld world(a);
  HoverFleet f(a);
  Clock::duration bare{}, fleet{};
  for (auto _ : state) {
    // A B B A.
    auto t0 = Clock::now();
    world.Step(kStepsPerAdvance);
    auto t1 = Clock::now();
    f.Advance();
    f.Advance();
    auto t2 = Clock::now();
    world.Step(kStepsPerAdvance);
    auto t3 = Clock::now();
    bare += (t1 - t0) + (t3 - t2);
    fleet += t2 - t1;
    benchmark::DoNotOptimize(&world.body(0));
    benchmark::DoNotOptimize(f.uavs.data());
    benchmark::ClobberMemory();
  }
  const double body_steps = BodySteps(2.0 * static_cast<double>(state.iterations()));
  const double bare_ns = std::chrono::duration<double, std::nano>(bare).count() / body_steps;
  const double fleet_ns = std::chrono::duration<double, std::nano>(fleet).count() / body_steps;
  state.counters["bare_ns_per_body_step"] = bare_ns;
  state.counters["fleet_ns_per_body_step"] = fleet_ns;
  state.counters["ratio"] = fleet_ns / bare_ns;
}

void BM_RigidBodyRun(benchmark::State& state) {
  const sim::Scenario s = config::ReadScenario("train-1");
  const core::Gains gains = config::ReadGains("hand-tuned");
  const sim::Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(s.fire, s.aoi, s.steps, s.dt_s);
  const sim::FlightModel model{sim::Dynamics::kRigidBody, &airframe, sim::EnergyModel::kPhysical};
  BareWorld world(airframe.physics);  // kBodies = 15 = the scenario's fleet
  BareWorld spinning(airframe.physics, btVector3(0.08, -0.06, 0.03));
  // The run in slices of kSliceSteps high-level steps, each between halves of the bare
  // worlds' as many physics steps (B/2 C/2 A C/2 B/2): the load of this VM drifts over
  // seconds, and each slice takes a few tenths of a second.
  constexpr int kSliceSteps = 50;
  const long slice_world_steps = std::lround(kSliceSteps * s.dt_s * s.rigid_body.physics_hz);
  const int half = static_cast<int>(slice_world_steps / 2), rest = static_cast<int>(slice_world_steps - half);
  Clock::duration bare{}, bare_spinning{}, cosim{};
  long world_steps = 0;
  sim::RunMetrics m;
  for (auto _ : state) {
    const sim::RunModel run_model(s, gains, history, model);
    sim::RunState run(run_model);
    while (run.step < s.steps) {
      const int slice_end = std::min(run.step + kSliceSteps, s.steps);
      auto t0 = Clock::now();
      world.Step(half);
      auto t1 = Clock::now();
      spinning.Step(half);
      auto t2 = Clock::now();
      while (run.step < slice_end) sim::Step(run_model, run);
      auto t3 = Clock::now();
      spinning.Step(rest);
      auto t4 = Clock::now();
      world.Step(rest);
      auto t5 = Clock::now();
      bare += (t1 - t0) + (t5 - t4);
      bare_spinning += (t2 - t1) + (t4 - t3);
      cosim += t3 - t2;
      world_steps += slice_world_steps;
    }
    m = sim::Finish(run_model, run).metrics;
    benchmark::DoNotOptimize(&world.body(0));
    benchmark::DoNotOptimize(&spinning.body(0));
    benchmark::ClobberMemory();
  }
  const double runs = static_cast<double>(state.iterations());
  const double body_steps = static_cast<double>(world_steps) * s.fleet.uav_count;
  const double cosim_s = std::chrono::duration<double>(cosim).count();
  const double bare_ns = std::chrono::duration<double, std::nano>(bare).count() / body_steps;
  const double cosim_ns = 1e9 * cosim_s / body_steps;
  state.counters["real_time_factor"] = runs * s.steps * s.dt_s / cosim_s;
  state.counters["uav_physics_steps_per_s"] = body_steps / cosim_s;
  state.counters["cosim_ns_per_body_step"] = cosim_ns;
  state.counters["bare_ns_per_body_step"] = bare_ns;
  const double spinning_ns = std::chrono::duration<double, std::nano>(bare_spinning).count() / body_steps;
  state.counters["ratio"] = cosim_ns / bare_ns;
  state.counters["bare_spinning_ns_per_body_step"] = spinning_ns;
  state.counters["ratio_to_spinning"] = cosim_ns / spinning_ns;
  state.counters["coverage_final"] = m.coverage_final;
  state.counters["collisions"] = m.collisions;
  state.counters["crashed"] = m.crashed;
}

void BM_TurbulenceCost(benchmark::State& state) {
  constexpr int kSteps = 600;       // of 1 s: 3.6e6 body-steps per run
  constexpr int kSliceSteps = 25;   // a slice takes a few tenths of a second
  sim::Scenario off = config::ReadScenario("train-1");
  off.steps = kSteps;
  sim::Scenario on = off;
  on.rigid_body.turbulence.level = wind::TurbulenceLevel::kModerate;
  if (state.range(0) > 0) on.rigid_body.wind_sample_hz = static_cast<double>(state.range(0));
  const core::Gains gains = config::ReadGains("hand-tuned");
  const sim::Airframe airframe = config::ReadAirframe("paper-quad");
  const fire::FireHistory history(off.fire, off.aoi, off.steps, off.dt_s);
  const sim::FlightModel model{sim::Dynamics::kRigidBody, &airframe, sim::EnergyModel::kPhysical};
  // Flies `run` up to `steps` further steps; returns the thread CPU time it took.
  const auto fly = [](const sim::RunModel& m, sim::RunState& run, int steps) {
    const int end = std::min(run.step + steps, m.scenario().steps);
    const auto t0 = Clock::now();
    while (run.step < end) sim::Step(m, run);
    return Clock::now() - t0;
  };
  Clock::duration off_time{}, on_time{};
  sim::RunMetrics off_metrics, on_metrics;
  for (auto _ : state) {
    const sim::RunModel off_model(off, gains, history, model), on_model(on, gains, history, model);
    sim::RunState off_run(off_model), on_run(on_model);
    while (off_run.step < kSteps || on_run.step < kSteps) {
      off_time += fly(off_model, off_run, kSliceSteps);  // A B B A
      on_time += fly(on_model, on_run, kSliceSteps);
      on_time += fly(on_model, on_run, kSliceSteps);
      off_time += fly(off_model, off_run, kSliceSteps);
    }
    off_metrics = sim::Finish(off_model, off_run).metrics;
    on_metrics = sim::Finish(on_model, on_run).metrics;
    benchmark::DoNotOptimize(&off_metrics);
    benchmark::DoNotOptimize(&on_metrics);
    benchmark::ClobberMemory();
  }
  const double body_steps = static_cast<double>(state.iterations()) * kSteps *
                            static_cast<double>(std::lround(off.dt_s * off.rigid_body.physics_hz)) * off.fleet.uav_count;
  const double off_ns = std::chrono::duration<double, std::nano>(off_time).count() / body_steps;
  const double on_ns = std::chrono::duration<double, std::nano>(on_time).count() / body_steps;
  state.counters["off_ns_per_body_step"] = off_ns;
  state.counters["on_ns_per_body_step"] = on_ns;
  state.counters["ratio"] = on_ns / off_ns;
  state.counters["wind_sample_hz"] = on.rigid_body.wind_sample_hz;
  state.counters["on_collisions"] = on_metrics.collisions;
  state.counters["on_crashed"] = on_metrics.crashed;
}

}  // namespace

BENCHMARK(BM_RigidBodyRun)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_BareBulletStep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RigidBodyFleetHover)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RigidBodyFleetVsBareBullet)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TurbulenceCost)->Arg(0)->Arg(400)->Unit(benchmark::kSecond)->Iterations(1);
