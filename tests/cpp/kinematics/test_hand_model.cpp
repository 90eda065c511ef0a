#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "ndacatch/kinematics/fingertip_ik.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/kinematics/hand_collision.hpp"
#include "ndacatch/kinematics/hand_model.hpp"
#include "ndacatch/parsers/urdf.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::message_of;

namespace {

Eigen::VectorXd random_q(const HandModel& h, std::mt19937& rng) {
  const Eigen::MatrixX2d L = h.joint_limits();
  Eigen::VectorXd q(h.n_joints());
  for (int i = 0; i < h.n_joints(); ++i)
    q(i) = std::uniform_real_distribution<double>(L(i, 0), L(i, 1))(rng);
  return q;
}

}  // namespace

TEST(HandModel, NdaHandStructure) {
  const HandModel& h = nda();
  EXPECT_EQ(h.n_fingers(), 3);
  EXPECT_EQ(h.n_joints(), 9);
  EXPECT_EQ(h.fingers()[0].name, "finger1");
  EXPECT_EQ(h.joints()[0].name, "finger1_joint1");
  EXPECT_EQ(h.joints()[8].name, "finger3_joint3");
  EXPECT_NEAR(h.total_mass(), 0.6, 1e-9);
  for (const auto& f : h.fingers()) EXPECT_EQ(f.joints.size(), 3u);
  // Thumb joint-1 axis 30 degrees from z; fingers 2 and 3 along x (seed 000, II-A).
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(9);
  const Eigen::Matrix3Xd Jw = h.angular_jacobian(q, h.fingers()[0].tip_link);
  EXPECT_NEAR(std::acos(Jw.col(0).dot(Eigen::Vector3d::UnitZ())), M_PI / 6, 1e-12);
  for (int f : {1, 2}) {
    const Eigen::Matrix3Xd Jf = h.angular_jacobian(q, h.fingers()[f].tip_link);
    EXPECT_TRUE(Jf.col(3 * f).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  }
}

TEST(HandModel, PointJacobianMatchesCentralDifferences) {
  const HandModel& h = nda();
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_q(h, rng);
    for (int link = 1; link < static_cast<int>(h.links().size()); ++link) {
      const Eigen::Vector3d p(0.01, -0.004, 0.003);
      const Eigen::Matrix3Xd J = h.point_jacobian(q, link, p);
      for (int j = 0; j < h.n_joints(); ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp(j) += 1e-6;
        qm(j) -= 1e-6;
        const Eigen::Vector3d fd = (h.point_position(qp, link, p) - h.point_position(qm, link, p)) / 2e-6;
        EXPECT_LT((J.col(j) - fd).norm(), 1e-8) << h.links()[link].name << " joint " << j;
      }
    }
  }
}

TEST(HandModel, AngularJacobianMatchesFiniteRotation) {
  const HandModel& h = nda();
  std::mt19937 rng(11);
  const Eigen::VectorXd q = random_q(h, rng);
  const int link = h.fingers()[2].tip_link;
  const Eigen::Matrix3Xd Jw = h.angular_jacobian(q, link);
  for (int j = 0; j < h.n_joints(); ++j) {
    Eigen::VectorXd qp = q;
    qp(j) += 1e-7;
    const Eigen::Matrix3d dR = h.link_pose(qp, link).linear() * h.link_pose(q, link).linear().transpose();
    const Eigen::AngleAxisd aa(dR);
    EXPECT_LT((aa.axis() * aa.angle() / 1e-7 - Jw.col(j)).norm(), 1e-6);
  }
}

