// The motor model (sim/motor.hpp) and the seed's actuator figures (seed 000,
// II: fingertip 5.1 m/s and 28.5 N; joint 1 through 180 deg in about 0.3 s and
// along a 5.5 Hz sine without delay), each measured on the simulated joints
// and links of the Bullet world, with the motors of docs/realism.md (Actuators).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ndacatch/sim/motor.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/trial.hpp"

#include "fixtures.hpp"
#include "realistic_actuators.hpp"

using namespace ndacatch;
using ndacatch::test::nda;

namespace {
// A world whose ball is far away (the default), with or without the motors.
WorldOptions hand_only(bool motors) {
  WorldOptions o = test::far_ball_world();
  if (motors) o.motor = test::realistic_motors();
  return o;
}

constexpr double kSeedTipSpeed = 5.1, kSeedTipForce = 28.5;  // m/s, N (seed 000, II)
}  // namespace

TEST(Motor, TorqueSpeedLineAndCurrentLimit) {
  MotorParams m;
  m.stall_torque = 3.0;
  m.no_load_speed = 40.0;
  m.peak_torque = 1.0;
  // At rest the current limit bites; near the no-load speed the voltage does.
  EXPECT_DOUBLE_EQ(motor_torque_range(m, 0.0).upper, 1.0);
  EXPECT_DOUBLE_EQ(motor_torque_range(m, 0.0).lower, -1.0);
  EXPECT_NEAR(motor_torque_range(m, 36.0).upper, 3.0 * (1 - 36.0 / 40.0), 1e-12);
  EXPECT_NEAR(motor_torque_range(m, 40.0).upper, 0.0, 1e-12);
  EXPECT_LT(motor_torque_range(m, 44.0).upper, 0.0);      // beyond no-load speed it can only brake
  EXPECT_DOUBLE_EQ(motor_torque_range(m, 36.0).lower, -1.0);  // braking: back-EMF helps, current limits
  EXPECT_DOUBLE_EQ(motor_output(m, 0.5, 10.0), 0.5);      // within the range: as asked
  EXPECT_DOUBLE_EQ(motor_output(m, 5.0, 10.0), 1.0);
  m.viscous_friction = 0.01;
  m.coulomb_friction = 0.02;
  EXPECT_NEAR(motor_output(m, 0.5, 10.0), 0.5 - 0.1 - 0.02, 1e-9);
  EXPECT_DOUBLE_EQ(motor_output(m, 0.5, 0.0), 0.5);  // no friction torque at rest
}

TEST(Motor, BadParametersNameTheKey) {
  MotorParams m;
  m.no_load_speed = 0;
  EXPECT_EQ(test::message_of([&] { validate(m, "motor.joint2"); }),
            "motor.joint2.no_load_speed must be finite and > 0, got 0.000000");
  WorldOptions o = hand_only(true);
  o.motor.joint3.peak_torque = -1;
  EXPECT_EQ(test::message_of([&] { validate(o, "scenario: "); }),
            "scenario: motor.joint3.peak_torque must be finite and > 0, got -1.000000");
  o = hand_only(true);
  o.motor.arm_z.coulomb_friction = NAN;
  EXPECT_NE(test::message_of([&] { validate(o); }).find("motor.arm_z.coulomb_friction"), std::string::npos);
  o = hand_only(false);
  o.motor.joint1.stall_torque = -1;  // not checked while the motors are off
  EXPECT_EQ(test::message_of([&] { validate(o); }), "no error");
}

namespace {
// Fastest fingertip-centre speed (finite differences of the simulated links)
// of a full closing step of every flexion joint, from the open to the closed
// limit, and how often a joint's speed changed sign above half its limit (chatter).
std::pair<double, int> closing_step(bool motors) {
  World w(nda(), hand_only(motors));
  const Eigen::MatrixX2d L = nda().joint_limits();
  Eigen::VectorXd q = w.q();
  for (const auto& F : nda().fingers())
    for (std::size_t k = 1; k < F.joints.size(); ++k) q(F.joints[k]) = L(F.joints[k], 0);
  w.set_hand_state(q);
  for (const auto& F : nda().fingers())
    for (std::size_t k = 1; k < F.joints.size(); ++k) q(F.joints[k]) = L(F.joints[k], 1);
  w.set_joint_targets(q);
  double v_max = 0;
  int flips = 0;
  const Eigen::VectorXd limit = nda().velocity_limits();
  Eigen::VectorXd qd_before = w.qd();
  for (int i = 0; i < 150; ++i) {
    const Eigen::VectorXd before = w.q();
    w.step();
    for (int f = 0; f < nda().n_fingers(); ++f) {
      const double v = (nda().fingertip_center(w.q(), f) - nda().fingertip_center(before, f)).norm() / w.options().dt;
      v_max = std::max(v_max, v);
    }
    const Eigen::VectorXd qd = w.qd();
    for (Eigen::Index j = 0; j < qd.size(); ++j)
      flips += qd(j) * qd_before(j) < 0 && std::abs(qd(j)) > 0.5 * limit(j) && std::abs(qd_before(j)) > 0.5 * limit(j);
    qd_before = qd;
  }
  return {v_max, flips};
}
}  // namespace

