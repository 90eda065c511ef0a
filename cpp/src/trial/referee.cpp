#include "ndacatch/trial/referee.hpp"

#include <algorithm>
#include <stdexcept>

#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/grasp/grasp_quality.hpp"
#include "ndacatch/grasp/manipulability.hpp"

namespace ndacatch {

double held_sigma(const HandModel& hand, const Eigen::VectorXd& q, const Eigen::Vector3d& center,
                  const std::vector<FingerContact>& fc) {
  if (fc.empty()) return NAN;
  Eigen::MatrixX3d P(fc.size(), 3), N(fc.size(), 3);
  for (std::size_t i = 0; i < fc.size(); ++i) {
    P.row(i) = fc[i].point.transpose();
    N.row(i) = fc[i].normal.transpose();
  }
  try {
    const std::vector<ContactModel> models(fc.size(), ContactModel::HardFinger);
    return manipulability(grasp_matrix(P, N, models, center), hand.hand_jacobian(q, fc)).sigma;
  } catch (const std::invalid_argument&) {
    return NAN;  // e.g. two contacts leave the object free to spin: not kinematically identical
  }
}

std::vector<FingerContact> held_contacts(const HandModel& hand, const std::vector<WorldContact>& contacts) {
  std::vector<FingerContact> fc;
  for (int f = 0; f < hand.n_fingers(); ++f) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    int k = 0;
    for (const auto& c : contacts)
      if (c.finger == f) {
        p += c.point;
        n += c.normal;
        ++k;
      }
    if (k == 0 || n.norm() < 1e-9) continue;
    fc.push_back({f, p / k, n.normalized(), ContactModel::HardFinger});
  }
  return fc;
}

namespace {

// epsilon (L1) of the held grasp with the nominal fingertip friction: 0 without force closure.
double achieved_epsilon(const Eigen::MatrixX3d& P, const Eigen::MatrixX3d& N, const Eigen::Vector3d& center,
                        double friction) {
  if (P.rows() == 0) return NAN;
  try {
    return grasp_quality(P, N, center, ContactModel::HardFinger, friction, kDefaultConeEdges, std::nullopt,
                         std::nullopt, QualitySpaces::L1Epsilon)
        .epsilon_l1;
  } catch (const std::invalid_argument&) {
    return NAN;
  }
}

}  // namespace

Referee::Referee(const Scenario& sc, const HandModel& hand, const CatchPlan& plan)
    : plan_(plan), x2_(sc.control.x2), x3_(sc.planner.x_c), hold_time_(sc.control.hold_time), dt_(sc.world.dt),
      friction_(sc.world.contact.fingertip.friction), arm_limits_(hand.arm_joint_limits()),
      arm_speed_(hand.arm_velocity_limits()) {
  arm_acceleration_limit_.resize(hand.n_arm_joints());
  for (int k = 0; k < hand.n_arm_joints(); ++k) {
    const bool prismatic = hand.arm_joints()[k].prismatic;
    arm_prismatic_.push_back(prismatic);
    arm_acceleration_limit_(k) =
        prismatic ? sc.world.servo.arm_linear_acceleration : sc.world.servo.arm_angular_acceleration;
  }
}

bool Referee::observe(const TrueState& s, const PhaseController& controller) {
  bool decided = false;
  measure_arm(s);
  if (controller.events().out_of_reach) {
    v_.outcome = Outcome::OutOfReach;
    decided = true;
  }
  measure_flight(s);
  std::set<int> fingers;
  bool hand_touch = false, table_touch = false;
  for (const auto& c : s.contacts) {
    if (c.link >= 0) hand_touch = true;
    if (c.finger >= 0) fingers.insert(c.finger);
    if (c.body == "table") table_touch = true;
  }
  if (!contact_ && hand_touch) {
    contact_ = true;
    v_.t_contact = s.t;
    p_contact_ = s.ball;
    t_judge_ = s.t + hold_time_;
    record_first_contact(s);
  }
  check_readiness(s, controller);
  if (fingers.size() >= 2) between_fingers_ = true;
  if (contact_) measure_contact(s, fingers);
  if (contact_ && judge_contact(s, fingers, table_touch)) decided = true;
  if (contact_) v_.held_time = s.t - v_.t_contact;
  last_ball_velocity_ = s.ball_velocity;
  last_q_ = s.q;
  last_arm_q_ = s.hand->arm_q();
  return decided;
}

