#include "ndacatch/grasp/grasp_properties.hpp"

#include <stdexcept>
#include <string>

#include "ndacatch/util/check.hpp"
#include "ndacatch/grasp/jacobian.hpp"
#include "ndacatch/grasp/subspace.hpp"

namespace ndacatch {

void check_grasp_pair(const Eigen::Ref<const Eigen::MatrixXd>& G,
                      const Eigen::Ref<const Eigen::MatrixXd>& J, const char* j_name) {
  check::nonempty(G, "G");
  check::nonempty(J, j_name);
  check::finite(G, "G");
  check::finite(J, j_name);
  if (J.rows() != G.cols())
    throw std::invalid_argument(std::string(j_name) + " must have as many rows as G has columns (" +
                                std::to_string(G.cols()) + "), got " + check::dims(J));
  // Products of entries near 1e154 overflow (manipulability's Gram matrices returned NaN).
  for (const auto* M : {&G, &J})
    if (M->cwiseAbs().maxCoeff() > kMaxAnalysisEntry)
      throw std::invalid_argument(std::string(M == &G ? "G" : j_name) + " entries must be at most 1e100 in magnitude");
  // The analysis returns dense square null-space bases: G of 111111 x 9 asked for a
  // 111111 x 111111 one (std::bad_alloc, or the OOM killer where memory is overcommitted).
  for (const Eigen::Index d : {G.rows(), G.cols(), J.cols()})
    if (d > kMaxAnalysisSize)
      throw std::invalid_argument(std::string("G and ") + j_name + " must have at most " +
                                  std::to_string(kMaxAnalysisSize) + " rows and columns, got G " + check::dims(G) +
                                  ", " + j_name + " " + check::dims(J));
}

GraspAnalysis analyze_grasp(const Eigen::Ref<const Eigen::MatrixXd>& G,
                            const Eigen::Ref<const Eigen::MatrixXd>& J, double rtol) {
  check_grasp_pair(G, J);
  check::tolerance(rtol, "rtol");
  GraspAnalysis a;
  a.n_v = static_cast<int>(G.rows());
  a.l = static_cast<int>(G.cols());
  a.n_q = static_cast<int>(J.cols());

  const Subspaces sg = subspaces(G, rtol);
  const Subspaces sj = subspaces(J, rtol);
  a.rank_G = sg.rank;
  a.rank_J = sj.rank;
  a.rank_GJ = rank(G * J, rtol);
  a.null_G = sg.null;
  a.null_Gt = sg.left_null;
  a.null_J = sj.null;
  a.null_Jt = sj.left_null;
  a.dim_null_G = static_cast<int>(a.null_G.cols());
  a.dim_null_Gt = static_cast<int>(a.null_Gt.cols());
  a.dim_null_J = static_cast<int>(a.null_J.cols());
  a.dim_null_Jt = static_cast<int>(a.null_Jt.cols());

  a.sufficient = a.dim_null_G > 0;
  a.indeterminate = a.dim_null_Gt > 0;
  a.defective = a.dim_null_Jt > 0;
  a.redundant = a.dim_null_J > 0;
  a.motion_controllable = a.rank_GJ == a.rank_G && a.rank_G == a.n_v;
  a.uncontrollable_internal = null_intersection(G, J.transpose(), rtol);
  a.internal_forces_controllable = a.uncontrollable_internal.cols() == 0;
  return a;
}

ArmHandAnalysis analyze_arm_hand(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                 const Eigen::Ref<const Eigen::MatrixXd>& J_hand,
                                 const Eigen::Ref<const Eigen::MatrixXd>& J_arm, double rtol) {
  check_grasp_pair(G, J_hand, "J_hand");
  check_grasp_pair(G, J_arm, "J_arm");
  check::tolerance(rtol, "rtol");
  ArmHandAnalysis r;
  r.n_qa = static_cast<int>(J_arm.cols());
  r.hand = analyze_grasp(G, J_hand, rtol);
  r.arm_hand = analyze_grasp(G, arm_hand_jacobian(J_hand, J_arm), rtol);

  r.lhs_5_5 = r.arm_hand.dim_null_J - r.hand.dim_null_J + r.hand.dim_null_Jt;
  r.condition_5_5 = r.lhs_5_5 == r.n_qa;

  r.null_Jt_arm = subspaces(J_arm, rtol).left_null;
  r.dim_null_Jt_arm = static_cast<int>(r.null_Jt_arm.cols());
  r.dim_intersection_6_2 =
      static_cast<int>(null_intersection(J_hand.transpose(), J_arm.transpose(), rtol).cols());
  r.condition_6_2 = r.dim_intersection_6_2 == 0;

  const Eigen::MatrixXd GJh_t = (G * J_hand).transpose();
  const Eigen::MatrixXd GJa_t = (G * J_arm).transpose();
  r.null_GJ_hand_t = subspaces(GJh_t, rtol).null;
  r.null_GJ_arm_t = subspaces(GJa_t, rtol).null;
  r.dim_null_GJ_hand_t = static_cast<int>(r.null_GJ_hand_t.cols());
  r.dim_null_GJ_arm_t = static_cast<int>(r.null_GJ_arm_t.cols());
  r.dim_intersection_6_3 = static_cast<int>(null_intersection(GJh_t, GJa_t, rtol).cols());
  r.condition_6_3 = r.dim_intersection_6_3 == 0;
  return r;
}

}  // namespace ndacatch
