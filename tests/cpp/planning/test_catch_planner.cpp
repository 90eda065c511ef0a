#include <gtest/gtest.h>

#include <cmath>

#include "ndacatch/planning/catch_planner.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/kinematics/hand_collision.hpp"
#include "ndacatch/grasp/manipulability.hpp"
#include "ndacatch/parsers/urdf.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;

namespace {
const CatchPlan& default_plan() {
  static const CatchPlan plan = plan_catch_grasps(nda(), PlannerOptions{});
  return plan;
}
}  // namespace

TEST(CatchPlanner, EveryCandidateSatisfiesItsConstraints) {
  const CatchPlan& p = default_plan();
  ASSERT_EQ(p.candidates.size(), 21u);
  const Eigen::MatrixX2d L = nda().joint_limits();
  for (const auto& c : p.candidates) {
    if (!c.feasible) {
      EXPECT_FALSE(c.reason.empty());
      continue;
    }
    EXPECT_LE(c.offsets_deg.cwiseAbs().maxCoeff(), 15.0 + 1e-9);
    for (int f = 0; f < 3; ++f) {
      EXPECT_NEAR((c.contact_points.col(f) - c.ball_center).norm(), 0.031, 1e-12);
      // The fingertip sphere touches the contact point from outside.
      const Eigen::Vector3d tip = nda().fingertip_center(c.q_goal, f);
      EXPECT_NEAR((tip - c.ball_center).norm(), 0.031 + nda().fingers()[f].tip_radius, 1e-9);
    }
    EXPECT_TRUE(((c.q_goal - L.col(0)).array() >= 0).all() && ((L.col(1) - c.q_goal).array() >= 0).all());
    EXPECT_GE(hand_clearance(nda(), c.q_goal, c.ball_center, 0.031, {0, 1, 2}).distance, -1e-9);
    if (c.primary_feasible) {
      EXPECT_GE(c.sigma, c.sigma_primary);
    }
    // sigma recomputed from the reported contacts and the hand Jacobian at q_goal.
    std::vector<FingerContact> cs;
    for (int f = 0; f < 3; ++f) cs.push_back({f, c.contact_points.col(f), c.contact_normals.col(f), ContactModel::HardFinger});
    const Eigen::MatrixXd G = grasp_matrix(c.contact_points.transpose(), c.contact_normals.transpose(),
                                           std::vector<ContactModel>(3, ContactModel::HardFinger), c.ball_center);
    EXPECT_NEAR(manipulability(G, nda().hand_jacobian(c.q_goal, cs)).sigma, c.sigma, 1e-12 * c.sigma);
  }
}

TEST(CatchPlanner, StandbyAndLineOneFollowTheSeed) {
  const CatchPlan& p = default_plan();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(9);
  int n = 0;
  for (const auto& c : p.candidates)
    if (c.feasible) {
      mean += c.q_goal;
      ++n;
    }
  mean /= n;
  for (int j = 0; j < 9; ++j) {
    const double open = (j % 3 == 1) ? 30.0 * M_PI / 180.0 : 0.0;
    EXPECT_NEAR(p.q_standby(j), mean(j) - open, 1e-12) << "joint " << j;
  }
  double dt = 0;
  const Eigen::VectorXd v = nda().velocity_limits();
  for (const auto& c : p.candidates)
    if (c.feasible) dt = std::max(dt, ((c.q_goal - p.q_standby).cwiseAbs().cwiseQuotient(v)).maxCoeff());
  EXPECT_DOUBLE_EQ(p.dt_max, dt);
  EXPECT_DOUBLE_EQ(p.x1, 3.0 * dt + 0.07);  // eq. (6) with v_x = -3 m/s
  EXPECT_DOUBLE_EQ(line1_position(-2.0, 0.13, 0.07), 0.33);
}

TEST(CatchPlanner, DeterministicAndValidated) {
  PlannerOptions o;
  o.z_c = {-0.01, 0.0};
  const CatchPlan a = plan_catch_grasps(nda(), o), b = plan_catch_grasps(nda(), o);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(a.candidates[i].q_goal, b.candidates[i].q_goal);
    EXPECT_EQ(a.candidates[i].sigma, b.candidates[i].sigma);
  }
  o.z_c = {NAN};
  EXPECT_THROW(plan_catch_grasps(nda(), o), std::invalid_argument);
  o.z_c.assign(1001, 0.0);  // 10^6 heights planned for ever before the limit
  EXPECT_THROW(plan_catch_grasps(nda(), o), std::invalid_argument);
  o.ball_radius = 1e154;  // too large for the IK to find a start: an error naming ball_radius
  o.z_c = {0.0};
  EXPECT_THROW(plan_catch_grasps(nda(), o), std::invalid_argument);
  o.ball_radius = 0.031;
  o.z_c = {0.0};
  o.ball_speed_x = 1.0;
  EXPECT_THROW(plan_catch_grasps(nda(), o), std::invalid_argument);
  o.ball_speed_x = -3.0;
  o.primary_angles_deg = {0.0};
  EXPECT_THROW(plan_catch_grasps(nda(), o), std::invalid_argument);
}

TEST(CatchPlanner, UnreachableCandidateIsReportedNotDropped) {
  PlannerOptions o;
  o.z_c = {0.0, 0.3};  // 30 cm above the palm: out of reach
  const CatchPlan p = plan_catch_grasps(nda(), o);
  ASSERT_EQ(p.candidates.size(), 2u);
  EXPECT_TRUE(p.candidates[0].feasible);
  EXPECT_FALSE(p.candidates[1].feasible);
  EXPECT_FALSE(p.candidates[1].primary_feasible);
  EXPECT_NE(p.candidates[1].reason.find("unreachable"), std::string::npos);
  EXPECT_TRUE(std::isnan(p.candidates[1].sigma));
}
