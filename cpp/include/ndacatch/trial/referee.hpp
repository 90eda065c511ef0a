// The referee of a catching trial: it reads the true state every tick (the
// controller never sees it) and names the outcome.
//
// Outcomes:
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
//   the hand can reach from within the arm's limits; the trial ends there;
// - slipped: the hand held the ball (the thumb and another finger touching it
//   for kHeldTicks ticks in a row) and lost it before the judging time (it
//   fell, or got away).
// Bounced off and missed name the first link the ball touched in the detail
// (a fingertip pad or a bare link: their restitutions differ).
//
// Every trial with a contact also records how hard the ball met the hand:
// the relative speed of the ball and the touched link's point at the first
// contact (the ball's velocity of the tick before, the point's from the
// link's poses of the two ticks), the peak total ball-hand normal force
// (Bullet's impulse over the step), and how long the ball stayed in the hand.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <deque>
#include <set>
#include <string>
#include <vector>

#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/kinematics/hand_model.hpp"
#include "ndacatch/planning/catch_planner.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/outcome.hpp"
#include "ndacatch/trial/scenario.hpp"

namespace ndacatch {

// The true state of one tick, as the world has it after its step.
struct TrueState {
  double t = 0.0;
  Eigen::Vector3d ball = Eigen::Vector3d::Zero(), ball_velocity = Eigen::Vector3d::Zero();
  Eigen::VectorXd q, arm_q, arm_qd;    // the hand's joints; the arm's (empty for a hand alone)
  std::vector<WorldContact> contacts;  // of the ball
  const HandModel* hand = nullptr;     // the world's hand (its arm where the world has it)
};

// The grasp the hand actually holds: one hard-finger contact per touching
// finger (the mean of its contact points and of its normals).
std::vector<FingerContact> held_contacts(const HandModel& hand, const std::vector<WorldContact>& contacts);
// sigma of a held grasp (hard-finger contacts, G about the ball's centre); NaN
// without contacts or where the contacts leave the ball free.
double held_sigma(const HandModel& hand, const Eigen::VectorXd& q, const Eigen::Vector3d& center,
                  const std::vector<FingerContact>& fc);

// What the referee found, beyond the outcome.
struct Verdict {
  Outcome outcome = Outcome::Missed;
  std::string detail;
  double t_contact = NAN;                       // first contact with the hand (s)
  Eigen::Vector3d catch_point = Eigen::Vector3d::Constant(NAN);
  std::vector<int> fingers_holding;             // at the judging time
  double sigma_achieved = NAN;                  // caught: sigma of the grasp the hand holds
  // Caught: epsilon (L1, hard fingers, 8-edge cones, the nominal fingertip friction) of that grasp,
  // 0 without force closure; computed once, when the catch is judged.
  double epsilon_achieved = NAN;
  Eigen::MatrixX3d held_points, held_normals;   // caught: the held grasp, one contact per touching finger
  double lateral_deviation = NAN;  // true y where the free flight crosses line 3 (m), taken at line 2
  // Arm: largest excess beyond a position limit (m or rad), largest |velocity| / velocity limit.
  double arm_limit_excess = 0.0, arm_speed_ratio = 0.0;
  // Arm: the largest acceleration a linear stage really had, averaged over 10 ms
  // (m/s^2), and the largest such acceleration of any arm joint / its limit.
  double arm_peak_acceleration = 0.0, arm_acceleration_ratio = 0.0;
  // The first contact: the link touched, the relative speed of the ball and
  // the link's point (m/s), and the speed at which they approach along the
  // contact normal (> 0: approaching).
  std::string first_link;
  double contact_speed = NAN, contact_normal_speed = NAN;
  double peak_impact_force = NAN;  // N: the largest total ball-hand normal force of any tick after contact
  double held_time = NAN;          // s: first contact to the ball leaving the hand, or to the judging time
};

// Ticks in a row with the thumb and another finger on the ball that count as held.
inline constexpr int kHeldTicks = 20;

class Referee {
 public:
  // The plan is borrowed: it must outlive the referee (in a trial, both live in its state),
  // and the controller passed to observe() must run the same plan.
  Referee(const Scenario& scenario, const HandModel& hand, const CatchPlan& plan);

  // One tick; true once the outcome is decided (the trial may end). s.hand must be set.
  bool observe(const TrueState& s, const PhaseController& controller);
  // The outcome when the trial has ended, given what the controller did.
  Outcome judge(const ControllerEvents& events);

  const Verdict& verdict() const { return v_; }

 private:
  void measure_arm(const TrueState& s);
  void measure_arm_acceleration(const TrueState& s);
  void measure_flight(const TrueState& s);
  void check_readiness(const TrueState& s, const PhaseController& controller);
  bool judge_contact(const TrueState& s, const std::set<int>& fingers, bool table_touch);
  void record_first_contact(const TrueState& s);
  void measure_contact(const TrueState& s, const std::set<int>& fingers);
  Outcome lost(Outcome otherwise) const;  // a ball lost after contact: slipped once held

  const CatchPlan& plan_;
  double x2_, x3_, hold_time_, dt_;
  double friction_;  // the scenario's nominal ball-on-fingertip friction (the held grasp's epsilon)
  Eigen::MatrixX2d arm_limits_;
  Eigen::VectorXd arm_speed_, arm_acceleration_limit_;
  std::vector<bool> arm_prismatic_;
  std::deque<std::pair<double, Eigen::VectorXd>> arm_qd_window_;  // (t, arm_qd) over the last 10 ms
  Verdict v_;
  bool contact_ = false, crossed_line2_ = false, between_fingers_ = false;
  bool readiness_checked_ = false, late_on_arrival_ = false;
  Eigen::Vector3d p_contact_ = Eigen::Vector3d::Zero();
  double t_judge_ = INFINITY;
  // The tick before: the ball's velocity and the hand's pose, for the contact speed.
  Eigen::Vector3d last_ball_velocity_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd last_q_, last_arm_q_;
  int held_ticks_ = 0;  // in a row, the thumb and another finger on the ball
  bool held_ = false;   // held once
};

}  // namespace ndacatch
