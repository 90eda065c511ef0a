// The servo references' profile generator (sim/actuator.hpp), against the
// continuous time-optimal profile: a strict reference (the motor-driven
// joints') stops exactly on its target within two ticks of the continuous
// profile's time, never changes its velocity by more than a_max dt, never
// passes a target it started toward from rest, and then rests (no cycle
// around the target).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "ndacatch/sim/actuator.hpp"

using namespace ndacatch;

namespace {
constexpr double kDt = 1e-3;

JointReference one_joint(double v_max, double a_max, bool strict) {
  JointReference r(Eigen::VectorXd::Constant(1, -10.0), Eigen::VectorXd::Constant(1, 10.0),
                   Eigen::VectorXd::Constant(1, v_max), Eigen::VectorXd::Constant(1, a_max));
  r.set_strict(strict);
  r.reset(Eigen::VectorXd::Zero(1));
  return r;
}

// Time of the continuous time-optimal move over d from rest to rest:
// triangular below the speed limit, trapezoidal above it.
double continuous_time(double d, double v_max, double a_max) {
  const double d_triangle = v_max * v_max / a_max;
  return d <= d_triangle ? 2.0 * std::sqrt(d / a_max) : d / v_max + v_max / a_max;
}
}  // namespace

TEST(JointReference, StrictStopsOnTheTargetAsFastAsTheContinuousProfile) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> dist(1e-4, 3.0), vmax(0.5, 40.0), amax(40.0, 5000.0);
  for (int k = 0; k < 200; ++k) {
    const double d = (k % 2 ? -1 : 1) * dist(rng), v_max = vmax(rng), a_max = amax(rng);  // both ways
    JointReference r = one_joint(v_max, a_max, true);
    r.set_target(Eigen::VectorXd::Constant(1, d));
    int ticks = 0;
    double v = 0;
    while (!(r.position()(0) == d && r.velocity()(0) == 0.0) && ticks < 100000) {
      r.step(kDt);
      ++ticks;
      EXPECT_LE(std::abs(r.velocity()(0) - v), a_max * kDt * (1 + 1e-12)) << "acceleration limit, move " << k;
      EXPECT_LE(std::abs(r.velocity()(0)), v_max * (1 + 1e-12)) << "velocity limit, move " << k;
      EXPECT_LE(r.position()(0) * (d > 0 ? 1 : -1), std::abs(d)) << "passed the target, move " << k;
      v = r.velocity()(0);
    }
    ASSERT_EQ(r.position()(0), d) << "move " << k << ": d " << d << " v_max " << v_max << " a_max " << a_max;
    // The grid costs at most the rounding up to whole ticks at each end of the move.
    EXPECT_LE(ticks * kDt, continuous_time(std::abs(d), v_max, a_max) + 2.0 * kDt) << "move " << k;
    EXPECT_GE(ticks * kDt, continuous_time(std::abs(d), v_max, a_max) - kDt) << "move " << k;
    // At rest on it afterwards.
    for (int t = 0; t < 50; ++t) r.step(kDt);
    EXPECT_EQ(r.position()(0), d);
    EXPECT_EQ(r.velocity()(0), 0.0);
  }
}

TEST(JointReference, StrictSettlesAfterATargetMovedUnderIt) {
  // Targets that jump while the reference moves (a controller re-aiming the
  // hand), including inside its braking distance and behind it: it may pass
  // such a target, but it comes back and rests on it within the time a move
  // from its worst state takes.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> target(-2.0, 2.0), when(1, 60);
  const double v_max = 40.0, a_max = 3000.0;  // the fingers' flexion joints (world.hpp)
  for (int k = 0; k < 200; ++k) {
    JointReference r = one_joint(v_max, a_max, true);
    r.set_target(Eigen::VectorXd::Constant(1, target(rng)));
    const int jumps = static_cast<int>(when(rng));
    double v = 0;
    for (int t = 0; t < jumps; ++t) {
      r.step(kDt);
      EXPECT_LE(std::abs(r.velocity()(0) - v), a_max * kDt * (1 + 1e-12));
      v = r.velocity()(0);
    }
    const double goal = target(rng);
    r.set_target(Eigen::VectorXd::Constant(1, goal));
    for (int t = 0; t < 200; ++t) {
      r.step(kDt);
      EXPECT_LE(std::abs(r.velocity()(0) - v), a_max * kDt * (1 + 1e-12));
      v = r.velocity()(0);
    }
    EXPECT_EQ(r.position()(0), goal) << "jump " << k;
    EXPECT_EQ(r.velocity()(0), 0.0) << "jump " << k;
  }
}

TEST(JointReference, TheContinuousRuleDithersOnTheGridTheStrictOneDoesNot) {
  // Why the strict rule plans on the grid: sqrt(2 a e) toward the target,
  // held to a dt per tick and allowed only to land within a dt (the strict
  // rule before this one, written out here), crosses the target faster than
  // that and cycles around it for ever: the first half documents that
  // premise (a 6-tick cycle at 3 rad/s here; 3.2 rad/s in the hand's
  // joint 3), the second checks the class against it.
  const double a = 3000.0, v_max = 40.0, d = 0.77;  // one of the moves it does not stop from (0.3 it does)
  double q = 0, v = 0, late_speed = 0;
  for (int t = 0; t < 1000; ++t) {
    const double e = d - q;
    const double v_des = std::copysign(std::min(v_max, std::sqrt(2 * a * std::abs(e))), e);
    const double v_new = v + std::clamp(v_des - v, -a * kDt, a * kDt);
    double q_new = q + 0.5 * (v + v_new) * kDt;
    const bool passes = (e > 0 && q_new >= d) || (e < 0 && q_new <= d) || e == 0;
    if (passes && std::abs(v_new) <= a * kDt) {
      q_new = d;
      v = 0;
    } else {
      v = v_new;
    }
    q = q_new;
    if (t > 900) late_speed = std::max(late_speed, std::abs(v));
  }
  EXPECT_GT(late_speed, 1.0);  // still moving at over 1 rad/s after 0.9 s

  JointReference r = one_joint(v_max, a, true);
  r.set_target(Eigen::VectorXd::Constant(1, d));
  for (int t = 0; t < 1000; ++t) r.step(kDt);
  EXPECT_EQ(r.position()(0), d);
  EXPECT_EQ(r.velocity()(0), 0.0);
}

TEST(JointReference, LenientLandsOnAPassedTarget) {
  // The ideal world's reference (no motors) lands on a target it would pass,
  // velocity and all: its last step drops more than a dt of speed.
  const double a = 3000.0;
  JointReference r = one_joint(40.0, a, false);
  r.set_target(Eigen::VectorXd::Constant(1, 0.77));
  double v = 0, largest_drop = 0;
  for (int t = 0; t < 1000; ++t) {
    r.step(kDt);
    largest_drop = std::max(largest_drop, v - r.velocity()(0));
    v = r.velocity()(0);
  }
  EXPECT_EQ(r.position()(0), 0.77);
  EXPECT_EQ(r.velocity()(0), 0.0);
  EXPECT_GT(largest_drop, a * kDt * 1.01);
}

TEST(JointReference, AStepNeedsAPositiveTick) {
  JointReference r = one_joint(40.0, 3000.0, true);
  EXPECT_THROW(r.step(0.0), std::invalid_argument);
  EXPECT_THROW(r.step(NAN), std::invalid_argument);
}
