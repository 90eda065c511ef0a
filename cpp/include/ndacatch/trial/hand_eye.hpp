// Hand-eye calibration of the stereo pair (the predictive modes' rig).
//
// A rig calibrated once keeps its error (CameraSettings::calibration, drawn
// once per calibration seed): every point triangulated near the catch is off
// by about the same few millimetres (the realistic default's draw: 4.6 mm rms
// over the catching region, 4.8 mm where the ball met the arm's hand), which
// is enough for the arm to close the third finger beside the ball. A
// lab measures that bias: the hand holds the ball at known points of its
// workspace (the robot's kinematics place it; exact here, as this world
// models no kinematic error), both cameras image it through their true
// cameras (sharp and noise-free: many frames of a still ball averaged), the
// tracker and the triangulation use the nominal cameras as in a trial, and
// the least-squares affine map from the triangulated points to the known
// ones corrects every later triangulated point. The estimator and the
// controller still never see the true cameras: only what they measured.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "ndacatch/trial/scenario.hpp"

namespace ndacatch {

struct HandEyeCorrection {
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  int points = 0;           // calibration points both cameras saw
  double rms_before = 0.0;  // m: triangulated against known, over those points
  double rms_after = 0.0;   // m: corrected against known
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return A * x + b; }
};

// The calibration points: a 3 x 5 x 3 grid about the catching point
// (planner.x_c, 0, 0), x +-20 mm, y +-80 mm and z +-40 mm, where the arm
// carries the hand and the fixed hand's grasps reach.
std::vector<Eigen::Vector3d> hand_eye_points(const Scenario& sc);

// The correction of the scenario's stereo pair from those points (identity,
// no points, for a monocular scenario). Throws std::runtime_error when both
// cameras see fewer than 12 of them (too few for the affine map's 12 values).
HandEyeCorrection calibrate_hand_eye(const Scenario& sc);

// calibrate_hand_eye, computed once per rig (the settings it depends on) and
// kept for the process; safe from several threads.
const HandEyeCorrection& hand_eye_correction(const Scenario& sc);

}  // namespace ndacatch
