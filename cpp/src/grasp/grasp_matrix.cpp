#include "ndacatch/grasp/grasp_matrix.hpp"

#include <stdexcept>
#include <string>

#include "ndacatch/util/check.hpp"

namespace ndacatch {
namespace {

void check_contacts(const Eigen::Ref<const Eigen::MatrixXd>& points,
                    const Eigen::Ref<const Eigen::MatrixXd>& normals,
                    const std::vector<ContactModel>& models, Eigen::Index dim) {
  check::nonempty(points, "points");
  check::shape(points, -1, dim, "points");
  check::shape(normals, points.rows(), dim, "normals");
  check::finite(points, "points");
  check::finite(normals, "normals");
  if (static_cast<Eigen::Index>(models.size()) != points.rows())
    throw std::invalid_argument("models has " + std::to_string(models.size()) +
                                " entries for " + std::to_string(points.rows()) + " contacts");
  for (Eigen::Index i = 0; i < normals.rows(); ++i)
    if (!(normals.row(i).norm() > 1e-12))
      throw std::invalid_argument("normals row " + std::to_string(i) + " has zero length");
}

int total_rows(const std::vector<ContactModel>& models, bool planar) {
  int l = 0;
  for (auto m : models) l += contact_rows(m, planar);
  return l;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}

}  // namespace

Eigen::MatrixXd grasp_matrix(const Eigen::Ref<const Eigen::MatrixXd>& points,
                             const Eigen::Ref<const Eigen::MatrixXd>& normals,
                             const std::vector<ContactModel>& models,
                             const Eigen::Vector3d& center) {
  check_contacts(points, normals, models, 3);
  if (!center.allFinite()) throw std::invalid_argument("center contains NaN or infinite values");
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(6, total_rows(models, false));
  Eigen::Index col = 0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Matrix3d R = contact_frame(normals.row(i).transpose());
    const Eigen::Vector3d r = points.row(i).transpose() - center;
    // Force R*lambda at the point gives the wrench [R; r x R] lambda.
    Eigen::Matrix<double, 6, 4> Gi = Eigen::Matrix<double, 6, 4>::Zero();
    Gi.topLeftCorner<3, 3>() = R;
    Gi.bottomLeftCorner<3, 3>() = skew(r) * R;
    Gi.block<3, 1>(3, 3) = R.col(0);  // soft finger: moment about the normal
    const int n = contact_rows(models[i]);
    G.middleCols(col, n) = Gi.leftCols(n);
    col += n;
  }
  return G;
}

Eigen::MatrixXd planar_grasp_matrix(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                    const Eigen::Ref<const Eigen::MatrixXd>& normals,
                                    const std::vector<ContactModel>& models,
                                    const Eigen::Vector2d& center, bool rotation) {
  check_contacts(points, normals, models, 2);
  if (!center.allFinite()) throw std::invalid_argument("center contains NaN or infinite values");
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(rotation ? 3 : 2, total_rows(models, true));
  Eigen::Index col = 0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector2d x = normals.row(i).transpose().stableNormalized();  // no overflow for huge normals
    const Eigen::Vector2d y(-x.y(), x.x());
    const Eigen::Vector2d r = points.row(i).transpose() - center;
    const auto cross = [&](const Eigen::Vector2d& f) { return r.x() * f.y() - r.y() * f.x(); };
    Eigen::Matrix3d Gi = Eigen::Matrix3d::Zero();
    Gi.block<2, 1>(0, 0) = x;
    Gi.block<2, 1>(0, 1) = y;
    Gi(2, 0) = cross(x);
    Gi(2, 1) = cross(y);
    Gi(2, 2) = 1.0;  // soft finger: moment about z
    const int n = contact_rows(models[i], true);
    G.middleCols(col, n) = Gi.topLeftCorner(G.rows(), n);
    col += n;
  }
  return G;
}

}  // namespace ndacatch
