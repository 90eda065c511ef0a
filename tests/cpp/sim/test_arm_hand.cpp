// The NDA Hand on its catching stage: the composed model, J_a and
// J_AHO against finite differences of the combined kinematics, and the
// simulated arm within its limits.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "ndacatch/grasp/contact.hpp"
#include "ndacatch/kinematics/hand_model.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/parsers/urdf.hpp"

using namespace ndacatch;

namespace {

const HandModel& arm_hand() {
  static const HandModel h = load_arm_hand_urdf_files(NDA_ARM_URDF, NDA_HAND_URDF);
  return h;
}

Eigen::VectorXd uniform_in(const Eigen::MatrixX2d& L, std::mt19937& rng) {
  Eigen::VectorXd q(L.rows());
  for (Eigen::Index i = 0; i < L.rows(); ++i) q(i) = std::uniform_real_distribution<double>(L(i, 0), L(i, 1))(rng);
  return q;
}

// Each finger's contact: a point on its fingertip sphere, held in the tip
// link's frame so that it moves with the finger.
struct TipPoint { int finger; Eigen::Vector3d local, normal_local; };

std::vector<TipPoint> tip_points(const HandModel& h) {
  std::vector<TipPoint> out;
  for (int f = 0; f < h.n_fingers(); ++f) {
    const Finger& F = h.fingers()[f];
    const Eigen::Vector3d dir = Eigen::Vector3d(0.3 + f, -0.5, 0.8).normalized();
    out.push_back({f, F.tip_center + F.tip_radius * dir, -dir});
  }
  return out;
}

std::vector<FingerContact> contacts_at(const HandModel& h, const Eigen::VectorXd& q, const std::vector<TipPoint>& tp,
                                       ContactModel model) {
  std::vector<FingerContact> cs;
  for (const auto& t : tp) {
    const Eigen::Isometry3d T = h.link_pose(q, h.fingers()[t.finger].tip_link);
    cs.push_back({t.finger, T * t.local, T.linear() * t.normal_local, model});
  }
  return cs;
}

// Contact rows of a motion of the tip points by finite differences: the linear
// velocity in the contact frame (R^T dp) and, for soft fingers, the spin about
// the normal (n^T w), with the contact frames held at the base configuration.
Eigen::MatrixXd fd_rows(HandModel h, const Eigen::VectorXd& q, const Eigen::VectorXd& qa,
                        const std::vector<TipPoint>& tp, ContactModel model, bool arm, int k, double eps) {
  h.set_arm_q(qa);
  const auto base = contacts_at(h, q, tp, model);
  auto pose = [&](double s, int f) {
    Eigen::VectorXd qq = q, aa = qa;
    (arm ? aa : qq)(k) += s;
    h.set_arm_q(aa);
    return h.link_pose(qq, h.fingers()[f].tip_link);
  };
  const int rows = contact_rows(model);
  Eigen::MatrixXd out(rows * static_cast<int>(tp.size()), 1);
  for (std::size_t i = 0; i < tp.size(); ++i) {
    const Eigen::Isometry3d Tp = pose(eps, tp[i].finger), Tm = pose(-eps, tp[i].finger);
    const Eigen::Vector3d v = (Tp * tp[i].local - Tm * tp[i].local) / (2 * eps);
    const Eigen::Matrix3d dR = (Tp.linear() - Tm.linear()) / (2 * eps) * pose(0, tp[i].finger).linear().transpose();
    const Eigen::Vector3d w(dR(2, 1), dR(0, 2), dR(1, 0));
    const Eigen::Matrix3d R = contact_frame(base[i].normal);
    const Eigen::Vector3d lin = R.transpose() * v;
    out.block(rows * i, 0, std::min(rows, 3), 1) = lin.head(std::min(rows, 3));
    if (rows == 4) out(rows * i + 3, 0) = base[i].normal.dot(w);
  }
  return out;
}

}  // namespace

TEST(ArmHand, ComposedModelKeepsTheHandAndAddsTheArm) {
  const HandModel& ah = arm_hand();
  const HandModel hand = load_hand_urdf_file(NDA_HAND_URDF);
  EXPECT_EQ(ah.n_arm_joints(), 3);
  EXPECT_EQ(ah.n_joints(), hand.n_joints());
  EXPECT_EQ(ah.links()[ah.palm_link()].name, "palm");
  EXPECT_EQ(ah.arm_joints()[0].name, "arm_y");
  EXPECT_TRUE(ah.arm_joints()[0].prismatic);
  EXPECT_FALSE(ah.arm_joints()[2].prismatic);
  EXPECT_EQ(hand.n_arm_joints(), 0);
  // At home the palm is where the fixed hand stands; arm_y moves it along y.
  std::mt19937 rng(3);
  const Eigen::VectorXd q = uniform_in(hand.joint_limits(), rng);
  for (int f = 0; f < hand.n_fingers(); ++f)
    EXPECT_LT((ah.fingertip_center(q, f) - hand.fingertip_center(q, f)).norm(), 1e-12);
  HandModel moved = ah;
  moved.set_arm_q(Eigen::Vector3d(0.05, -0.02, 0.0));
  for (int f = 0; f < hand.n_fingers(); ++f)
    EXPECT_LT((moved.fingertip_center(q, f) - hand.fingertip_center(q, f) - Eigen::Vector3d(0, 0.05, -0.02)).norm(),
              1e-12);
}

