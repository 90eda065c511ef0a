#include "ndacatch/control/manipulation_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/grasp/subspace.hpp"

namespace ndacatch {
namespace {

Eigen::MatrixXd pinv(const Eigen::Ref<const Eigen::MatrixXd>& A) {
  return A.completeOrthogonalDecomposition().pseudoInverse();
}

// The grasp matrix and hand Jacobian of the contacts now, G about the object's centre.
void grasp_now(const HandModel& hand, const Eigen::VectorXd& q, const std::vector<FingerContact>& contacts,
               const Eigen::Vector3d& center, Eigen::MatrixXd& G, Eigen::MatrixXd& J) {
  Eigen::MatrixXd P(contacts.size(), 3), N(contacts.size(), 3);
  std::vector<ContactModel> models;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    P.row(i) = contacts[i].point.transpose();
    N.row(i) = contacts[i].normal.transpose();
    models.push_back(contacts[i].model);
  }
  G = grasp_matrix(P, N, models, center);
  J = hand.hand_jacobian(q, contacts);
}

// Time of a rest-to-rest trapezoid over a unit path with peak rate v and acceleration a.
double trapezoid_duration(double v, double a) {
  return v * v >= a ? 2.0 * std::sqrt(1.0 / a) : 1.0 / v + v / a;
}

}  // namespace

Eigen::VectorXd joint_rates_for_twist(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                      const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& nu) {
  if (G.cols() != J.rows()) throw std::invalid_argument("joint_rates_for_twist: G has " + std::to_string(G.cols()) +
                                                        " columns but J has " + std::to_string(J.rows()) + " rows");
  if (nu.size() != G.rows()) throw std::invalid_argument("joint_rates_for_twist: nu must have " +
                                                         std::to_string(G.rows()) + " entries (the rows of G)");
  return pinv(J) * (G.transpose() * nu);
}

Eigen::VectorXd controllable_internal_force(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                            const Eigen::Ref<const Eigen::MatrixXd>& J,
                                            const Eigen::Ref<const Eigen::VectorXd>& lambda, double rtol) {
  if (G.cols() != J.rows() || lambda.size() != G.cols())
    throw std::invalid_argument("controllable_internal_force: G, J and lambda disagree on the contact rows");
  const Eigen::MatrixXd B = subspaces(G, rtol).null;  // N(G)
  if (B.cols() == 0) return Eigen::VectorXd::Zero(lambda.size());
  // alpha in N(J^T B) gives the uncontrollable internal forces B alpha; keep
  // the coefficients' part in the row space of J^T B.
  const Eigen::MatrixXd JB = J.transpose() * B;
  const Eigen::MatrixXd U = subspaces(JB, rtol).null;
  Eigen::VectorXd alpha = B.transpose() * lambda;
  if (U.cols() > 0) alpha -= U * (U.transpose() * alpha);
  return B * alpha;
}

