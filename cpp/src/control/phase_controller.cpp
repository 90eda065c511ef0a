#include "ndacatch/control/phase_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ndacatch {

const char* to_string(Phase phase) {
  switch (phase) {
    case Phase::Standby: return "standby";
    case Phase::Preshape: return "preshape";
    case Phase::Catching: return "catching";
    case Phase::Holding: return "holding";
  }
  return "unknown";
}

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr std::size_t kVelocityWindow = 12;  // measurements in the velocity fit (12 ms at 1 kHz)
}  // namespace

PhaseController::PhaseController(const CatchPlan& plan, const HandModel& hand, const ControlSettings& settings,
                                 Mode mode)
    : plan_(plan), hand_(hand), s_(settings), mode_(mode) {
  bool any = false;  // paper mode picks only on the y_c row
  for (const auto& c : plan.candidates) any |= c.feasible && (predictive() || c.y_c == plan.options.y_c);
  if (!any)
    throw std::invalid_argument(predictive() ? "the plan has no feasible catching candidate"
                                            : "the plan has no feasible catching candidate on the y_c row");
  if (plan.q_standby.size() != hand.n_joints()) throw std::invalid_argument("the plan does not fit the hand");
  arm_home_ = hand.arm_q();
  if (with_arm()) {
    // The stages: prismatic arm joints whose axis is world y or z at home.
    HandModel home = hand;
    home.set_arm_q(Eigen::VectorXd::Zero(hand.n_arm_joints()).cwiseMax(hand.arm_joint_limits().col(0))
                       .cwiseMin(hand.arm_joint_limits().col(1)));
    const auto T = home.link_poses(plan.q_standby);
    for (int k = 0; k < hand.n_arm_joints(); ++k) {
      const HandJoint& J = hand.arm_joints()[k];
      if (!J.prismatic) continue;
      const Eigen::Vector3d a = T[J.link].linear() * hand.links()[J.link].axis;
      if (std::abs(std::abs(a.y()) - 1) < 1e-9 && arm_y_ < 0) arm_y_ = k, arm_sign_(0) = a.y() > 0 ? 1 : -1;
      if (std::abs(std::abs(a.z()) - 1) < 1e-9 && arm_z_ < 0) arm_z_ = k, arm_sign_(1) = a.z() > 0 ? 1 : -1;
    }
    if (arm_y_ < 0 || arm_z_ < 0)
      throw std::invalid_argument("arm mode needs an arm with prismatic joints along world y and z");
    double best = -1;
    for (int i = 0; i < static_cast<int>(plan.candidates.size()); ++i) {
      const CatchCandidate& c = plan.candidates[i];
      if (c.feasible && c.y_c == plan.options.y_c && c.sigma > best) best = c.sigma, aho_candidate_ = i;
    }
    if (aho_candidate_ < 0) throw std::invalid_argument("arm mode: the plan has no feasible candidate on the y_c row");
  }
  reset();
}

void PhaseController::reset() {
  phase_ = Phase::Standby;
  events_ = ControllerEvents{};
  targets_ = plan_.q_standby;
  preshape_ = plan_.q_standby;
  arm_targets_ = arm_home_;
  recent_.clear();
  t_ = NAN;
}

Eigen::Vector2d PhaseController::place_arm(const Eigen::Vector2d& predicted) {
  const Eigen::Vector2d yz = predicted - Eigen::Vector2d(s_.arm_aim_offset_y, s_.arm_aim_offset_z);
  const CatchCandidate& c = plan_.candidates[aho_candidate_];
  const Eigen::MatrixX2d L = hand_.arm_joint_limits();
  const int k[2] = {arm_y_, arm_z_};
  const double want[2] = {yz.x() - c.y_c, yz.y() - c.z_c};
  Eigen::Vector2d rel = yz;
  for (int i = 0; i < 2; ++i) {
    // Arm coordinates are displacements from home along the stage's axis.
    // Software limits 2 mm inside the URDF's (hard) ones, as on a real stage:
    // a ball's impact at full travel must not push the stage past its stop.
    const double soft = 0.002;
    const double q = std::clamp(arm_home_(k[i]) + arm_sign_(i) * want[i], L(k[i], 0) + soft, L(k[i], 1) - soft);
    arm_targets_(k[i]) = q;
    rel(i) -= arm_sign_(i) * (q - arm_home_(k[i]));
  }
  return rel;
}

