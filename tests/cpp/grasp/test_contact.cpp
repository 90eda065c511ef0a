#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "ndacatch/grasp/contact.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/grasp/jacobian.hpp"

using namespace ndacatch;

TEST(ContactFrame, IsRightHandedWithInwardNormalAsX) {
  for (const Eigen::Vector3d& n : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, -2),
                                  Eigen::Vector3d(0.3, -0.4, 0.5), Eigen::Vector3d(1e-3, 1, 1e-3)}) {
    const Eigen::Matrix3d R = contact_frame(n);
    EXPECT_TRUE((R.transpose() * R).isIdentity(1e-14));
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_TRUE(R.col(0).isApprox(n.normalized(), 1e-14));
  }
}

TEST(ContactFrame, RejectsZeroAndNonFiniteNormals) {
  EXPECT_THROW(contact_frame(Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(contact_frame(Eigen::Vector3d(std::nan(""), 0, 1)), std::invalid_argument);
  EXPECT_THROW(contact_frame(Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0, 0)),
               std::invalid_argument);
}

TEST(ContactModel, RowsAndNames) {
  EXPECT_EQ(contact_rows(ContactModel::Frictionless), 1);
  EXPECT_EQ(contact_rows(ContactModel::HardFinger), 3);
  EXPECT_EQ(contact_rows(ContactModel::SoftFinger), 4);
  EXPECT_EQ(contact_rows(ContactModel::HardFinger, true), 2);
  EXPECT_EQ(contact_rows(ContactModel::SoftFinger, true), 3);
  EXPECT_EQ(contact_model_from_name("Hard_Finger"), ContactModel::HardFinger);
  EXPECT_THROW(contact_model_from_name("sticky"), std::invalid_argument);
  EXPECT_THROW(contact_rows(static_cast<ContactModel>(7)), std::invalid_argument);
}

// G^T v must equal the object's contact-point velocity v + w x r in the
// contact frame (plus the spin about the normal for a soft finger).
TEST(GraspMatrix, TransposeMapsTwistToContactVelocities) {
  Eigen::MatrixXd P(3, 3), N(3, 3);
  P << 0.1, 0.0, 0.02, -0.05, 0.04, 0.0, 0.0, -0.03, 0.07;
  N << -1, 0.2, 0, 0.5, -0.8, 0.1, 0, 1, -1;
  const Eigen::Vector3d c(0.01, -0.02, 0.03);
  const std::vector<ContactModel> models{ContactModel::SoftFinger, ContactModel::HardFinger,
                                         ContactModel::Frictionless};
  const Eigen::MatrixXd G = grasp_matrix(P, N, models, c);
  ASSERT_EQ(G.rows(), 6);
  ASSERT_EQ(G.cols(), 8);
  Eigen::Matrix<double, 6, 1> tw;
  tw << 0.3, -0.1, 0.2, 1.5, -0.7, 0.4;
  const Eigen::VectorXd vs = G.transpose() * tw;
  Eigen::Index row = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Matrix3d R = contact_frame(N.row(i).transpose());
    const Eigen::Vector3d w = tw.tail<3>(), r = P.row(i).transpose() - c;
    const Eigen::Vector3d vp = tw.head<3>() + w.cross(r);
    const Eigen::Vector3d local = R.transpose() * vp;
    const int n = contact_rows(models[i]);
    for (int k = 0; k < std::min(n, 3); ++k) EXPECT_NEAR(vs(row + k), local(k), 1e-14);
    if (n == 4) {
      EXPECT_NEAR(vs(row + 3), R.col(0).dot(tw.tail<3>()), 1e-14);
    }
    row += n;
  }
}

TEST(GraspMatrix, RejectsBadInput) {
  Eigen::MatrixXd P(2, 3), N(2, 3);
  P.setZero();
  N << 1, 0, 0, -1, 0, 0;
  const std::vector<ContactModel> two{ContactModel::HardFinger, ContactModel::HardFinger};
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  EXPECT_THROW(grasp_matrix(P, N, {ContactModel::HardFinger}, c), std::invalid_argument);
  EXPECT_THROW(grasp_matrix(P, Eigen::MatrixXd::Zero(3, 3), two, c), std::invalid_argument);
  EXPECT_THROW(grasp_matrix(P, Eigen::MatrixXd::Zero(2, 3), two, c), std::invalid_argument);
  EXPECT_THROW(grasp_matrix(Eigen::MatrixXd(0, 3), Eigen::MatrixXd(0, 3), {}, c), std::invalid_argument);
  EXPECT_THROW(grasp_matrix(P.leftCols(2), N.leftCols(2), two, c), std::invalid_argument);
  Eigen::MatrixXd Pn = P;
  Pn(1, 2) = std::nan("");
  EXPECT_THROW(grasp_matrix(Pn, N, two, c), std::invalid_argument);
  EXPECT_THROW(grasp_matrix(P, N, two, Eigen::Vector3d(0, std::nan(""), 0)), std::invalid_argument);
}

TEST(Jacobian, BlockDiagonalAndArmHand) {
  const Eigen::MatrixXd A = Eigen::MatrixXd::Constant(3, 2, 1.0);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Constant(1, 3, 2.0);
  const Eigen::MatrixXd J = hand_jacobian({A, B});
  ASSERT_EQ(J.rows(), 4);
  ASSERT_EQ(J.cols(), 5);
  EXPECT_EQ(J.topLeftCorner(3, 2), A);
  EXPECT_EQ(J.bottomRightCorner(1, 3), B);
  EXPECT_TRUE(J.topRightCorner(3, 3).isZero());
  EXPECT_TRUE(J.bottomLeftCorner(1, 2).isZero());
  const Eigen::MatrixXd Ja = Eigen::MatrixXd::Constant(4, 1, 3.0);
  const Eigen::MatrixXd Jaho = arm_hand_jacobian(J, Ja);
  EXPECT_EQ(Jaho.leftCols(5), J);
  EXPECT_EQ(Jaho.col(5), Ja.col(0));
  EXPECT_THROW(arm_hand_jacobian(J, Eigen::MatrixXd::Ones(3, 1)), std::invalid_argument);
  EXPECT_THROW(hand_jacobian({}), std::invalid_argument);
}

TEST(ContactFrame, HugeNormalsDoNotOverflow) {
  // |n|^2 overflows to inf for entries this large: the frame must still be orthonormal.
  const Eigen::Matrix3d R = contact_frame(Eigen::Vector3d::Constant(7.7e153));
  EXPECT_TRUE((R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_TRUE(R.col(0).isApprox(Eigen::Vector3d::Constant(1 / std::sqrt(3.0)), 1e-12));
}
