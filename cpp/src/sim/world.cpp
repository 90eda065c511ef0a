#include "ndacatch/sim/world.hpp"

#include "ndacatch/sim/table_bounce.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "ndacatch/util/check.hpp"

static_assert(sizeof(btScalar) == 8, "ndacatch needs Bullet's double-precision build (bullet-float64)");

namespace ndacatch {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion bt(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}
btTransform bt(const Eigen::Isometry3d& T) {
  return btTransform(bt(Eigen::Matrix3d(T.linear())), bt(Eigen::Vector3d(T.translation())));
}

btCollisionShape* make_shape(const Primitive& p) {
  switch (p.kind) {
    case Primitive::Kind::Sphere: return new btSphereShape(p.radius);
    case Primitive::Kind::Cylinder: return new btCylinderShapeZ(btVector3(p.radius, p.radius, p.length / 2));
    case Primitive::Kind::Box: return new btBoxShape(bt(Eigen::Vector3d(p.size / 2)));
  }
  return nullptr;
}

// The diagonal of the joint-space mass matrix: the inertia of everything
// beyond the joint at link jl about its axis (its mass for a prismatic joint).
// Sets each servo's gains.
double inertia_beyond(const HandModel& hand, const std::vector<Eigen::Isometry3d>& T, int jl, bool prismatic) {
  const auto& links = hand.links();
  const Eigen::Vector3d z = T[jl].linear() * links[jl].axis, o = T[jl].translation();
  double I = 0;
  for (int l = jl; l < static_cast<int>(links.size()); ++l) {
    int a = l;  // is l in the subtree of jl? (parents come before children)
    while (a > jl) a = links[a].parent;
    if (a != jl) continue;
    if (prismatic) {
      I += links[l].mass;
      continue;
    }
    const Eigen::Vector3d c = T[l] * links[l].com;
    const Eigen::Vector3d zl = T[l].linear().transpose() * z;
    I += links[l].mass * z.cross(c - o).squaredNorm() + zl.dot(links[l].inertia * zl);
  }
  return I;
}

// What a group of joints is servoed to this tick: the reference's position,
// velocity and acceleration (the arm's after its input shaper).
struct ServoTarget {
  Eigen::VectorXd q, qd, qdd;
};

ServoTarget advance(JointReference& ref, InputShaper& shaper, double dt) {
  ServoTarget t;
  Eigen::VectorXd qd_before = ref.velocity();
  ref.step(dt);
  t.q = ref.position();
  t.qd = ref.velocity();
  if (shaper.delay_ticks() > 0) {
    qd_before = shaper.last_velocity();
    std::tie(t.q, t.qd) = shaper.shape(t.q, t.qd);
  }
  t.qdd = (t.qd - qd_before) / dt;
  return t;
}

// The drives of a group of joints: motors (empty: the URDF effort only) with
// their velocity-motor rows in Bullet's solver (null: none for that joint), the
// stages' masses beyond the URDF's and their compliances (empty: none).
struct Drives {
  const std::vector<MotorParams>& motors;
  const std::vector<btMultiBodyJointMotor*>& rows;
  const std::vector<double>& added_mass;
  std::vector<SeriesCompliance>* compliance;
  ServoGains gains;  // the group's position loop
};

// A velocity-motor row that Bullet's island solver also solves for a link
// without a collider (the arm's carriages): Bullet files a constraint under
// its link's collider's island and drops it when there is none, so the row
// takes the island of the first collider of its multibody (one island).
//
// Its solver row acts on its own joint only. Bullet's motor names the same
// multibody as its second body, whose Jacobian is all zeros, and still
// computes that body's response to it (a pass over every link) and dots and
// updates it in every iteration: half of what a motor row costs. The row is
// filled here without it (fillMultiBodyConstraint's first-body arithmetic, in
// its order), so the solve is the same up to the sign of zero terms.
class DriveRow : public btMultiBodyJointMotor {
 public:
  using btMultiBodyJointMotor::btMultiBodyJointMotor;
  int getIslandIdA() const override {
    if (const btMultiBodyLinkCollider* c = m_bodyA->getBaseCollider()) return c->getIslandTag();
    for (int l = 0; l < m_bodyA->getNumLinks(); ++l)
      if (const btMultiBodyLinkCollider* c = m_bodyA->getLink(l).m_collider) return c->getIslandTag();
    return -1;
  }
  int getIslandIdB() const override { return getIslandIdA(); }

  // btMultiBodyJointMotor::createConstraintRows with the one-body fill (revolute and prismatic joints).
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    if (m_numDofsFinalized != m_jacSizeBoth) finalizeMultiDof();
    if (m_numDofsFinalized != m_jacSizeBoth || m_maxAppliedImpulse == 0) return;
    const btMultibodyLink& link = m_bodyA->getLink(m_linkA);
    const btScalar q = m_bodyA->getJointPosMultiDof(m_linkA)[0], v = m_bodyA->getJointVelMultiDof(m_linkA)[0];
    const btScalar stabilisation = m_erp * (m_desiredPosition - q) / info.m_timeStep;
    const btScalar rhs = std::clamp(m_kp * stabilisation + v + m_kd * (m_desiredVelocity - v), -m_rhsClamp, m_rhsClamp);
    btMultiBodySolverConstraint& row = rows.expandNonInitializing();
    fill_own_joint(row, data, info, rhs);
    row.m_orgConstraint = this;
    row.m_orgDofIndex = 0;
    const btQuaternion rotation = link.m_cachedWorldTransform.getRotation();
    if (link.m_jointType == btMultibodyLink::eRevolute) {
      row.m_contactNormal1.setZero();
      row.m_contactNormal2.setZero();
      row.m_relpos1CrossNormal = quatRotate(rotation, link.m_axes[0].m_topVec);
      row.m_relpos2CrossNormal = -row.m_relpos1CrossNormal;
    } else {
      row.m_contactNormal1 = quatRotate(rotation, link.m_axes[0].m_bottomVec);
      row.m_contactNormal2 = -row.m_contactNormal1;
      row.m_relpos1CrossNormal.setZero();
      row.m_relpos2CrossNormal.setZero();
    }
  }