int PhaseController::nearest_candidate(double y, double z) const {
  int best = -1;
  double d_best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(plan_.candidates.size()); ++i) {
    const CatchCandidate& c = plan_.candidates[i];
    if (!c.feasible || (!predictive() && c.y_c != plan_.options.y_c)) continue;
    const double d = std::hypot(c.y_c - y, c.z_c - z);  // beyond the range: the nearest edge candidate
    if (d < d_best) {
      d_best = d;
      best = i;
    }
  }
  return best;
}

int PhaseController::chosen_candidate(const Eigen::Vector2d& yz, const Eigen::Vector2d& sigma_yz) const {
  const int nearest = nearest_candidate(yz.x(), yz.y());
  if (!(s_.grasp_margin > 0) || !sigma_yz.allFinite()) return nearest;
  const CatchCandidate& n = plan_.candidates[nearest];
  // Within the predicted spread (an ellipse of grasp_margin sigmas), and at
  // least the nearest candidate's distance, so there is always a choice.
  const Eigen::Vector2d axes = (s_.grasp_margin * sigma_yz).cwiseMax(1e-6);
  const auto spread = [&](const CatchCandidate& c) {
    return Eigen::Vector2d((c.y_c - yz.x()) / axes.x(), (c.z_c - yz.y()) / axes.y()).norm();
  };
  const double bound = std::max(1.0, spread(n));
  int best = nearest;
  for (int i = 0; i < static_cast<int>(plan_.candidates.size()); ++i) {
    const CatchCandidate& c = plan_.candidates[i];
    if (c.feasible && spread(c) <= bound && c.sigma > plan_.candidates[best].sigma) best = i;
  }
  return best;
}

// Paper mode stays the seed's strategy: the levers are the predictive modes'.
bool PhaseController::soft_catch() const {
  return (with_arm() || (predictive() && s_.catch_impedance_in_predictive)) && s_.catch_bandwidth_hz > 0;
}

std::pair<double, double> PhaseController::finger_impedance() const {
  if (!soft_catch() || !(t_ >= events_.t_close + s_.catch_impedance_delay)) return {0.0, 0.0};
  return {s_.catch_bandwidth_hz, s_.catch_damping_ratio};
}

bool PhaseController::reads_observations() const {
  switch (phase_) {
    case Phase::Standby:
    case Phase::Preshape: return true;
    case Phase::Catching: return predictive() && (std::isnan(events_.t_close) || s_.replan_while_closing);
    case Phase::Holding: return false;
  }
  return true;
}

Eigen::VectorXd PhaseController::opened(const Eigen::VectorXd& q, double rad) const {
  Eigen::VectorXd out = q;
  for (const auto& F : hand_.fingers())
    for (std::size_t k = 1; k < F.joints.size(); ++k) out(F.joints[k]) -= rad;  // positive closes
  const Eigen::MatrixX2d L = hand_.joint_limits();
  return out.cwiseMax(L.col(0)).cwiseMin(L.col(1));
}

double PhaseController::close_lead() const {
  const double spread = std::isfinite(events_.sigma_arrival) ? s_.close_sigma * events_.sigma_arrival : 0.0;
  return s_.close_lead + spread;
}

double PhaseController::velocity_x() const {
  // Least-squares slope of x(t) over the recent measurements.
  const double n = static_cast<double>(recent_.size());
  if (n < 2) return NAN;
  double st = 0, sx = 0, stt = 0, stx = 0;
  for (const auto& m : recent_) {
    st += m.t;
    sx += m.position.x();
    stt += m.t * m.t;
    stx += m.t * m.position.x();
  }
  const double den = n * stt - st * st;
  return den > 0 ? (n * stx - st * sx) / den : NAN;
}

void PhaseController::retarget(int candidate) {
  events_.candidate = candidate;
  preshape_ = opened(plan_.candidates[candidate].q_goal, s_.preshape_open_deg * kDeg);
  targets_ = preshape_;
}

