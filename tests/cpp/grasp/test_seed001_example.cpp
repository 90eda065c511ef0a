// Seed 001, section 6: the two-finger example, from its printed matrices.
// Every statement of (a)-(e), of points 1-3 of the AHO analysis and about
// (5.5), (6.2), (6.3) is checked against the definitions. Where the seed's
// prose or a printed vector disagrees with its own criteria, the test pins the
// mathematically correct value and says so.
#include <gtest/gtest.h>

#include <cmath>

#include "ndacatch/grasp/grasp_properties.hpp"
#include "ndacatch/grasp/manipulability.hpp"

using namespace ndacatch;

namespace {

const double s = std::sqrt(0.5);

Eigen::MatrixXd G() {
  Eigen::MatrixXd Gt(3, 2);  // printed as G^T
  Gt << s, s, -s, s, -1, 0;
  return Gt.transpose();
}
Eigen::MatrixXd J_HO() {
  Eigen::MatrixXd J(3, 2);
  J << s, 0, -s, 0, 0, 1;
  return J;
}
Eigen::MatrixXd J_AHO() {
  Eigen::MatrixXd J(3, 3);
  J << s, 0, s, -s, 0, s, 0, 1, 0;
  return J;
}
Eigen::MatrixXd J_a() { return J_AHO().rightCols(1); }

// True when the orthonormal basis B spans exactly the line of v.
bool spans_line(const Eigen::MatrixXd& B, Eigen::VectorXd v) {
  if (B.cols() != 1) return false;
  v.normalize();
  return std::abs(std::abs(B.col(0).dot(v)) - 1.0) < 1e-12;
}
// True when v lies in the span of the orthonormal basis B.
bool in_span(const Eigen::MatrixXd& B, const Eigen::VectorXd& v) {
  return (B * (B.transpose() * v) - v).norm() < 1e-12 * v.norm();
}

Eigen::VectorXd vec(std::initializer_list<double> x) {
  Eigen::VectorXd v(x.size());
  int i = 0;
  for (double e : x) v(i++) = e;
  return v;
}

}  // namespace

TEST(Seed001Example, PrintedRanksAndNullSpaces) {
  const GraspAnalysis a = analyze_grasp(G(), J_HO());
  EXPECT_EQ(a.rank_G, 2);
  EXPECT_EQ(a.dim_null_Gt, 0);
  EXPECT_EQ(a.rank_J, 2);
  EXPECT_EQ(a.dim_null_J, 0);
  EXPECT_EQ(a.rank_GJ, 1);
  EXPECT_NE(a.rank_GJ, a.rank_G);
  EXPECT_TRUE(spans_line(a.null_G, vec({1 / std::sqrt(2.0), -1 / std::sqrt(2.0), 1})));
  EXPECT_TRUE(spans_line(a.null_Jt, vec({1, 1, 0})));
  // N(GJ) = [1 1]^T
  const Eigen::MatrixXd GJ = G() * J_HO();
  EXPECT_NEAR((GJ * vec({1, 1})).norm(), 0.0, 1e-15);
}

TEST(Seed001Example, StatementsAtoE) {
  const GraspAnalysis a = analyze_grasp(G(), J_HO());
  EXPECT_FALSE(a.indeterminate);  // (a) not uncertain
  EXPECT_TRUE(a.sufficient);      // (b) sufficient ...
  // ... and the null-space forces compress the object: in world coordinates
  // finger 1 pushes along +X and finger 2 along -X (Fig. 3).
  Eigen::VectorXd lam = a.null_G.col(0);
  if (lam(2) < 0) lam = -lam;
  const Eigen::Vector2d x1(s, s), y1(-s, s), x2(-1, 0);
  const Eigen::Vector2d f1 = lam(0) * x1 + lam(1) * y1, f2 = lam(2) * x2;
  EXPECT_GT(f1.x(), 0.0);
  EXPECT_NEAR(f1.y(), 0.0, 1e-14);
  EXPECT_LT(f2.x(), 0.0);
  EXPECT_NEAR((f1 + f2).norm(), 0.0, 1e-14);
  EXPECT_TRUE(a.defective);  // (c) defective, lambda_1u along [1 1] in frame 1
  EXPECT_TRUE(spans_line(a.null_Jt, vec({1, 1, 0})));
  EXPECT_FALSE(a.redundant);            // (d)
  EXPECT_FALSE(a.motion_controllable);  // (e)
}

// The seed (AHO point 3) says control of the internal forces "was not
// available in the HO system". By its own criterion N(G) ∩ N(J^T) = 0 it is:
// N(G) = span[1/√2, -1/√2, 1] and N(J^T) = span[1, 1, 0] meet only in 0.
TEST(Seed001Example, HandAloneAlreadyControlsInternalForces) {
  const GraspAnalysis a = analyze_grasp(G(), J_HO());
  EXPECT_TRUE(a.internal_forces_controllable);
  EXPECT_EQ(a.uncontrollable_internal.cols(), 0);
}