 private:
  // fillMultiBodyConstraint for a velocity row on body A alone: no position
  // error, relaxation 1, no damping, no CFM.
  void fill_own_joint(btMultiBodySolverConstraint& row, btMultiBodyJacobianData& data, const btContactSolverInfo& info,
                      btScalar desired_velocity) {
    btMultiBody& mb = *m_bodyA;
    row.m_multiBodyA = &mb;
    row.m_multiBodyB = nullptr;
    row.m_solverBodyIdA = row.m_solverBodyIdB = -1;
    row.m_linkA = m_linkA;
    row.m_linkB = m_linkB;
    const int n = mb.getNumDofs() + 6;
    row.m_deltaVelAindex = mb.getCompanionId();
    if (row.m_deltaVelAindex < 0) {
      row.m_deltaVelAindex = data.m_deltaVelocities.size();
      mb.setCompanionId(row.m_deltaVelAindex);
      data.m_deltaVelocities.resize(data.m_deltaVelocities.size() + n);
    }
    row.m_jacAindex = data.m_jacobians.size();
    data.m_jacobians.resize(data.m_jacobians.size() + n);
    data.m_deltaVelocitiesUnitImpulse.resize(data.m_deltaVelocitiesUnitImpulse.size() + n);
    btScalar* jac = &data.m_jacobians[row.m_jacAindex];
    btScalar* delta = &data.m_deltaVelocitiesUnitImpulse[row.m_jacAindex];
    std::copy_n(jacobianA(0), n, jac);
    mb.calcAccelerationDeltasMultiDof(jac, delta, data.scratch_r, data.scratch_v);
    btScalar denom = 0;
    for (int i = 0; i < n; ++i) denom += jac[i] * delta[i];
    row.m_jacDiagABInv = denom > SIMD_EPSILON ? btScalar(1) / denom : btScalar(0);
    btScalar rel_vel = 0;
    for (int i = 0; i < n; ++i) rel_vel += mb.getVelocityVector()[i] * jac[i];
    row.m_friction = 0;
    row.m_appliedImpulse = 0;
    row.m_appliedPushImpulse = 0;
    const btScalar penetration_impulse = -btScalar(0) * info.m_erp / info.m_timeStep * row.m_jacDiagABInv;
    row.m_rhs = penetration_impulse + (desired_velocity - rel_vel) * btScalar(1) * row.m_jacDiagABInv;
    row.m_rhsPenetration = 0;
    row.m_cfm = 0;
    row.m_lowerLimit = -m_maxAppliedImpulse;
    row.m_upperLimit = m_maxAppliedImpulse;
    row.m_angularComponentA.setZero();
    row.m_angularComponentB.setZero();
  }
};

constexpr double kReachable = 0.98;  // of the no-load speed, at which the motor still has 2 % of its stall torque

// A motor-driven joint as a real servo drive runs it: a velocity loop far
// stiffer than the position loop around it, so the position loop asks for
// v_des = v_ref + w e / (2 zeta) (the PD law below, with the reference's
// velocity fed forward), held within the joint's velocity limit, and the
// velocity loop reaches it within the torque range the motor has at this
// speed. Bullet's solver runs the velocity loop (a velocity-motor row),
// implicitly with every other joint and contact: an explicit per-joint law is
// unstable where a finger's joints 2 and 3 are strongly coupled (M23^2 near
// M22 M33), the chatter of joint 3 at Bullet's velocity cap. The row's
// impulse is symmetric, so the range [lower, upper] is split into an explicit
// torque at its middle and a row bounded by its half width. `gain`: the
// share of the velocity error the loop closes per tick (1: within the tick).
// Returns the explicit torque (with the gear's friction).
double drive_motor(btMultiBodyJointMotor& row, const MotorParams& m, double v_des, double v, double gain, double dt) {
  const TorqueRange range = motor_torque_range(m, v);
  row.setVelocityTarget(v_des, gain);
  row.setMaxAppliedImpulse(0.5 * (range.upper - range.lower) * dt);
  return 0.5 * (range.upper + range.lower) + motor_output(m, 0.0, v);  // + minus the friction torque
}

// The position loop of a motor-driven joint: v_des = v_ref + w e / (2 zeta)
// (the PD law below, with the reference's velocity fed forward) within the
// joint's velocity limit and what the motor reaches: a row that can never
// reach its target leaves the speed to the explicit torque, whose back-EMF
// slope -stall / no_load is far too stiff a damper for explicit steps.
double velocity_demand(double q_ref, double v_ref, double q, double v_limit, const MotorParams* m, ServoGains g) {
  const double w = 2.0 * M_PI * g.bandwidth_hz;
  const double v_max = m ? std::min(v_limit, kReachable * m->no_load_speed) : v_limit;
  return std::clamp(v_ref + w * (q_ref - q) / (2.0 * g.damping_ratio), -v_max, v_max);
}

// The share of the velocity error a drive's velocity loop closes per tick.
double velocity_loop_gain(const WorldOptions& o) {
  const double f = o.motor.velocity_loop_hz;
  return f > 0 ? 1.0 - std::exp(-2.0 * M_PI * f * o.dt) : 1.0;
}

// A compliant drive (SeriesCompliance) runs the same cascade on its own side:
// the position loop on its encoder, the velocity loop within its motor's
// force range (the URDF effort without a motor model), the spring-damper to
// the load taken implicitly. Its velocity loop holds it against the spring,
// so the load rings at the mode as measured on a held carriage. Returns the
// spring-damper's force on the joint.
double servo_compliant(SeriesCompliance& c, double q_ref, double v_ref, double x_load, double v_load, double g_along,
                       const HandJoint& joint, const MotorParams* m, const WorldOptions& o, ServoGains g) {
  const double v_des = velocity_demand(q_ref, v_ref, c.x, joint.velocity, m, g);
  const double need = c.force_for_velocity(c.v + velocity_loop_gain(o) * (v_des - c.v), x_load, v_load, g_along, o.dt);
  // motor_output subtracts the gear's friction: the loop asks for it on top.
  const double f = m ? motor_output(*m, need - motor_output(*m, 0.0, c.v), c.v)
                     : std::clamp(need, -joint.effort, joint.effort);
  return c.advance(f, x_load, v_load, g_along, o.dt);
}

