// InHandEstimator and closest_point_on_link against independent expectations:
// the nearest point of every solid of the NDA Hand against a brute-force
// search over its surface; the held ball's centre against the catch planner's
// own grasps (fingertips placed one ball radius from a known centre); the
// integrated twist against a known object motion made by the joint rates of
// seed 001's qdot = J^+ G^T nu; and bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "fixtures.hpp"
#include "ndacatch/control/manipulation_controller.hpp"
#include "ndacatch/estimation/in_hand_estimator.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/kinematics/hand_collision.hpp"

namespace {

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::paper_plan;
using Eigen::Vector3d;

constexpr double kBall = 0.031;

// The surface points of a primitive on a fine grid (its link frame placed by T).
std::vector<Vector3d> surface_samples(const Primitive& p, const Eigen::Isometry3d& T) {
  const Eigen::Isometry3d X = T * p.origin;
  std::vector<Vector3d> out;
  const int n = 120;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < n; ++j) {
      const double a = M_PI * i / n, b = 2 * M_PI * j / n;
      switch (p.kind) {
        case Primitive::Kind::Sphere:
          out.push_back(X * Vector3d(p.radius * std::sin(a) * std::cos(b), p.radius * std::sin(a) * std::sin(b),
                                     p.radius * std::cos(a)));
          break;
        case Primitive::Kind::Cylinder: {
          const double z = -p.length / 2 + p.length * i / n;
          out.push_back(X * Vector3d(p.radius * std::cos(b), p.radius * std::sin(b), z));  // side
          const double rho = p.radius * i / n;
          out.push_back(X * Vector3d(rho * std::cos(b), rho * std::sin(b), p.length / 2));  // caps
          out.push_back(X * Vector3d(rho * std::cos(b), rho * std::sin(b), -p.length / 2));
          break;
        }
        case Primitive::Kind::Box: {
          const Vector3d h = p.size / 2;
          const double u = -1 + 2.0 * i / n, v = -1 + 2.0 * j / (n - 1);
          for (int axis = 0; axis < 3; ++axis)
            for (double side : {-1.0, 1.0}) {
              Vector3d local;
              local(axis) = side * h(axis);
              local((axis + 1) % 3) = u * h((axis + 1) % 3);
              local((axis + 2) % 3) = v * h((axis + 2) % 3);
              out.push_back(X * local);
            }
          break;
        }
      }
    }
  return out;
}

