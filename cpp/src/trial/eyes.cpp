#include "eyes.hpp"

#include <cmath>

namespace ndacatch {

Eye::Eye(const Camera& c, const CalibrationError& error, double ball_radius, bool off_plane)
    : camera(c), truth(with_error(c, error)), k1(error.k1), renderer(truth), tracker(c, [&] {
        BlobTrackerOptions o;
        o.ball_radius = ball_radius;
        if (off_plane) {
          o.min_area_ratio = 0.7;
          o.max_area_ratio = 1.45;
        }
        return o;
      }()), image(renderer.image_size()) {}

BallMeasurement distorted(const Eye& e, BallMeasurement m) {
  if (e.k1 == 0 || !m.found) return m;
  const Eigen::Vector2d uv = distort(e.truth, Eigen::Vector2d(m.u, m.v), e.k1);
  const Eigen::Vector2d blob = distort(e.truth, Eigen::Vector2d(m.blob_u, m.blob_v), e.k1);
  m.u = uv.x(), m.v = uv.y(), m.blob_u = blob.x(), m.blob_v = blob.y();
  const BlobTrackerOptions& o = e.tracker.options();
  m.world = intersect_plane(e.camera.ray(m.u, m.v), o.plane_point, o.plane_normal);
  return m;
}

std::vector<Eye> make_eyes(const Scenario& sc) {
  const bool stereo = predicts(sc.mode);
  const CameraSettings& c = sc.camera;
  const auto error = [&](int i) { return draw_calibration_error(c.calibration, c.calibration_seed, i); };
  std::vector<Eye> eyes;
  eyes.emplace_back(Camera::high_speed_default(c.width, c.height), error(0), sc.world.ball.radius, stereo);
  if (stereo)
    eyes.emplace_back(Camera::look_at(c.stereo_eye, c.stereo_target, Eigen::Vector3d::UnitZ(), c.width, c.height,
                                      c.stereo_fov_deg * M_PI / 180.0),
                      error(1), sc.world.ball.radius, true);
  return eyes;
}

}  // namespace ndacatch