// One tick of the servo law for a group of joints (the fingers, or the arm):
// tau = I (w^2 e + 2 zeta w de + qdd_ref), I the joint's inertia at the
// current pose; prismatic joints also carry their load's weight
// (feed-forward), as a real stage's current loop does. Motor-driven joints:
// drive_motor; compliant ones: servo_compliant.
void servo(btMultiBody& mb, const ServoTarget& ref, const std::vector<int>& links,
           const std::vector<HandJoint>& joints, const HandModel& hand, const std::vector<Eigen::Isometry3d>& T,
           const WorldOptions& o, const Drives& d) {
  const double w = 2.0 * M_PI * d.gains.bandwidth_hz, zeta = d.gains.damping_ratio;
  for (std::size_t j = 0; j < links.size(); ++j) {
    const int jl = joints[j].link, bl = links[j];
    const double q = mb.getJointPos(bl), v = mb.getJointVel(bl);
    const MotorParams* motor = d.motors.empty() ? nullptr : &d.motors[j];
    const double g_along = joints[j].prismatic ? o.gravity.dot(T[jl].linear() * hand.links()[jl].axis) : 0.0;
    if (d.compliance && (*d.compliance)[j].mass > 0) {
      mb.addJointTorque(bl, servo_compliant((*d.compliance)[j], ref.q(j), ref.qd(j), q, v, g_along, joints[j], motor, o, d.gains));
      continue;
    }
    if (!d.rows.empty() && d.rows[j]) {
      const double v_des = velocity_demand(ref.q(j), ref.qd(j), q, joints[j].velocity, motor, d.gains);
      mb.addJointTorque(bl, drive_motor(*d.rows[j], *motor, v_des, v, velocity_loop_gain(o), o.dt));
      continue;
    }
    const double I = inertia_beyond(hand, T, jl, joints[j].prismatic) + (d.added_mass.empty() ? 0.0 : d.added_mass[j]);
    double tau = I * (w * w * (ref.q(j) - q) + 2.0 * zeta * w * (ref.qd(j) - v)) + I * ref.qdd(j);
    if (joints[j].prismatic) tau -= I * g_along;
    // The motor's own limits replace the URDF's effort when it is modelled.
    tau = motor ? motor_output(*motor, tau, v) : std::clamp(tau, -joints[j].effort, joints[j].effort);
    mb.addJointTorque(bl, tau);
  }
}

}  // namespace

// A thrown ball is metres, metres per second and hundreds of rad/s; far
// beyond these the 1 ms Bullet step returns NaN.
constexpr double kMaxPosition = 100.0, kMaxSpeed = 100.0, kMaxSpin = 1e4, kMaxGravity = 1e3;

// Limits a catching experiment can use: a ball the hand can close around
// (5 mm to 0.2 m in radius, at most 10 kg), coefficients in their physical
// ranges, the ball's state and the table within kMax*.
void validate(const WorldOptions& o, const std::string& key_prefix) {
  const auto key = [&](const char* k) { return key_prefix + k; };
  check::in_open_closed(o.ball.radius, 0.005, 0.2, key("ball.radius"), " m");
  // From a ping-pong ball's 2.7 g down to 1 g: far lighter balls give NaN within the 1 ms step.
  check::in_closed(o.ball.mass, 1e-3, 10.0, key("ball.mass"), " kg");
  check::in_closed(o.ball.restitution, 0.0, 1.0, key("ball.restitution"));  // above 1 would create energy
  check::nonnegative(o.ball.friction, key("ball.friction"));
  check::nonnegative(o.ball.rolling_friction, key("ball.rolling_friction"));
  check::nonnegative(o.ball.spinning_friction, key("ball.spinning_friction"));
  // From a solid sphere (mass spread evenly, 0.4) down to a thin shell's 2/3; a
  // ball whose mass sat at its centre (0) would spin freely.
  check::in_closed(o.ball.inertia_factor, 0.1, 2.0 / 3.0, key("ball.inertia_factor"));
  const TableParams& t = o.table;
  check::in_closed(t.top_z, -kMaxPosition, kMaxPosition, key("table.top_z"), " m");
  check::in_closed(t.x_min, -kMaxPosition, kMaxPosition, key("table.x_min"), " m");
  check::in_open_closed(t.x_max, t.x_min, kMaxPosition, key("table.x_max"), " m");  // above x_min
  check::in_open_closed(t.y_half, 0.0, kMaxPosition, key("table.y_half"), " m");
  check::in_closed(t.backdrop_y, -kMaxPosition, kMaxPosition, key("table.backdrop_y"), " m");
  check::in_closed(t.restitution, 0.0, 1.0, key("table.restitution"));
  check::nonnegative(t.friction, key("table.friction"));
  validate(o.contact, key_prefix);
  validate(o.air, key_prefix);
  check::magnitude_at_most(o.release.position, kMaxPosition, key("release.position"), " m");
  check::magnitude_at_most(o.release.velocity, kMaxSpeed, key("release.velocity"), " m/s");
  check::magnitude_at_most(o.release.spin, kMaxSpin, key("release.spin"), " rad/s");
  check::in_open_closed(o.dt, 0.0, 0.01, key("dt"), " s");
  check::magnitude_at_most(o.gravity, kMaxGravity, key("gravity"), " m/s^2");
  check::number(o.bounce_lateral_velocity, key("bounce_lateral_velocity"));
  const ServoParams& v = o.servo;
  check::positive(v.joint1_acceleration, key("servo.joint1_acceleration"));
  check::positive(v.flexion_acceleration, key("servo.flexion_acceleration"));
  check::positive(v.damping_ratio, key("servo.damping_ratio"));
  check::positive(v.arm_linear_acceleration, key("servo.arm_linear_acceleration"));
  check::positive(v.arm_angular_acceleration, key("servo.arm_angular_acceleration"));
  check::in_open_closed(v.bandwidth_hz, 0.0, max_servo_bandwidth_hz(o.dt), key("servo.bandwidth_hz"),
                        " Hz (2 pi f dt <= 0.3)");
  if (o.motor.enabled) {
    const MotorOptions& m = o.motor;
    check::nonnegative(m.velocity_loop_hz, key("motor.velocity_loop_hz"));
    for (const auto& [name, p] : {std::pair<const char*, const MotorParams*>{"motor.joint1", &m.joint1},
                                  {"motor.joint2", &m.joint2}, {"motor.joint3", &m.joint3}, {"motor.arm_y", &m.arm_y},
                                  {"motor.arm_z", &m.arm_z}, {"motor.arm_roll", &m.arm_roll}})
      validate(*p, key(name));
  }
  if (o.arm.enabled) {
    check::in_closed(o.arm.y_added_mass, 0.0, 100.0, key("arm.y_added_mass"), " kg");
    check::in_closed(o.arm.z_added_mass, 0.0, 100.0, key("arm.z_added_mass"), " kg");
    // Explicit 1 kHz integration of the mode's spring needs omega dt well under 2.
    check::in_closed(o.arm.mode_hz, 0.0, 0.1 / o.dt, key("arm.mode_hz"), " Hz (0: rigid)");
    check::in_closed(o.arm.mode_damping, 0.0, 0.9, key("arm.mode_damping"));
    if (o.arm.mode_hz > 0 && !(o.arm.z_added_mass > 0))
      check::fail(key("arm.z_added_mass"), "must be > 0 with a structural mode (it is the mode's drive side)");
  }
}

