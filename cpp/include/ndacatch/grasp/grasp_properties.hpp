// Grasp properties read from null spaces (seed 001, sections 3, 5, 6).
#pragma once

#include <Eigen/Core>

namespace ndacatch {

constexpr double kDefaultRtol = 1e-9;

// Largest side of G or J the analyses accept: their null-space bases are dense and square in
// each side (4096^2 doubles = 134 MB), and the SVDs cubic in it.
constexpr Eigen::Index kMaxAnalysisSize = 4096;
constexpr double kMaxAnalysisEntry = 1e100;  // largest |entry| of G or J

struct GraspAnalysis {
  int n_v = 0;  // object twist dimension (rows of G)
  int l = 0;    // contact rows (columns of G, rows of J)
  int n_q = 0;  // joints (columns of J)
  int rank_G = 0, rank_J = 0, rank_GJ = 0;
  int dim_null_G = 0, dim_null_Gt = 0, dim_null_J = 0, dim_null_Jt = 0;
  bool sufficient = false;     // N(G) != 0: internal (squeezing) forces exist
  bool indeterminate = false;  // N(G^T) != 0: the object moves with the contacts still
  bool defective = false;      // N(J^T) != 0: contact forces the joints cannot produce
  bool redundant = false;      // N(J) != 0: joint motion that does not move the contacts
  bool motion_controllable = false;           // rank GJ = rank G = n_v
  bool internal_forces_controllable = false;  // N(G) ∩ N(J^T) = 0
  Eigen::MatrixXd null_G, null_Gt, null_J, null_Jt;  // orthonormal bases (columns)
  Eigen::MatrixXd uncontrollable_internal;           // basis of N(G) ∩ N(J^T)
};

// G (n_v x l), J (l x n_q). Throws std::invalid_argument on mismatched sizes,
// empty or non-finite input.
GraspAnalysis analyze_grasp(const Eigen::Ref<const Eigen::MatrixXd>& G,
                            const Eigen::Ref<const Eigen::MatrixXd>& J,
                            double rtol = kDefaultRtol);

struct ArmHandAnalysis {
  GraspAnalysis hand;      // G with J_HO
  GraspAnalysis arm_hand;  // G with J_AHO = [J_HO J_a]
  int n_qa = 0;            // arm joints (columns of J_a)

  // (5.5). The seed derives dim N(J_AHO^T) < dim N(J_AHO) - dim N(J_HO) +
  // dim N(J_HO^T) and concludes that dim N(J_AHO^T) = 0 needs the right side
  // to equal 1. Rank-nullity gives the exact identity
  //   dim N(J_AHO^T) = dim N(J_AHO) - dim N(J_HO) + dim N(J_HO^T) - n_qa,
  // so the right side must equal n_qa; the seed's "= 1" is the case n_qa = 1
  // of its example. condition_5_5 is the exact form: lhs_5_5 == n_qa.
  int lhs_5_5 = 0;  // dim N(J_AHO) - dim N(J_HO) + dim N(J_HO^T)
  bool condition_5_5 = false;

  // (6.2) N(J_HO^T) ∩ N(J_a^T) = 0 (equivalently N(J_AHO^T) = 0).
  int dim_null_Jt_arm = 0;           // dim N(J_a^T)
  int dim_intersection_6_2 = 0;      // dim N(J_HO^T) ∩ N(J_a^T)
  bool condition_6_2 = false;
  Eigen::MatrixXd null_Jt_arm;       // basis of N(J_a^T)

  // (6.3) N(J_HO^T G^T) ∩ N(J_a^T G^T) = 0 (equivalently rank G J_AHO = n_v).
  int dim_null_GJ_hand_t = 0;        // dim N((G J_HO)^T)
  int dim_null_GJ_arm_t = 0;         // dim N((G J_a)^T)
  int dim_intersection_6_3 = 0;
  bool condition_6_3 = false;
  Eigen::MatrixXd null_GJ_hand_t, null_GJ_arm_t;
};

// G (n_v x l), J_hand (l x n_qs), J_arm (l x n_qa).
ArmHandAnalysis analyze_arm_hand(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                 const Eigen::Ref<const Eigen::MatrixXd>& J_hand,
                                 const Eigen::Ref<const Eigen::MatrixXd>& J_arm,
                                 double rtol = kDefaultRtol);

// Shared argument checks for (G, J) pairs: non-empty, finite, rows(J) == cols(G).
void check_grasp_pair(const Eigen::Ref<const Eigen::MatrixXd>& G,
                      const Eigen::Ref<const Eigen::MatrixXd>& J, const char* j_name = "J");

}  // namespace ndacatch
