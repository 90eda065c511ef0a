#include "ndacatch/trial/hand_eye.hpp"

#include <Eigen/QR>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "eyes.hpp"
#include "ndacatch/trial/world_scene.hpp"
#include "ndacatch/vision/triangulation.hpp"

namespace ndacatch {
namespace {

// What a trial's eye measures of a still ball: rendered sharp and noise-free
// through the true camera, found by a fresh tracker, moved by the true lens.
BallMeasurement measure(Eye& e, const Scene& scene) {
  e.renderer.render(scene, e.image.data(), e.image.size(), RenderOptions{});
  BlobTracker tracker(e.camera, e.tracker.options());
  return distorted(e, tracker.update(e.image.data(), e.camera.width(), e.camera.height()));
}

double rms(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]).squaredNorm();
  return a.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace

std::vector<Eigen::Vector3d> hand_eye_points(const Scenario& sc) {
  std::vector<Eigen::Vector3d> points;
  for (double dx : {-0.02, 0.0, 0.02})
    for (double y : {-0.08, -0.04, 0.0, 0.04, 0.08})
      for (double z : {-0.04, 0.0, 0.04}) points.emplace_back(sc.planner.x_c + dx, y, z);
  return points;
}

HandEyeCorrection calibrate_hand_eye(const Scenario& sc) {
  HandEyeCorrection c;
  if (!predicts(sc.mode)) return c;
  std::vector<Eye> eyes = make_eyes(sc);
  std::vector<Eigen::Vector3d> known, seen;
  for (const Eigen::Vector3d& p : hand_eye_points(sc)) {
    const Scene scene = world_without_hand(p, sc.world);  // the ball on a thin stick, no occluder
    const BallMeasurement m0 = measure(eyes[0], scene), m1 = measure(eyes[1], scene);
    if (!m0.found || !m1.found) continue;
    try {
      seen.push_back(triangulate(eyes[0].camera, Eigen::Vector2d(m0.u, m0.v), eyes[1].camera,
                                 Eigen::Vector2d(m1.u, m1.v)));
      known.push_back(p);
    } catch (const std::invalid_argument&) {  // no 3D point from this pair of rays
    }
  }
  c.points = static_cast<int>(known.size());
  if (c.points < 12)
    throw std::runtime_error("hand-eye calibration: both cameras saw " + std::to_string(c.points) +
                             " of the calibration points, at least 12 are needed");
  // known = A seen + b, one least-squares problem [seen^T 1] [A^T; b^T] = known^T.
  Eigen::MatrixXd M(c.points, 4), K(c.points, 3);
  for (int i = 0; i < c.points; ++i) {
    M.row(i) << seen[i].transpose(), 1.0;
    K.row(i) = known[i].transpose();
  }
  const Eigen::MatrixXd X = M.colPivHouseholderQr().solve(K);  // 4 x 3
  c.A = X.topRows<3>().transpose();
  c.b = X.row(3).transpose();
  std::vector<Eigen::Vector3d> corrected;
  for (const auto& s : seen) corrected.push_back(c.apply(s));
  c.rms_before = rms(seen, known);
  c.rms_after = rms(corrected, known);
  return c;
}

const HandEyeCorrection& hand_eye_correction(const Scenario& sc) {
  // What calibrate_hand_eye reads: the rig, the ball, the catching point and the static world.
  const CameraSettings& cam = sc.camera;
  const CalibrationSpread& e = cam.calibration;
  const TableParams& t = sc.world.table;
  std::vector<double> key{static_cast<double>(predicts(sc.mode)), double(cam.width), double(cam.height), e.focal,
                          e.principal_point, e.rotation, e.translation, e.k1, double(cam.calibration_seed),
                          cam.stereo_eye.x(), cam.stereo_eye.y(), cam.stereo_eye.z(), cam.stereo_target.x(),
                          cam.stereo_target.y(), cam.stereo_target.z(), cam.stereo_fov_deg, sc.world.ball.radius,
                          sc.planner.x_c, t.top_z, t.x_min, t.x_max, t.y_half, t.backdrop_y};
  static std::mutex mutex;
  static std::map<std::vector<double>, std::unique_ptr<const HandEyeCorrection>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& entry = cache[key];
  if (!entry) entry = std::make_unique<const HandEyeCorrection>(calibrate_hand_eye(sc));
  return *entry;
}

}  // namespace ndacatch
