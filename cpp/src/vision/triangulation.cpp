#include "ndacatch/vision/triangulation.hpp"

#include <cmath>
#include <stdexcept>

namespace ndacatch {

Triangulation triangulate_rays(const Ray& a, const Ray& b) {
  if (!a.origin.allFinite() || !a.direction.allFinite() || !b.origin.allFinite() || !b.direction.allFinite())
    throw std::invalid_argument("rays must be finite");
  const Eigen::Vector3d da = a.direction.normalized(), db = b.direction.normalized();
  // Closest points a.o + s da and b.o + t db: the segment between them is
  // perpendicular to both rays (2 x 2 normal equations, determinant sin^2).
  const double c = da.dot(db);
  const double det = 1.0 - c * c;
  if (!(det > 1e-12)) throw std::invalid_argument("the rays are parallel (angle < 1e-6 rad): no triangulation");
  const Eigen::Vector3d w = a.origin - b.origin;
  const double d = da.dot(w), e = db.dot(w);
  const double s = (c * e - d) / det, t = (e - c * d) / det;
  if (s <= 0) throw std::invalid_argument("the rays meet behind camera_a");
  if (t <= 0) throw std::invalid_argument("the rays meet behind camera_b");
  const Eigen::Vector3d pa = a.origin + s * da, pb = b.origin + t * db;
  return Triangulation{0.5 * (pa + pb), (pa - pb).norm(), s, t};
}

Triangulation triangulate_full(const Camera& camera_a, const Eigen::Vector2d& uv_a, const Camera& camera_b,
                               const Eigen::Vector2d& uv_b) {
  if (!uv_a.allFinite()) throw std::invalid_argument("uv_a contains NaN or infinite values");
  if (!uv_b.allFinite()) throw std::invalid_argument("uv_b contains NaN or infinite values");
  return triangulate_rays(camera_a.ray(uv_a.x(), uv_a.y()), camera_b.ray(uv_b.x(), uv_b.y()));
}

Eigen::Vector3d triangulate(const Camera& camera_a, const Eigen::Vector2d& uv_a, const Camera& camera_b,
                            const Eigen::Vector2d& uv_b) {
  return triangulate_full(camera_a, uv_a, camera_b, uv_b).point;
}

}  // namespace ndacatch