bool PhaseController::predicted_past(const BallObservation& m, double line) const {
  if (!m.prediction_valid || !std::isfinite(m.vx_cross) || m.vx_cross >= 0) return false;
  return m.t >= m.t_cross - (line - plan_.x3) / -m.vx_cross;
}

void PhaseController::aim(const BallObservation& m) {
  if (!m.prediction_valid || !std::isfinite(m.t_cross) || !m.yz_cross.allFinite()) return;
  events_.y_pred = m.yz_cross.x();
  events_.z_pred = m.yz_cross.y();
  const Eigen::Vector2d yz = with_arm() ? place_arm(m.yz_cross) : Eigen::Vector2d(m.yz_cross);
  const int c = chosen_candidate(yz, m.sigma_yz);
  const CatchCandidate& cc = plan_.candidates[c];
  events_.reach_error = std::hypot(cc.y_c - yz.x(), cc.z_c - yz.y());
  if (c != events_.candidate) {
    if (std::isnan(events_.t_close)) retarget(c);
    else {  // re-planned while closing: straight to the new grasp
      events_.candidate = c;
      targets_ = plan_.candidates[c].q_goal;
    }
  }
  if (phase_ == Phase::Catching) {
    events_.t_arrival = m.t_cross;
    if (std::isfinite(m.sigma_t)) events_.sigma_arrival = m.sigma_t;
  }
}

const Eigen::VectorXd& PhaseController::update(const BallObservation& m) {
  t_ = m.t;
  if (m.found) {
    if (!m.position.allFinite()) throw std::invalid_argument("measurement position is not finite");
    recent_.push_back(m);
    if (recent_.size() > kVelocityWindow) recent_.pop_front();
  }
  const double vx = velocity_x();
  const bool approaching = std::isfinite(vx) && vx < 0;
  const double x = m.position.x(), z = m.position.z();
  switch (phase_) {
    case Phase::Standby:
      // The arm needs the whole flight after the bounce: it follows the
      // prediction from the first one, before the fingers pre-shape.
      if (with_arm() && m.prediction_valid && m.yz_cross.allFinite()) place_arm(m.yz_cross);
      // Predictive: also without a measurement when the prediction says the
      // ball crossed line 1 (far off the plane it may be outside a camera).
      if ((m.found && approaching && x <= s_.x1) || (predictive() && predicted_past(m, s_.x1))) {
        events_.t_line1 = m.t;
        events_.z1 = m.found ? z : m.yz_cross.y();
        retarget(nearest_candidate(plan_.options.y_c, events_.z1));
        events_.candidate_line1 = events_.candidate;
        phase_ = Phase::Preshape;
        if (predictive()) aim(m);
      }
      break;
    case Phase::Preshape:
      if (predictive()) aim(m);
      if ((m.found && x <= s_.x2) || (predictive() && predicted_past(m, s_.x2))) {
        events_.t_line2 = m.t;
        events_.z2 = m.found ? z : NAN;
        if (!predictive()) retarget(nearest_candidate(plan_.options.y_c, z));
        events_.vx_line2 = vx;
        events_.t_arrival = approaching ? m.t + (x - plan_.x3) / -vx : m.t;
        phase_ = Phase::Catching;
        if (predictive()) aim(m);
        if (with_arm() && std::isfinite(events_.reach_error) && events_.reach_error > s_.reach_tolerance) {
          events_.out_of_reach = true;  // decided before the catch: the hand stays open
          phase_ = Phase::Holding;
        }
      }
      break;
    case Phase::Catching:
      if (predictive() && (std::isnan(events_.t_close) || s_.replan_while_closing)) aim(m);
      if (std::isnan(events_.t_close) && m.t >= events_.t_arrival - close_lead()) {
        events_.t_close = m.t;
        targets_ = plan_.candidates[events_.candidate].q_goal;
      }
      if (m.t >= events_.t_arrival + s_.squeeze_delay) {
        events_.t_squeeze = m.t;
        const bool gentle = soft_catch() && s_.catch_squeeze_deg > 0;
        targets_ = opened(plan_.candidates[events_.candidate].q_goal,
                          -(gentle ? s_.catch_squeeze_deg : s_.squeeze_deg) * kDeg);
        phase_ = Phase::Holding;
      }
      break;
    case Phase::Holding:
      break;
  }
  return targets_;
}

}  // namespace ndacatch
