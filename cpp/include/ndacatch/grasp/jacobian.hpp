// Assembly of the hand Jacobian (seed 001, eq. 2.6) and of the arm + hand
// Jacobian J_AHO = [J_HO J_a] (eq. 4.1).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace ndacatch {

// Block diagonal diag(J_1, ..., J_m); J_i maps finger i's joint rates to its
// contact's v_si (contact frame). Empty blocks (a finger with no contact rows
// or no joints) are allowed; the list itself must not be empty.
Eigen::MatrixXd hand_jacobian(const std::vector<Eigen::MatrixXd>& finger_jacobians);

// [J_hand J_arm]: J_arm (l x n_qa) maps arm joint rates to the same stacked
// contact velocities.
Eigen::MatrixXd arm_hand_jacobian(const Eigen::Ref<const Eigen::MatrixXd>& J_hand,
                                  const Eigen::Ref<const Eigen::MatrixXd>& J_arm);

// J_i for a contact whose world-frame point Jacobian is Jp (3 x n) and whose
// angular Jacobian is Jw (3 x n), expressed in contact frame R for `model`:
// rows R^T Jp, plus n^T Jw for a soft finger; frictionless keeps the normal row.
// Used by kinematics to turn link Jacobians into contact rows.
Eigen::MatrixXd contact_jacobian(const Eigen::Matrix3d& R,
                                 const Eigen::Ref<const Eigen::MatrixXd>& Jp,
                                 const Eigen::Ref<const Eigen::MatrixXd>& Jw, int rows);

}  // namespace ndacatch
