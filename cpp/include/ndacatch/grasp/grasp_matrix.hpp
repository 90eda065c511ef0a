// The grasp matrix G (seed 001, eqs. 2.1, 2.2, 2.5): G^T v = v_s and
// G lambda = -psi, with v = [v; w] the object twist at `center` (world frame)
// and lambda, v_s stacked contact by contact in their contact frames.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "ndacatch/grasp/contact.hpp"

namespace ndacatch {

// Spatial grasp, n_v = 6. points and normals are (m x 3), one row per contact;
// normals point into the object (need not be unit length). Returns (6 x l),
// l = sum of contact_rows(models[i]).
Eigen::MatrixXd grasp_matrix(const Eigen::Ref<const Eigen::MatrixXd>& points,
                             const Eigen::Ref<const Eigen::MatrixXd>& normals,
                             const std::vector<ContactModel>& models,
                             const Eigen::Vector3d& center);

// Planar grasp in the x-y plane. points and normals are (m x 2). With
// `rotation` the object twist is [v_x, v_y, w_z] (n_v = 3); without it only
// [v_x, v_y] (n_v = 2, the translational object of seed 001's example).
// Contact frame: x the inward normal, y the normal turned +90 degrees about z.
// Rows per contact: frictionless 1, hard finger 2, soft finger 3 (spin about
// z; with rotation off the spin row is zero).
Eigen::MatrixXd planar_grasp_matrix(const Eigen::Ref<const Eigen::MatrixXd>& points,
                                    const Eigen::Ref<const Eigen::MatrixXd>& normals,
                                    const std::vector<ContactModel>& models,
                                    const Eigen::Vector2d& center, bool rotation = true);

}  // namespace ndacatch