void Referee::record_first_contact(const TrueState& s) {
  const WorldContact* first = nullptr;
  for (const auto& c : s.contacts)
    if (c.link >= 0 && (!first || c.normal_force > first->normal_force)) first = &c;
  v_.first_link = s.hand->links()[first->link].name;
  if (last_q_.size() == 0) return;  // contact at the first tick: no motion to difference
  // The touched point's velocity: where the link's last pose carried it, over the tick.
  HandModel before = *s.hand;
  before.set_arm_q(last_arm_q_);
  const Eigen::Isometry3d now = s.hand->link_poses(s.q)[first->link];
  const Eigen::Isometry3d then = before.link_poses(last_q_)[first->link];
  const Eigen::Vector3d point_velocity = (first->point - then * (now.inverse() * first->point)) / dt_;
  const Eigen::Vector3d relative = last_ball_velocity_ - point_velocity;
  v_.contact_speed = relative.norm();
  v_.contact_normal_speed = -relative.dot(first->normal);  // the normal points into the ball
}

void Referee::measure_contact(const TrueState& s, const std::set<int>& fingers) {
  double force = 0;
  for (const auto& c : s.contacts)
    if (c.link >= 0) force += c.normal_force;
  v_.peak_impact_force = std::isnan(v_.peak_impact_force) ? force : std::max(v_.peak_impact_force, force);
  held_ticks_ = fingers.count(0) > 0 && fingers.size() >= 2 ? held_ticks_ + 1 : 0;
  held_ = held_ || held_ticks_ >= kHeldTicks;
}

Outcome Referee::lost(Outcome otherwise) const { return held_ ? Outcome::Slipped : otherwise; }

void Referee::measure_arm(const TrueState& s) {
  for (Eigen::Index k = 0; k < s.arm_q.size(); ++k) {
    v_.arm_limit_excess =
        std::max({v_.arm_limit_excess, arm_limits_(k, 0) - s.arm_q(k), s.arm_q(k) - arm_limits_(k, 1)});
    v_.arm_speed_ratio = std::max(v_.arm_speed_ratio, std::abs(s.arm_qd(k)) / arm_speed_(k));
  }
  measure_arm_acceleration(s);
}

// The acceleration a stage really has, as an accelerometer low-passed at
// ~100 Hz would read it: the change of the simulated velocity over 10 ms.
void Referee::measure_arm_acceleration(const TrueState& s) {
  constexpr double window = 0.010;
  if (s.arm_qd.size() == 0) return;
  arm_qd_window_.emplace_back(s.t, s.arm_qd);
  while (s.t - arm_qd_window_.front().first > window + 1e-9) arm_qd_window_.pop_front();
  const double span = s.t - arm_qd_window_.front().first;
  if (span < window - 1e-9) return;
  const Eigen::VectorXd a = (s.arm_qd - arm_qd_window_.front().second) / span;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    if (arm_prismatic_[k]) v_.arm_peak_acceleration = std::max(v_.arm_peak_acceleration, std::abs(a(k)));
    v_.arm_acceleration_ratio = std::max(v_.arm_acceleration_ratio, std::abs(a(k)) / arm_acceleration_limit_(k));
  }
}

void Referee::measure_flight(const TrueState& s) {
  if (!(s.ball.x() <= x2_)) return;
  crossed_line2_ = true;
  if (std::isnan(v_.lateral_deviation)) {
    // Where the free flight would cross line 3 sideways, from line 2 (the
    // hand cannot have touched the ball yet there).
    const Eigen::Vector3d& v = s.ball_velocity;
    v_.lateral_deviation = v.x() < 0 ? s.ball.y() + v.y() * (s.ball.x() - x3_) / -v.x() : s.ball.y();
  }
}

