// Numerical rank, null spaces and subspace intersections from the SVD.
#pragma once

#include <Eigen/Core>

namespace ndacatch {

// The four fundamental subspaces of A from one SVD. A singular value counts
// toward the rank when it exceeds rtol * (largest singular value).
struct Subspaces {
  int rank = 0;
  Eigen::MatrixXd null;       // orthonormal basis of N(A)   (cols(A) x dim)
  Eigen::MatrixXd left_null;  // orthonormal basis of N(A^T) (rows(A) x dim)
};

Subspaces subspaces(const Eigen::Ref<const Eigen::MatrixXd>& A, double rtol);

int rank(const Eigen::Ref<const Eigen::MatrixXd>& A, double rtol);

// Orthonormal basis of N(A) ∩ N(B) = N([A; B]); A and B need the same columns.
Eigen::MatrixXd null_intersection(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                  const Eigen::Ref<const Eigen::MatrixXd>& B, double rtol);

}  // namespace ndacatch
