// InHandEstimator and closest_point_on_link against independent expectations:
// the nearest point of every solid of the NDA Hand against a brute-force
// search over its surface; the held ball's centre against the catch planner's
// own grasps (fingertips placed one ball radius from a known centre), also
// with every contact squeezed in; the integrated twist against finite
// differences of the contact points' forward kinematics; and bad input.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "fixtures.hpp"
#include "ndacatch/control/manipulation_controller.hpp"
#include "ndacatch/estimation/in_hand_estimator.hpp"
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

// The direction the contact normals (3 x m) see least: the eigenvector of
// sum n n^T with the smallest eigenvalue (across the contacts' near-common plane).
Vector3d weakest(const Eigen::Matrix3Xd& normals) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(normals * normals.transpose());
  return eig.eigenvectors().col(0);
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
    // they observe the centre; across the contacts' plane they barely do.
    const Vector3d off(0.003, -0.003, 0.003);
    const InHandEstimate& e = est.reset(c.q_goal, tip_links(hand), c.ball_center + off);
    const Vector3d axis = weakest(c.contact_normals);
    const Vector3d err = e.position - c.ball_center;
    EXPECT_LT((err - err.dot(axis) * axis).norm(), 2e-4) << "candidate y " << c.y_c << " z " << c.z_c;
    EXPECT_LE(std::abs(err.dot(axis)), std::abs(off.dot(axis)) + 2e-4);  // at worst the guess, where they barely see
    ASSERT_EQ(e.contacts.size(), 3u);
    for (const FingerContact& fc : e.contacts) {  // within the kept offset of one radius, normals inward
      EXPECT_NEAR((fc.point - e.position).norm(), kBall, std::abs(off.dot(axis)) + 2e-4);
      EXPECT_GT(fc.normal.dot(e.position - fc.point), 0.0);
    }
    ++tested;
  }
  EXPECT_GT(tested, 10);
}

TEST(InHandEstimator, AFingersSqueezeDoesNotPushTheCentreOffTheContactsPlane) {
  // The planned grasps' fingertips one radius from the centre, seen by an
  // estimator that believes the ball 0.3 mm larger: every contact pressed
  // 0.3 mm in, as a squeeze presses them. Across the near-great-circle plane
  // of the three contacts the residuals would push the centre off by
  // sqrt(2 r depth) = 4.3 mm (and by depth / sin u = 1.2 mm for contacts u =
  // 15 deg off it); held still for 200 ticks, the estimate stays there.
  const HandModel& hand = nda();
  int tested = 0;
  for (const CatchCandidate& c : paper_plan().candidates) {
    if (!c.feasible) continue;
    InHandEstimator est(hand, kBall + 3e-4);
    est.reset(c.q_goal, tip_links(hand), c.ball_center);
    const Eigen::VectorXd still = Eigen::VectorXd::Zero(hand.n_joints());
    for (int k = 0; k < 200; ++k) est.update(c.q_goal, still, tip_links(hand), 1e-3);
    const Vector3d axis = weakest(c.contact_normals);
    const Vector3d err = est.estimate().position - c.ball_center;
    EXPECT_LT(std::abs(err.dot(axis)), 1e-4) << "candidate y " << c.y_c << " z " << c.z_c;
    EXPECT_LT((err - err.dot(axis) * axis).norm(), 5e-4);
    ++tested;
  }
  EXPECT_GT(tested, 10);
}

