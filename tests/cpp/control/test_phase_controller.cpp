#include <gtest/gtest.h>

#include <Eigen/Core>

#include "ndacatch/control/phase_controller.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::paper;
using ndacatch::test::paper_plan;
using ndacatch::test::predictive_plan;

TEST(PhaseController, LinesTriggerThePhasesAndPickTheNearestCandidate) {
  PhaseController c(paper_plan(), nda(), paper().control);
  auto obs = [](double t, double x, double z) {
    BallObservation o;
    o.found = true;
    o.t = t;
    o.position = Eigen::Vector3d(x, 0, z);
    return o;
  };
  double t = 0, x = 0.5;
  for (; x > 0.331; x -= 0.002, t += 1e-3) c.update(obs(t, x, -0.05));
  EXPECT_EQ(c.phase(), Phase::Standby);
  EXPECT_EQ(c.targets(), paper_plan().q_standby);
  c.update(obs(t, 0.3295, 0.0071));
  EXPECT_EQ(c.phase(), Phase::Preshape);
  EXPECT_NEAR(c.events().z1, 0.0071, 1e-12);
  EXPECT_EQ(c.events().candidate, 14);  // z_c = 8 mm is nearest to 7.1 mm
  // Beyond the range: clamped to the end candidate.
  x = 0.3295;
  for (; x > 0.151; x -= 0.002, t += 1e-3) c.update(obs(t, x, 0.0));
  c.update(obs(t, 0.1495, -0.05));
  EXPECT_EQ(c.phase(), Phase::Catching);
  EXPECT_EQ(c.events().candidate, 0);
  EXPECT_NE(c.events().candidate, c.events().candidate_line1);  // re-targeted at line 2
  EXPECT_NEAR(c.events().vx_line2, -2.0, 1e-6);
  EXPECT_NEAR(c.events().t_arrival, t + (0.1495 - 0.07) / 2.0, 1e-6);
  // Without measurements the closing still happens at the predicted time.
  BallObservation none;
  for (int i = 0; i < 60; ++i) {
    none.t = t + i * 1e-3;
    c.update(none);
  }
  EXPECT_EQ(c.phase(), Phase::Holding);
  EXPECT_NEAR(c.events().t_close, c.events().t_arrival - paper().control.close_lead, 1.1e-3);
}

namespace {
// A predictive observation: the ball at x on the plane, and a prediction of
// its crossing at (t_cross, yz) with the given spread.
BallObservation predicted(double t, double x, double t_cross, Eigen::Vector2d yz, double sigma_t = 0.002,
                          Eigen::Vector2d sigma_yz = Eigen::Vector2d(0.004, 0.002)) {
  BallObservation o;
  o.found = true;
  o.t = t;
  o.position = Eigen::Vector3d(x, yz.x(), yz.y());
  o.prediction_valid = true;
  o.t_cross = t_cross;
  o.yz_cross = yz;
  o.vx_cross = -2.0;
  o.sigma_t = sigma_t;
  o.sigma_yz = sigma_yz;
  return o;
}

// Flies a predictive controller along x = 0.5 - 2 t toward the crossing at
// t = 0.215 s, (y, z) = yz, and returns it once past line 2.
PhaseController fly_to_line2(ControlSettings settings, const Eigen::Vector2d& yz) {
  PhaseController c(predictive_plan(), nda(), settings, Mode::Predictive);
  double t = 0;
  for (double x = 0.5; x > 0.14; x -= 0.002, t += 1e-3) c.update(predicted(t, x, 0.215, yz));
  return c;
}
}  // namespace

TEST(PhaseController, GraspMarginPicksTheHighestSigmaWithinThePredictedSpread) {
  const Eigen::Vector2d yz(0.012, 0.003);
  const CatchPlan& plan = predictive_plan();
  ControlSettings s = paper().control;
  const int nearest = fly_to_line2(s, yz).events().candidate;
  s.grasp_margin = 2.0;
  const int chosen = fly_to_line2(s, yz).events().candidate;
  ASSERT_GE(nearest, 0);
  ASSERT_GE(chosen, 0);
  // The nearest, by brute force over the feasible candidates.
  double d_min = INFINITY;
  for (const auto& c : plan.candidates)
    if (c.feasible) d_min = std::min(d_min, std::hypot(c.y_c - yz.x(), c.z_c - yz.y()));
  EXPECT_NEAR(std::hypot(plan.candidates[nearest].y_c - yz.x(), plan.candidates[nearest].z_c - yz.y()), d_min, 1e-12);
  // The margin's choice: no feasible candidate inside the 2-sigma ellipse has a larger sigma.
  const auto inside = [&](const CatchCandidate& c) {
    return std::hypot((c.y_c - yz.x()) / 0.008, (c.z_c - yz.y()) / 0.004) <= 1.0 + 1e-12;
  };
  EXPECT_TRUE(inside(plan.candidates[chosen])) << plan.candidates[chosen].y_c << " " << plan.candidates[chosen].z_c
                                               << " nearest " << plan.candidates[nearest].y_c << " "
                                               << plan.candidates[nearest].z_c;
  EXPECT_GE(plan.candidates[chosen].sigma, plan.candidates[nearest].sigma);
  for (const auto& c : plan.candidates)
    if (c.feasible && inside(c)) EXPECT_LE(c.sigma, plan.candidates[chosen].sigma);
}