// Explicit PD on coupled fingers rings above about 45 Hz at 1 kHz (measured).
double max_servo_bandwidth_hz(double dt) { return 0.3 / (2.0 * M_PI * dt); }

// Bullet's pools for contact manifolds and collision algorithms: its default
// of 4096 each is zeroed on every world's construction (half of it: 1.15 ->
// 0.58 ms). The hand's colliders pair only with the ball (build_colliders),
// so a world has at most a dozen pairs, and beyond a pool Bullet allocates
// from the heap.
namespace {
btDefaultCollisionConstructionInfo collision_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 64;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return info;
}
}  // namespace

// Everything Bullet, owned here and destroyed in reverse order.
struct World::Bullet {
  btDefaultCollisionConfiguration config{collision_pools()};
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::unique_ptr<btMultiBody> hand;
  std::unique_ptr<btDefaultMotionState> ball_motion;
  std::unique_ptr<btRigidBody> ball, backdrop;  // the table is analytic (table_bounce.hpp)
  TableContact table_contact;                   // of the last step
  // The velocity loops of motor-driven joints (MotorOptions), owned by `constraints`; null: none.
  std::vector<btMultiBodyJointMotor*> hand_motor_rows, arm_motor_rows;

  Bullet() {
    world = std::make_unique<btMultiBodyDynamicsWorld>(&dispatcher, &broadphase, &solver, &config);
  }
  ~Bullet() {
    for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
    for (auto& c : colliders) world->removeCollisionObject(c.get());
    if (hand) world->removeMultiBody(hand.get());
    for (auto* b : {ball.get(), backdrop.get()})
      if (b) world->removeRigidBody(b);
  }
  btCollisionShape* own(btCollisionShape* s) {
    shapes.emplace_back(s);
    return s;
  }
};

World::World(const HandModel& hand, WorldOptions options) : hand_(hand), options_(std::move(options)) {
  validate(options_);
  if (options_.q_initial.size() == 0) {
    const Eigen::MatrixX2d L = hand_.joint_limits();
    options_.q_initial = (L.col(0) + L.col(1)) / 2;
  }
  hand_.check_q(options_.q_initial, "q_initial");
  if (options_.arm_q_initial.size() == 0) options_.arm_q_initial = hand_.arm_q();
  hand_.set_arm_q(options_.arm_q_initial);  // checks size, NaN and limits
  reset();
}

World::~World() = default;

namespace {
btVector3 inertia_diag(const HandLink& L) { return btVector3(L.inertia(0, 0), L.inertia(1, 1), L.inertia(2, 2)); }

// The distal links, which carry the fingertip pads.
bool is_fingertip(const HandModel& hand, int link) {
  for (const auto& f : hand.fingers())
    if (f.tip_link == link) return true;
  return false;
}
}  // namespace

void World::build() {
  bt_ = std::make_unique<Bullet>();
  bt_->world->setGravity(bt(options_.gravity));
  build_hand();
  build_colliders();
  build_joint_limits();
  build_ball_and_backdrop();
}

// The arm's stages as built (ArmStructure): the mass each link gets in Bullet
// beyond the URDF's, at its centre of mass; sets arm_added_mass_, the mass
// each arm joint carries beyond the URDF's. With the structural mode, the z
// drive's mass moves with the y carriage in Bullet and along z in the
// drive's own state.
std::vector<double> World::arm_masses() {
  const auto& links = hand_.links();
  const ArmStructure& A = options_.arm;
  const bool mode = A.enabled && A.mode_hz > 0;
  std::vector<double> carried(links.size(), 0.0), added(links.size(), 0.0);
  for (std::size_t l = 0; A.enabled && l < links.size(); ++l) {
    if (links[l].name == "arm_y_carriage") {
      carried[l] = A.y_added_mass;
      added[l] = A.y_added_mass + (mode ? A.z_added_mass : 0.0);
    }
    if (links[l].name == "arm_z_carriage") {
      carried[l] = A.z_added_mass;
      added[l] = mode ? 0.0 : A.z_added_mass;
    }
  }
  arm_added_mass_.assign(hand_.n_arm_joints(), 0.0);
  for (std::size_t l = 0; l < links.size(); ++l)
    for (int a = static_cast<int>(l); a >= 0; a = links[a].parent)  // every arm joint l hangs on
      if (links[a].arm_joint >= 0 && hand_.arm_joints()[links[a].arm_joint].prismatic)
        arm_added_mass_[links[a].arm_joint] += carried[l];
  return added;
}

// The hand: the root link is the fixed base; links keep their URDF order
// (parents first), Bullet link i is HandModel link i + 1. Each Bullet link
// frame sits at the link's centre of mass with the URDF link's orientation
// (the inertia tensor's diagonal is used: exact for principal-axis links).
void World::build_hand() {
  const auto& links = hand_.links();
  const int n_links = static_cast<int>(links.size()) - 1;
  const std::vector<double> added = arm_masses();
  bt_->hand = std::make_unique<btMultiBody>(n_links, 0.0, inertia_diag(links[0]), true, false);
  btMultiBody& mb = *bt_->hand;
  mb.setBaseWorldTransform(bt(Eigen::Isometry3d(hand_.base() * Eigen::Translation3d(links[0].com))));
  joint_link_.assign(hand_.n_joints(), -1);
  arm_link_.assign(hand_.n_arm_joints(), -1);
  for (int l = 1; l <= n_links; ++l) {
    const HandLink& L = links[l];
    const HandLink& P = links[L.parent];
    const btQuaternion rot_parent_to_this = bt(Eigen::Matrix3d(L.origin.linear().transpose()));
    const btVector3 parent_com_to_pivot = bt(Eigen::Vector3d(L.origin.translation() - P.com));
    const btVector3 pivot_to_com = bt(L.com);
    const bool prismatic = (L.arm_joint >= 0 && hand_.arm_joints()[L.arm_joint].prismatic) ||
                           (L.joint >= 0 && hand_.joints()[L.joint].prismatic);
    if (prismatic) {
      mb.setupPrismatic(l - 1, L.mass + added[l], inertia_diag(L), L.parent - 1, rot_parent_to_this, bt(L.axis),
                        parent_com_to_pivot, pivot_to_com, true);
      (L.joint >= 0 ? joint_link_[L.joint] : arm_link_[L.arm_joint]) = l - 1;
    } else if (L.joint >= 0 || L.arm_joint >= 0) {
      mb.setupRevolute(l - 1, L.mass + added[l], inertia_diag(L), L.parent - 1, rot_parent_to_this, bt(L.axis),
                       parent_com_to_pivot, pivot_to_com, true);
      (L.joint >= 0 ? joint_link_[L.joint] : arm_link_[L.arm_joint]) = l - 1;
    } else {
      mb.setupFixed(l - 1, L.mass + added[l], inertia_diag(L), L.parent - 1, rot_parent_to_this, parent_com_to_pivot,
                    pivot_to_com, true);
    }
  }
  mb.finalizeMultiDof();
  mb.setCanSleep(false);
  mb.setHasSelfCollision(false);  // the planner keeps fingers apart; palm-finger contact is not modelled
  mb.setLinearDamping(0.0);
  mb.setAngularDamping(0.0);
  bt_->world->addMultiBody(&mb);
}

