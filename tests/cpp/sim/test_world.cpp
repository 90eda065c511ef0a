#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ndacatch/parsers/urdf.hpp"
#include "ndacatch/sim/table_bounce.hpp"
#include "ndacatch/sim/world.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;

namespace {
WorldOptions open_air() { return test::far_ball_world(); }
}  // namespace

TEST(World, FreeFlightFollowsTheBallisticPath) {
  World w(nda(), open_air());
  const Eigen::Vector3d p0 = w.ball_position(), v0 = w.ball_velocity();
  w.step(300);
  const double t = w.time();
  EXPECT_NEAR(t, 0.3, 1e-12);
  const Eigen::Vector3d g(0, 0, -9.81);
  const Eigen::Vector3d expect = p0 + v0 * t + 0.5 * g * t * t;
  // Semi-implicit Euler's error is g t dt / 2 = 1.5 mm here; allow it.
  EXPECT_LT((w.ball_position() - expect).norm(), 0.5 * 9.81 * t * 1e-3 + 1e-6);
  EXPECT_LT((w.ball_velocity() - (v0 + g * t)).norm(), 1e-9);
}

TEST(World, BounceApexFollowsTheRestitution) {
  WorldOptions o;
  o.release.position = Eigen::Vector3d(0.7, 0.0, 0.2);
  o.release.velocity = Eigen::Vector3d::Zero();
  World w(nda(), o);
  const double r = o.ball.radius, floor = o.table.top_z + r;
  const double e = o.ball.restitution * o.table.restitution;
  double h0 = w.ball_position().z() - floor, apex = -1, prev_vz = 0;
  bool bounced = false;
  for (int i = 0; i < 1500 && apex < 0; ++i) {
    w.step();
    const double vz = w.ball_velocity().z();
    if (vz > 0) bounced = true;
    if (bounced && prev_vz > 0 && vz <= 0) apex = w.ball_position().z() - floor;
    prev_vz = vz;
  }
  ASSERT_GT(apex, 0);
  EXPECT_NEAR(apex / h0, e * e, 0.03);  // the apex height scales with e^2
}

TEST(World, EnergyNeverGrows) {
  WorldOptions o;
  o.release.position = Eigen::Vector3d(0.7, 0.0, 0.2);
  o.release.velocity = Eigen::Vector3d(-0.3, 0.1, 0.0);
  World w(nda(), o);
  const double m = o.ball.mass;
  auto energy = [&] {
    const double I = 0.4 * m * o.ball.radius * o.ball.radius;
    return 0.5 * m * w.ball_velocity().squaredNorm() + 0.5 * I * w.ball_spin().squaredNorm() +
           m * 9.81 * w.ball_position().z();
  };
  double e_max = energy();
  for (int i = 0; i < 1500; ++i) {
    w.step();
    const double e = energy();
    EXPECT_LE(e, e_max + 1e-3 * e_max + 1e-6) << "t = " << w.time();
    e_max = std::max(e_max, e);
  }
}

TEST(World, SameSetupSameRun) {
  World a(nda()), b(nda());
  a.step(500);
  b.step(500);
  EXPECT_EQ(a.ball_position(), b.ball_position());
  a.reset();
  a.step(500);
  EXPECT_EQ(a.ball_position(), b.ball_position());
  EXPECT_EQ(a.q(), b.q());
}

