// The manipulation phase after a catch (issue 17), run on the catching trial's
// own World: the ball as Bullet holds it (it can slip, roll or drop), the
// manipulation controller commanding the joints, and the measures of every task.
// The controller is fed the hand's own estimate of the held ball (its encoders
// and per-link contact sensing, estimation/in_hand_estimator.hpp), or with
// sensing = "true" the simulator's ball and contacts (an upper bound); the
// measures are always of the true ball (docs/manipulation.md).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "ndacatch/control/manipulation_task.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/trial.hpp"

namespace ndacatch {

// The measures of one task.
struct TaskResult {
  std::string name;
  bool attempted = true;  // false: the ball was lost in an earlier task (the rest are measures of nothing)
  // Within tolerance of the goal from task_time to the budget's end, and held: a
  // translation judged on the position (tolerance), a rotation on the orientation
  // (tolerance_deg), a sequence on both if it has both.
  bool success = false;
  bool held = false;      // at the budget's end: the thumb and another finger touch the ball, off the table
  double planned_duration = NAN;  // s: the fastest feasible motion the controller planned
  double task_time = NAN;  // s from the task's start to when its error entered tolerance for good (success only)
  double tracking_error = NAN, tracking_error_deg = NAN;  // RMS over the task (m, deg): achieved vs commanded
  double final_error = NAN, final_error_deg = NAN;        // from the goal at the budget's end
  double slip = 0.0;       // m: the largest relative sliding distance of a finger's contacts on the ball
  // N: the smallest, over ticks and pressing fingers, of f_n - |f_t| / mu (the
  // normal force the finger could lose before sliding), from the finger's
  // Bullet contact forces averaged over 10 ms; NaN if nothing pressed.
  double friction_margin = NAN;
};

// The 1 kHz record: commanded and achieved object pose relative to the pose
// when the manipulation began (position m, rotation vector rad; N x 6).
struct ManipulationLog {
  Eigen::VectorXd t;
  Eigen::MatrixXd commanded, achieved;
  Eigen::MatrixXd estimated;  // the controller's belief of the pose, from the same start
  Eigen::VectorXi task;  // index of the task each tick belongs to (-1: settling)
};

struct ManipulationResult {
  std::vector<TaskResult> tasks;
  double sigma_start = NAN;  // sigma of the grasp when the manipulation began
  // RMS over the ticks the ball is held of the controller's ball estimate
  // from the true ball: the centre (m) and the turn (deg); 0 with sensing = "true".
  double estimate_error = NAN, estimate_error_deg = NAN;
  ManipulationLog log;
};

// Runs the settings' tasks on `world` from now (a caught ball), each from the
// previous task's goal, until a task ends without the ball held: the tasks
// after it are not attempted (their measures NaN) and the log ends there.
// The arm, if any, stays at its targets. ball_guess: where the hand believes
// the ball's centre to be now (world, m; run_manipulation_trial gives the
// planned grasp's centre), which fixes what the contacts leave free; NaN: the
// touching fingertips' mean (estimation/in_hand_estimator.hpp).
ManipulationResult manipulate(World& world, const ManipulationSettings& settings, bool log = true,
                              const Eigen::Vector3d& ball_guess = Eigen::Vector3d::Constant(NAN));

struct ManipulationTrial {
  TrialResult trial;
  bool manipulated = false;  // the catch succeeded and the tasks ran
  ManipulationResult manipulation;
};

// A catching trial (Trial), and if the ball is caught, the scenario's
// manipulation on the same world.
ManipulationTrial run_manipulation_trial(const Scenario& scenario, const HandModel& hand, const CatchPlan& plan,
                                         std::uint64_t seed, const TrialOptions& options = {});

}  // namespace ndacatch