// The broadphase group of the hand's colliders (beyond Bullet's predefined ones).
constexpr int kHandGroup = 64;

namespace {
// The farthest a primitive reaches from its own origin.
double extent(const Primitive& p) {
  switch (p.kind) {
    case Primitive::Kind::Sphere: return p.radius;
    case Primitive::Kind::Cylinder: return std::hypot(p.length / 2, p.radius);
    case Primitive::Kind::Box: return p.size.norm() / 2;
  }
  return 0.0;
}
}  // namespace

// Colliders: a compound of the link's primitives, placed relative to its COM.
void World::build_colliders() {
  btMultiBody& mb = *bt_->hand;
  const auto& links = hand_.links();
  for (int l = 0; l < static_cast<int>(links.size()); ++l) {
    const HandLink& L = links[l];
    if (L.collisions.empty()) continue;
    auto* compound = new btCompoundShape();
    bt_->own(compound);
    for (const auto& p : L.collisions)
      compound->addChildShape(bt(Eigen::Isometry3d(Eigen::Translation3d(-L.com) * p.origin)), bt_->own(make_shape(p)));
    for (const auto& p : L.collisions) link_reach_ = std::max(link_reach_, p.origin.translation().norm() + extent(p));
    auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, l - 1);
    col->setCollisionShape(compound);
    col->setFriction(options_.ball.friction);  // enters Bullet's rolling-friction product with the ball's
    col->setUserIndex(l);
    use_contact_material(*col, is_fingertip(hand_, l) ? &options_.contact.fingertip : &options_.contact.link);
    // The hand's links in a group of their own that collides only with the
    // ball: self-collision is off, so a hand-hand pair could only reach the
    // narrowphase to be rejected there (78 pairs a step), and the static
    // backdrop is out of the hand's reach.
    bt_->world->addCollisionObject(col.get(), kHandGroup,
                                   btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter ^ kHandGroup);
    if (l == 0) mb.setBaseCollider(col.get());
    else mb.getLink(l - 1).m_collider = col.get();
    bt_->colliders.push_back(std::move(col));
  }
}

// Joint limits (constraint rows only when a limit is reached) and the servo
// references, finger joints and arm joints.
void World::build_joint_limits() {
  btMultiBody& mb = *bt_->hand;
  const auto add_limit = [&](int link, double lower, double upper) {
    auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(&mb, link, lower, upper);
    bt_->world->addMultiBodyConstraint(limit.get());
    bt_->constraints.push_back(std::move(limit));
  };
  const auto& joints = hand_.joints();
  for (int j = 0; j < hand_.n_joints(); ++j) add_limit(joint_link_[j], joints[j].lower, joints[j].upper);
  Eigen::VectorXd a_max(hand_.n_joints());
  for (const auto& F : hand_.fingers())
    for (std::size_t k = 0; k < F.joints.size(); ++k)
      a_max(F.joints[k]) = k == 0 ? options_.servo.joint1_acceleration : options_.servo.flexion_acceleration;
  const Eigen::MatrixX2d L = hand_.joint_limits();
  reference_ = JointReference(L.col(0), L.col(1), hand_.velocity_limits(), a_max);
  const auto& arm = hand_.arm_joints();
  const Eigen::MatrixX2d LA = hand_.arm_joint_limits();
  Eigen::VectorXd arm_a_max(hand_.n_arm_joints());
  for (int k = 0; k < hand_.n_arm_joints(); ++k) {
    arm_a_max(k) = arm[k].prismatic ? options_.servo.arm_linear_acceleration : options_.servo.arm_angular_acceleration;
    add_limit(arm_link_[k], LA(k, 0), LA(k, 1));
  }
  // A real drive's profile generator keeps its acceleration limit
  // (JointReference::set_strict) and plans the arm's moves at 85 % of it: the
  // position loop's corrections ride on the profile, and the stage's measured
  // acceleration (10 ms average) must stay within the limit.
  const bool real_drives = options_.motor.enabled || options_.arm.enabled;
  arm_reference_ = JointReference(LA.col(0), LA.col(1), hand_.arm_velocity_limits(),
                                  real_drives ? Eigen::VectorXd(0.85 * arm_a_max) : arm_a_max);
  // The fingers' references are strict with their motors only: without them
  // the explicit PD would follow a reference that passes the closing target.
  reference_.set_strict(options_.motor.enabled);
  arm_reference_.set_strict(real_drives);
  choose_motors();
  build_arm_mode();
  add_motor_rows();
}

// A velocity-motor row per motor-driven joint (a compliant one runs its own: servo_compliant).
void World::add_motor_rows() {
  btMultiBody& mb = *bt_->hand;
  const auto add = [&](int link) {
    auto row = std::make_unique<DriveRow>(&mb, link, 0.0, 0.0);
    btMultiBodyJointMotor* raw = row.get();
    bt_->world->addMultiBodyConstraint(raw);
    bt_->constraints.push_back(std::move(row));
    return raw;
  };
  bt_->hand_motor_rows.clear();
  bt_->arm_motor_rows.clear();
  if (hand_motors_.empty()) return;
  for (int j = 0; j < hand_.n_joints(); ++j) bt_->hand_motor_rows.push_back(add(joint_link_[j]));
  for (int k = 0; k < hand_.n_arm_joints(); ++k)
    bt_->arm_motor_rows.push_back(arm_compliance_[k].mass > 0 ? nullptr : add(arm_link_[k]));
}

