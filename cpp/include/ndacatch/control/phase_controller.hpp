// The three-phase catching controller of seed 000, section III-A, driven by
// camera measurements only.
//
// Standby: hold the standby configuration until the measured ball crosses
// line 1. There the measured height z1 picks the nearest candidate (clamped to
// the candidates' range) and the hand pre-shapes toward its theta_goal, with
// joints 2 and 3 held `preshape_open_deg` open so the ball can fly in. At line
// 2 the measured z2 re-picks the candidate and the hand re-targets. Closing is
// timed by the predicted arrival at line 3: the arrival time comes from the
// measured horizontal velocity (a least-squares line through the recent
// measurements) at line 2; `close_lead` before it the targets become
// theta_goal, and at the arrival they move `squeeze_deg` beyond it on joints
// 2 and 3, so the servos press the planned contacts with up to their torque
// limit. After line 2 no measurement is needed: the fingers hide the ball.
//
// Predictive mode (beyond the seed): the observation carries the estimator's
// predicted crossing of line 3 (stereo 3D measurements, a ballistic fit).
// From line 1 on, every tick with a valid prediction re-picks the candidate
// nearest the predicted (y, z) among all lateral rows of the plan, and the
// predicted time replaces the line-2 arrival estimate, until the closing
// begins. The line-1 and line-2 decisions also happen without a measurement
// there, when the prediction says the ball has crossed the line (a camera may
// lose it near the hand or far off the plane).
//
// Arm mode (predictive with the hand on an arm): the plan's grasp
// with the largest sigma on the y_c row is the AHO choice; from the first
// valid prediction on (already in standby) the arm's y and z stages carry
// that candidate's catching point to the predicted crossing, within their
// limits. What the limits leave over the hand takes up as in predictive mode
// (the nearest candidate of all rows, relative to the arm). If at the line-2
// decision the nearest candidate is farther than reach_tolerance from the
// predicted crossing, the ball is out of reach and the hand does not close.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <string>
#include <utility>

#include "ndacatch/planning/catch_planner.hpp"
#include "ndacatch/kinematics/hand_model.hpp"
#include "ndacatch/control/control_settings.hpp"
#include "ndacatch/control/mode.hpp"

namespace ndacatch {

enum class Phase { Standby = 0, Preshape = 1, Catching = 2, Holding = 3 };
constexpr int kPhaseCount = 4;
const char* to_string(Phase phase);  // "standby", "preshape", "catching", "holding"

struct BallObservation {
  bool found = false;
  double t = 0.0;                                      // time of the frame (s)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world estimate (m)
  // Predictive mode: the predicted crossing of line 3 (valid or not).
  bool prediction_valid = false;
  double t_cross = NAN;
  Eigen::Vector2d yz_cross = Eigen::Vector2d::Constant(NAN);
  double vx_cross = NAN;  // m/s at the crossing
  double sigma_t = NAN;   // 1 sigma of t_cross (s)
  Eigen::Vector2d sigma_yz = Eigen::Vector2d::Constant(NAN);  // 1 sigma of yz_cross (m)
};

struct ControllerEvents {
  double t_line1 = NAN, t_line2 = NAN, t_close = NAN, t_squeeze = NAN;
  double z1 = NAN, z2 = NAN;
  double vx_line2 = NAN;          // measured horizontal velocity at line 2 (m/s)
  double y_pred = NAN, z_pred = NAN;  // predictive: the last prediction used (m)
  double t_arrival = NAN;         // predicted arrival at line 3 (s)
  double sigma_arrival = NAN;     // predictive: its 1 sigma (s)
  int candidate_line1 = -1, candidate = -1;
  // Arm mode.
  double reach_error = NAN;  // distance (m) of the chosen candidate from the predicted crossing
  bool out_of_reach = false;  // decided at line 2
};

class PhaseController {
 public:
  // Arm mode needs a hand with prismatic arm joints along world y and z at home.
  PhaseController(const CatchPlan& plan, const HandModel& hand, const ControlSettings& settings,
                  Mode mode = Mode::Paper);

  // One tick: the newest measurement in, the joint targets out.
  const Eigen::VectorXd& update(const BallObservation& m);
  void reset();

  Mode mode() const { return mode_; }
  Phase phase() const { return phase_; }
  const ControllerEvents& events() const { return events_; }
  const Eigen::VectorXd& targets() const { return targets_; }
  const Eigen::VectorXd& arm_targets() const { return arm_targets_; }  // n_arm_joints (home outside arm mode)
  // From catch_impedance_delay after the closing starts, with
  // settings.catch_bandwidth_hz > 0: the fingers' servo bandwidth and damping
  // ratio; else (0, 0), the servo's own.
  std::pair<double, double> finger_impedance() const;
  // Whether update() still reads its observations: not after line 2 in paper
  // mode, nor once the closing starts in the predictive modes (unless
  // re-planning while closing), nor in the hold: it keeps its targets and
  // timing then, so a trial may stop its cameras.
  bool reads_observations() const;
  // The configuration the hand is meant to have reached before the ball arrives.
  const Eigen::VectorXd& preshape() const { return preshape_; }

 private:
  bool predictive() const { return predicts(mode_); }
  bool with_arm() const { return mode_ == Mode::Arm; }
  bool soft_catch() const;  // the catch impedance (and catch_squeeze_deg) apply in this mode
  int nearest_candidate(double y, double z) const;  // paper mode: only the y_c row
  // Predictive: the nearest, or with a grasp margin the best sigma within the spread.
  int chosen_candidate(const Eigen::Vector2d& yz, const Eigen::Vector2d& sigma_yz) const;
  void aim(const BallObservation& m);               // predictive: re-pick and re-time
  bool predicted_past(const BallObservation& m, double line) const;  // the prediction says: crossed it
  void retarget(int candidate);  // pre-shape toward that candidate's theta_goal
  Eigen::Vector2d place_arm(const Eigen::Vector2d& predicted);  // arm mode: returns the aim relative to the arm
  Eigen::VectorXd opened(const Eigen::VectorXd& q, double rad) const;  // joints 2, 3 by rad (negative opens)
  double velocity_x() const;
  double close_lead() const;  // close_lead, plus close_sigma of the arrival's uncertainty

  const CatchPlan& plan_;
  const HandModel& hand_;
  ControlSettings s_;
  Mode mode_ = Mode::Paper;
  int arm_y_ = -1, arm_z_ = -1;            // arm joints moving the palm along world y and z
  Eigen::Vector2d arm_sign_ = Eigen::Vector2d::Ones();
  int aho_candidate_ = -1;                 // arm mode: the grasp the arm carries to the ball
  Phase phase_ = Phase::Standby;
  ControllerEvents events_;
  Eigen::VectorXd targets_, preshape_, arm_home_, arm_targets_;
  std::deque<BallObservation> recent_;  // found measurements, newest last
  double t_ = NAN;                      // the latest observation's time
};

}  // namespace ndacatch
