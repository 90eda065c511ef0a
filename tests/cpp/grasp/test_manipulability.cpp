#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <stdexcept>

#include "grasps.hpp"
#include "ndacatch/grasp/manipulability.hpp"

using namespace ndacatch;
using test_grasps::antipodal;
using test_grasps::ring;

namespace {

// Second method: a non-orthonormal basis of N([G^T -J]) from a full-pivot LU
// kernel and the generalized form C_V (C_theta^T C_theta)^-1 C_V^T.
Eigen::VectorXd eigenvalues_by_lu_kernel(const Eigen::MatrixXd& G, const Eigen::MatrixXd& J) {
  Eigen::MatrixXd M(G.cols(), G.rows() + J.cols());
  M << G.transpose(), -J;
  const Eigen::MatrixXd C = M.fullPivLu().kernel();
  const Eigen::MatrixXd CV = C.topRows(G.rows()), Ct = C.bottomRows(J.cols());
  const Eigen::MatrixXd A = CV * (Ct.transpose() * Ct).inverse() * CV.transpose();
  Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().reverse();
  return e;
}

}  // namespace

// J orthogonal (Cartesian fingers): qdot = J^T G^T V and the ellipsoid is
// V^T G G^T V <= 1. For three contacts at radius rho in the y-z plane,
// G G^T = diag(3, 3, 3, 3 rho^2, 1.5 rho^2, 1.5 rho^2), so the eigenvalues are
// 1/(1.5 rho^2) twice, 1/(3 rho^2), then 1/3 three times: sigma = 1/3.
TEST(Manipulability, RingOfThreeClosedForm) {
  const double rho = 0.031;
  const auto g = ring(3, ContactModel::HardFinger, rho);
  const Manipulability m = manipulability(g.G, g.J);
  ASSERT_EQ(m.eigenvalues.size(), 6);
  const double big = 1.0 / (1.5 * rho * rho), mid = 1.0 / (3 * rho * rho);
  EXPECT_NEAR(m.eigenvalues(0) / big, 1.0, 1e-10);
  EXPECT_NEAR(m.eigenvalues(1) / big, 1.0, 1e-10);
  EXPECT_NEAR(m.eigenvalues(2) / mid, 1.0, 1e-10);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(m.eigenvalues(i), 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.sigma, 1.0 / 3.0, 1e-12);
  // The third axis is the spin about x (the ring's axis).
  EXPECT_NEAR(std::abs(m.axes(3, 2)), 1.0, 1e-10);
  EXPECT_TRUE((m.axes.transpose() * m.axes).isIdentity(1e-10));
}

TEST(Manipulability, AgreesWithLuKernelMethod) {
  for (const auto& g : {ring(3, ContactModel::HardFinger), ring(4, ContactModel::SoftFinger, 0.04, true),
                        ring(3, ContactModel::HardFinger, 0.02)}) {
    const Manipulability m = manipulability(g.G, g.J);
    const Eigen::VectorXd ref = eigenvalues_by_lu_kernel(g.G, g.J);
    ASSERT_EQ(ref.size(), m.eigenvalues.size());
    for (Eigen::Index i = 0; i < ref.size(); ++i)
      EXPECT_NEAR(m.eigenvalues(i), ref(i), 1e-9 * ref(0));
  }
}

// Soft fingers without spin joints cannot spin the ball about any contact
// normal; the normals span the y-z plane, so the object cannot turn about y or
// z: those two eigenvalues are 0 and sigma = 0. Turning about x (the ring's
// axis) only slides the contacts tangentially and stays possible.
TEST(Manipulability, ZeroWhenADirectionCannotBeMoved) {
  const auto g = ring(3, ContactModel::SoftFinger);
  const Manipulability m = manipulability(g.G, g.J);
  EXPECT_EQ(m.sigma, 0.0);
  EXPECT_EQ(m.eigenvalues(4), 0.0);
  EXPECT_GT(m.eigenvalues(3), 0.1);
  for (int k : {4, 5}) {
    const Eigen::VectorXd ax = m.axes.col(k);
    EXPECT_NEAR(ax(4) * ax(4) + ax(5) * ax(5), 1.0, 1e-10);
  }
}

// Antipodal hard fingers leave the spin about x free (indeterminate): the
// object moves with the joints still, so the measure is undefined.
TEST(Manipulability, IndeterminateGraspThrows) {
  const auto g = antipodal(ContactModel::HardFinger);
  EXPECT_THROW(manipulability(g.G, g.J), std::invalid_argument);
}

TEST(Manipulability, BadInput) {
  const auto g = ring(3, ContactModel::HardFinger);
  EXPECT_THROW(manipulability(g.G, g.J.leftCols(0)), std::invalid_argument);
  EXPECT_THROW(manipulability(g.G.leftCols(8), g.J), std::invalid_argument);
  Eigen::MatrixXd Jn = g.J;
  Jn(2, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(manipulability(g.G, Jn), std::invalid_argument);
}
