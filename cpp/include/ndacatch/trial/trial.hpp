// One catching trial at 1 kHz: world -> renderer -> image -> tracker ->
// estimate -> controller -> joint targets -> world, and a referee that reads
// the true state to name the outcome.
//
// See referee.hpp for how each outcome is judged.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ndacatch/estimation/ball_estimator.hpp"
#include "ndacatch/planning/catch_planner.hpp"
#include "ndacatch/kinematics/hand_model.hpp"
#include "ndacatch/trial/outcome.hpp"
#include "ndacatch/trial/perturbations.hpp"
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
  std::vector<int> phase;  // per tick: the controller's Phase at its end
};

struct TrialResult {
  Outcome outcome = Outcome::Missed;
  std::string detail;
  std::uint64_t seed = 0;
  double t_line1 = NAN, t_line2 = NAN, t_contact = NAN, t_close = NAN, t_arrival = NAN;
  double z1 = NAN, z2 = NAN;
  int candidate = -1, candidate_line1 = -1;
  double sigma_planned = NAN, sigma_achieved = NAN;
  double epsilon_achieved = NAN;  // caught: epsilon (L1) of the grasp held (referee.hpp)
  Eigen::MatrixX3d held_points, held_normals;  // caught: that grasp's contacts, one per finger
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
  // The largest acceleration a linear stage had, averaged over 10 ms (m/s^2),
  // and the largest such acceleration of any arm joint / its limit.
  double arm_peak_acceleration = 0.0, arm_acceleration_ratio = 0.0;
  // How the ball met the hand (referee.hpp): the first link touched, the
  // relative speed at first contact and its normal part (m/s), the peak
  // ball-hand normal force (N) and how long the ball stayed in the hand (s).
  // contact_normal_speed > 0: the ball and the link approached.
  std::string first_link;
  double contact_speed = NAN, contact_normal_speed = NAN, peak_impact_force = NAN, held_time = NAN;
  double duration = 0.0;             // simulated seconds
  TrialLog log;
  StageTimes times;
};

struct TrialOptions {
  bool log = true;          // keep the 1 kHz logs
  bool time_stages = false;  // measure each stage per tick
  // Render and track nothing in the controller's hold (from the ball's
  // planned arrival on), whatever skip_unread_vision (below) says: for
  // policies that see the ball until it reaches the hand (the controller
  // reads no frame of the hold either, so its outcome and events do not
  // change).
  bool skip_hold_vision = false;
  // Render and track only while the controller reads the cameras: once it
  // ignores them for good (paper mode after line 2, the predictive modes once
  // the closing starts, and the hold) the cameras are not simulated, the log's
  // ball_measured is NaN and its confidence 0. Off: every tick is seen (the
  // same outcome and events: the controller reads none of it).
  bool skip_unread_vision = true;
  // Render only the tracker's window while it tracks, and the whole frame
  // only when it must search it, and there add the noise only to rows where
  // it can move a pixel across the tracker's threshold: the same
  // measurements as whole noisy frames (Trial::image completes the frame).
  bool window_render = true;
};

// The estimator's model of the scenario's world (not a trial's perturbed
// draw: the controller never sees that).
BallEstimatorOptions estimator_options(const Scenario& scenario);

struct TrialState;  // trial.cpp: the world, cameras, estimator, controller and referee of one trial
class World;
class PhaseController;
struct BallObservation;
struct BallMeasurement;
class Camera;

// One trial advanced a tick at a time: what run_trial runs to the end, for
// callers that step it themselves (environments, phases after the catch).
// The plan must come from plan_catch_grasps(hand, planner_options(scenario));
// the scenario, hand and plan must outlive the trial.
class Trial {
 public:
  Trial(const Scenario& scenario, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed,
        const TrialOptions& options = {});
  ~Trial();
  Trial(const Trial&) = delete;
  Trial& operator=(const Trial&) = delete;

  // One 1 kHz tick (physics, sensing, estimate, command, record, judge);
  // false once the outcome is decided or the scenario's duration has run out.
  bool tick();
  // tick() in two halves, for callers that command the hand themselves
  // (environments): begin_tick() steps the world and senses it (this tick's
  // observation() and images are then ready); end_tick() applies a command,
  // records and judges, and returns what tick() returns. Without targets it
  // applies the phase controller's, so begin_tick(); end_tick(); is tick().
  // The controller decides in both cases: the referee judges readiness (late,
  // lost_track, out_of_reach) against its plan, as in run_trial. A caller's
  // targets (n_joints, and n_arm_joints for the arm) reach the servos after
  // the same latency as the controller's; the world follows them within the
  // joint limits.
  void begin_tick();
  bool end_tick();
  bool end_tick(const Eigen::VectorXd& q_target, const Eigen::VectorXd& arm_target);
  bool done() const;
  int ticks() const;  // ticks run so far

  // The referee's verdict, the controller's events and the logs so far.
  TrialResult result();

  const World& world() const;
  World& world();
  const PhaseController& controller() const;
  const BallObservation& observation() const;  // this tick's, as the controller saw it
  // The cameras (1, or the stereo pair of the predictive modes): each one's
  // nominal model (what the tracker uses; the images come through it with the
  // drawn calibration error), this tick's image (row-major, width * height *
  // channels bytes: the whole frame as the camera saw it, completed on
  // demand where the tick rendered only what the tracker reads) and what the
  // tracker measured in it.
  int cameras() const;
  const Camera& camera(int camera) const;
  const std::vector<std::uint8_t>& image(int camera) const;
  const BallMeasurement& measurement(int camera) const;

 private:
  std::unique_ptr<TrialState> state_;
  TrialResult partial_;  // seed, draw, logs and stage times as they grow
  TrialOptions options_;
  bool finish_tick(const Eigen::VectorXd* q_target, const Eigen::VectorXd* arm_target);

  int n_ticks_ = 0, tick_ = 0;
  bool decided_ = false;
  bool mid_tick_ = false;    // between begin_tick() and end_tick()
  double estimate_us_ = 0;  // begin_tick()'s share of the control stage (timing)
};

// The plan must come from plan_catch_grasps(hand, planner_options(scenario)).
TrialResult run_trial(const Scenario& scenario, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed,
                      const TrialOptions& options = {});

}  // namespace ndacatch
