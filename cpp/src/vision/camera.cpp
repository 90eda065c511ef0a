#include "ndacatch/vision/camera.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ndacatch/util/check.hpp"

namespace ndacatch {
namespace {

constexpr int kMaxSize = 1 << 14;  // guards against absurd buffers (16384 px a side)

void image_size(int n, const char* name) {
  if (n <= 0 || n > kMaxSize)
    throw std::invalid_argument(std::string(name) + " must be in [1, " + std::to_string(kMaxSize) +
                                "], got " + std::to_string(n));
}

}  // namespace

Eigen::Matrix2d SphereImage::covariance() const { return shape.inverse() / 4.0; }

Eigen::Vector2d SphereImage::half_extent() const {
  // The extreme u of {p : p^T E p <= 1} is sqrt((E^-1)_00), likewise for v.
  const Eigen::Matrix2d inv = shape.inverse();
  return Eigen::Vector2d(std::sqrt(inv(0, 0)), std::sqrt(inv(1, 1)));
}

Camera::Camera(double fx, double fy, double cx, double cy, int width, int height,
               const Eigen::Isometry3d& pose, bool color)
    : fx_(fx), fy_(fy), cx_(cx), cy_(cy), width_(width), height_(height), color_(color), pose_(pose) {
  check::positive(fx, "fx");
  check::positive(fy, "fy");
  check::number(cx, "cx");
  check::number(cy, "cy");
  image_size(width, "width");
  image_size(height, "height");
  check::finite(pose.matrix(), "pose");
  const Eigen::Matrix3d R = pose.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
    throw std::invalid_argument("pose rotation must be orthonormal with determinant +1");
  // Store an exactly orthonormal rotation so that rays are unit length.
  pose_.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
  inv_ = pose_.inverse(Eigen::Isometry);
}

Camera Camera::look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up,
                       int width, int height, double fov_y, bool color) {
  check::finite(eye, "eye");
  check::finite(target, "target");
  check::finite(up, "up");
  image_size(width, "width");
  image_size(height, "height");
  // From 1e-6 rad: a subnormal fov_y would give an infinite focal length.
  if (!std::isfinite(fov_y) || fov_y < 1e-6 || fov_y >= M_PI)
    throw std::invalid_argument("fov_y must be in [1e-6, pi) rad, got " + std::to_string(fov_y));
  const Eigen::Vector3d forward = target - eye;
  if (!forward.allFinite()) throw std::invalid_argument("target - eye must be finite");
  if (forward.stableNorm() < 1e-12) throw std::invalid_argument("target must differ from eye");
  // Only the directions matter: stable normalisation keeps a huge vector from overflowing its norm.
  const double distance = forward.norm();
  const Eigen::Vector3d z = std::isfinite(distance) ? Eigen::Vector3d(forward / distance) : forward.stableNormalized();
  if (up.stableNorm() < 1e-12) throw std::invalid_argument("up must be non-zero and not parallel to the viewing direction");
  const Eigen::Vector3d right = z.cross(up.stableNormalized());  // looking along z with `up` up, x = z x up is to the right
  if (right.norm() < 1e-9)
    throw std::invalid_argument("up must be non-zero and not parallel to the viewing direction");
  const Eigen::Vector3d x = right.normalized();
  const Eigen::Vector3d y = z.cross(x);  // down
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = y;
  pose.linear().col(2) = z;
  pose.translation() = eye;
  const double f = 0.5 * height / std::tan(0.5 * fov_y);
  return Camera(f, f, 0.5 * width, 0.5 * height, width, height, pose, color);
}

Camera Camera::high_speed_default(int width, int height) {
  return look_at(Eigen::Vector3d(0.275, -1.0, -0.07), Eigen::Vector3d(0.275, 0.0, -0.07), Eigen::Vector3d::UnitZ(),
                 width, height, 40.0 * M_PI / 180.0, false);
}

Camera Camera::camcorder_default() {
  // Close to the hand, from the camera side and above, like the seed's Fig. 13.
  return look_at(Eigen::Vector3d(0.42, -0.36, 0.16), Eigen::Vector3d(0.12, 0.0, -0.06), Eigen::Vector3d::UnitZ(),
                 480, 360, 45.0 * M_PI / 180.0, true);
}

