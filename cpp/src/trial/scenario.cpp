#include "ndacatch/trial/scenario.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

#include "ndacatch/util/check.hpp"

namespace ndacatch {
namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) {
  throw std::invalid_argument("scenario: " + key + ": " + what);
}
// The realistic-sensing keys: sub-frames and the calibration spreads.
void validate_sensing(const CameraSettings& c) {
  if (c.subframes < 1 || c.subframes > 64) fail("camera.subframes", "must be in [1, 64]");
  if (c.calibration_seed < 0) fail("camera.calibration.seed", "must be >= 0");
  const CalibrationSpread& k = c.calibration;
  for (const auto& [v, name, max, unit] :
       {std::tuple{k.focal, "focal_std", 0.1, ""}, {k.principal_point, "principal_point_std", 20.0, " px"},
        {k.rotation, "rotation_std", 0.05, " rad"}, {k.translation, "translation_std", 0.05, " m"},
        {k.k1, "k1_std", 0.5, ""}})
    if (!(v >= 0 && v <= max))
      fail(std::string("camera.calibration.") + name, "must be in [0, " + check::bound(max) + "]" + unit);
}
}  // namespace

void validate(const Scenario& s) {
  if (!(s.control.reach_tolerance >= 0 && s.control.reach_tolerance <= 0.1))
    fail("control.reach_tolerance", "must be in [0, 0.1] m");
  if (!(s.duration > 0 && s.duration <= 60)) fail("duration", "must be in (0, 60] s");
  try {
    validate(s.manipulation);
  } catch (const std::invalid_argument& e) {  // named as the scenario's other keys are
    throw std::invalid_argument(std::string("scenario: ") + e.what());
  }
  const auto& c = s.control;
  if (!(c.x1 > c.x2 && c.x2 > s.planner.x_c))
    fail("lines", "need x1 > x2 > x3 (the ball flies toward -x), got " + std::to_string(c.x1) + ", " +
                      std::to_string(c.x2) + ", " + std::to_string(s.planner.x_c));
  if (std::abs(s.camera.rate_hz - c.rate_hz) > 1e-9 || std::abs(c.rate_hz * s.world.dt - 1.0) > 1e-9)
    fail("camera.rate_hz", "the camera, the controller and the 1 ms world step must share one rate (1000 Hz)");
  if (s.camera.width < 16 || s.camera.height < 16 || s.camera.width > 4096 || s.camera.height > 4096)
    fail("camera", "width and height must be in [16, 4096]");
  if (s.camera.noise_std < 0 || s.camera.noise_std > 36) fail("camera.noise_std", "must be in [0, 36] gray levels");
  if (s.camera.exposure < 0 || s.camera.exposure > 0.01) fail("camera.exposure", "must be in [0, 0.01] s");
  validate_sensing(s.camera);
  if ((s.camera.stereo_eye - s.camera.stereo_target).norm() < 0.05)
    fail("camera.stereo_eye", "must be away from stereo_target");
  if (!(s.camera.stereo_fov_deg > 5 && s.camera.stereo_fov_deg < 120)) fail("camera.stereo_fov_deg", "must be in (5, 120)");
  if (c.latency_ticks < 1 || c.latency_ticks > 100) fail("control.latency_ticks", "must be in [1, 100]");
  if (c.hold_time <= 0 || c.hold_time > 10) fail("control.hold_time", "must be in (0, 10] s");
  if (c.close_lead < 0 || c.close_lead > 0.2) fail("control.close_lead", "must be in [0, 0.2] s");
  if (c.preshape_open_deg < 0 || c.preshape_open_deg > 60) fail("control.preshape_open_deg", "must be in [0, 60]");
  if (c.squeeze_deg < 0 || c.squeeze_deg > 60) fail("control.squeeze_deg", "must be in [0, 60]");
  if (c.squeeze_delay < 0 || c.squeeze_delay > 0.1) fail("control.squeeze_delay", "must be in [0, 0.1] s");
  if (!(c.close_sigma >= 0 && c.close_sigma <= 5)) fail("control.close_sigma", "must be in [0, 5]");
  if (!(c.grasp_margin >= 0 && c.grasp_margin <= 5)) fail("control.grasp_margin", "must be in [0, 5]");
  if (!(c.catch_bandwidth_hz >= 0 && c.catch_bandwidth_hz <= max_servo_bandwidth_hz(s.world.dt)))
    fail("control.catch_bandwidth_hz", "must be 0 (the servo's own) or in (0, " +
                                           std::to_string(max_servo_bandwidth_hz(s.world.dt)) + "] Hz");
  if (!(c.catch_damping_ratio > 0 && c.catch_damping_ratio <= 20))
    fail("control.catch_damping_ratio", "must be in (0, 20]");
  if (!(c.catch_impedance_delay >= 0 && c.catch_impedance_delay <= 1))
    fail("control.catch_impedance_delay", "must be in [0, 1] s");
  for (const auto& [key, v] : {std::pair<const char*, double>{"control.arm_aim_offset_y", c.arm_aim_offset_y},
                               {"control.arm_aim_offset_z", c.arm_aim_offset_z}})
    if (!(std::abs(v) <= 0.02)) fail(key, "must be within +-0.02 m (a point inside the grasp)");
  if (!(c.catch_squeeze_deg >= 0 && c.catch_squeeze_deg <= 45))
    fail("control.catch_squeeze_deg", "must be in [0, 45] deg (0: squeeze_deg)");
  // The TOML key of the servo bandwidth is the controller's; its limit is the world's.
  const double bandwidth = s.world.servo.bandwidth_hz, max_bandwidth = max_servo_bandwidth_hz(s.world.dt);
  if (!(bandwidth > 0 && bandwidth <= max_bandwidth))
    fail("control.servo_bandwidth_hz", "must be in (0, " + std::to_string(max_bandwidth) + "] Hz (2 pi f dt <= 0.3)");
  // Every other quantity of the world has one limit, the world's, named by its TOML key.
  validate(s.world, "scenario: ");
  const Perturbations& P = s.perturbations;
  for (const auto& [v, name] : {std::pair{P.lateral_velocity_std, "lateral_velocity_std"},
                                {P.lateral_velocity_max, "lateral_velocity_max"},
                                {P.release_position_std, "release_position_std"},
                                {P.release_speed_std, "release_speed_std"}, {P.release_spin_std, "release_spin_std"},
                                {P.restitution_std, "restitution_std"}, {P.friction_std, "friction_std"},
                                {P.camera_noise_std, "camera_noise_std"},
                                {P.hand_restitution_std, "hand_restitution_std"},
                                {P.hand_friction_std, "hand_friction_std"},
                                {P.drag_coefficient_std, "drag_coefficient_std"}, {P.lift_std, "lift_std"}})
    if (v < 0) fail(std::string("perturbations.") + name, "must be >= 0");
  if (P.lateral_velocity_std > 5 || P.lateral_velocity_max > 5 || P.release_position_std > 0.2 ||
      P.release_speed_std > 0.5 || P.hand_restitution_std > 1 || P.hand_friction_std > 2 ||
      P.drag_coefficient_std > 2 || P.lift_std > 1)
    fail("perturbations", "spreads that large make no sense for this experiment");
  if (P.dropped_frames < 0 || P.dropped_frames > 1) fail("perturbations.dropped_frames", "must be a probability");
  if (P.extra_latency_max < 0 || P.extra_latency_max > 100)
    fail("perturbations.extra_latency_max", "must be in [0, 100] ticks");
  if (s.world.release.position.z() < s.world.table.top_z + s.world.ball.radius)
    fail("release.position", "the ball starts inside the table");
}

PlannerOptions planner_options(const Scenario& s) {
  PlannerOptions o = s.planner;
  o.y_extra = predicts(s.mode) ? s.lateral_rows : std::vector<double>{};
  return o;
}

}  // namespace ndacatch