TEST(ClosestPointOnLink, MatchesABruteForceSearchOverEverySolidOfTheHand) {
  const HandModel& hand = nda();
  const Eigen::VectorXd q = paper_plan().q_standby;
  const auto T = hand.link_poses(q);
  std::mt19937 rng(7);
  std::normal_distribution<double> offset(0.0, 0.03);
  int checked = 0;
  for (int l = 0; l < static_cast<int>(hand.links().size()); ++l) {
    if (hand.links()[l].collisions.empty()) {
      EXPECT_FALSE(closest_point_on_link(hand, T, l, Vector3d::Zero()).allFinite());
      continue;
    }
    std::vector<Vector3d> samples;
    for (const Primitive& p : hand.links()[l].collisions) {
      const auto s = surface_samples(p, T[l]);
      samples.insert(samples.end(), s.begin(), s.end());
    }
    for (int k = 0; k < 20; ++k) {
      const Vector3d x = T[l].translation() + Vector3d(offset(rng), offset(rng), offset(rng));
      const Vector3d c = closest_point_on_link(hand, T, l, x);
      double brute = INFINITY;
      for (const Vector3d& s : samples) brute = std::min(brute, (s - x).norm());
      if ((c - x).norm() < 1e-12) continue;  // x inside the solid: the solid's nearest point is x itself
      // The grid's spacing bounds how far the brute-force distance lies above the true one.
      EXPECT_LE((c - x).norm(), brute + 1e-9) << hand.links()[l].name;
      EXPECT_NEAR((c - x).norm(), brute, 1.5e-3) << hand.links()[l].name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_THROW(closest_point_on_link(hand, T, -1, Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(closest_point_on_link(hand, {}, 0, Vector3d::Zero()), std::invalid_argument);
}

// The tip links of the fingers, which the planner's grasps touch the ball with.
std::vector<int> tip_links(const HandModel& hand) {
  std::vector<int> tips;
  for (const Finger& f : hand.fingers()) tips.push_back(f.tip_link);
  return tips;
}

TEST(InHandEstimator, FindsThePlannedBallFromTheFingertipsAlone) {
  const HandModel& hand = nda();
  int tested = 0;
  for (const CatchCandidate& c : paper_plan().candidates) {
    if (!c.feasible) continue;
    InHandEstimator est(hand, kBall);
    // A guess 3 mm off in every direction: the contacts pull it back where
    // they determine the centre; across the contacts' plane they barely do.
    const Vector3d off(0.003, -0.003, 0.003);
    const InHandEstimate& e = est.reset(c.q_goal, tip_links(hand), c.ball_center + off);
    const Eigen::Matrix3Xd& n = c.contact_normals;
    Vector3d axis = (n.col(1) - n.col(0)).cross(n.col(2) - n.col(0)).normalized();  // the weak direction
    const Vector3d err = e.position - c.ball_center;
    EXPECT_LT((err - err.dot(axis) * axis).norm(), 2e-4) << "candidate y " << c.y_c << " z " << c.z_c;
    // The prior's 1 % pull on a 3 mm guess error: residuals of ~30 um.
    EXPECT_LT(e.rms_residual, 1e-4);
    ASSERT_EQ(e.contacts.size(), 3u);
    for (const FingerContact& fc : e.contacts) {  // at one radius from the centre, normals inward
      EXPECT_NEAR((fc.point - e.position).norm(), kBall, 1e-4);
      EXPECT_GT(fc.normal.dot(e.position - fc.point), 0.0);
    }
    ++tested;
  }
  EXPECT_GT(tested, 10);
}

TEST(InHandEstimator, IntegratesTheObjectTwistTheJointsMake) {
  const HandModel& hand = nda();
  const CatchCandidate* pick = nullptr;
  for (const CatchCandidate& c : paper_plan().candidates)
    if (c.feasible && std::abs(c.z_c) < 1e-9) pick = &c;
  ASSERT_NE(pick, nullptr);
  InHandEstimator est(hand, kBall);
  Eigen::VectorXd q = pick->q_goal;
  est.reset(q, tip_links(hand), pick->ball_center);
  const Vector3d c0 = est.estimate().position;
  // A slow rotation about z with a translation along x, made by the joint rates qdot = J^+ G^T nu.
  Eigen::Matrix<double, 6, 1> nu;
  nu << 0.01, 0.0, 0.0, 0.0, 0.0, 0.2;  // m/s, rad/s
  const double dt = 1e-3;
  const int ticks = 100;
  for (int k = 0; k < ticks; ++k) {
    const InHandEstimate& e = est.estimate();
    Eigen::MatrixXd P(e.contacts.size(), 3), N(e.contacts.size(), 3);
    for (std::size_t i = 0; i < e.contacts.size(); ++i)
      P.row(i) = e.contacts[i].point.transpose(), N.row(i) = e.contacts[i].normal.transpose();
    const Eigen::MatrixXd G = grasp_matrix(P, N, std::vector<ContactModel>(e.contacts.size(), ContactModel::HardFinger),
                                           e.position);
    const Eigen::VectorXd qd = joint_rates_for_twist(G, hand.hand_jacobian(q, e.contacts), nu);
    q += dt * qd;
    est.update(q, qd, tip_links(hand), dt);
  }
  // What the grasp lets the joints do of nu (three hard fingers: all of it), integrated.
  const double angle = rotation_vector(est.estimate().rotation).norm();
  EXPECT_NEAR(angle, 0.2 * ticks * dt, 0.002);
  EXPECT_GT(rotation_vector(est.estimate().rotation).normalized().z(), 0.99);
  EXPECT_NEAR((est.estimate().position - c0).x(), 0.01 * ticks * dt, 2e-4);
}

TEST(InHandEstimator, WithoutContactsKeepsItsEstimateAndRejectsBadInput) {
  const HandModel& hand = nda();
  const CatchCandidate& c = paper_plan().candidates.front();
  EXPECT_THROW(InHandEstimator(hand, 0.0), std::invalid_argument);
  EXPECT_THROW(InHandEstimator(hand, NAN), std::invalid_argument);
  InHandEstimator est(hand, kBall);
  EXPECT_FALSE(est.reset(c.q_goal, {}).position.allFinite());  // no contact, no guess: nothing known
  const Vector3d guess(0.07, 0.0, 0.0);
  EXPECT_TRUE(est.reset(c.q_goal, {}, guess).position.isApprox(guess));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(hand.n_joints());
  EXPECT_TRUE(est.update(c.q_goal, zero, {}, 1e-3).position.isApprox(guess));
  EXPECT_TRUE(est.estimate().contacts.empty());
  EXPECT_THROW(est.reset(c.q_goal, {99}), std::invalid_argument);
  EXPECT_THROW(est.reset(Eigen::VectorXd::Zero(2), {}), std::invalid_argument);
  EXPECT_THROW(est.update(c.q_goal, zero, {}, 0.0), std::invalid_argument);
  Eigen::VectorXd bad = zero;
  bad(0) = NAN;
  EXPECT_THROW(est.update(c.q_goal, bad, {}, 1e-3), std::invalid_argument);
}

}  // namespace
