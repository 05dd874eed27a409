#include "dynamics/rigid_body_fleet.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/param_table.hpp"

namespace firetrack::dynamics {
namespace {

// docs/design.md section 7: in single precision a 0.01 m/s motion at x = 2000 m is lost.
static_assert(std::is_same_v<btScalar, double>, "link Bullet's bullet-float64 pkg-config module");

constexpr int kGroundIndex = -1;            // user index of the ground body; UAV i has index i
constexpr int kMaxBulletPoolSize = 4096;    // Bullet's default pool size; beyond it Bullet allocates
constexpr double kMinPhysicsHz = 50.0;      // [Hz]
constexpr double kMaxPhysicsHz = 10000.0;   // [Hz]
// Broadphase velocity prediction [-]: a UAV's tree leaf reaches this many half-extents
// (0.54 m for a 0.5 m sphere) ahead along its motion, so a UAV at 5 m/s and 400 Hz is
// reinserted into the tree (and its pairs searched) every ~90 physics steps instead of every
// ~4 (Bullet's default 0: only its 5 cm margin). The tree only proposes pairs; contacts come
// from the exact sphere tests, so a fleet without contacts flies the same bits.
constexpr double kBroadphasePrediction = 2.0;

core::Vec3 ToEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btVector3 ToBullet(const core::Vec3& v) { return {v.x(), v.y(), v.z()}; }

[[noreturn]] void Invalid(const std::string& what) {
  throw std::invalid_argument("RigidBodyFleet: " + what);
}

void CheckParams(const RigidBodyFleetParams& p) {
  if (!(p.physics_hz >= kMinPhysicsHz && p.physics_hz <= kMaxPhysicsHz)) {
    Invalid("physics_hz must be in [50, 10000], got " + core::FormatNumber(p.physics_hz));
  }
  core::ValidateAirframeParams(p.airframe, "RigidBodyFleet");
  if (!p.wind_W.allFinite()) Invalid("wind_W must be finite");
  if (!(p.wind_sample_hz >= 1.0 && p.wind_sample_hz <= kMaxPhysicsHz)) {
    Invalid("wind_sample_hz must be in [1, 10000], got " + core::FormatNumber(p.wind_sample_hz));
  }
}

// Pools sized for every UAV touching the ground and every pair of UAVs touching at once.
btDefaultCollisionConstructionInfo PoolSizes(std::size_t n) {
  btDefaultCollisionConstructionInfo info;
  const std::size_t pairs = n + n * (n - (n > 0 ? 1 : 0)) / 2 + 16;
  const int size = static_cast<int>(std::min<std::size_t>(pairs, kMaxBulletPoolSize));
  info.m_defaultMaxPersistentManifoldPoolSize = size;
  info.m_defaultMaxCollisionAlgorithmPoolSize = size;
  return info;
}

// The Bullet objects of one flight. Every Launch builds a new one, so that a relaunched
// fleet repeats a fresh one bit for bit (the broadphase tree and the pair cache keep
// history).
struct World {
  World(const RigidBodyFleetParams& p, std::size_t n)
      : collision_config(PoolSizes(n)),
        dispatcher(&collision_config),
        world(&dispatcher, &broadphase, &solver, &collision_config),
        ground_shape(btVector3(0.0, 0.0, 1.0), 0.0),
        uav_shape(p.airframe.collision_radius_m),
        ground(0.0, nullptr, &ground_shape) {
    world.setGravity(btVector3(0.0, 0.0, -core::kGravity));
    // Push interpenetrating bodies apart by position only (split impulse), never by
    // velocity: Bullet's default does so only below 4 cm and otherwise adds a separating
    // velocity of erp depth / h, a bounce of 0.2 m/s per mm at 400 Hz despite restitution 0.
    world.getSolverInfo().m_splitImpulsePenetrationThreshold = 0.0;
    broadphase.setVelocityPrediction(kBroadphasePrediction);
    ground.setUserIndex(kGroundIndex);
    world.addRigidBody(&ground);
    bodies.reserve(n);
  }
  ~World() {
    // The world must not outlive what it points to: take everything out first.
    for (auto& b : bodies) {
      if (b->isInWorld()) world.removeRigidBody(b.get());
    }
    world.removeRigidBody(&ground);
  }
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world;
  btStaticPlaneShape ground_shape;  // z = 0, normal +z_W
  btSphereShape uav_shape;          // shared by every UAV
  btRigidBody ground;               // static
  std::vector<std::unique_ptr<btRigidBody>> bodies;  // UAV i, user index i
};

}  // namespace

struct RigidBodyFleet::Impl {
  Impl(const RigidBodyFleetParams& p, core::FlightController& c);

