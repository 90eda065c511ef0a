// Analytic grasps shared by the C++ tests.
#pragma once

#include <cmath>
#include <vector>

#include "ndacatch/grasp/contact.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/grasp/jacobian.hpp"

namespace test_grasps {

struct Grasp {
  Eigen::MatrixXd points, normals;
  std::vector<ndacatch::ContactModel> models;
  Eigen::MatrixXd G, J;
};

// Contact rows of a finger whose joints move its tip in world directions
// `dirs` (3 x k; spin joints add an angular column `spin`, 3 x k).
inline Eigen::MatrixXd finger_rows(const Eigen::Vector3d& normal, ndacatch::ContactModel model,
                                   const Eigen::MatrixXd& dirs, const Eigen::MatrixXd& spin) {
  return ndacatch::contact_jacobian(ndacatch::contact_frame(normal), dirs, spin,
                                    ndacatch::contact_rows(model));
}

// m contacts on a circle of radius rho in the y-z plane around the origin,
// evenly spaced, normals pointing at the centre; each finger Cartesian
// (three prismatic joints along world x, y, z: J_i = R_i^T), plus a spin
// joint about the normal when `spin_joint`.
inline Grasp ring(int m, ndacatch::ContactModel model, double rho = 0.031,
                  bool spin_joint = false) {
  Grasp g;
  g.points.resize(m, 3);
  g.normals.resize(m, 3);
  std::vector<Eigen::MatrixXd> fingers;
  for (int i = 0; i < m; ++i) {
    const double a = 2.0 * M_PI * i / m;
    const Eigen::Vector3d p(0.0, rho * std::cos(a), rho * std::sin(a));
    g.points.row(i) = p.transpose();
    g.normals.row(i) = -p.normalized().transpose();
    g.models.push_back(model);
    Eigen::MatrixXd dirs = Eigen::MatrixXd::Zero(3, spin_joint ? 4 : 3);
    Eigen::MatrixXd spin = Eigen::MatrixXd::Zero(3, dirs.cols());
    dirs.leftCols(3).setIdentity();
    if (spin_joint) spin.col(3) = -p.normalized();
    fingers.push_back(finger_rows(-p.normalized(), model, dirs, spin));
  }
  g.G = ndacatch::grasp_matrix(g.points, g.normals, g.models, Eigen::Vector3d::Zero());
  g.J = ndacatch::hand_jacobian(fingers);
  return g;
}

// Two antipodal contacts at -/+ r on the x-axis, Cartesian fingers.
inline Grasp antipodal(ndacatch::ContactModel model, double r = 0.031, bool spin_joint = false) {
  Grasp g;
  g.points.resize(2, 3);
  g.normals.resize(2, 3);
  g.points << -r, 0, 0, r, 0, 0;
  g.normals << 1, 0, 0, -1, 0, 0;
  std::vector<Eigen::MatrixXd> fingers;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d n = g.normals.row(i).transpose();
    g.models.push_back(model);
    Eigen::MatrixXd dirs = Eigen::MatrixXd::Zero(3, spin_joint ? 4 : 3);
    Eigen::MatrixXd spin = Eigen::MatrixXd::Zero(3, dirs.cols());
    dirs.leftCols(3).setIdentity();
    if (spin_joint) spin.col(3) = n;
    fingers.push_back(finger_rows(n, model, dirs, spin));
  }
  g.G = ndacatch::grasp_matrix(g.points, g.normals, g.models, Eigen::Vector3d::Zero());
  g.J = ndacatch::hand_jacobian(fingers);
  return g;
}

}  // namespace test_grasps