// J qdot must equal the contact-frame velocity of the finger point at the
// contact, the same rows G^T v gives for the object.
TEST(HandModel, HandJacobianIsInContactFrames) {
  const HandModel& h = nda();
  std::mt19937 rng(3);
  const Eigen::VectorXd q = random_q(h, rng);
  std::vector<FingerContact> cs;
  for (int f = 0; f < 3; ++f) {
    const Eigen::Vector3d p = h.fingertip_center(q, f) + Eigen::Vector3d(0.0, 0.0, -0.009);
    cs.push_back({f, p, Eigen::Vector3d(0.2, 0.1, -1.0 + f), f == 1 ? ContactModel::SoftFinger : ContactModel::HardFinger});
  }
  const Eigen::MatrixXd J = h.hand_jacobian(q, cs);
  ASSERT_EQ(J.rows(), 10);
  Eigen::VectorXd qd(9);
  qd << 0.3, -0.2, 0.5, 1.0, -0.4, 0.2, 0.1, 0.7, -0.6;
  const Eigen::VectorXd vs = J * qd;
  int row = 0;
  for (const auto& c : cs) {
    const int tip = h.fingers()[c.finger].tip_link;
    const Eigen::Isometry3d T = h.link_pose(q, tip);
    const Eigen::Vector3d local = T.inverse() * c.point;  // the finger point at the contact
    const Eigen::Vector3d v = h.point_jacobian(q, tip, local) * qd;
    const Eigen::Matrix3d R = contact_frame(c.normal);
    EXPECT_LT((vs.segment<3>(row) - R.transpose() * v).norm(), 1e-12);
    if (c.model == ContactModel::SoftFinger) {
      EXPECT_NEAR(vs(row + 3), R.col(0).dot(h.angular_jacobian(q, tip) * qd), 1e-12);
      row += 4;
    } else {
      row += 3;
    }
    // Block diagonal: no column of another finger.
    for (int j = 0; j < 9; ++j)
      if (j / 3 != c.finger) {
        EXPECT_EQ(J.block(row - contact_rows(c.model), j, contact_rows(c.model), 1).norm(), 0.0);
      }
  }
}

TEST(FingertipIk, ReachesTargetsOfKnownConfigurations) {
  const HandModel& h = nda();
  std::mt19937 rng(5);
  const Eigen::MatrixX2d L = h.joint_limits();
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::VectorXd q_true = random_q(h, rng);
    for (int f = 0; f < 3; ++f) {
      const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 1.0).normalized();
      const Eigen::Vector3d point = h.fingertip_center(q_true, f) + h.fingers()[f].tip_radius * n;
      const IkResult r = fingertip_ik(h, f, point, n, (L.col(0) + L.col(1)) / 2);
      ASSERT_TRUE(r.ok) << r.reason;
      EXPECT_LT(r.residual, 1e-9);
      EXPECT_LT((h.fingertip_center(r.q, f) + h.fingers()[f].tip_radius * n - point).norm(), 1e-9);
      EXPECT_TRUE(((r.q - L.col(0)).array() >= 0).all() && ((L.col(1) - r.q).array() >= 0).all());
    }
  }
}

TEST(FingertipIk, UnreachableIsAClearFailure) {
  const HandModel& h = nda();
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(9);
  const IkResult r = fingertip_ik(h, 1, Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(1, 0, 0), q0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("unreachable"), std::string::npos);
  EXPECT_GT(r.residual, 0.3);
  EXPECT_THROW(fingertip_ik(h, 5, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), q0), std::invalid_argument);
  EXPECT_THROW(fingertip_ik(h, 0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), q0), std::invalid_argument);
  EXPECT_THROW(fingertip_ik(h, 0, Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::UnitX(), q0), std::invalid_argument);
}