TEST(PhaseController, CloseSigmaStartsTheClosingThatManySigmasEarlier) {
  for (const double k : {0.0, 2.0}) {
    ControlSettings s = paper().control;
    s.close_sigma = k;
    PhaseController c = fly_to_line2(s, Eigen::Vector2d(0.0, 0.0));
    double t = 0.181;
    for (; c.phase() == Phase::Catching; t += 1e-3) c.update(predicted(t, 0.5 - 2 * t, 0.215, {0.0, 0.0}));
    EXPECT_NEAR(c.events().t_close, 0.215 - s.close_lead - k * 0.002, 1.01e-3) << k;
    EXPECT_NEAR(c.events().sigma_arrival, 0.002, 1e-15);
  }
}

TEST(PhaseController, ReplanningWhileClosingFollowsTheLatestPrediction) {
  for (const bool replan : {false, true}) {
    ControlSettings s = paper().control;
    s.replan_while_closing = replan;
    PhaseController c = fly_to_line2(s, Eigen::Vector2d(0.0, 0.0));
    const int before = c.events().candidate;
    double t = 0.181;
    // Closing starts; then the prediction moves 20 mm up and 2 ms later.
    for (; std::isnan(c.events().t_close); t += 1e-3) c.update(predicted(t, 0.5 - 2 * t, 0.215, {0.0, 0.0}));
    EXPECT_EQ(c.reads_observations(), replan);  // a trial may stop its cameras when it does not
    c.update(predicted(t, 0.5 - 2 * t, 0.217, {0.0, 0.02}));
    if (replan) {
      EXPECT_NE(c.events().candidate, before);
      EXPECT_NEAR(predictive_plan().candidates[c.events().candidate].z_c, 0.02, 1e-9);
      EXPECT_EQ(c.targets(), predictive_plan().candidates[c.events().candidate].q_goal);
      EXPECT_DOUBLE_EQ(c.events().t_arrival, 0.217);
    } else {
      EXPECT_EQ(c.events().candidate, before);
      EXPECT_DOUBLE_EQ(c.events().t_arrival, 0.215);
    }
  }
}

TEST(PhaseController, FingerImpedanceStartsWithTheClosing) {
  ControlSettings s = paper().control;
  s.catch_bandwidth_hz = 15.0;
  s.catch_damping_ratio = 2.0;
  {
    PhaseController fixed = fly_to_line2(s, Eigen::Vector2d(0.0, 0.0));  // the fixed hand: only when asked
    for (double t = 0.181; std::isnan(fixed.events().t_close); t += 1e-3)
      fixed.update(predicted(t, 0.5 - 2 * t, 0.215, {0, 0}));
    EXPECT_EQ(fixed.finger_impedance(), std::make_pair(0.0, 0.0));
  }
  s.catch_impedance_in_predictive = true;
  PhaseController c = fly_to_line2(s, Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(c.finger_impedance(), std::make_pair(0.0, 0.0));  // not yet closing: the servo's own
  for (double t = 0.181; std::isnan(c.events().t_close); t += 1e-3) c.update(predicted(t, 0.5 - 2 * t, 0.215, {0, 0}));
  EXPECT_EQ(c.finger_impedance(), std::make_pair(15.0, 2.0));
}

TEST(PhaseController, FingerImpedanceCanWaitAfterTheClosing) {
  ControlSettings s = paper().control;
  s.catch_bandwidth_hz = 15.0;
  s.catch_impedance_delay = 0.010;
  s.catch_impedance_in_predictive = true;
  PhaseController c = fly_to_line2(s, Eigen::Vector2d(0.0, 0.0));
  double t = 0.181;
  for (; std::isnan(c.events().t_close); t += 1e-3) c.update(predicted(t, 0.5 - 2 * t, 0.215, {0, 0}));
  const double t_close = c.events().t_close;
  for (; t < t_close + 0.0095; t += 1e-3) {
    c.update(predicted(t, 0.5 - 2 * t, 0.215, {0, 0}));
    EXPECT_EQ(c.finger_impedance().first, 0.0) << t - t_close;
  }
  c.update(predicted(t_close + 0.0105, 0.1, 0.215, {0, 0}));
  EXPECT_EQ(c.finger_impedance().first, 15.0);
}

// catch_squeeze_deg: where the soft catch applies, joints 2 and 3 squeeze by
// its angle past theta_goal; elsewhere by squeeze_deg.
TEST(PhaseController, TheSoftCatchSqueezesByItsOwnAngle) {
  for (const bool soft : {false, true}) {
    ControlSettings s = paper().control;
    s.catch_bandwidth_hz = 15.0;
    s.squeeze_deg = 10.0;
    s.catch_squeeze_deg = 6.0;
    s.catch_impedance_in_predictive = soft;
    PhaseController c = fly_to_line2(s, Eigen::Vector2d(0.0, 0.0));
    for (double t = 0.181; c.phase() != Phase::Holding && t < 0.4; t += 1e-3)
      c.update(predicted(t, 0.5 - 2 * t, 0.215, {0, 0}));
    ASSERT_EQ(c.phase(), Phase::Holding);
    const Eigen::VectorXd& goal = predictive_plan().candidates[c.events().candidate].q_goal;
    const Eigen::MatrixX2d L = nda().joint_limits();
    int checked = 0;
    for (const auto& F : nda().fingers())
      for (std::size_t k = 0; k < F.joints.size(); ++k) {
        const int j = F.joints[k];
        const double want = k == 0 ? goal(j) : std::min(goal(j) + (soft ? 6.0 : 10.0) * M_PI / 180, L(j, 1));
        EXPECT_NEAR(c.targets()(j), want, 1e-12) << "joint " << j << (soft ? " (soft)" : "");
        checked += k > 0 && want < L(j, 1);
      }
    EXPECT_GT(checked, 3);  // most squeezed joints are within their limits
  }
}
