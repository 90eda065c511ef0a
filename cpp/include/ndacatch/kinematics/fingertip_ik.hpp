// Fingertip inverse kinematics: place a finger's fingertip sphere so that it
// touches a given point of an object with a given (inward) normal.
#pragma once

#include <Eigen/Core>
#include <string>

#include "ndacatch/kinematics/hand_model.hpp"

namespace ndacatch {

struct IkResult {
  bool ok = false;
  Eigen::VectorXd q;        // the whole hand's q: q0 with this finger's joints solved
  double residual = 0.0;    // |fingertip centre - target centre| (m)
  std::string reason;       // why not, when !ok
};

// The sphere touches `point` with inward normal `normal` when its centre is at
// point - r * normal / |normal|. Damped least squares with the joint limits
// enforced by projection, from q0 first and then from a few spread starts;
// ok when the residual is below `tol` metres. `max_starts` caps the starts
// tried (-1: all ten); a planner with a good warm start needs only one or two.
IkResult fingertip_ik(const HandModel& hand, int finger, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& normal, const Eigen::Ref<const Eigen::VectorXd>& q0,
                      double tol = 1e-10, int max_starts = -1);

}  // namespace ndacatch