TEST(SeedFigures, FingertipSpeedIsAtMostTheSeeds) {
  const double ideal = closing_step(false).first, motors = closing_step(true).first;
  std::printf("fingertip speed of a full closing step: %.2f m/s without motors, %.2f m/s with\n", ideal, motors);
  EXPECT_GT(ideal, kSeedTipSpeed);  // the ideal servo outruns the seed's hand
  EXPECT_LE(motors, kSeedTipSpeed);
  EXPECT_GT(motors, 0.85 * kSeedTipSpeed);  // and the motors are not slower than it needs
}

// The same step without motors makes joint 3 chatter at Bullet's velocity
// cap (the explicit per-joint servo on coupled joints 2 and 3); the motors'
// velocity loops, solved with the rest, do not.
TEST(SeedFigures, NoJointChattersInAClosingStep) {
  const int ideal = closing_step(false).second, motors = closing_step(true).second;
  std::printf("fast sign flips of a joint's speed in a full closing step: %d without motors, %d with\n", ideal, motors);
  EXPECT_GT(ideal, 10);
  EXPECT_EQ(motors, 0);
}

// The drives' profile generator stops on the tick grid: a motor-driven hand
// sent from anywhere in its range to mid-range targets comes to rest on them.
// (Its continuous braking rule left a joint 3 cycling at 3.2 rad/s from
// three of these eight starts.)
TEST(SeedFigures, TheDrivenHandComesToRestOnItsTargets) {
  std::mt19937 rng(0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::MatrixX2d L = nda().joint_limits();
  const Eigen::VectorXd mid = (L.col(0) + L.col(1)) / 2;
  for (int start = 0; start < 8; ++start) {
    WorldOptions o = hand_only(true);
    o.q_initial = L.col(0);
    for (int j = 0; j < nda().n_joints(); ++j) o.q_initial(j) += unit(rng) * (L(j, 1) - L(j, 0));
    World w(nda(), o);
    w.set_joint_targets(mid);
    w.step(800);
    double fastest = 0;
    for (int i = 0; i < 200; ++i) {
      w.step();
      fastest = std::max(fastest, w.qd().cwiseAbs().maxCoeff());
    }
    EXPECT_LT(fastest, 1e-6) << "start " << start;
    EXPECT_LT((w.q() - mid).cwiseAbs().maxCoeff(), 1e-3) << "start " << start;
  }
}

namespace {
// The seed's fingertip force: finger 2 straight and level (joints 2 and 3 at
// 0, its levers to the fingertip 90 and 35 mm) presses down on the ball,
// held in place under the fingertip (a 10 kg ball put back at rest every
// tick: a fixed obstacle, which the contacts' gentle position correction
// could not keep a 50 g ball from being pushed through), while its servo
// drives joints 2 and 3 toward their closed limits. The steady normal force of the finger on the ball, averaged over 0.1 s.
double pressing_force(bool motors) {
  WorldOptions o = hand_only(motors);
  o.q_initial = Eigen::VectorXd::Zero(nda().n_joints());
  const Eigen::Vector3d tip = nda().fingertip_center(o.q_initial, 1);
  const double r = o.ball.radius, tip_radius = nda().fingers()[1].tip_radius;
  const Eigen::Vector3d ball = tip - Eigen::Vector3d(0, 0, tip_radius + r + 1e-4);
  o.gravity = Eigen::Vector3d::Zero();
  o.ball.mass = 10.0;
  World w(nda(), o);
  Eigen::VectorXd press = o.q_initial;
  for (int j : nda().fingers()[1].joints) press(j) = j == nda().fingers()[1].joints[0] ? 0.0 : nda().joint_limits()(j, 1);
  w.set_joint_targets(press);
  double force = 0;
  for (int i = 0; i < 300; ++i) {
    w.set_ball(ball, Eigen::Vector3d::Zero());
    w.step();
    if (i < 200) continue;
    for (const auto& k : w.contacts())
      if (k.finger == 1) force += k.normal_force / 100;
  }
  return force;
}
}  // namespace

TEST(SeedFigures, FingertipForceIsAtMostTheSeeds) {
  const double ideal = pressing_force(false), motors = pressing_force(true);
  std::printf("straight finger pressing on a fixed ball: %.1f N without motors, %.1f N with\n", ideal, motors);
  EXPECT_LE(motors, kSeedTipForce + 0.05);  // the seed's figure to its three digits
  EXPECT_GT(motors, 0.9 * kSeedTipForce);  // the drives' current limit is the seed's force
}

// Joint 1 of finger 2 from -90 to +90 degrees: about 0.3 s (seed 000, II),
// never faster than its 12 rad/s.
TEST(SeedFigures, JointOneTurnsHalfACircleInAboutPointThreeSeconds) {
  World w(nda(), hand_only(true));
  const Eigen::MatrixX2d L = nda().joint_limits();
  Eigen::VectorXd q = w.q();
  q(3) = L(3, 0);
  w.set_hand_state(q);
  q(3) = L(3, 1);
  w.set_joint_targets(q);
  double t_reach = -1, v_max = 0;
  for (int i = 0; i < 600; ++i) {
    w.step();
    v_max = std::max(v_max, std::abs(w.qd()(3)));
    if (t_reach < 0 && std::abs(w.q()(3) - L(3, 1)) < 0.02) t_reach = w.time();
  }
  std::printf("joint 1 through 180 deg: %.3f s, peak %.2f rad/s\n", t_reach, v_max);
  ASSERT_GT(t_reach, 0);
  EXPECT_NEAR(t_reach, 0.30, 0.03);
  EXPECT_LE(v_max, nda().velocity_limits()(3) * 1.01);
}

// Joint 1 follows a 5.5 Hz sine of 15 degrees (the largest the seed's
// acceleration allows, docs/nda_hand.md) "without delay": the simulated
// joint's first harmonic, fitted by least squares over four periods, keeps
// >= 90 % of the amplitude and lags its reference by less than 5 degrees of
// phase (the motor and servo add no delay); the reference itself, a
// time-optimal chaser of the moving target, lags the target by ~20 degrees.
TEST(SeedFigures, JointOneTracksAFivePointFiveHertzSine) {
  World w(nda(), hand_only(true));
  const double f = 5.5, A = 15 * M_PI / 180;
  Eigen::VectorXd q = w.q();
  q(3) = 0.0;
  w.set_hand_state(q);
  Eigen::Vector2d joint = Eigen::Vector2d::Zero(), reference = Eigen::Vector2d::Zero();  // sin, cos parts
  int n = 0;
  for (int i = 1; i <= 1000; ++i) {
    const double t = i * w.options().dt;
    q(3) = A * std::sin(2 * M_PI * f * t);
    w.set_joint_targets(q);
    w.step();
    if (t > 0.2 && t <= 0.2 + 4 / f) {  // four whole periods after the start-up
      const Eigen::Vector2d basis(std::sin(2 * M_PI * f * t), std::cos(2 * M_PI * f * t));
      joint += w.q()(3) * basis;
      reference += w.reference().position()(3) * basis;
      ++n;
    }
  }
  const auto lag_deg = [](const Eigen::Vector2d& p) { return -std::atan2(p(1), p(0)) * 180 / M_PI; };
  const double amplitude = 2 * joint.norm() / n;
  std::printf("joint 1 at 5.5 Hz: amplitude ratio %.3f, lag %.1f deg behind the target, %.1f behind its reference\n",
              amplitude / A, lag_deg(joint), lag_deg(joint) - lag_deg(reference));
  EXPECT_GT(amplitude / A, 0.9);
  EXPECT_LT(amplitude / A, 1.1);
  EXPECT_LT(std::abs(lag_deg(joint) - lag_deg(reference)), 5.0);
  EXPECT_LT(std::abs(lag_deg(joint)), 25.0);
}

namespace {
// The largest joint speed of the seed's catch (the ideal world's nominal
// throw: a ball that cannot bounce off, so only the drives move the joints), from the
// simulated joint positions of the trial's log, relative to each joint's limit,
// and how many times a joint's speed changed sign above half its limit (chatter).
std::pair<double, int> catch_speeds(bool motors) {
  Scenario s = test::ideal();
  if (motors) s.world.motor = test::realistic_motors();
  const TrialResult r = run_trial(s, nda(), test::ideal_plan(), 0);
  const Eigen::VectorXd vmax = nda().velocity_limits();
  const double dt = s.world.dt;
  double ratio = 0;
  int flips = 0;
  for (Eigen::Index j = 0; j < r.log.q.cols(); ++j) {
    double prev = 0;
    for (Eigen::Index i = 1; i < r.log.q.rows(); ++i) {
      const double v = (r.log.q(i, j) - r.log.q(i - 1, j)) / dt;
      ratio = std::max(ratio, std::abs(v) / vmax(j));
      if (std::abs(v) > 0.5 * vmax(j) && std::abs(prev) > 0.5 * vmax(j) && v * prev < 0) ++flips;
      prev = v;
    }
  }
  return {ratio, flips};
}
}  // namespace

TEST(SeedFigures, NoJointChattersOrOverspeedsInACatch) {
  const auto [ideal_ratio, ideal_flips] = catch_speeds(false);
  const auto [ratio, flips] = catch_speeds(true);
  std::printf("catch, largest joint speed / limit: %.2f (%d fast sign flips) without motors, %.2f (%d) with\n",
              ideal_ratio, ideal_flips, ratio, flips);
  EXPECT_EQ(flips, 0);
  EXPECT_LE(ratio, 1.05);
}
