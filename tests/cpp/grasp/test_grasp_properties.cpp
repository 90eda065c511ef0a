// Analytic grasps for each contact model, each property both true and false.
#include <gtest/gtest.h>

#include <stdexcept>

#include "grasps.hpp"
#include "ndacatch/grasp/grasp_properties.hpp"
#include "ndacatch/grasp/manipulability.hpp"

using namespace ndacatch;
using test_grasps::antipodal;
using test_grasps::ring;

// Two antipodal hard fingers: the spin about the line through the contacts is
// free (indeterminate), one squeeze force (sufficient), Cartesian fingers are
// square and invertible (neither defective nor redundant); rank G = 5 < 6.
TEST(AnalyticGrasps, AntipodalHardFingers) {
  const auto g = antipodal(ContactModel::HardFinger);
  const GraspAnalysis a = analyze_grasp(g.G, g.J);
  EXPECT_EQ(a.rank_G, 5);
  EXPECT_EQ(a.dim_null_Gt, 1);
  EXPECT_EQ(a.dim_null_G, 1);
  EXPECT_TRUE(a.indeterminate);
  EXPECT_TRUE(a.sufficient);
  EXPECT_FALSE(a.defective);
  EXPECT_FALSE(a.redundant);
  EXPECT_FALSE(a.motion_controllable);
  EXPECT_TRUE(a.internal_forces_controllable);
  // The free twist is the spin about x.
  EXPECT_NEAR(std::abs(a.null_Gt(3, 0)), 1.0, 1e-12);
}