Eigen::Matrix3d Camera::K() const {
  Eigen::Matrix3d K;
  K << fx_, 0, cx_, 0, fy_, cy_, 0, 0, 1;
  return K;
}

bool Camera::project_point(const Eigen::Vector3d& world, Eigen::Vector2d& uv) const {
  const Eigen::Vector3d p = inv_ * world;
  if (!(p.z() > 0)) return false;
  uv << fx_ * p.x() / p.z() + cx_, fy_ * p.y() / p.z() + cy_;
  return true;
}

Projection Camera::project(const Eigen::Ref<const Eigen::MatrixXd>& points) const {
  check::finite(points, "points");
  const bool columns = points.rows() == 3;
  if (!columns && points.cols() != 3)
    throw std::invalid_argument("points must be 3 x N or N x 3, got " + check::dims(points));
  const Eigen::Index n = columns ? points.cols() : points.rows();
  Projection out;
  out.uv.resize(2, n);
  out.in_front.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector3d w = columns ? Eigen::Vector3d(points.col(k)) : Eigen::Vector3d(points.row(k).transpose());
    Eigen::Vector2d uv;
    out.in_front(k) = project_point(w, uv);
    out.uv.col(k) = out.in_front(k) ? uv : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

Ray Camera::ray(double u, double v) const {
  if (!std::isfinite(u) || !std::isfinite(v)) throw std::invalid_argument("u and v must be finite");
  const Eigen::Vector3d d((u - cx_) / fx_, (v - cy_) / fy_, 1.0);
  return Ray{pose_.translation(), (pose_.linear() * d).normalized()};
}

SphereImage Camera::sphere_image(const Eigen::Vector3d& center, double radius) const {
  check::finite(center, "center");
  check::positive(radius, "radius");
  SphereImage s;
  const Eigen::Vector3d C = inv_ * center;
  // Entirely in front (z > r) is exactly when the tangent cone cuts the image
  // plane in an ellipse (not a parabola or hyperbola).
  if (!(C.z() > radius)) return s;
  s.center_image << fx_ * C.x() / C.z() + cx_, fy_ * C.y() / C.z() + cy_;
  // A direction d is on the cone tangent to the sphere when the angle between
  // d and C is asin(r / |C|): (d.C)^2 = |d|^2 (|C|^2 - r^2), i.e.
  // d^T Q d = 0 with Q = C C^T - (|C|^2 - r^2) I, positive inside. With
  // d = K^-1 [u v 1]^T it is a conic in pixels: [u v 1] K^-T Q K^-1 [u v 1]^T.
  const Eigen::Matrix3d Q = C * C.transpose() - (C.squaredNorm() - radius * radius) * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d Kinv = K().inverse();
  const Eigen::Matrix3d P = Kinv.transpose() * Q * Kinv;
  const Eigen::Matrix2d M = P.topLeftCorner<2, 2>();
  const Eigen::Vector2d b = P.topRightCorner<2, 1>();
  // f(p) = p^T M p + 2 b^T p + c = (p - p0)^T M (p - p0) + c0 with p0 = -M^-1 b.
  const Eigen::Vector2d p0 = -M.ldlt().solve(b);
  const double c0 = P(2, 2) + b.dot(p0);
  if (!(c0 > 0)) return s;
  s.shape = -M / c0;  // f >= 0 inside  <=>  (p - p0)^T (-M / c0) (p - p0) <= 1
  const double det = s.shape.determinant();
  if (!(det > 0) || !(s.shape(0, 0) > 0)) return s;
  s.center = p0;
  s.area = M_PI / std::sqrt(det);
  s.valid = true;
  return s;
}

std::optional<Eigen::Vector3d> intersect_plane(const Ray& ray, const Eigen::Vector3d& point,
                                               const Eigen::Vector3d& normal) {
  const double denom = ray.direction.dot(normal);
  if (std::abs(denom) < 1e-12 * normal.norm()) return std::nullopt;
  const double t = (point - ray.origin).dot(normal) / denom;
  if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
  return Eigen::Vector3d(ray.origin + t * ray.direction);
}

}  // namespace ndacatch