TEST(Seed001Example, ArmHandPoints1To3) {
  const ArmHandAnalysis r = analyze_arm_hand(G(), J_HO(), J_a());
  Eigen::MatrixXd GJ(2, 3);
  GJ << 1, -1, 0, 0, 0, 1;
  EXPECT_TRUE((G() * J_AHO()).isApprox(GJ, 1e-14));  // printed GJ
  // 1. Not redundant, not defective.
  EXPECT_EQ(r.arm_hand.dim_null_J, 0);
  EXPECT_EQ(r.arm_hand.dim_null_Jt, 0);
  EXPECT_FALSE(r.arm_hand.redundant);
  EXPECT_FALSE(r.arm_hand.defective);
  EXPECT_TRUE(r.hand.defective);
  // 2. rank G J_AHO = rank G = 2 = n_v.
  EXPECT_EQ(r.arm_hand.rank_GJ, 2);
  EXPECT_TRUE(r.arm_hand.motion_controllable);
  // 3. N(G) ∩ N(J_AHO^T) = 0.
  EXPECT_TRUE(r.arm_hand.internal_forces_controllable);
}

TEST(Seed001Example, Conditions) {
  const ArmHandAnalysis r = analyze_arm_hand(G(), J_HO(), J_a());
  // (5.5): dim N(J_HO^T) - dim N(J_HO) = 1, so dim N(J_AHO) must be 0; it is.
  EXPECT_EQ(r.hand.dim_null_Jt - r.hand.dim_null_J, 1);
  EXPECT_EQ(r.lhs_5_5, 1);
  EXPECT_EQ(r.n_qa, 1);
  EXPECT_TRUE(r.condition_5_5);

  // (6.2): the seed prints N(J_a^T) = [1 -1 0]^T. J_a^T is 1 x 3, so its
  // null space is 2-D: span{[1 -1 0], [0 0 1]}. The condition still holds.
  EXPECT_EQ(r.dim_null_Jt_arm, 2);
  EXPECT_TRUE(in_span(r.null_Jt_arm, vec({1, -1, 0})));
  EXPECT_TRUE(in_span(r.null_Jt_arm, vec({0, 0, 1})));
  EXPECT_TRUE(spans_line(r.hand.null_Jt, vec({1, 1, 0})));
  EXPECT_EQ(r.dim_intersection_6_2, 0);
  EXPECT_TRUE(r.condition_6_2);

  // (6.3): N((G J_HO)^T) = [0 1]^T as printed. The seed also prints
  // N((G J_a)^T) = N[0 1] = [0 1]^T, but N([0 1]) = span[1 0]^T; with its
  // printed vector the two spaces would coincide and (6.3) would fail,
  // contradicting its conclusion. With the correct [1 0] they meet in 0.
  EXPECT_TRUE(spans_line(r.null_GJ_hand_t, vec({0, 1})));
  EXPECT_TRUE(spans_line(r.null_GJ_arm_t, vec({1, 0})));
  EXPECT_FALSE(in_span(r.null_GJ_arm_t, vec({0, 1})));
  EXPECT_EQ(r.dim_intersection_6_3, 0);
  EXPECT_TRUE(r.condition_6_3);
}

// (6.2) is equivalent to N(J_AHO^T) = 0 and (6.3) to rank G J_AHO = n_v;
// the exact (5.5) to dim N(J_AHO^T) = 0. Check the equivalences on the HO
// system "with no arm help": an arm column that moves the object only along X.
TEST(Seed001Example, ConditionsFailWithAnUnhelpfulArm) {
  Eigen::MatrixXd Ja(3, 1);
  Ja << s, -s, 0;  // the arm moves finger 1 along +X, like q1
  const ArmHandAnalysis r = analyze_arm_hand(G(), J_HO(), Ja);
  EXPECT_FALSE(r.condition_6_2);
  EXPECT_FALSE(r.condition_6_3);
  EXPECT_FALSE(r.condition_5_5);
  EXPECT_TRUE(r.arm_hand.defective);
  EXPECT_FALSE(r.arm_hand.motion_controllable);
  EXPECT_TRUE(r.arm_hand.redundant);
}

// The manipulability of the example, derived by hand. HO: G^T V = J qdot
// forces V_y = 0 and qdot = (V_x, -V_x), so |qdot|^2 = 2 V_x^2 and the
// ellipsoid is a segment: eigenvalues [1/2, 0]. AHO: qdot = (V_x, -V_x, V_y),
// |qdot|^2 = 2 V_x^2 + V_y^2: eigenvalues [1 (along Y), 1/2 (along X)].
TEST(Seed001Example, Manipulability) {
  const Manipulability ho = manipulability(G(), J_HO());
  EXPECT_NEAR(ho.eigenvalues(0), 0.5, 1e-12);
  EXPECT_NEAR(ho.eigenvalues(1), 0.0, 1e-12);
  EXPECT_NEAR(ho.sigma, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(ho.axes(0, 0)), 1.0, 1e-12);
  const Manipulability aho = manipulability(G(), J_AHO());
  EXPECT_NEAR(aho.eigenvalues(0), 1.0, 1e-12);
  EXPECT_NEAR(aho.eigenvalues(1), 0.5, 1e-12);
  EXPECT_NEAR(aho.sigma, 0.5, 1e-12);
  EXPECT_NEAR(std::abs(aho.axes(1, 0)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(aho.axes(0, 1)), 1.0, 1e-12);
}
