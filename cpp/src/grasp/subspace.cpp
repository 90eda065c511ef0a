#include "ndacatch/grasp/subspace.hpp"

#include <Eigen/SVD>

namespace ndacatch {

Subspaces subspaces(const Eigen::Ref<const Eigen::MatrixXd>& A, double rtol) {
  Subspaces s;
  const Eigen::Index m = A.rows(), n = A.cols();
  if (m == 0 || n == 0) {
    s.null = Eigen::MatrixXd::Identity(n, n);
    s.left_null = Eigen::MatrixXd::Identity(m, m);
    return s;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  const double tol = rtol * sv(0);
  int r = 0;
  while (r < sv.size() && sv(r) > tol) ++r;
  s.rank = r;
  s.null = svd.matrixV().rightCols(n - r);
  s.left_null = svd.matrixU().rightCols(m - r);
  return s;
}

int rank(const Eigen::Ref<const Eigen::MatrixXd>& A, double rtol) {
  if (A.rows() == 0 || A.cols() == 0) return 0;
  const Eigen::VectorXd sv = A.jacobiSvd().singularValues();
  int r = 0;
  while (r < sv.size() && sv(r) > rtol * sv(0)) ++r;
  return r;
}

Eigen::MatrixXd null_intersection(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                  const Eigen::Ref<const Eigen::MatrixXd>& B, double rtol) {
  Eigen::MatrixXd AB(A.rows() + B.rows(), A.cols());
  AB << A, B;
  return subspaces(AB, rtol).null;
}

}  // namespace ndacatch
