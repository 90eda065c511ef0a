// Contact models and contact frames (seed 001, section 2).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace ndacatch {

// The value is the number of rows a contact of this model contributes to
// lambda and v_s in a spatial grasp.
enum class ContactModel : int {
  Frictionless = 1,  // normal force / normal velocity only
  HardFinger = 3,    // point contact with friction: full force, linear velocity
  SoftFinger = 4,    // hard finger plus the moment / spin about the normal
};

// Rows per contact; `planar` gives the 2D counts (1, 2, 3) for n_v = 3 grasps.
int contact_rows(ContactModel model, bool planar = false);

// Parses "frictionless", "hard_finger", "soft_finger" (case-insensitive).
ContactModel contact_model_from_name(const std::string& name);
std::string contact_model_name(ContactModel model);

// Contact frame as columns [x y z]: x is the unit inward normal (into the
// object), y and z span the tangent plane, right-handed. The tangent axes are a
// deterministic function of the normal, so the same normal always gives the
// same frame. Throws std::invalid_argument for a zero or non-finite normal.
Eigen::Matrix3d contact_frame(const Eigen::Vector3d& normal);

}  // namespace ndacatch