  void Launch(std::span<const core::UavState> uavs);
  void Advance(std::span<const core::Vec3> v_sp_W, double dt_s, std::span<core::UavState> uavs);

  // Applies UAV i's rotor thrust and torques and its body drag for the coming physics step.
  // sample_wind: this physics step takes a new wind sample from the source.
  void ApplyRotorsAndDrag(int i, const core::Vec3& v_sp_W, bool sample_wind);
  // Reads UAV i's state from Bullet into states_[i] and tracks its tilt; returns the cosine
  // of its tilt (z_B . z_W).
  double ReadState(int i);
  // Scans the contact manifolds after a physics step: new UAV pairs, ground crashes.
  void ScanContacts();
  // Takes UAV i out of the world: it stays where it is, at rest, rotors stopped.
  void Remove(int i);

  const RigidBodyFleetParams params_;
  core::FlightController& controller_;
  core::PhysicsObserver* observer_ = nullptr;
  core::WindSource* wind_source_ = nullptr;

  // Derived constants.
  std::array<double, 4> rotor_x_m_{};  // hub x in B, order FR, RL, FL, RR [m]
  std::array<double, 4> rotor_y_m_{};  // hub y in B [m]
  double drag_side_kg_m_ = 0.0;        // 0.5 rho S_side [kg/m]
  double drag_top_kg_m_ = 0.0;         // 0.5 rho S_top [kg/m]

