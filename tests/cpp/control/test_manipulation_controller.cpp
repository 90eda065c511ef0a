#include <gtest/gtest.h>

#include "ndacatch/control/manipulation_controller.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/grasp/subspace.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::ideal_plan;
using ndacatch::test::message_of;

namespace {

// A planned catching grasp: its q, contacts and G about the ball's centre.
struct Held {
  Eigen::VectorXd q;
  std::vector<FingerContact> contacts;
  Eigen::Vector3d center;
  Eigen::MatrixXd G, J;
};

Held planned_grasp(int candidate) {
  const CatchCandidate& c = ideal_plan().candidates.at(candidate);
  Held h{c.q_goal, {}, c.ball_center, {}, {}};
  for (int f = 0; f < nda().n_fingers(); ++f)
    h.contacts.push_back({f, c.contact_points.col(f), c.contact_normals.col(f), ContactModel::HardFinger});
  h.G = grasp_matrix(c.contact_points.transpose(), c.contact_normals.transpose(),
                     std::vector<ContactModel>(3, ContactModel::HardFinger), c.ball_center);
  h.J = nda().hand_jacobian(h.q, h.contacts);
  return h;
}

// The finger's material point at contact f, in its tip link's frame.
Eigen::Vector3d material_point(const Held& h, int f) {
  const int link = nda().fingers()[f].tip_link;
  return nda().link_pose(h.q, link).inverse() * h.contacts[f].point;
}

}  // namespace

// Finite differences of the forward kinematics: the fingers' contact points,
// moved by qdot h, move as the points of the rigid object with twist nu.
TEST(ManipulationController, JointRatesReproduceTheObjectTwistByFiniteDifferences) {
  const Held h = planned_grasp(10);
  Eigen::Matrix<double, 6, 1> nu;
  nu << 0.02, -0.01, 0.03, 0.5, -0.3, 0.8;  // m/s, rad/s
  const Eigen::VectorXd qdot = joint_rates_for_twist(h.G, h.J, nu);
  const double dt = 1e-7;
  for (int f = 0; f < 3; ++f) {
    const int link = nda().fingers()[f].tip_link;
    const Eigen::Vector3d local = material_point(h, f);
    const Eigen::Vector3d moved =
        (nda().point_position(h.q + dt * qdot, link, local) - nda().point_position(h.q, link, local)) / dt;
    const Eigen::Vector3d object = nu.head<3>() + nu.tail<3>().cross(h.contacts[f].point - h.center);
    EXPECT_LT((moved - object).norm(), 1e-5 * object.norm()) << "finger " << f;
  }
}

TEST(ManipulationController, JointRatesCheckTheirShapes) {
  const Held h = planned_grasp(10);
  EXPECT_NE(message_of([&] { joint_rates_for_twist(h.G, h.J, Eigen::VectorXd::Zero(5)); }).find("nu must have 6"),
            std::string::npos);
  EXPECT_NE(message_of([&] { joint_rates_for_twist(h.G, h.J.topRows(6), Eigen::VectorXd::Zero(6)); }).find("rows"),
            std::string::npos);
}

// With a full-rank J every internal force is controllable: the result is the
// orthogonal projection of lambda onto N(G), I - G^+ G.
TEST(ManipulationController, InternalForceIsTheProjectionOntoTheNullSpaceOfG) {
  const Held h = planned_grasp(10);
  const Eigen::VectorXd lambda = normal_squeeze(3);
  const Eigen::VectorXd internal = controllable_internal_force(h.G, h.J, lambda);
  EXPECT_LT((h.G * internal).norm(), 1e-12);
  const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(9, 9) - h.G.completeOrthogonalDecomposition().pseudoInverse() * h.G;
  EXPECT_LT((internal - P * lambda).norm(), 1e-10);
  EXPECT_GT(internal.norm(), 0.5);  // three inward pushes on a ball are mostly internal
}

// Two fingers locked (no joint moves their contacts) make the squeeze between
// them uncontrollable: the result stays in N(G) and leaves N(G) ∩ N(J^T).
TEST(ManipulationController, InternalForceLeavesOutWhatNoJointTorqueMakes) {
  Held h = planned_grasp(10);
  Eigen::MatrixXd J = h.J;
  J.topRows(6).setZero();  // the thumb's and finger 1's contact rows
  const Eigen::VectorXd internal = controllable_internal_force(h.G, J, normal_squeeze(3));
  EXPECT_LT((h.G * internal).norm(), 1e-12);
  const Eigen::MatrixXd lost = null_intersection(h.G, J.transpose(), kDefaultRtol);
  ASSERT_GT(lost.cols(), 0);
  EXPECT_LT((lost.transpose() * internal).norm(), 1e-10);
  const Eigen::VectorXd all = controllable_internal_force(h.G, h.J, normal_squeeze(3));
  EXPECT_GT((lost.transpose() * all).norm(), 1e-3);  // with every finger free that squeeze is kept
}

TEST(ManipulationTask, TasksParseIntoMotions) {
  const ManipulationTask t = parse_task("+x -rz", 0.005, 0.1);
  ASSERT_EQ(t.steps.size(), 2u);
  EXPECT_EQ(t.steps[0].translation, Eigen::Vector3d(0.005, 0, 0));
  EXPECT_EQ(t.steps[1].rotation, Eigen::Vector3d(0, 0, -0.1));
}

TEST(ManipulationTask, BadTaskSpecsAreClearErrors) {
  EXPECT_NE(message_of([] { parse_task("x", 0.005, 0.1); }).find("step \"x\" has no sign"), std::string::npos);
  EXPECT_NE(message_of([] { parse_task("+w", 0.005, 0.1); }).find("has no axis x, y or z"), std::string::npos);
  EXPECT_NE(message_of([] { parse_task("  ", 0.005, 0.1); }).find("a task is empty"), std::string::npos);
  ManipulationSettings s;
  s.budget = 0;
  EXPECT_NE(message_of([&] { validate(s); }).find("manipulation.budget"), std::string::npos);
  s = ManipulationSettings{};
  s.grasps = {"best"};
  EXPECT_NE(message_of([&] { validate(s); }).find("unknown grasp \"best\""), std::string::npos);
  s = ManipulationSettings{};
  s.tasks = {};
  EXPECT_NE(message_of([&] { validate(s); }).find("at least one task"), std::string::npos);
}

// The planned motion is the fastest the joints allow at speed_fraction 1: its
// peak joint speed meets one joint's limit and exceeds none.
TEST(ManipulationController, PlannedMotionMeetsTheJointLimits) {
  const Held h = planned_grasp(10);
  ManipulationSettings s;
  s.speed_fraction = 1.0;
  JointRateLimits L{Eigen::VectorXd::Constant(9, 2.0), Eigen::VectorXd::Constant(9, 1e6)};
  ManipulationController c(nda(), s, L);
  ObjectPose pose{h.center, Eigen::Matrix3d::Identity()};
  c.hold(h.q, pose, 0.0);
  ObjectMotion m;
  m.translation = Eigen::Vector3d(0.005, 0, 0);
  const double T = c.start(m, h.contacts, h.q, 0.0);
  // Peak rate of the unit path: acceleration is nearly unbounded, so T ~ 1 / v.
  const Eigen::VectorXd u = joint_rates_for_twist(h.G, h.J, (Eigen::VectorXd(6) << 0.005, 0, 0, 0, 0, 0).finished());
  EXPECT_NEAR(T, u.cwiseAbs().maxCoeff() / 2.0, 1e-3 * T + 2e-3);
  EXPECT_NEAR((c.goal().position - h.center).x(), 0.005, 1e-15);
}