TEST(ArmHand, ArmJacobianAndJahoMatchFiniteDifferences) {
  const HandModel& ah = arm_hand();
  std::mt19937 rng(11);
  for (ContactModel model : {ContactModel::HardFinger, ContactModel::SoftFinger, ContactModel::Frictionless}) {
    for (int trial = 0; trial < 5; ++trial) {
      HandModel h = ah;
      const Eigen::VectorXd q = uniform_in(h.joint_limits(), rng), qa = uniform_in(h.arm_joint_limits() * 0.9, rng);
      h.set_arm_q(qa);
      const auto tp = tip_points(h);
      const auto cs = contacts_at(h, q, tp, model);
      const Eigen::MatrixXd Ja = h.arm_jacobian(q, cs), Jh = h.hand_jacobian(q, cs);
      ASSERT_EQ(Ja.cols(), 3);
      ASSERT_EQ(Ja.rows(), Jh.rows());
      Eigen::MatrixXd Jaho(Jh.rows(), Jh.cols() + Ja.cols());
      Jaho << Jh, Ja;
      for (int k = 0; k < Jaho.cols(); ++k) {
        const bool arm = k >= h.n_joints();
        const Eigen::MatrixXd fd = fd_rows(h, q, qa, tp, model, arm, arm ? k - h.n_joints() : k, 1e-6);
        EXPECT_LT((Jaho.col(k) - fd).cwiseAbs().maxCoeff(), 1e-7) << "model " << static_cast<int>(model) << " column " << k;
      }
    }
  }
}

TEST(ArmHand, BadInputIsNamed) {
  HandModel h = arm_hand();
  auto msg = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg([&] { h.set_arm_q(Eigen::Vector3d(0.5, 0, 0)); }).find("arm_y"), std::string::npos);
  EXPECT_NE(msg([&] { h.set_arm_q(Eigen::Vector2d(0, 0)); }).find("3 arm joint values"), std::string::npos);
  EXPECT_NE(msg([&] { h.set_arm_q(Eigen::Vector3d(NAN, 0, 0)); }).find("NaN"), std::string::npos);
  EXPECT_NE(msg([] { compose_urdf("<notrobot/>", "<robot name='x'></robot>"); }).find("arm URDF"), std::string::npos);
  EXPECT_NE(msg([] { load_arm_hand_urdf_files("/nonexistent.urdf", NDA_HAND_URDF); }).find("cannot read"),
            std::string::npos);
}

TEST(ArmHand, SimulatedArmReachesItsTargetsWithinItsLimits) {
  WorldOptions o;
  o.release.position = Eigen::Vector3d(1.0, 0.0, 0.2);  // out of the way
  World w(arm_hand(), o);
  const Eigen::MatrixX2d L = arm_hand().arm_joint_limits();
  const Eigen::VectorXd v = arm_hand().arm_velocity_limits();
  w.set_arm_targets(Eigen::Vector3d(0.12, -0.06, 0.4));
  double max_speed_ratio = 0, max_excess = 0;
  for (int i = 0; i < 400; ++i) {
    w.step();
    const Eigen::VectorXd a = w.arm_q(), ad = w.arm_qd();
    for (int k = 0; k < 3; ++k) {
      max_speed_ratio = std::max(max_speed_ratio, std::abs(ad(k)) / v(k));
      max_excess = std::max({max_excess, L(k, 0) - a(k), a(k) - L(k, 1)});
    }
  }
  EXPECT_LT((w.arm_q() - Eigen::Vector3d(0.12, -0.06, 0.4)).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(max_speed_ratio, 1.05);
  EXPECT_LE(max_excess, 0.0);
  // The model the world keeps follows the simulated arm.
  EXPECT_LT((w.hand().arm_q() - w.arm_q()).norm(), 1e-12);
  // A target beyond a limit stops at the limit.
  w.set_arm_targets(Eigen::Vector3d(0.5, 0.0, 0.0));
  for (int i = 0; i < 400; ++i) w.step();
  EXPECT_NEAR(w.arm_q()(0), L(0, 1), 2e-3);
  EXPECT_LE(w.arm_q()(0), L(0, 1) + 1e-4);
}