  std::unique_ptr<World> world_;
  int n_ = 0;
  std::vector<core::RigidBodyState> states_;  // per UAV, after the last physics step
  std::vector<char> live_;                    // per UAV: its body is in the world_
  std::vector<core::Vec3> wind_W_;            // per UAV: the air velocity it flies through
  std::vector<char> ground_hit_;              // per UAV: touched the ground in this physics step
  std::vector<double> cos_tilt_min_;          // per UAV: cosine of max_tilt_rad_
  std::vector<double> max_tilt_rad_;          // per UAV: largest tilt since Launch [rad]
  std::vector<char> touching_;                // n x n, upper triangle: pair (i, j) in contact
  std::vector<char> seen_;                    // n x n scratch: pair (i, j) has contact points now
  std::vector<UavPair> touching_pairs_;       // the pairs with touching_ set
  std::vector<UavPair> new_contacts_;         // of the last Advance
  std::vector<core::Vec3> v_sp_W_;            // per UAV: the setpoint it flew in the last Advance (zero: it did not fly)
  std::vector<char> flew_;                    // per UAV: live when the last Advance began
  long physics_steps_ = 0;
  long wind_every_ = 1;       // physics steps per wind sample
  double h_s_ = 0.0;          // physics step of the last Advance [s]
  double motor_alpha_ = 0.0;  // 1 - exp(-h / tau): exact first-order lag over one step
};

RigidBodyFleet::Impl::Impl(const RigidBodyFleetParams& p, core::FlightController& c)
    : params_(p), controller_(c) {
  CheckParams(p);
  const core::AirframeParams& a = p.airframe;
  for (int r = 0; r < 4; ++r) {
    const core::Vec3 hub = a.RotorPosition_B(r);
    rotor_x_m_[r] = hub.x();
    rotor_y_m_[r] = hub.y();
  }
  drag_side_kg_m_ = 0.5 * a.air_density_kg_m3 * a.drag_area_side_m2;
  drag_top_kg_m_ = 0.5 * a.air_density_kg_m3 * a.drag_area_top_m2;
  wind_every_ = std::max(1L, std::lround(p.physics_hz / p.wind_sample_hz));
}

void RigidBodyFleet::Impl::Launch(std::span<const core::UavState> uavs) {
  const core::AirframeParams& a = params_.airframe;
  n_ = static_cast<int>(uavs.size());
  world_.reset();  // the old bodies leave the old world before it goes
  world_ = std::make_unique<World>(params_, uavs.size());

  const btVector3 inertia = ToBullet(a.inertia_kg_m2);  // diagonal, the airframe's (not the sphere's)
  const double w_hover = a.HoverRotorSpeed_rad_s();
  states_.assign(n_, core::RigidBodyState{});
  live_.assign(n_, 0);
  wind_W_.assign(n_, params_.wind_W);
  v_sp_W_.assign(n_, core::Vec3::Zero());
  flew_.assign(n_, 0);
  ground_hit_.assign(n_, 0);
  cos_tilt_min_.assign(n_, 1.0);
  max_tilt_rad_.assign(n_, 0.0);
  touching_.assign(static_cast<std::size_t>(n_) * n_, 0);
  seen_.assign(static_cast<std::size_t>(n_) * n_, 0);
  touching_pairs_.clear();
  touching_pairs_.reserve(static_cast<std::size_t>(n_) * (n_ > 0 ? n_ - 1 : 0) / 2);
  new_contacts_.clear();
  new_contacts_.reserve(touching_pairs_.capacity());
  physics_steps_ = 0;
  h_s_ = 0.0;

  for (int i = 0; i < n_; ++i) {
    const core::UavState& u = uavs[i];
    btRigidBody::btRigidBodyConstructionInfo info(a.mass_kg, nullptr, &world_->uav_shape, inertia);
    info.m_startWorldTransform.setIdentity();
    info.m_startWorldTransform.setOrigin(ToBullet(u.p_WB));
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(i);
    body->setActivationState(DISABLE_DEACTIVATION);  // a hovering body must not fall asleep

    core::RigidBodyState& s = states_[i];
    s.p_WB = u.p_WB;
    s.q_WB = core::Quat::Identity();
    s.w_WB_B.setZero();
    if (u.crashed) {
      s.v_WB.setZero();
      s.w_rotor_rad_s.setZero();
    } else {
      // Level, not rotating, rotors at hover; v_WB is honoured (tests launch UAVs moving).
      s.v_WB = u.v_WB;
      s.w_rotor_rad_s.setConstant(w_hover);
      body->setLinearVelocity(ToBullet(u.v_WB));
      world_->world.addRigidBody(body.get());
      live_[i] = 1;
    }
    world_->bodies.push_back(std::move(body));
    if (live_[i]) controller_.Reset(i, s);
    if (wind_source_ != nullptr) wind_source_->Reset(i);
  }
}

void RigidBodyFleet::Impl::ApplyRotorsAndDrag(int i, const core::Vec3& v_sp_W, bool sample_wind) {
  const core::AirframeParams& a = params_.airframe;
  btRigidBody& body = *world_->bodies[i];
  core::RigidBodyState& s = states_[i];

  // Rotor speeds follow the commands through the motor lag.
  const core::Vec4 w_cmd = controller_.Update(i, s, v_sp_W, h_s_);
  core::Vec4& w = s.w_rotor_rad_s;
  w += motor_alpha_ * (w_cmd - w);
  core::Vec3& wind_W = wind_W_[i];
  if (sample_wind) {
    wind_W = wind_source_->Sample(i, s, static_cast<double>(physics_steps_) * h_s_,
                                  static_cast<double>(wind_every_) * h_s_);
  }
  if (observer_ != nullptr) observer_->OnPhysicsStep(i, s, wind_W, h_s_);
  const core::Vec4 w2 = w.cwiseAbs2();
  const core::Vec4 thrust_n = a.thrust_coefficient * w2;

  // Thrust along z_B at the hubs = one central force plus a roll/pitch torque; reaction
  // torques -spin_i k_m w_i^2 about z_B (FR, RL spin CCW, FL, RR CW).
  double tx = 0.0, ty = 0.0;
  for (int r = 0; r < 4; ++r) {
    tx += rotor_y_m_[r] * thrust_n[r];
    ty -= rotor_x_m_[r] * thrust_n[r];
  }
  const double tz = a.torque_coefficient * (w2[2] + w2[3] - w2[0] - w2[1]);
  const btMatrix3x3& R_WB = body.getCenterOfMassTransform().getBasis();
  const double thrust_total_n = thrust_n.sum();

  // Body drag against the air, world axes: F = -0.5 rho |v_air| diag(S_side, S_side, S_top) v_air.
  const core::Vec3 v_air = s.v_WB - wind_W;
  const double speed = v_air.norm();
  const btVector3 f_W(R_WB[0][2] * thrust_total_n - drag_side_kg_m_ * speed * v_air.x(),
                      R_WB[1][2] * thrust_total_n - drag_side_kg_m_ * speed * v_air.y(),
                      R_WB[2][2] * thrust_total_n - drag_top_kg_m_ * speed * v_air.z());
  body.applyCentralForce(f_W);
  body.applyTorque(R_WB * btVector3(tx, ty, tz));
}

double RigidBodyFleet::Impl::ReadState(int i) {
  const btRigidBody& body = *world_->bodies[i];
  const btTransform& X_WB = body.getCenterOfMassTransform();
  const btMatrix3x3& R_WB = X_WB.getBasis();
  core::RigidBodyState& s = states_[i];
  s.p_WB = ToEigen(X_WB.getOrigin());
  s.v_WB = ToEigen(body.getLinearVelocity());
  s.w_WB_B = ToEigen(body.getAngularVelocity() * R_WB);  // R^T w_W
  btQuaternion q;
  R_WB.getRotation(q);
  core::Quat q_WB(q.w(), q.x(), q.y(), q.z());
  // Keep the sign continuous from step to step (both signs are the same rotation).
  if (q_WB.coeffs().dot(s.q_WB.coeffs()) < 0.0) q_WB.coeffs() = -q_WB.coeffs();
  s.q_WB = q_WB;

  // Running maximum tilt; acos only when it grows.
  const double cos_tilt = R_WB[2][2];
  if (cos_tilt < cos_tilt_min_[i]) {
    cos_tilt_min_[i] = cos_tilt;
    max_tilt_rad_[i] = std::acos(std::max(-1.0, cos_tilt));
  }
  return cos_tilt;
}

void RigidBodyFleet::Impl::ScanContacts() {
  btCollisionDispatcher& d = world_->dispatcher;
  const int manifolds = d.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    const int points = pm->getNumContacts();
    if (points == 0) continue;
    int i = pm->getBody0()->getUserIndex();
    int j = pm->getBody1()->getUserIndex();
    bool penetrating = false;
    for (int k = 0; k < points && !penetrating; ++k) {
      penetrating = pm->getContactPoint(k).getDistance() <= 0.0;
    }
    if (i == kGroundIndex || j == kGroundIndex) {
      if (penetrating) ground_hit_[std::max(i, j)] = 1;
      continue;
    }
    if (i > j) std::swap(i, j);
    const std::size_t ij = static_cast<std::size_t>(i) * n_ + j;
    // A contact begins when the spheres interpenetrate and lasts while Bullet keeps any
    // point for the pair (up to its contact breaking threshold apart): a resting contact
    // whose distance flickers around zero counts once.
    if (!touching_[ij] && penetrating) {
      touching_[ij] = 1;
      touching_pairs_.emplace_back(i, j);
      new_contacts_.emplace_back(i, j);
    }
    seen_[ij] = 1;
  }
  // Pairs that have no contact points any more have separated.
  std::erase_if(touching_pairs_, [&](const UavPair& pair) {
    const std::size_t ij = static_cast<std::size_t>(pair.first) * n_ + pair.second;
    const bool gone = !seen_[ij];
    seen_[ij] = 0;
    if (gone) touching_[ij] = 0;
    return gone;
  });
}