// The z stage's structural mode (ArmStructure): a spring-damper between its
// drive's mass and the load m_l beyond the joint (the hand on its column),
// the mode as a tap test measures it with the carriage held by its servo:
// k = m_l omega^2, c = 2 zeta m_l omega (omega = 2 pi mode_hz). The drive's
// velocity loop holds its carriage (servo_compliant), so the held value is
// the one a move excites and the shaper's; a free carriage would ring at
// mode_hz sqrt(1 + m_l / m_drive) (84 Hz for 1.7 kg on a 0.5 kg forcer).
void World::build_arm_mode() {
  arm_compliance_.assign(hand_.n_arm_joints(), SeriesCompliance{});
  arm_shaper_ = InputShaper();
  const ArmStructure& A = options_.arm;
  // A hand alone (paper and predictive modes) has no stage to ring on.
  if (!A.enabled || A.mode_hz <= 0 || hand_.n_arm_joints() == 0) return;
  const auto& arm = hand_.arm_joints();
  const auto it = std::find_if(arm.begin(), arm.end(), [](const HandJoint& j) { return j.name == "arm_z"; });
  if (it == arm.end() || !it->prismatic) throw std::invalid_argument("arm.mode_hz: the arm has no prismatic arm_z stage");
  const double load = inertia_beyond(hand_, hand_.link_poses(options_.q_initial), it->link, true);
  const double omega = 2.0 * M_PI * A.mode_hz;
  SeriesCompliance& c = arm_compliance_[it - arm.begin()];
  c.mass = A.z_added_mass;
  c.stiffness = load * omega * omega;
  c.damping = 2.0 * A.mode_damping * load * omega;
  if (A.input_shaping) arm_shaper_ = InputShaper(A.mode_hz, A.mode_damping, options_.dt);
}

// Joint k of a finger gets the motor of joint k + 1, its current limit no
// higher than the joint's URDF effort (the seed's force times the joint's
// lever: the thumb's shorter joint 2 gets less); an arm joint the motor of its name.
void World::choose_motors() {
  hand_motors_.clear();
  arm_motors_.clear();
  const MotorOptions& m = options_.motor;
  if (!m.enabled) return;
  hand_motors_.resize(hand_.n_joints());
  for (const auto& F : hand_.fingers())
    for (std::size_t k = 0; k < F.joints.size(); ++k) {
      MotorParams& p = hand_motors_[F.joints[k]];
      p = k == 0 ? m.joint1 : k == 1 ? m.joint2 : m.joint3;
      p.peak_torque = std::min(p.peak_torque, hand_.joints()[F.joints[k]].effort);
    }
  for (const auto& J : hand_.arm_joints()) {
    if (J.name == "arm_y") arm_motors_.push_back(m.arm_y);
    else if (J.name == "arm_z") arm_motors_.push_back(m.arm_z);
    else if (J.name == "arm_roll") arm_motors_.push_back(m.arm_roll);
    else throw std::invalid_argument("motor: no motor for the arm joint '" + J.name + "' (arm_y, arm_z, arm_roll)");
  }
}

// The backdrop and the ball (the table is not a Bullet body: see table_bounce.hpp).
void World::build_ball_and_backdrop() {
  auto& w = *bt_->world;
  auto make_static = [&](const Eigen::Vector3d& half, const Eigen::Vector3d& center, double restitution,
                         double friction, int id) {
    btCollisionShape* shape = bt_->own(new btBoxShape(bt(half)));
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform.setOrigin(bt(center));
    auto body = std::make_unique<btRigidBody>(info);
    body->setRestitution(restitution);
    body->setFriction(friction);
    // No rolling/spinning friction of its own: Bullet combines them as
    // r_a f_b + f_a r_b, so the ball's own coefficients set the effect.
    body->setUserIndex(id);
    w.addRigidBody(body.get());
    return body;
  };
  const TableParams& t = options_.table;
  bt_->backdrop = make_static(Eigen::Vector3d(1.0, 0.01, 0.6), Eigen::Vector3d(0.4, t.backdrop_y + 0.01, 0.0), 0.5,
                              0.5, -3);

  // The ball.
  const BallParams& b = options_.ball;
  btCollisionShape* sphere = bt_->own(new btSphereShape(b.radius));
  const btVector3 inertia = btVector3(1, 1, 1) * (b.inertia_factor * b.mass * b.radius * b.radius);
  bt_->ball_motion = std::make_unique<btDefaultMotionState>();
  btRigidBody::btRigidBodyConstructionInfo info(b.mass, bt_->ball_motion.get(), sphere, inertia);
  bt_->ball = std::make_unique<btRigidBody>(info);
  bt_->ball->setRestitution(b.restitution);
  bt_->ball->setFriction(b.friction);
  bt_->ball->setRollingFriction(b.rolling_friction);
  bt_->ball->setSpinningFriction(b.spinning_friction);
  bt_->ball->setActivationState(DISABLE_DEACTIVATION);
  bt_->ball->setDamping(0.0, 0.0);
  bt_->ball->setUserIndex(-1);
  w.addRigidBody(bt_->ball.get());
}

void World::reset() {
  // A fresh Bullet world: contact caches and warm starts would otherwise make
  // a reset run differ from the first one.
  build();
  steps_ = 0;
  bounced_ = false;
  rest_steps_ = 0;
  hand_impedance_ = {};
  set_arm_state(options_.arm_q_initial);
  set_hand_state(options_.q_initial);
  const Release& r = options_.release;
  set_ball(r.position, r.velocity, r.spin);
}

namespace {
// The hand counts as at rest below this joint speed (rad/s, m/s) over this
// many steps in a row (one is not enough: a hand placed at rest starts to
// sag under gravity): its residual settling after the start is ~1e-13 within
// 0.15 s.
constexpr double kRestSpeed = 1e-9;
constexpr int kRestSteps = 10;
// The ball counts as far beyond a link's reach plus what it flies in this
// time, plus a gap: the hand wakes 20 ticks before any contact could start.
constexpr double kWakeLead = 0.02, kWakeGap = 0.01;

bool at_rest(const JointReference& ref) {
  return ref.velocity().isZero() && ref.position() == ref.target();
}
}  // namespace

