#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "ndacatch/kinematics/fingertip_ik.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/kinematics/hand_collision.hpp"
#include "ndacatch/kinematics/hand_model.hpp"

using namespace ndacatch;

namespace {

const HandModel& nda() {
  static const HandModel hand = HandModel::from_urdf_file(NDA_HAND_URDF);
  return hand;
}

Eigen::VectorXd random_q(const HandModel& h, std::mt19937& rng) {
  const Eigen::MatrixX2d L = h.joint_limits();
  Eigen::VectorXd q(h.n_joints());
  for (int i = 0; i < h.n_joints(); ++i)
    q(i) = std::uniform_real_distribution<double>(L(i, 0), L(i, 1))(rng);
  return q;
}

// A minimal two-link hand, edited into malformed variants by the tests.
std::string tiny(const std::string& joint2_type = "revolute", const std::string& extra = "",
                 bool tip_sphere = true) {
  return std::string(R"(<robot name="tiny">
  <link name="palm"/>
  <link name="a"/>
  <link name="f_tip">)") +
         (tip_sphere ? R"(<collision><geometry><sphere radius="0.01"/></geometry></collision>)" : "") + R"(</link>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type=")" + joint2_type + R"("><parent link="a"/><child link="f_tip"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
)" + extra + "</robot>";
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
      if (j / 3 != c.finger) EXPECT_EQ(J.block(row - contact_rows(c.model), j, contact_rows(c.model), 1).norm(), 0.0);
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

TEST(HandModel, DeepOrEntityLadenXmlIsRejectedBeforeParsing) {
  // 200000 nested tags overflowed TinyXML's recursive parser (a segfault).
  std::string deep = "<robot name='x'>";
  for (int i = 0; i < 200000; ++i) deep += "<a x='/>'>";
  EXPECT_THROW(
      {
        try {
          HandModel::from_urdf_string(deep);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("nested more than"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  const std::string bomb = "<?xml version='1.0'?><!DOCTYPE r [<!ENTITY a 'aaaaaaaaaa'>"
                           "<!ENTITY b '&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;'>]><robot name='&b;'/>";
  try {
    HandModel::from_urdf_string(bomb);
    ADD_FAILURE() << "a DOCTYPE was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DOCTYPE"), std::string::npos) << e.what();
  }
  // Comments, processing instructions, quoted '>' and self-closing tags do not count as depth.
  std::string ok = "<?xml version='1.0'?><!-- <<<< -->" + tiny();
  for (int i = 0; i < 500; ++i) ok.insert(ok.find("<link name=\"a\"/>"), "<!-- c --><b x='>'/>");
  EXPECT_NO_THROW(HandModel::from_urdf_string(ok));
}

TEST(HandModel, MalformedUrdfsAreClearErrors) {
  auto message = [](const std::string& xml) {
    try {
      HandModel::from_urdf_string(xml);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NO_THROW(HandModel::from_urdf_string(tiny()));
  EXPECT_NE(message(tiny("floating")).find("must be revolute"), std::string::npos);
  EXPECT_NE(message(tiny("revolute", "", false)).find("no fingertip"), std::string::npos);
  // A joint naming a link that does not exist.
  EXPECT_NE(message(tiny("revolute", R"(<joint name="j3" type="fixed"><parent link="a"/><child link="ghost"/></joint>)"))
                .find("ghost"),
            std::string::npos);
  // A loop: f_tip gets a second parent.
  EXPECT_NE(message(tiny("revolute", R"(<joint name="j3" type="fixed"><parent link="palm"/><child link="f_tip"/></joint>)"))
                .find("twice"),
            std::string::npos);
  // urdfdom logs a bad number and carries on with 0 in its place: the loader must not.
  std::string bad_mass = tiny();
  bad_mass.replace(bad_mass.find(R"(<link name="palm"/>)"), 19,
                   R"(<link name="palm"><inertial><mass value="abc"/>)"
                   R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>)");
  EXPECT_NE(message(bad_mass).find("mass [abc] is not a float"), std::string::npos) << message(bad_mass);
  // A loop away from the root: j1 hangs link a below f_tip, its own descendant. urdfdom builds
  // that, and the walk from the root used to drop a and f_tip silently.
  std::string detached = tiny("revolute", R"(<link name="b"/><joint name="j0" type="fixed"><parent link="palm"/><child link="b"/></joint>)");
  detached.replace(detached.find(R"(<parent link="palm"/><child link="a"/>)"), 21, R"(<parent link="f_tip"/>)");
  EXPECT_NE(message(detached).find("not connected to the root"), std::string::npos) << message(detached);
  // Physically impossible values were accepted: a negative mass, a negative fingertip radius,
  // an origin 1e308 m away (its kinematics overflow to inf).
  std::string neg_mass = bad_mass;
  neg_mass.replace(neg_mass.find("abc"), 3, "-1");
  EXPECT_NE(message(neg_mass).find("negative mass"), std::string::npos) << message(neg_mass);
  std::string neg_radius = tiny();
  neg_radius.replace(neg_radius.find("radius=\"0.01\""), 13, "radius=\"-0.01\"");
  EXPECT_NE(message(neg_radius).find("'f_tip' collision size must be positive"), std::string::npos)
      << message(neg_radius);
  std::string far = tiny();
  far.replace(far.find("xyz=\"0.1 0 0\""), 13, "xyz=\"1e308 0 0\"");
  EXPECT_NE(message(far).find("joint 'j2' origin"), std::string::npos) << message(far);
  EXPECT_NE(message("<robot name='x'><link name='a'/>").find("malformed URDF"), std::string::npos);
  EXPECT_NE(message("not xml at all").find("malformed URDF"), std::string::npos);
  EXPECT_THROW(HandModel::from_urdf_file("/nonexistent.urdf"), std::invalid_argument);
  EXPECT_THROW(nda().link_index("nope"), std::invalid_argument);
  EXPECT_THROW(nda().link_poses(Eigen::VectorXd::Zero(3)), std::invalid_argument);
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
