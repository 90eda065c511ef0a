// One catching trial at 1 kHz: world -> renderer -> image -> tracker ->
// estimate -> controller -> joint targets -> world, and a referee that reads
// the true state to name the outcome.
//
// Outcomes (judged on the true state; the controller never sees it):
// - caught: at t_contact + hold_time the ball touches at least two fingers,
//   the thumb among them, and it has not touched the table since t_contact;
// - dropped: after touching the hand the ball touched the table (or fell
//   10 cm below its height at first contact) before that;
// - bounced_off: the ball was between two fingers (touching both) at some
//   time, then got 0.1 m away from its position at first contact (and did
//   not fall onto the table first);
// - late: when the ball arrived (its first contact with the hand or its
//   crossing of line 3, whichever came first) the hand was not yet on its
//   planned motion (the controller still before line 2, or a joint more than
//   0.1 rad outside the range between the pre-shape and theta_goal), and the
//   ball was not caught;
// - lost_track: the tracker lost the ball before the controller could take
//   its line-2 decision while the ball did cross line 2, and it was not
//   caught;
// - missed: the ball never was between two fingers: it flew past, or only
//   glanced off one finger or the palm and flew on;
// - out_of_reach (arm mode): at its line-2 decision the controller found the
//   predicted crossing farther than control.reach_tolerance from every grasp
//   the hand can reach from within the arm's limits; the trial ends there.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "ndacatch/estimation/ball_estimator.hpp"
#include "ndacatch/planning/catch_planner.hpp"
#include "ndacatch/kinematics/hand_model.hpp"
#include "ndacatch/trial/scenario.hpp"

namespace ndacatch {

struct TrialLog {
  Eigen::VectorXd t;               // N
  Eigen::MatrixX3d ball_true;      // N x 3
  Eigen::MatrixX3d ball_measured;  // N x 3, NaN where the tracker had no ball
  Eigen::VectorXd confidence;      // N
  Eigen::MatrixXd q, q_target;     // N x n_joints
  Eigen::MatrixXd arm_q, arm_q_target;  // N x n_arm_joints (0 columns for a hand alone)
  Eigen::VectorXi phase;           // N, Phase values

  // Sizes every log to n ticks, keeping the first ones (to trim after an early end).
  void resize(Eigen::Index n, Eigen::Index joints, Eigen::Index arm_joints = 0);
};

struct StageTimes {  // per tick, microseconds
  std::vector<double> physics, render, track, control;
};

// What one trial drew from its seed (scenario perturbations); the nominal
// throw when every spread is 0.
struct TrialDraw {
  double lateral_velocity = 0.0;                             // m/s along y at the bounce
  Eigen::Vector3d release_offset = Eigen::Vector3d::Zero();  // m
  double speed_scale = 1.0;
  Eigen::Vector3d spin_offset = Eigen::Vector3d::Zero();     // rad/s
  double restitution = NAN, friction = NAN;                  // of the ball
  double camera_noise_std = NAN;                             // gray levels
  int extra_latency = 0;                                     // ticks
};

// The draw of trial `seed`: a fixed number of draws from its own stream, so a
// spread set to 0 does not shift the others.
TrialDraw draw_perturbations(const Scenario& scenario, std::uint64_t seed);

struct TrialResult {
  std::string outcome = "missed";
  std::string detail;
  std::uint64_t seed = 0;
  double t_line1 = NAN, t_line2 = NAN, t_contact = NAN, t_close = NAN, t_arrival = NAN;
  double z1 = NAN, z2 = NAN;
  int candidate = -1, candidate_line1 = -1;
  double sigma_planned = NAN, sigma_achieved = NAN;
  Eigen::Vector3d catch_point = Eigen::Vector3d::Constant(NAN);
  std::vector<int> fingers_holding;  // at the judging time
  TrialDraw draw;
  double lateral_deviation = NAN;  // true y where the free flight crosses line 3 (m), taken at line 2
  int dropped_frames = 0;
  // Arm: the chosen grasp's distance from the predicted crossing at line 2,
  // and how the arm kept its limits (largest excess beyond a position limit
  // in m or rad, largest |velocity| / velocity limit), over every tick.
  double reach_error = NAN;
  double arm_limit_excess = 0.0, arm_speed_ratio = 0.0;
  double duration = 0.0;             // simulated seconds
  TrialLog log;
  StageTimes times;
};

struct TrialOptions {
  bool log = true;          // keep the 1 kHz logs
  bool time_stages = false;  // measure each stage per tick
};

// The estimator's model of the scenario's world (not a trial's perturbed
// draw: the controller never sees that).
BallEstimatorOptions estimator_options(const Scenario& scenario);

// The plan must come from plan_catch_grasps(hand, planner_options(scenario)).
TrialResult run_trial(const Scenario& scenario, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed,
                      const TrialOptions& options = {});

}  // namespace ndacatch