Eigen::VectorXd normal_squeeze(int contacts) {
  if (contacts < 0) throw std::invalid_argument("normal_squeeze: contacts must be >= 0");
  Eigen::VectorXd lambda = Eigen::VectorXd::Zero(3 * contacts);
  for (int i = 0; i < contacts; ++i) lambda(3 * i) = 1.0;
  return lambda;
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d& w) {
  const double a = w.norm();
  return a < 1e-15 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

Eigen::Matrix<double, 6, 1> pose_error(const ObjectPose& target, const ObjectPose& pose) {
  Eigen::Matrix<double, 6, 1> e;
  e << target.position - pose.position, rotation_vector(target.rotation * pose.rotation.transpose());
  return e;
}

ManipulationController::ManipulationController(const HandModel& hand, const ManipulationSettings& settings,
                                               JointRateLimits limits)
    : hand_(hand), settings_(settings), limits_(std::move(limits)) {
  validate(settings_);
  if (limits_.speed.size() != hand.n_joints() || limits_.acceleration.size() != hand.n_joints())
    throw std::invalid_argument("ManipulationController: limits need one speed and acceleration per joint");
  if (!(limits_.speed.array() > 0).all() || !(limits_.acceleration.array() > 0).all())
    throw std::invalid_argument("ManipulationController: joint speed and acceleration limits must be > 0");
}

void ManipulationController::hold(const Eigen::VectorXd& q, const ObjectPose& pose, double t) {
  hand_.check_q(q);
  q_ref_ = q;
  targets_ = q;
  start_ = goal_ = pose;
  displacement_.setZero();
  t0_ = t;
  duration_ = 0.0;
}

void ManipulationController::rebase(const ObjectPose& pose) {
  start_ = goal_ = pose;
  displacement_.setZero();
  duration_ = 0.0;
}

double ManipulationController::start(const ObjectMotion& motion, const std::vector<FingerContact>& contacts,
                                     const Eigen::VectorXd& q, double t) {
  if (q_ref_.size() == 0) throw std::logic_error("ManipulationController::start before hold");
  start_ = goal_;
  goal_.position = start_.position + motion.translation;
  goal_.rotation = rotation_from_vector(motion.rotation) * start_.rotation;
  displacement_ << motion.translation, motion.rotation;
  t0_ = t;
  // The joint motion the whole displacement needs; its largest share of each
  // joint's limits sets the path's rate and acceleration.
  double v = INFINITY, a = INFINITY;
  if (!contacts.empty()) {
    Eigen::MatrixXd G, J;
    grasp_now(hand_, q, contacts, start_.position, G, J);
    const Eigen::VectorXd u = joint_rates_for_twist(G, J, displacement_).cwiseAbs();
    for (Eigen::Index j = 0; j < u.size(); ++j)
      if (u(j) > 1e-12) {
        v = std::min(v, limits_.speed(j) / u(j));
        a = std::min(a, limits_.acceleration(j) / u(j));
      }
  }
  if (!std::isfinite(v) || !std::isfinite(a)) {  // no contacts or no joint motion: use the whole budget
    s_rate_ = 2.0 / settings_.budget;
    s_accel_ = 4.0 / (settings_.budget * settings_.budget);
  } else {
    s_rate_ = settings_.speed_fraction * v;
    s_accel_ = settings_.speed_fraction * a;
  }
  duration_ = trapezoid_duration(s_rate_, s_accel_);
  return duration_;
}

double ManipulationController::path(double t, double* rate) const {
  const double tau = t - t0_;
  *rate = 0.0;
  if (duration_ <= 0 || tau >= duration_) return duration_ <= 0 ? 0.0 : 1.0;
  if (tau <= 0) return 0.0;
  const double v = std::min(s_rate_, std::sqrt(s_accel_));  // the peak rate the trapezoid reaches
  const double ta = v / s_accel_;                          // its ramp time
  if (tau < ta) {
    *rate = s_accel_ * tau;
    return 0.5 * s_accel_ * tau * tau;
  }
  if (tau > duration_ - ta) {
    const double r = duration_ - tau;
    *rate = s_accel_ * r;
    return 1.0 - 0.5 * s_accel_ * r * r;
  }
  *rate = v;
  return 0.5 * v * ta + v * (tau - ta);
}

ObjectPose ManipulationController::reference(double t) const {
  double rate = 0;
  const double s = path(t, &rate);
  ObjectPose p;
  p.position = start_.position + s * displacement_.head<3>();
  p.rotation = rotation_from_vector(s * displacement_.tail<3>()) * start_.rotation;
  return p;
}

const Eigen::VectorXd& ManipulationController::update(double t, double dt, const ObjectPose& pose,
                                                      const Eigen::VectorXd& q,
                                                      const std::vector<FingerContact>& contacts,
                                                      const Eigen::VectorXd& stiffness) {
  if (q_ref_.size() == 0) throw std::logic_error("ManipulationController::update before hold");
  if (stiffness.size() != q.size() || !(stiffness.array() > 0).all())
    throw std::invalid_argument("ManipulationController::update: stiffness needs one positive value per joint");
  if (contacts.empty()) return targets_;  // nothing held: keep the last targets
  double rate = 0;
  path(t, &rate);
  const Eigen::Matrix<double, 6, 1> nu =
      rate * displacement_ + 2.0 * M_PI * settings_.feedback_hz * pose_error(reference(t), pose);
  Eigen::MatrixXd G, J;
  grasp_now(hand_, q, contacts, pose.position, G, J);
  q_ref_ += dt * joint_rates_for_twist(G, J, nu);
  // The reference stays near the joints: a direction the hand cannot move the
  // ball in (a finger against its stop) must not wind it up.
  constexpr double kLead = 0.1;  // rad
  const Eigen::MatrixX2d L = hand_.joint_limits();
  q_ref_ = q_ref_.cwiseMax((q.array() - kLead).matrix()).cwiseMin((q.array() + kLead).matrix());
  q_ref_ = q_ref_.cwiseMax(L.col(0)).cwiseMin(L.col(1));
  // The squeeze: the controllable internal force nearest an inward push at
  // every contact, its joint torques, and the offsets the servo turns into them.
  const Eigen::VectorXd lambda =
      settings_.grip_force * controllable_internal_force(G, J, normal_squeeze(static_cast<int>(contacts.size())));
  const Eigen::VectorXd tau = J.transpose() * lambda;
  const double cap = settings_.squeeze_deg * M_PI / 180.0;
  const Eigen::VectorXd offset = tau.cwiseQuotient(stiffness).cwiseMax(-cap).cwiseMin(cap);
  targets_ = (q_ref_ + offset).cwiseMax(L.col(0)).cwiseMin(L.col(1));
  return targets_;
}

}  // namespace ndacatch
