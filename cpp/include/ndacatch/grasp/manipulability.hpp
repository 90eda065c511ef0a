// The manipulability measure of seed 000, section III-B and appendix (eqs. 1-11).
#pragma once

#include <Eigen/Core>

#include "ndacatch/grasp/grasp_properties.hpp"

namespace ndacatch {

struct Manipulability {
  // n_v eigenvalues d_1 >= ... >= d_nv of Q: the squared semi-axes of the
  // ellipsoid of object twists reachable with |theta_dot| <= 1, zero along
  // directions the hand cannot move the object.
  Eigen::VectorXd eigenvalues;
  // sigma = d_p, the smallest of them (eq. 5). The seed's prose calls d_p the
  // "minimum singular value"; by eqs. (4) and (11) it is an eigenvalue of Q,
  // i.e. a squared speed per squared unit joint rate. We follow the equations.
  double sigma = 0.0;
  Eigen::MatrixXd axes;  // n_v x n_v, column i the principal direction of d_i
};

// G (n_v x l), J (l x n_q). With C = [C_V; C_theta] an orthonormal basis of
// N([G^T -J]), the ellipsoid is {C_V z : |C_theta z| <= 1}. Throws
// std::invalid_argument when C_theta^T C_theta is singular (the system is not
// kinematically identical: the object can move while every joint is still).
Manipulability manipulability(const Eigen::Ref<const Eigen::MatrixXd>& G,
                              const Eigen::Ref<const Eigen::MatrixXd>& J,
                              double rtol = kDefaultRtol);

}  // namespace ndacatch