void World::step(int n) {
  if (n < 0) throw std::invalid_argument("step count must be >= 0");
  for (int s = 0; s < n; ++s) {
    if (hand_asleep() && !settled(asleep_poses_)) set_hand_asleep(false);
    if (!hand_asleep()) {
      // The inertia about a joint changes several-fold as a finger curls;
      // gains from a stale value would make the explicit servo ring or diverge.
      // One set of link poses serves both groups.
      const auto T = hand_.link_poses(q());
      rest_steps_ = options_.sleep_settled_hand && settled(T) ? rest_steps_ + 1 : 0;
      if (rest_steps_ < kRestSteps) {
        drive(T);
      } else {  // no torque this step: Bullet would keep a sleeping body's for its wake-up
        asleep_poses_ = T;
        set_hand_asleep(true);
      }
    }
    bt_->ball->applyCentralForce(bt(aerodynamic_force(options_.air, options_.ball.radius, ball_velocity(), ball_spin())));
    bt_->world->stepSimulation(options_.dt, 0);  // exactly one internal step; clears the torques
    sync_arm();
    resolve_table();
    ++steps_;
  }
}

// The servos of the hand's joints and of the arm's, for this step.
void World::drive(const std::vector<Eigen::Isometry3d>& T) {
  btMultiBody& mb = *bt_->hand;
  static const std::vector<double> none;
  static InputShaper pass_through;
  servo(mb, advance(reference_, pass_through, options_.dt), joint_link_, hand_.joints(), hand_, T, options_,
        {hand_motors_, bt_->hand_motor_rows, none, nullptr, hand_gains()});
  if (hand_.n_arm_joints() > 0)
    servo(mb, advance(arm_reference_, arm_shaper_, options_.dt), arm_link_, hand_.arm_joints(), hand_, T, options_,
          {arm_motors_, bt_->arm_motor_rows, arm_added_mass_, &arm_compliance_,
           {options_.servo.bandwidth_hz, options_.servo.damping_ratio}});
}

bool World::hand_asleep() const { return !bt_->hand->isAwake(); }

// The references at rest on their targets (no move under way or asked for),
// the joints still, and the ball far.
bool World::settled(const std::vector<Eigen::Isometry3d>& T) const {
  if (!at_rest(reference_) || qd().cwiseAbs().maxCoeff() >= kRestSpeed) return false;
  if (hand_.n_arm_joints() > 0 &&
      (!at_rest(arm_reference_) || arm_qd().cwiseAbs().maxCoeff() >= kRestSpeed || arm_shaper_.delay_ticks() > 0))
    return false;
  return ball_far(T);
}

bool World::ball_far(const std::vector<Eigen::Isometry3d>& T) const {
  const Eigen::Vector3d p = ball_position();
  const double reach = link_reach_ + options_.ball.radius + ball_velocity().norm() * kWakeLead + kWakeGap;
  for (const auto& pose : T)
    if ((pose.translation() - p).norm() < reach) return false;
  return true;
}

// Bullet skips a multibody whose colliders are ISLAND_SLEEPING; with
// can-sleep on and an infinite threshold its own motion check keeps it so.
void World::set_hand_asleep(bool asleep) {
  btMultiBody& mb = *bt_->hand;
  rest_steps_ = 0;
  mb.setCanSleep(asleep);
  mb.setSleepThreshold(asleep ? std::numeric_limits<double>::infinity() : 0.0);
  mb.setSleepTimeout(0.0);
  asleep ? mb.goToSleep() : mb.wakeUp();
  for (auto& c : bt_->colliders) c->forceActivationState(asleep ? ISLAND_SLEEPING : ACTIVE_TAG);
}

TableSurface table_surface(const BallParams& ball, const TableParams& table) {
  TableSurface s;
  s.top_z = table.top_z;
  s.x_min = table.x_min;
  s.x_max = table.x_max;
  s.y_half = table.y_half;
  s.restitution = ball.restitution * table.restitution;  // combined as Bullet combines them
  s.friction = ball.friction * table.friction;
  s.rolling_friction = ball.rolling_friction;
  s.spinning_friction = ball.spinning_friction;
  s.inertia_factor = ball.inertia_factor;
  return s;
}

void World::set_hand_impedance(double bandwidth_hz, double damping_ratio) {
  if (bandwidth_hz == 0 && damping_ratio == 0) {
    hand_impedance_ = {};
    return;
  }
  check::in_open_closed(bandwidth_hz, 0.0, max_servo_bandwidth_hz(options_.dt), "hand impedance bandwidth_hz");
  check::positive(damping_ratio, "hand impedance damping_ratio");
  hand_impedance_ = {bandwidth_hz, damping_ratio};
}

ServoGains World::hand_gains() const {
  return hand_impedance_.bandwidth_hz > 0 ? hand_impedance_
                                          : ServoGains{options_.servo.bandwidth_hz, options_.servo.damping_ratio};
}

void World::resolve_table() {
  const BallParams& b = options_.ball;
  const TableSurface surface = table_surface(b, options_.table);
  BallState state{ball_position(), ball_velocity(), ball_spin()};
  bt_->table_contact = resolve_table_contact(state, surface, b.mass, b.radius, options_.dt, -options_.gravity.z());
  if (!bt_->table_contact.touching) return;
  if (!bounced_ && state.velocity.z() > 0) {
    bounced_ = true;
    state.velocity.y() += options_.bounce_lateral_velocity;
  }
  set_ball(state.position, state.velocity, state.spin);
}

void World::set_ball(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, const Eigen::Vector3d& spin) {
  check::magnitude_at_most(position, kMaxPosition, "position", " m");
  check::magnitude_at_most(velocity, kMaxSpeed, "velocity", " m/s");
  check::magnitude_at_most(spin, kMaxSpin, "spin", " rad/s");
  btTransform T;
  T.setIdentity();
  T.setOrigin(bt(position));
  btRigidBody& ball = *bt_->ball;
  ball.setWorldTransform(T);
  ball.getMotionState()->setWorldTransform(T);
  ball.setInterpolationWorldTransform(T);
  ball.setLinearVelocity(bt(velocity));
  ball.setAngularVelocity(bt(spin));
  ball.setInterpolationLinearVelocity(bt(velocity));
  ball.setInterpolationAngularVelocity(bt(spin));
  ball.clearForces();
  ball.activate(true);
}

Eigen::Vector3d World::ball_position() const { return eig(bt_->ball->getWorldTransform().getOrigin()); }
Eigen::Vector3d World::ball_velocity() const { return eig(bt_->ball->getLinearVelocity()); }
Eigen::Vector3d World::ball_spin() const { return eig(bt_->ball->getAngularVelocity()); }