void RigidBodyFleet::Impl::Remove(int i) {
  world_->world.removeRigidBody(world_->bodies[i].get());
  live_[i] = 0;
  core::RigidBodyState& s = states_[i];
  s.v_WB.setZero();
  s.w_WB_B.setZero();
  s.w_rotor_rad_s.setZero();
}

void RigidBodyFleet::Impl::Advance(std::span<const core::Vec3> v_sp_W, double dt_s,
                                   std::span<core::UavState> uavs) {
  if (!world_) throw std::logic_error("RigidBodyFleet: Advance before Launch");
  if (uavs.size() != static_cast<std::size_t>(n_) || v_sp_W.size() != uavs.size()) {
    throw std::invalid_argument("RigidBodyFleet: Advance got " + std::to_string(uavs.size()) +
                                " UAVs and " + std::to_string(v_sp_W.size()) +
                                " setpoints, launched " + std::to_string(n_));
  }
  if (!(dt_s > 0.0 && std::isfinite(dt_s))) {
    Invalid("dt_s must be > 0 and finite, got " + core::FormatNumber(dt_s));
  }
  const long n_sub = std::max(1L, std::lround(dt_s * params_.physics_hz));
  const double h = dt_s / static_cast<double>(n_sub);
  if (h != h_s_) {
    h_s_ = h;
    const double tau_s = params_.airframe.motor_time_constant_s;
    motor_alpha_ = tau_s > 0.0 ? -std::expm1(-h / tau_s) : 1.0;  // tau = 0: no lag
  }
  new_contacts_.clear();

  // UAVs that the caller crashed (an empty battery) leave the world, at the position the
  // caller gives them (a UAV that ran out of energy has landed).
  for (int i = 0; i < n_; ++i) {
    if (live_[i] && uavs[i].crashed) {
      Remove(i);
      states_[i].p_WB = uavs[i].p_WB;
    }
    flew_[i] = live_[i];
    v_sp_W_[i] = live_[i] ? v_sp_W[i] : core::Vec3::Zero();
  }

  for (long k = 0; k < n_sub; ++k) {
    const bool sample_wind = wind_source_ != nullptr && physics_steps_ % wind_every_ == 0;  // once per step
    for (int i = 0; i < n_; ++i) {
      if (live_[i]) ApplyRotorsAndDrag(i, v_sp_W[i], sample_wind);
    }
    world_->world.stepSimulation(h, 0);  // exactly one step of h
    ++physics_steps_;
    ScanContacts();
    for (int i = 0; i < n_; ++i) {
      if (!live_[i]) continue;
      const double cos_tilt = ReadState(i);
      core::CrashCause cause = core::CrashCause::kNone;
      if (ground_hit_[i]) {
        cause = core::CrashCause::kGround;
        ground_hit_[i] = 0;
      } else if (cos_tilt < 0.0) {
        cause = core::CrashCause::kTilt;
      }
      if (cause != core::CrashCause::kNone) {
        Remove(i);
        uavs[i].crashed = true;
        uavs[i].crash_cause = cause;
      }
    }
  }

  for (int i = 0; i < n_; ++i) {
    const core::RigidBodyState& s = states_[i];
    core::UavState& u = uavs[i];
    u.p_WB = s.p_WB;
    u.v_WB = s.v_WB;
    u.q_WB = s.q_WB;
    u.max_tilt_rad = max_tilt_rad_[i];
  }
}

