// Stereo triangulation: the world point seen at pixel uv_a by camera_a and at
// uv_b by camera_b, as the midpoint of the shortest segment between the two
// pixel rays. (The midpoint is exact for consistent measurements; with pixel
// noise it is close to the optimal reprojection-error estimate when the rays
// meet at a good angle, and needs no iteration.)
#pragma once

#include <Eigen/Core>

#include "ndacatch/vision/camera.hpp"

namespace ndacatch {

struct Triangulation {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // the midpoint (world)
  double gap = 0.0;        // distance between the rays at their closest points (m)
  double depth_a = 0.0;    // distance along each ray from its camera to its closest point (m)
  double depth_b = 0.0;
};

// Throws std::invalid_argument for non-finite uv_a / uv_b, rays closer to
// parallel than 1e-6 rad, or a closest point behind either camera.
Triangulation triangulate_rays(const Ray& a, const Ray& b);
Eigen::Vector3d triangulate(const Camera& camera_a, const Eigen::Vector2d& uv_a, const Camera& camera_b,
                            const Eigen::Vector2d& uv_b);
Triangulation triangulate_full(const Camera& camera_a, const Eigen::Vector2d& uv_a, const Camera& camera_b,
                               const Eigen::Vector2d& uv_b);

}  // namespace ndacatch
