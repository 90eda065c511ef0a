// A catching scenario: the world, the camera, the lines, the controller and
// the planner settings of one experiment (read from TOML by
// ndacatch/parsers/scenario_toml.hpp).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ndacatch/control/control_settings.hpp"
#include "ndacatch/control/manipulation_task.hpp"
#include "ndacatch/control/mode.hpp"
#include "ndacatch/planning/catch_planner.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/vision/calibration_error.hpp"
#include "ndacatch/vision/sensor_noise.hpp"

namespace ndacatch {

// A box that only the cameras see (an obstacle in the view), for occlusion tests.
struct Occluder {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.1);
  double gray = 40;
};

struct CameraSettings {
  std::vector<Occluder> occluders;
  int width = 256, height = 256;
  double rate_hz = 1000.0;   // one frame per control tick at 1 kHz
  double noise_std = 2.0;    // gray levels
  NoiseModel noise_model = NoiseModel::FixedField;  // TOML "fixed_field" | "independent"
  double exposure = 0.0;     // s of motion blur (0: none)
  int subframes = 4;         // sub-frame renders averaged over the exposure (and the pixel area)
  bool pixel_area = false;   // integrate each pixel over its area (RenderOptions::pixel_area)
  // The rig's calibration error: drawn once per calibration_seed (a campaign
  // shares one calibrated rig), independently per camera; the renderer sees
  // the true cameras, the tracker and triangulation the nominal ones.
  CalibrationSpread calibration;
  int calibration_seed = 0;
  // The predictive modes correct their triangulated points by the rig's
  // hand-eye calibration (hand_eye.hpp); false: as triangulated.
  bool hand_eye = false;
  // The second camera of the stereo pair (predictive mode): above and in
  // front of the flight, looking down at it; same resolution and rate.
  Eigen::Vector3d stereo_eye{0.30, -0.70, 0.55};
  Eigen::Vector3d stereo_target{0.275, 0.0, -0.07};
  double stereo_fov_deg = 40.0;
};

// Per-trial random spreads, each drawn from the trial's seed (all default 0:
// the nominal throw). Normal distributions with these standard deviations,
// except dropped_frames (a probability per frame), extra_latency_max (a
// uniform integer 0..max of extra ticks) and lateral_velocity_max (uniform).
struct Perturbations {
  double lateral_velocity_std = 0.0;  // m/s added along y at the bounce
  double lateral_velocity_max = 0.0;  // m/s: plus a uniform draw in [-max, max] (sweeps)
  double release_position_std = 0.0;  // m, per axis
  double release_speed_std = 0.0;     // relative, scales the release velocity
  double release_spin_std = 0.0;      // rad/s, per axis
  double restitution_std = 0.0;       // of the ball on the table (clamped to [0, 1])
  double friction_std = 0.0;          // of the ball on the table (clamped to >= 0)
  double hand_restitution_std = 0.0;  // of the ball on the fingertips and on the links, each (clamped to [0, 1])
  double hand_friction_std = 0.0;     // of the ball on the fingertips and on the links, each (clamped to [0, 2])
  double drag_coefficient_std = 0.0;  // of the air's C_d (clamped to [0, 2])
  double lift_std = 0.0;              // of the Magnus lift's plateau C_L (clamped to [0, 1])
  double camera_noise_std = 0.0;      // gray levels added to the camera's noise (clamped >= 0)
  double dropped_frames = 0.0;        // probability that a frame yields no measurement
  int extra_latency_max = 0;          // ticks
};

struct Scenario {
  std::string name = "paper";
  Mode mode = Mode::Paper;
  std::string hand_urdf;        // empty: the built-in NDA Hand
  std::string arm_urdf;         // arm mode; empty: the built-in catching stage (nda_arm.urdf)
  WorldOptions world;
  CameraSettings camera;
  ControlSettings control;
  PlannerOptions planner;             // the seed's candidates: the y_c row
  std::vector<double> lateral_rows;   // [planner] y rows beyond y_c, used in predictive and arm modes only
  Perturbations perturbations;
  double duration = 1.2;        // s of simulated time per trial
  ManipulationSettings manipulation;  // [manipulation]: the tasks after a catch (run_manipulation_trial)
};

// Checks the values of a scenario built in code (the loader calls it too).
void validate(const Scenario& s);

// The planner options the scenario's mode uses: paper mode plans the y_c row
// only (its standby is the seed's), predictive mode adds the lateral rows.
PlannerOptions planner_options(const Scenario& s);

}  // namespace ndacatch
