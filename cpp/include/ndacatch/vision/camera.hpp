// A pinhole camera: intrinsics (fx, fy, cx, cy, width, height) and its pose in
// the world. Camera frame: x right, y down, z forward along the optical axis.
//
// Pixel convention: pixel (i, j) (column i, row j) covers [i, i+1) x [j, j+1)
// in (u, v); its centre is at (i + 0.5, j + 0.5). So u = fx * x / z + cx,
// and a point on the optical axis lands on (cx, cy); with cx = width / 2 that
// is the corner shared by the four middle pixels.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace ndacatch {

// A pixel rectangle [x0, x1) x [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
};

struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();     // the camera centre (world)
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit length (world)
};

// Projections of N points: uv (2 x N) and in_front(k) = the point has z > 0 in
// the camera frame. Points not in front get NaN in uv, so they cannot be
// mistaken for pixels; check in_front.
struct Projection {
  Eigen::Matrix2Xd uv;
  Eigen::Array<bool, Eigen::Dynamic, 1> in_front;
};

// The image of a sphere: the ellipse cut from the image plane by the cone of
// rays tangent to the sphere. Pixels p inside: (p - center)^T shape (p - center) <= 1.
// valid is false unless the sphere is entirely in front of the camera (z > r).
struct SphereImage {
  bool valid = false;
  Eigen::Vector2d center_image = Eigen::Vector2d::Zero();  // projection of the sphere's centre
  Eigen::Vector2d center = Eigen::Vector2d::Zero();        // the ellipse's centre = its area centroid
  Eigen::Matrix2d shape = Eigen::Matrix2d::Zero();
  double area = 0.0;                                       // px^2
  Eigen::Matrix2d covariance() const;  // second moments of the filled ellipse: shape^-1 / 4
  // Half extents of the bounding rectangle (px).
  Eigen::Vector2d half_extent() const;
};

class Camera {
 public:
  // pose: the camera frame in the world (its rotation's columns are the camera
  // axes x right, y down, z forward in world coordinates). color: 3-channel RGB
  // images, else 8-bit grayscale. Throws std::invalid_argument naming the
  // argument for non-positive focal lengths or sizes, non-finite values or a
  // pose whose rotation is not a proper rotation.
  Camera(double fx, double fy, double cx, double cy, int width, int height,
         const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity(), bool color = false);

  // A camera at `eye` looking at `target`, `up` pointing up in the image;
  // square pixels, principal point at the image centre, fov_y the full
  // vertical field of view (rad, in (0, pi)).
  static Camera look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                        const Eigen::Vector3d& up, int width, int height, double fov_y,
                        bool color = false);

  // The seed's 1 kHz camera: 256 x 256 grayscale, 40 deg field of view, 1.0 m
  // in front of the flight plane y = 0 on the -y side, looking along +y at
  // (0.275, 0, -0.07). World +x points to the RIGHT of the image (u grows with
  // x), world +z UP (v shrinks as z grows). At y = 0 it sees x in [-0.089,
  // 0.639] and z in [-0.434, 0.294] m: the table bounce near x = 0.48 and the
  // hand at the origin; the 62 mm ball is about 22 px across.
  static Camera high_speed_default(int width = 256, int height = 256);

  // A colour "camcorder" for videos: 480 x 360 RGB, 45 deg vertical field of
  // view, oblique from the front right and above ((0.85, -0.75, 0.30),
  // looking at (0.22, 0, -0.09)): hand, table and flight in one picture.
  static Camera camcorder_default();

  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool color() const { return color_; }
  int channels() const { return color_ ? 3 : 1; }
  const Eigen::Isometry3d& pose() const { return pose_; }        // camera -> world
  const Eigen::Isometry3d& world_to_camera() const { return inv_; }
  Eigen::Vector3d position() const { return pose_.translation(); }
  Eigen::Matrix3d K() const;

  // Points as 3 x N (columns are points) or N x 3 (rows are points, when
  // there are not 3 rows). Throws for other shapes or non-finite entries.
  Projection project(const Eigen::Ref<const Eigen::MatrixXd>& points) const;
  // One point; false (uv untouched) unless it is in front of the camera.
  bool project_point(const Eigen::Vector3d& world, Eigen::Vector2d& uv) const;

  // The ray through pixel coordinates (u, v) (any finite values, also outside
  // the image). Throws for non-finite u or v.
  Ray ray(double u, double v) const;

  // Whether (u, v) is inside the image rectangle [0, width) x [0, height).
  bool in_image(double u, double v) const {
    return u >= 0 && v >= 0 && u < width_ && v < height_;
  }

  // The analytic image of a sphere (world centre, radius > 0).
  SphereImage sphere_image(const Eigen::Vector3d& center, double radius) const;

 private:
  double fx_, fy_, cx_, cy_;
  int width_, height_;
  bool color_;
  Eigen::Isometry3d pose_, inv_;
};

// Where a ray meets the plane through `point` with normal `normal`; empty
// when the ray is parallel to the plane or meets it behind its origin.
std::optional<Eigen::Vector3d> intersect_plane(const Ray& ray, const Eigen::Vector3d& point,
                                               const Eigen::Vector3d& normal);

}  // namespace ndacatch