// Soft fingers resist that spin (not indeterminate), but Cartesian fingers
// cannot twist: the two moment rows of J are zero (defective), the equal
// twisting moments are internal forces the joints cannot control, and the
// object's spin cannot be commanded.
TEST(AnalyticGrasps, AntipodalSoftFingersWithoutSpinJoints) {
  const auto g = antipodal(ContactModel::SoftFinger);
  const GraspAnalysis a = analyze_grasp(g.G, g.J);
  EXPECT_EQ(a.rank_G, 6);
  EXPECT_FALSE(a.indeterminate);
  EXPECT_EQ(a.dim_null_G, 2);
  EXPECT_TRUE(a.defective);
  EXPECT_EQ(a.dim_null_Jt, 2);
  EXPECT_EQ(a.rank_GJ, 5);
  EXPECT_FALSE(a.motion_controllable);
  EXPECT_FALSE(a.internal_forces_controllable);
  ASSERT_EQ(a.uncontrollable_internal.cols(), 1);
  // Only the moment rows (3 and 7) take part, equally.
  const Eigen::VectorXd u = a.uncontrollable_internal.col(0);
  EXPECT_NEAR(std::abs(u(3)), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(u(3), u(7), 1e-12);
  EXPECT_NEAR(u.norm() - std::abs(u(3)) * std::sqrt(2.0), 0.0, 1e-12);
}

// With a spin joint on each finger everything becomes controllable.
TEST(AnalyticGrasps, AntipodalSoftFingersWithSpinJoints) {
  const auto g = antipodal(ContactModel::SoftFinger, 0.031, true);
  const GraspAnalysis a = analyze_grasp(g.G, g.J);
  EXPECT_FALSE(a.defective);
  EXPECT_FALSE(a.redundant);
  EXPECT_TRUE(a.motion_controllable);
  EXPECT_TRUE(a.internal_forces_controllable);
}

// Three hard fingers 120 degrees apart, J = I in the world: the textbook good
// grasp, with the three internal forces of a triangle.
TEST(AnalyticGrasps, RingOfThreeHardFingers) {
  const auto g = ring(3, ContactModel::HardFinger);
  const GraspAnalysis a = analyze_grasp(g.G, g.J);
  EXPECT_EQ(a.rank_G, 6);
  EXPECT_EQ(a.dim_null_G, 3);
  EXPECT_TRUE(a.sufficient);
  EXPECT_FALSE(a.indeterminate);
  EXPECT_FALSE(a.defective);
  EXPECT_FALSE(a.redundant);
  EXPECT_TRUE(a.motion_controllable);
  EXPECT_TRUE(a.internal_forces_controllable);
  EXPECT_TRUE((g.G * a.null_G).isZero(1e-12));
}

// Three frictionless contacts pointing at the centre: one internal force (the
// equal pushes), but the object slides freely in 4 directions.
TEST(AnalyticGrasps, RingOfThreeFrictionless) {
  const auto g = ring(3, ContactModel::Frictionless);
  const GraspAnalysis a = analyze_grasp(g.G, g.J);
  EXPECT_EQ(a.rank_G, 2);
  EXPECT_EQ(a.dim_null_G, 1);
  EXPECT_EQ(a.dim_null_Gt, 4);
  EXPECT_TRUE(a.sufficient);
  EXPECT_TRUE(a.indeterminate);
  EXPECT_FALSE(a.defective);  // each 1 x 3 row is nonzero
  EXPECT_TRUE(a.redundant);   // 9 joints, 3 contact rows
  EXPECT_EQ(a.dim_null_J, 6);
  EXPECT_FALSE(a.motion_controllable);
  EXPECT_TRUE(a.internal_forces_controllable);
  Eigen::VectorXd ones = Eigen::VectorXd::Ones(3).normalized();
  EXPECT_NEAR(std::abs(a.null_G.col(0).dot(ones)), 1.0, 1e-12);
}

// Two contacts only (not sufficient in the frictionless case: no opposing pair).
TEST(AnalyticGrasps, SingleFrictionlessPushIsNotSufficient) {
  Eigen::MatrixXd P(1, 3), N(1, 3);
  P << -0.03, 0, 0;
  N << 1, 0, 0;
  const Eigen::MatrixXd G = grasp_matrix(P, N, {ContactModel::Frictionless}, Eigen::Vector3d::Zero());
  const Eigen::MatrixXd J = Eigen::MatrixXd::Ones(1, 1);
  const GraspAnalysis a = analyze_grasp(G, J);
  EXPECT_FALSE(a.sufficient);
  EXPECT_TRUE(a.indeterminate);
  EXPECT_TRUE(a.internal_forces_controllable);  // vacuously: N(G) = 0
}

TEST(AnalyticGrasps, BadInput) {
  const auto g = ring(3, ContactModel::HardFinger);
  EXPECT_THROW(analyze_grasp(g.G, g.J.topRows(8)), std::invalid_argument);
  EXPECT_THROW(analyze_grasp(Eigen::MatrixXd(0, 0), g.J), std::invalid_argument);
  Eigen::MatrixXd Gn = g.G;
  Gn(0, 0) = std::nan("");
  EXPECT_THROW(analyze_grasp(Gn, g.J), std::invalid_argument);
  EXPECT_THROW(analyze_grasp(g.G, g.J, 0.0), std::invalid_argument);
  EXPECT_THROW(analyze_arm_hand(g.G, g.J, Eigen::MatrixXd::Ones(8, 1)), std::invalid_argument);
}

TEST(GraspProperties, OversizedInputIsAClearErrorNotAnAllocation) {
  // Beyond the size limit the null-space basis alone would need gigabytes: a clear error instead.
  const Eigen::MatrixXd G = Eigen::MatrixXd::Zero(kMaxAnalysisSize + 1, 3), J = Eigen::MatrixXd::Identity(3, 3);
  try {
    analyze_grasp(G, J);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 4096 rows and columns"), std::string::npos) << e.what();
  }
  EXPECT_THROW(manipulability(Eigen::MatrixXd::Zero(6, 3), Eigen::MatrixXd::Zero(3, kMaxAnalysisSize + 1)),
               std::invalid_argument);
  // Entries this large overflow sigma's products to NaN: an error instead.
  EXPECT_THROW(manipulability(Eigen::MatrixXd::Constant(6, 9, 5.5e153), Eigen::MatrixXd::Identity(9, 9)),
               std::invalid_argument);
}