// Joint 1 through 180 degrees in about 0.3 s (seed 000, II-A) and a small
// pre-shaping move well under 0.05 s, within the URDF limits.
TEST(World, ServoStepsMatchTheSeedFigures) {
  World w(nda(), open_air());
  const Eigen::MatrixX2d L = nda().joint_limits();
  Eigen::VectorXd q = w.q();
  q(3) = L(3, 0);
  w.set_hand_state(q);
  q(3) = L(3, 1);  // finger 2, joint 1: -90 -> +90 degrees
  w.set_joint_targets(q);
  double t_reach = -1;
  const Eigen::VectorXd vmax = nda().velocity_limits();
  for (int i = 0; i < 600; ++i) {
    w.step();
    EXPECT_LE(std::abs(w.qd()(3)), vmax(3) * 1.15);
    EXPECT_GE(w.q()(3), L(3, 0) - 0.02);
    EXPECT_LE(w.q()(3), L(3, 1) + 0.02);
    if (t_reach < 0 && std::abs(w.q()(3) - L(3, 1)) < 0.02) t_reach = w.time();
  }
  ASSERT_GT(t_reach, 0);
  EXPECT_NEAR(t_reach, 0.30, 0.03);

  // A 10 degree move of every flexion joint.
  const Eigen::VectorXd start = w.q();
  Eigen::VectorXd goal = start;
  for (int j : {1, 2, 4, 5, 7, 8}) goal(j) += 10 * M_PI / 180;
  w.set_joint_targets(goal);
  double t0 = w.time(), t_small = -1;
  for (int i = 0; i < 100 && t_small < 0; ++i) {
    w.step();
    if ((w.q() - goal).cwiseAbs().maxCoeff() < 0.5 * M_PI / 180) t_small = w.time() - t0;
  }
  ASSERT_GT(t_small, 0);
  EXPECT_LT(t_small, 0.03);  // the seed: "less than 0.05 sec"
}

TEST(World, ContactsNameTheBodies) {
  WorldOptions o;
  o.release.position = Eigen::Vector3d(0.7, 0.0, o.table.top_z + o.ball.radius + 0.001);
  o.release.velocity = Eigen::Vector3d::Zero();
  World w(nda(), o);
  w.step(200);  // resting on the table
  const auto cs = w.contacts();
  ASSERT_FALSE(cs.empty());
  EXPECT_EQ(cs[0].body, "table");
  EXPECT_NEAR(cs[0].normal.z(), 1.0, 1e-6);
  double f = 0;
  for (const auto& c : cs) f += c.normal_force;
  EXPECT_NEAR(f, o.ball.mass * 9.81, 0.05 * o.ball.mass * 9.81);
  // A ball dropped onto a fingertip touches that finger.
  World h(nda(), open_air());
  const Eigen::Vector3d tip = nda().fingertip_center(h.q(), 1);
  h.set_ball(tip + Eigen::Vector3d(0, 0, 0.031 + 0.009 + 0.002), Eigen::Vector3d::Zero());
  bool touched = false;
  for (int i = 0; i < 40 && !touched; ++i) {
    h.step();
    for (const auto& c : h.contacts()) touched |= c.finger == 1;
  }
  EXPECT_TRUE(touched);
}

