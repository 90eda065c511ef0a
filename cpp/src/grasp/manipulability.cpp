#include "ndacatch/grasp/manipulability.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <limits>
#include <stdexcept>

#include "ndacatch/util/check.hpp"

namespace ndacatch {

// Because C is orthonormal, C_V^T C_V + C_theta^T C_theta = I. With the SVD
// C_V = U S W^T, Q = P^-T C_V^T C_V P^-1 has the nonzero eigenvalues
// s_i^2 / (1 - s_i^2), the same as those of C_V (C_theta^T C_theta)^-1 C_V^T,
// whose eigenvectors U are the principal directions in object-twist space.
// So everything follows from the n_v x n_v matrix S = C_V C_V^T, the V-block
// of the orthogonal projector onto N([G^T -J]); a singular C_theta^T C_theta
// shows up as an eigenvalue 1 of S. S does not depend on the basis C.
namespace {

using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;

// S = I - G (G^T G + J J^T)^-1 G^T when M = [G^T -J] has full row rank
// (the projector onto range(M^T) is M^T (M M^T)^-1 M). Stack-sized for up to
// kMaxGramRows contact rows (no heap allocation on the hot path). Returns
// false when l is larger or the Gram matrix is too ill-conditioned for this
// to be accurate; the QR path then decides.
constexpr int kMaxGramRows = 24;
using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxGramRows, kMaxGramRows>;
using Rect = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxGramRows, 6>;

bool projector_block_by_gram(const Eigen::Ref<const Eigen::MatrixXd>& G,
                             const Eigen::Ref<const Eigen::MatrixXd>& J, Small& S) {
  if (G.cols() > kMaxGramRows) return false;
  Gram gram = G.transpose() * G;
  gram.noalias() += J * J.transpose();
  Eigen::LLT<Gram> llt(gram);
  if (llt.info() != Eigen::Success) return false;
  const auto d = llt.matrixLLT().diagonal();
  // cond(gram) ~ (max/min diagonal of L)^2; keep the error below ~1e-10.
  if (!(d.minCoeff() > 1e-3 * d.maxCoeff())) return false;
  Rect X = G.transpose();
  llt.matrixL().solveInPlace(X);  // L^-1 G^T
  S = Small::Identity(G.rows(), G.rows());
  S.noalias() -= X.transpose() * X;
  return true;
}

// General case: an orthonormal null-space basis from a pivoted QR of M^T.
Small projector_block_by_qr(const Eigen::Ref<const Eigen::MatrixXd>& G,
                            const Eigen::Ref<const Eigen::MatrixXd>& J, double rtol) {
  const Eigen::Index n_v = G.rows(), n = n_v + J.cols();
  Eigen::MatrixXd Mt(n, G.cols());
  Mt << G, -J.transpose();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Mt);
  qr.setThreshold(rtol);
  const Eigen::Index r = qr.rank();
  const Eigen::MatrixXd Q = qr.householderQ();
  const Eigen::MatrixXd C_V = Q.block(0, r, n_v, n - r);
  return C_V * C_V.transpose();
}

}  // namespace

Manipulability manipulability(const Eigen::Ref<const Eigen::MatrixXd>& G,
                              const Eigen::Ref<const Eigen::MatrixXd>& J, double rtol) {
  check_grasp_pair(G, J);
  check::tolerance(rtol, "rtol");
  if (G.rows() > 6)
    throw std::invalid_argument("G must have at most 6 rows (n_v <= 6), got " + check::dims(G));
  const Eigen::Index n_v = G.rows();

  Small S;
  if (!projector_block_by_gram(G, J, S)) S = projector_block_by_qr(G, J, rtol);

  Eigen::SelfAdjointEigenSolver<Small> eig(S);
  const auto& mu = eig.eigenvalues();  // ascending, in [0, 1]
  if (mu(n_v - 1) > 1.0 - rtol)
    throw std::invalid_argument(
        "C_theta^T C_theta is singular: the grasp is not kinematically identical "
        "(the object can move while the joints are still, e.g. an indeterminate grasp)");

  // Round-off below 100 eps is a zero, so an immovable direction reads 0.
  constexpr double kZero = 100 * std::numeric_limits<double>::epsilon();
  Manipulability m;
  m.eigenvalues.resize(n_v);
  m.axes.resize(n_v, n_v);
  for (Eigen::Index i = 0; i < n_v; ++i) {
    const Eigen::Index k = n_v - 1 - i;  // descending order
    const double s2 = std::max(mu(k), 0.0);
    m.eigenvalues(i) = s2 <= kZero ? 0.0 : s2 / (1.0 - s2);
    m.axes.col(i) = eig.eigenvectors().col(k);
  }
  m.sigma = m.eigenvalues(n_v - 1);
  if (!m.eigenvalues.allFinite() || !m.axes.allFinite())  // never a silent NaN
    throw std::invalid_argument("manipulability is not finite for this G and J (badly scaled input)");
  return m;
}

}  // namespace ndacatch
