// The flat observation an environment gives a policy: what the phase
// controller sees of the ball (its BallObservation) and the hand's joint
// state, float64 and NaN-free, so that a policy given only this vector can
// decide as the controller does.
//
// Layout (observation_size(n_joints, n_arm) values):
//   [0]    t, the frame's time (s)
//   [1]    found: 1 when the camera estimate is valid, else 0
//   [2..4] the estimated ball centre (m; 0 when not found): paper mode the
//          plane estimate on y = 0, predictive modes the stereo point
//   [5]    prediction_valid: 1 when the estimator's predicted crossing of
//          line 3 is valid and finite, else 0 (always 0 in paper mode)
//   [6]    t_cross (s), [7..8] (y, z) at line 3 (m), [9] vx there (m/s);
//          0 when not valid
//   then q (n_joints, rad), qd (n_joints, rad/s), arm_q (n_arm, m or rad),
//   arm_qd (n_arm).
#pragma once

#include <Eigen/Core>

#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/sim/world.hpp"

namespace ndacatch {

constexpr int kBallObservationSize = 10;

int observation_size(int n_joints, int n_arm);

// Writes the layout above into `out` (observation_size values).
void write_observation(const BallObservation& ball, const World& world, Eigen::Ref<Eigen::VectorXd> out);

// The BallObservation a vector of that layout carries (its first
// kBallObservationSize values): what the controller saw, the invalid fields NaN.
BallObservation read_ball_observation(const Eigen::Ref<const Eigen::VectorXd>& observation);

}  // namespace ndacatch