TEST(HandModel, BadLookupsAndJointVectorsAreClearErrors) {
  EXPECT_THROW(nda().link_index("nope"), std::invalid_argument);
  EXPECT_THROW(nda().link_poses(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(HandModel, BuildsFromAPlainDescription) {
  // palm -> a (revolute z) -> f_tip (prismatic y, a sphere of 1 cm at 2 cm along x).
  HandDescription d;
  d.name = "plain";
  d.links.resize(3);
  d.links[0].name = "palm";
  d.links[1].name = "a";
  d.links[1].parent = 0;
  d.links[1].joint = 0;
  d.links[2].name = "f_tip";
  d.links[2].parent = 1;
  d.links[2].joint = 1;
  d.links[2].origin.translation() << 0.1, 0, 0;
  d.links[2].axis = Eigen::Vector3d::UnitY();
  d.links[2].mass = 0.2;
  Primitive tip;
  tip.radius = 0.01;
  tip.origin.translation() << 0.02, 0, 0;
  d.links[2].collisions.push_back(tip);
  d.joints.resize(2);
  d.joints[0] = {"j1", -1, -1, -1.0, 1.0, 1.0, 1.0, false};
  d.joints[1] = {"j2", -1, -1, -0.05, 0.05, 1.0, 1.0, true};
  const HandModel h(d);
  EXPECT_EQ(h.name(), "plain");
  ASSERT_EQ(h.n_fingers(), 1);
  EXPECT_EQ(h.fingers()[0].name, "f");
  EXPECT_EQ(h.fingers()[0].tip_link, 2);
  EXPECT_DOUBLE_EQ(h.fingers()[0].tip_radius, 0.01);
  EXPECT_EQ(h.n_joints(), 2);
  EXPECT_EQ(h.n_arm_joints(), 0);
  EXPECT_EQ(h.joints()[1].link, 2);
  EXPECT_TRUE(h.joints()[1].prismatic);
  EXPECT_DOUBLE_EQ(h.total_mass(), 0.2);
  const Eigen::Vector2d q(M_PI / 2, 0.03);  // a turned 90 degrees about z, f_tip slid 3 cm along its y
  EXPECT_TRUE(h.fingertip_center(q, 0).isApprox(Eigen::Vector3d(-0.03, 0.12, 0), 1e-12));
  // Links out of order, and a tip without its sphere.
  HandDescription swapped = d;
  std::swap(swapped.links[1], swapped.links[2]);
  EXPECT_NE(message_of([&] { HandModel{swapped}; }).find("link 'f_tip' must come after its parent"),
            std::string::npos);
  HandDescription no_tip = d;
  no_tip.links[2].collisions.clear();
  EXPECT_NE(message_of([&] { HandModel{no_tip}; }).find("'f_tip' has no fingertip"), std::string::npos);
  // The joint values the URDF reader checks are the model's to check: a description built in code
  // meets the same rules.
  const auto joint_error = [&](auto edit) {
    HandDescription bad = d;
    edit(bad);
    return message_of([&] { HandModel{bad}; });
  };
  EXPECT_EQ(joint_error([](HandDescription& b) { std::swap(b.joints[0].lower, b.joints[0].upper); }),
            "hand description: joint 'j1' needs finite limits with lower < upper");
  EXPECT_EQ(joint_error([](HandDescription& b) { b.joints[1].upper = NAN; }),
            "hand description: joint 'j2' needs finite limits with lower < upper");
  EXPECT_EQ(joint_error([](HandDescription& b) { b.joints[0].velocity = -1; }),
            "hand description: joint 'j1' needs positive, finite velocity and effort limits");
  EXPECT_EQ(joint_error([](HandDescription& b) { b.joints[1].effort = NAN; }),
            "hand description: joint 'j2' needs positive, finite velocity and effort limits");
  EXPECT_EQ(joint_error([](HandDescription& b) { b.links[2].axis *= 5; }),
            "hand description: joint 'j2': the axis of link 'f_tip' must be a unit vector");
  EXPECT_EQ(joint_error([](HandDescription& b) { b.joints.push_back(b.joints[0]); b.joints.back().name = "loose"; }),
            "hand description: joint 'loose' belongs to no link");
}

TEST(Collision, PrimitiveDistances) {
  EXPECT_NEAR(point_segment_distance({0, 1, 0}, {-1, 0, 0}, {1, 0, 0}), 1.0, 1e-15);
  EXPECT_NEAR(point_segment_distance({3, 0, 0}, {-1, 0, 0}, {1, 0, 0}), 2.0, 1e-15);
  EXPECT_NEAR(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {0.5, -1, 1}, {0.5, 1, 1}), 1.0, 1e-15);
  EXPECT_NEAR(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}), 1.0, 1e-15);
  EXPECT_NEAR(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}), 1.0, 1e-15);  // parallel
  const Eigen::Isometry3d box = Eigen::Isometry3d::Identity();
  EXPECT_NEAR(point_box_distance({2, 0, 0}, box, {2, 2, 2}), 1.0, 1e-15);
  EXPECT_NEAR(point_box_distance({0.5, 0, 0}, box, {2, 2, 2}), -0.5, 1e-15);
  EXPECT_NEAR(point_box_distance({2, 2, 0}, box, {2, 2, 2}), std::sqrt(2.0), 1e-15);
}

TEST(Collision, BallInsideTheHandIsPenetration) {
  const HandModel& h = nda();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(9);
  const Eigen::Vector3d on_finger = h.fingertip_center(q, 1);
  const Clearance c = hand_clearance(h, q, on_finger + Eigen::Vector3d(0.0, 0.0, 0.01), 0.031, {});
  EXPECT_LT(c.distance, 0.0);
  const Clearance far = hand_clearance(h, q, Eigen::Vector3d(1.0, 0, 0), 0.031, {});
  EXPECT_GT(far.distance, 0.0);
}