TEST(InHandEstimator, TheTwistIsTheRigidMotionOfTheContactPointsTheJointsMove) {
  // Against finite differences: the contact points carried by their links
  // from q to q + h qd (forward kinematics), and the rigid motion that best
  // fits their displacements, solved here by normal equations of its own.
  const HandModel& hand = nda();
  const CatchCandidate* pick = nullptr;
  for (const CatchCandidate& c : paper_plan().candidates)
    if (c.feasible && std::abs(c.z_c) < 1e-9) pick = &c;
  ASSERT_NE(pick, nullptr);
  const std::vector<int> tips = tip_links(hand);
  InHandEstimator est(hand, kBall);
  est.reset(pick->q_goal, tips, pick->ball_center);
  const Vector3d c0 = est.estimate().position;
  std::vector<Vector3d> local;
  const auto T0 = hand.link_poses(pick->q_goal);
  for (std::size_t i = 0; i < tips.size(); ++i)
    local.push_back(T0[tips[i]].inverse() * est.estimate().contacts[i].point);
  Eigen::VectorXd qd(hand.n_joints());
  for (int j = 0; j < qd.size(); ++j) qd(j) = 0.05 * std::sin(1.0 + 2.0 * j);  // rad/s, any motion
  const double h = 1e-6;
  const auto T1 = hand.link_poses(pick->q_goal + h * qd);
  Eigen::Matrix<double, 6, 6> N = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (std::size_t i = 0; i < tips.size(); ++i) {
    const Vector3d p = T0[tips[i]] * local[i], v = (T1[tips[i]] * local[i] - p) / h, r = p - c0;
    Eigen::Matrix<double, 3, 6> a = Eigen::Matrix<double, 3, 6>::Zero();  // v = v_c + w x r
    a.leftCols<3>().setIdentity();
    a(0, 4) = r.z(), a(0, 5) = -r.y(), a(1, 3) = -r.z(), a(1, 5) = r.x(), a(2, 3) = r.y(), a(2, 4) = -r.x();
    N += a.transpose() * a;
    b += a.transpose() * v;
  }
  const Eigen::Matrix<double, 6, 1> nu = N.ldlt().solve(b);
  const double dt = 1e-3;
  est.update(pick->q_goal, qd, tips, dt);
  const Vector3d turned = rotation_vector(est.estimate().rotation);
  EXPECT_LT((turned - dt * nu.tail<3>()).norm(), 1e-4 * dt * nu.tail<3>().norm());
  EXPECT_GT(nu.tail<3>().norm(), 1e-3);  // the motion turns the contacts
}

TEST(InHandEstimator, WithoutContactsKeepsItsEstimateAndRejectsBadInput) {
  const HandModel& hand = nda();
  const CatchCandidate& c = paper_plan().candidates.front();
  EXPECT_THROW(InHandEstimator(hand, 0.0), std::invalid_argument);
  EXPECT_THROW(InHandEstimator(hand, NAN), std::invalid_argument);
  InHandEstimator est(hand, kBall);
  // No contact and no guess: the fingertips' mean, a point inside the grasp.
  Vector3d tips = Vector3d::Zero();
  for (int f = 0; f < hand.n_fingers(); ++f) tips += hand.fingertip_center(c.q_goal, f) / hand.n_fingers();
  EXPECT_TRUE(est.reset(c.q_goal, {}).position.isApprox(tips));
  const Vector3d guess(0.07, 0.0, 0.0);
  EXPECT_TRUE(est.reset(c.q_goal, {}, guess).position.isApprox(guess));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(hand.n_joints());
  EXPECT_TRUE(est.update(c.q_goal, zero, {}, 1e-3).position.isApprox(guess));
  EXPECT_TRUE(est.estimate().contacts.empty());
  // Contacts last tick and none now: the joints' motion still carries the estimate.
  est.reset(c.q_goal, tip_links(hand), c.ball_center);
  const Vector3d before = est.estimate().position;
  Eigen::VectorXd qd = zero;
  qd(hand.fingers()[0].joints[0]) = 0.5;
  est.update(c.q_goal, qd, {}, 1e-3);
  EXPECT_GT((est.estimate().position - before).norm(), 1e-7);
  EXPECT_TRUE(est.estimate().contacts.empty());
  EXPECT_THROW(est.reset(c.q_goal, {99}), std::invalid_argument);
  EXPECT_THROW(est.reset(Eigen::VectorXd::Zero(2), {}), std::invalid_argument);
  EXPECT_THROW(est.update(c.q_goal, zero, {}, 0.0), std::invalid_argument);
  Eigen::VectorXd bad = zero;
  bad(0) = NAN;
  EXPECT_THROW(est.update(c.q_goal, bad, {}, 1e-3), std::invalid_argument);
}

}  // namespace
