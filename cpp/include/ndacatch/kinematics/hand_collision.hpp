// Clearances between the hand's collision primitives and a ball, and between
// the fingers and the palm: the "no interpenetration" test of the planner.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ndacatch/kinematics/hand_model.hpp"

namespace ndacatch {

struct Clearance {
  double distance = INFINITY;  // smallest signed gap (m); negative: penetration
  std::string pair;            // which two bodies set it
};

// Smallest gap over: the ball against every primitive of the hand except the
// fingertip spheres of the fingers in `touching` (those touch by design); the
// primitives of different fingers against each other; and each finger's
// links beyond its first against the root (palm). Cylinders count as capsules.
Clearance hand_clearance(const HandModel& hand, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Vector3d& ball_center, double ball_radius,
                         const std::vector<int>& touching);

// Primitive distances, exposed for tests.
double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);
double segment_segment_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                                const Eigen::Vector3d& b0, const Eigen::Vector3d& b1);
// Signed distance from a point to a box (pose, full extents): negative inside.
double point_box_distance(const Eigen::Vector3d& p, const Eigen::Isometry3d& box, const Eigen::Vector3d& size);

// The point of link `link`'s collision solid nearest to p, for the solids the
// world simulates (spheres, cylinders as cylinders, boxes), with the link
// poses T (HandModel::link_poses): on its surface when p is outside it.
// NaN for a link without collision primitives.
Eigen::Vector3d closest_point_on_link(const HandModel& hand, const std::vector<Eigen::Isometry3d>& T, int link,
                                      const Eigen::Vector3d& p);

}  // namespace ndacatch