TEST(World, BadInputIsAClearError) {
  World w(nda());
  EXPECT_THROW(w.set_ball(Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(w.set_joint_targets(Eigen::VectorXd::Zero(3)), std::invalid_argument);
  EXPECT_THROW(w.set_joint_targets(Eigen::VectorXd::Constant(9, NAN)), std::invalid_argument);
  EXPECT_THROW(w.step(-1), std::invalid_argument);
  WorldOptions o;
  o.ball.mass = -1;
  EXPECT_THROW(World(nda(), o), std::invalid_argument);
  o = WorldOptions{};
  o.ball.restitution = 1.5;
  EXPECT_THROW(World(nda(), o), std::invalid_argument);
}

namespace {
std::string validation_error(const WorldOptions& o, const std::string& prefix = "") {
  try {
    validate(o, prefix);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(World, ValidateNamesTheScenarioKey) {
  EXPECT_EQ(validation_error(WorldOptions{}), "no error");
  WorldOptions o;
  o.ball.radius = 0.25;
  EXPECT_EQ(validation_error(o), "ball.radius must be in (0.005, 0.2] m");
  EXPECT_EQ(validation_error(o, "scenario: "), "scenario: ball.radius must be in (0.005, 0.2] m");
  o = WorldOptions{};
  o.ball.mass = 20;
  EXPECT_EQ(validation_error(o), "ball.mass must be in [0.001, 10] kg");
  o.ball.mass = 5e-324;  // a denormal mass turns the ball's state NaN within a step
  EXPECT_EQ(validation_error(o), "ball.mass must be in [0.001, 10] kg");
  o = WorldOptions{};
  o.table.restitution = 1.5;
  EXPECT_EQ(validation_error(o, "world."), "world.table.restitution must be in [0, 1]");
  o = WorldOptions{};
  o.table.x_max = o.table.x_min;
  EXPECT_NE(validation_error(o).find("table.x_max must be in (0.15, 100] m"), std::string::npos);
  o = WorldOptions{};
  o.release.spin = Eigen::Vector3d(0, 2e4, 0);
  EXPECT_EQ(validation_error(o), "release.spin must be at most 10000 rad/s in magnitude");
  o = WorldOptions{};
  o.release.velocity.x() = NAN;
  EXPECT_EQ(validation_error(o), "release.velocity contains NaN or infinite values");
  o = WorldOptions{};
  o.servo.bandwidth_hz = 60;  // 2 pi 60 Hz 1 ms > 0.3
  EXPECT_NE(validation_error(o).find("servo.bandwidth_hz must be in (0, 47.7"), std::string::npos);
  o = WorldOptions{};
  o.servo.damping_ratio = 0;
  EXPECT_EQ(validation_error(o), "servo.damping_ratio must be finite and > 0, got 0.000000");
}

// A solid sphere that lands sliding leaves rolling at 5/7 of its horizontal
// speed when friction is high enough, and keeps it when friction is zero.
TEST(TableBounce, SlidingSphereLeavesRolling) {
  TableSurface t;
  t.restitution = 0.8;
  t.friction = 10.0;
  const double m = 0.05, r = 0.031;
  BallState b;
  b.position = Eigen::Vector3d(0, 0, r - 1e-3);
  b.velocity = Eigen::Vector3d(-2.0, 0.0, -2.5);
  const TableContact c = resolve_table_contact(b, t, m, r, 1e-3, 9.81);
  ASSERT_TRUE(c.touching);
  EXPECT_NEAR(b.velocity.x(), -2.0 * 5.0 / 7.0, 1e-12);
  EXPECT_NEAR(b.velocity.z(), 2.0, 1e-12);
  EXPECT_NEAR(b.spin.y(), b.velocity.x() / r, 1e-9);  // rolling: w_y = v_x / r
  EXPECT_NEAR(c.normal_impulse, m * 1.8 * 2.5, 1e-12);
  EXPECT_NEAR(b.position.z(), r + 0.8e-3, 1e-15);
  t.friction = 0.0;
  BallState s;
  s.position = Eigen::Vector3d(0, 0, r - 1e-3);
  s.velocity = Eigen::Vector3d(-2.0, 0.0, -2.5);
  resolve_table_contact(s, t, m, r, 1e-3, 9.81);
  EXPECT_EQ(s.velocity.x(), -2.0);
  EXPECT_EQ(s.spin.norm(), 0.0);
}

// Limited friction slides the whole impact: dv = mu (1 + e) |v_n|.
TEST(TableBounce, CoulombLimitedImpact) {
  TableSurface t;
  t.restitution = 0.5;
  t.friction = 0.1;
  BallState b;
  b.position = Eigen::Vector3d(0, 0, 0.03);
  b.velocity = Eigen::Vector3d(3.0, 0.0, -1.0);
  resolve_table_contact(b, t, 0.05, 0.031, 1e-3, 9.81);
  EXPECT_NEAR(b.velocity.x(), 3.0 - 0.1 * 1.5 * 1.0, 1e-12);
}

TEST(TableBounce, OffTheTableNothingHappens) {
  TableSurface t;
  t.x_max = 0.5;
  BallState b;
  b.position = Eigen::Vector3d(0.6, 0, 0.0);
  b.velocity = Eigen::Vector3d(0, 0, -1);
  EXPECT_FALSE(resolve_table_contact(b, t, 0.05, 0.031, 1e-3, 9.81).touching);
  EXPECT_EQ(b.velocity.z(), -1.0);
}

TEST(World, AbsurdBallStatesAreRejectedNotTurnedIntoNaN) {
  // Spins and speeds far beyond the limits would turn the ball's state into NaN within a few steps.
  World w(nda(), WorldOptions{});
  EXPECT_THROW(w.set_ball(Eigen::Vector3d(0.5, 0, 0.1), Eigen::Vector3d(-2, 0, 0), Eigen::Vector3d::Constant(3e88)),
               std::invalid_argument);
  EXPECT_THROW(w.set_ball(Eigen::Vector3d(0.5, 0, 0.1), Eigen::Vector3d(-1e6, 0, 0), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  w.set_ball(Eigen::Vector3d(0.5, 0, 0.1), Eigen::Vector3d(-100, 0, 0), Eigen::Vector3d(0, 1e4, 0));  // the limits
  w.step(50);
  EXPECT_TRUE(w.ball_position().allFinite() && w.ball_spin().allFinite() && w.q().allFinite());
  WorldOptions o;
  o.release.spin = Eigen::Vector3d::Constant(3e88);
  EXPECT_THROW(World(nda(), o), std::invalid_argument);
  WorldOptions big;
  big.ball.radius = 8e77;
  EXPECT_THROW(World(nda(), big), std::invalid_argument);
}

TEST(World, HandImpedanceSetsTheFingersStiffness) {
  // Held still against gravity, the ideal world's PD law tau = I (w^2 e + ...)
  // leaves a static error e = tau_g / (I w^2): half the bandwidth, four
  // times the error (while the sag is small enough to leave tau_g and I as they are).
  const auto sag = [](double bandwidth_hz) {
    World w(nda(), open_air());
    if (bandwidth_hz > 0) w.set_hand_impedance(bandwidth_hz, 1.0);
    const Eigen::VectorXd q = w.q();  // the middle of the ranges: no finger touches another
    w.set_joint_targets(q);
    w.step(400);
    return (w.q() - q).eval();
  };
  const Eigen::VectorXd stiff = sag(0), soft = sag(20.0);
  const double base = World(nda(), open_air()).options().servo.bandwidth_hz;
  Eigen::Index j;
  stiff.cwiseAbs().maxCoeff(&j);
  ASSERT_GT(std::abs(stiff(j)), 1e-4);
  EXPECT_NEAR(soft(j) / stiff(j), std::pow(base / 20.0, 2), 0.05 * std::pow(base / 20.0, 2));
  EXPECT_EQ(sag(base), stiff);  // the servo's own gains, set explicitly: the same run
}

TEST(World, HandImpedanceRejectsImpossibleGainsAndResets) {
  World w(nda(), open_air());
  EXPECT_THROW(w.set_hand_impedance(-1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(w.set_hand_impedance(1e4, 1.0), std::invalid_argument);
  EXPECT_THROW(w.set_hand_impedance(10.0, 0.0), std::invalid_argument);
  w.set_hand_impedance(10.0, 2.0);
  EXPECT_EQ(w.hand_gains().bandwidth_hz, 10.0);
  EXPECT_EQ(w.hand_gains().damping_ratio, 2.0);
  w.set_hand_impedance(0.0, 0.0);
  EXPECT_EQ(w.hand_gains().bandwidth_hz, w.options().servo.bandwidth_hz);
  w.set_hand_impedance(10.0, 2.0);
  w.reset();
  EXPECT_EQ(w.hand_gains().bandwidth_hz, w.options().servo.bandwidth_hz);
}

TEST(World, ServoStiffnessIsTheImpedanceInForce) {
  World w(nda(), open_air());
  const Eigen::VectorXd own = w.servo_stiffness();
  const double base = w.options().servo.bandwidth_hz;
  w.set_hand_impedance(15.0, 2.0);
  const Eigen::VectorXd soft = w.servo_stiffness();
  ASSERT_GT(own.minCoeff(), 0.0);
  for (Eigen::Index j = 0; j < own.size(); ++j)
    EXPECT_NEAR(soft(j) / own(j), std::pow(15.0 / base, 2), 1e-12) << "joint " << j;
  w.set_hand_impedance(0.0, 0.0);
  EXPECT_EQ(w.servo_stiffness(), own);
}