RigidBodyFleet::RigidBodyFleet(const RigidBodyFleetParams& params, core::FlightController& controller)
    : impl_(std::make_unique<Impl>(params, controller)) {}

RigidBodyFleet::~RigidBodyFleet() = default;

void RigidBodyFleet::Launch(std::span<const core::UavState> uavs) { impl_->Launch(uavs); }

void RigidBodyFleet::Advance(std::span<const core::Vec3> v_sp_W, double dt_s,
                             std::span<core::UavState> uavs) {
  impl_->Advance(v_sp_W, dt_s, uavs);
}

void RigidBodyFleet::set_observer(core::PhysicsObserver* observer) { impl_->observer_ = observer; }

void RigidBodyFleet::set_wind_source(core::WindSource* wind) { impl_->wind_source_ = wind; }

const core::Vec3& RigidBodyFleet::wind_W(int uav) const {
  if (uav < 0 || uav >= impl_->n_) {
    throw std::out_of_range("RigidBodyFleet: no UAV " + std::to_string(uav) + " of " +
                            std::to_string(impl_->n_));
  }
  return impl_->wind_W_[uav];
}

std::span<const UavPair> RigidBodyFleet::new_contacts() const { return impl_->new_contacts_; }

core::Vec3 RigidBodyFleet::tracked_setpoint_W(int uav) const {
  if (uav < 0 || uav >= impl_->n_) {
    throw std::out_of_range("RigidBodyFleet: no UAV " + std::to_string(uav) + " of " +
                            std::to_string(impl_->n_));
  }
  // A UAV that flew tracks its controller's shaped setpoint, or the one it was given.
  if (!impl_->flew_[uav]) return core::Vec3::Zero();
  return impl_->controller_.shaped_setpoint_W(uav).value_or(impl_->v_sp_W_[uav]);
}

const core::RigidBodyState& RigidBodyFleet::rigid_state(int uav) const {
  if (uav < 0 || uav >= impl_->n_) {
    throw std::out_of_range("RigidBodyFleet: no UAV " + std::to_string(uav) + " of " +
                            std::to_string(impl_->n_));
  }
  return impl_->states_[uav];
}

long RigidBodyFleet::physics_steps() const { return impl_->physics_steps_; }

}  // namespace firetrack::dynamics