namespace {
// Positions (or velocities) of the Bullet links that carry the given joints.
Eigen::VectorXd joint_state(const btMultiBody& mb, const std::vector<int>& links, bool velocity) {
  Eigen::VectorXd v(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) v(i) = velocity ? mb.getJointVel(links[i]) : mb.getJointPos(links[i]);
  return v;
}
}  // namespace

Eigen::VectorXd World::q() const { return joint_state(*bt_->hand, joint_link_, false); }
Eigen::VectorXd World::qd() const { return joint_state(*bt_->hand, joint_link_, true); }

void World::set_joint_targets(const Eigen::VectorXd& q) { reference_.set_target(q); }

Eigen::VectorXd World::servo_stiffness() const {
  const auto T = hand_.link_poses(q());
  const double w = 2.0 * M_PI * hand_gains().bandwidth_hz;  // the impedance in force, if one is set
  Eigen::VectorXd k(hand_.n_joints());
  for (int j = 0; j < hand_.n_joints(); ++j)
    k(j) = inertia_beyond(hand_, T, hand_.joints()[j].link, hand_.joints()[j].prismatic) * w * w;
  return k;
}

Eigen::VectorXd World::arm_q() const { return joint_state(*bt_->hand, arm_link_, false); }
Eigen::VectorXd World::arm_qd() const { return joint_state(*bt_->hand, arm_link_, true); }

void World::set_arm_targets(const Eigen::VectorXd& q_a) { arm_reference_.set_target(q_a); }

void World::sync_arm() {
  if (hand_.n_arm_joints() == 0) return;
  // The limit constraints allow a sliver of overshoot; the model takes none.
  const Eigen::MatrixX2d L = hand_.arm_joint_limits();
  hand_.set_arm_q(arm_q().cwiseMax(L.col(0)).cwiseMin(L.col(1)));
}

namespace {
// Teleport joints to `q` at rest, and move the colliders with the links now
// rather than at the next step.
void place_joints(btMultiBody& mb, const std::vector<int>& links, const Eigen::VectorXd& q) {
  for (std::size_t i = 0; i < links.size(); ++i) {
    mb.setJointPos(links[i], q(i));
    mb.setJointVel(links[i], 0.0);
  }
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb.forwardKinematics(scratch_q, scratch_m);
  mb.updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
}
}  // namespace

// A compliant drive stands at q_a and its load where the spring holds its
// weight (g_along / omega^2 below it, 0.16 mm at 40 Hz), so that the mode
// starts at rest.
void World::set_arm_state(const Eigen::VectorXd& q_a) {
  hand_.set_arm_q(q_a);  // checks size, NaN and limits
  if (hand_asleep()) set_hand_asleep(false);
  rest_steps_ = 0;  // placed at rest is not settled under its loads
  Eigen::VectorXd load = q_a;
  const auto T = hand_.link_poses(q());
  for (std::size_t k = 0; k < arm_compliance_.size(); ++k) {
    SeriesCompliance& c = arm_compliance_[k];
    c.x = q_a(k);
    c.v = 0.0;
    if (c.mass <= 0) continue;
    const HandJoint& J = hand_.arm_joints()[k];
    const double weight = inertia_beyond(hand_, T, J.link, true) * options_.gravity.dot(T[J.link].linear() * hand_.links()[J.link].axis);
    load(k) += weight / c.stiffness;
  }
  place_joints(*bt_->hand, arm_link_, load);
  arm_reference_.reset(q_a);
  if (arm_shaper_.delay_ticks() > 0) arm_shaper_.reset(q_a);
}

void World::set_hand_state(const Eigen::VectorXd& q) {
  hand_.check_q(q, "q");
  if (hand_asleep()) set_hand_asleep(false);
  rest_steps_ = 0;  // placed at rest is not settled under its loads
  place_joints(*bt_->hand, joint_link_, q);
  reference_.reset(q);
}

std::vector<std::pair<std::string, std::string>> World::overlapping_pairs() const {
  const auto name = [&](const btBroadphaseProxy* p) -> std::string {
    const int id = static_cast<const btCollisionObject*>(p->m_clientObject)->getUserIndex();
    return id >= 0 ? hand_.links()[id].name : id == -1 ? "ball" : "backdrop";
  };
  std::vector<std::pair<std::string, std::string>> out;
  const btBroadphasePairArray& pairs = bt_->world->getPairCache()->getOverlappingPairArray();
  for (int i = 0; i < pairs.size(); ++i) out.emplace_back(name(pairs[i].m_pProxy0), name(pairs[i].m_pProxy1));
  return out;
}

std::vector<WorldContact> World::contacts() const {
  std::vector<WorldContact> out;
  if (bt_->table_contact.touching) {
    WorldContact c;
    c.body = "table";
    c.point = bt_->table_contact.point;
    c.normal = Eigen::Vector3d::UnitZ();
    c.normal_force = bt_->table_contact.normal_impulse / options_.dt;
    out.push_back(c);
  }
  const btCollisionObject* ball = bt_->ball.get();
  const int n = bt_->dispatcher.getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = bt_->dispatcher.getManifoldByIndexInternal(i);
    const bool ball_is_a = m->getBody0() == ball, ball_is_b = m->getBody1() == ball;
    if (!ball_is_a && !ball_is_b) continue;
    const btCollisionObject* other = ball_is_a ? m->getBody1() : m->getBody0();
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& pt = m->getContactPoint(k);
      if (pt.getDistance() > 1e-4) continue;  // speculative points ahead of contact
      WorldContact c;
      const int id = other->getUserIndex();
      if (id >= 0) {
        c.link = id;
        c.body = hand_.links()[id].name;
        c.finger = hand_.links()[id].finger;
      } else {
        c.body = "backdrop";
      }
      // m_normalWorldOnB points from B toward A; we want it from the other body into the ball.
      const Eigen::Vector3d nB = eig(pt.m_normalWorldOnB);
      c.normal = ball_is_a ? nB : Eigen::Vector3d(-nB);
      c.point = eig(ball_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
      c.normal_force = pt.getAppliedImpulse() / options_.dt;
      // Bullet's friction impulses act on body A along the lateral directions; the ball's share has A's sign.
      const Eigen::Vector3d lateral = eig(pt.m_lateralFrictionDir1) * pt.m_appliedImpulseLateral1 +
                                      eig(pt.m_lateralFrictionDir2) * pt.m_appliedImpulseLateral2;
      c.tangential_force = (ball_is_a ? lateral : Eigen::Vector3d(-lateral)) / options_.dt;
      c.depth = std::max(0.0, -static_cast<double>(pt.getDistance()));
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace ndacatch