// Was the hand ready when the ball arrived (first contact or line 3,
// whichever came first)? Ready: past line 2, every joint within 0.1 rad of
// the range between the pre-shape and theta_goal.
void Referee::check_readiness(const TrueState& s, const PhaseController& controller) {
  if (readiness_checked_ || !(contact_ || s.ball.x() <= x3_)) return;
  readiness_checked_ = true;
  late_on_arrival_ = controller.phase() < Phase::Catching;
  if (late_on_arrival_) return;
  const Eigen::VectorXd& a = controller.preshape();
  const int candidate = controller.events().candidate;
  if (candidate < 0 || candidate >= static_cast<int>(plan_.candidates.size()))
    throw std::logic_error("referee: the controller's candidate is not in the referee's plan");
  const Eigen::VectorXd& b = plan_.candidates[candidate].q_goal;
  for (Eigen::Index j = 0; j < s.q.size(); ++j)
    late_on_arrival_ |= s.q(j) < std::min(a(j), b(j)) - 0.1 || s.q(j) > std::max(a(j), b(j)) + 0.1;
}

// After the first contact: dropped, gone (bounced off or missed), or, at the
// judging time, held or not.
bool Referee::judge_contact(const TrueState& s, const std::set<int>& fingers, bool table_touch) {
  if (table_touch || s.ball.z() < p_contact_.z() - 0.1) {
    v_.outcome = lost(Outcome::Dropped);
    return true;
  }
  if ((s.ball - p_contact_).norm() > 0.1) {
    // A glancing touch of one finger is a miss.
    v_.outcome = lost(between_fingers_ ? Outcome::BouncedOff : Outcome::Missed);
    v_.detail = "first touched " + v_.first_link;
    return true;
  }
  if (!(s.t >= t_judge_)) return false;
  v_.fingers_holding.assign(fingers.begin(), fingers.end());
  v_.catch_point = s.ball;
  if (fingers.count(0) > 0 && fingers.size() >= 2) {
    v_.outcome = Outcome::Caught;
    const std::vector<FingerContact> fc = held_contacts(*s.hand, s.contacts);
    v_.held_points.resize(fc.size(), 3);
    v_.held_normals.resize(fc.size(), 3);
    for (std::size_t i = 0; i < fc.size(); ++i) {
      v_.held_points.row(i) = fc[i].point.transpose();
      v_.held_normals.row(i) = fc[i].normal.transpose();
    }
    v_.sigma_achieved = held_sigma(*s.hand, s.q, s.ball, fc);
    v_.epsilon_achieved = achieved_epsilon(v_.held_points, v_.held_normals, s.ball, friction_);
  } else {
    v_.outcome = lost(fingers.empty() ? Outcome::BouncedOff : Outcome::Dropped);
    v_.detail = "not held by two fingers with the thumb at t_contact + hold_time";
  }
  return true;
}

Outcome Referee::judge(const ControllerEvents& e) {
  if (e.out_of_reach) {
    v_.detail = "the predicted crossing is " + std::to_string(e.reach_error * 1000) +
                " mm from the nearest grasp within the arm's limits";
  } else if (v_.outcome != Outcome::Caught) {
    if (std::isnan(e.t_line2) && crossed_line2_) {
      v_.outcome = Outcome::LostTrack;
      v_.detail = std::isnan(e.z1) ? "no measurement at line 1" : "no measurement at line 2";
    } else if (contact_ && late_on_arrival_) {
      v_.outcome = Outcome::Late;
      v_.detail = "first contact before the pre-shape was formed";
    } else if ((!contact_ || !between_fingers_) && v_.outcome != Outcome::Dropped) {
      v_.outcome = Outcome::Missed;
    }
  }
  return v_.outcome;
}

}  // namespace ndacatch
