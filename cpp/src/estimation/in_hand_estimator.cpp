#include "ndacatch/estimation/in_hand_estimator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/kinematics/hand_collision.hpp"

namespace ndacatch {
namespace {

// The prior's weight against a contact's distance residual: small, so that
// three contacts decide the centre and the prior only fills the directions
// fewer contacts leave free (its pull is 1 % of a contact's).
constexpr double kPriorWeight = 0.1;
constexpr int kIterations = 8;
constexpr double kStep = 1e-10;  // m: converged

Eigen::Matrix3d turn(const Eigen::Vector3d& w) {
  const double a = w.norm();
  return a < 1e-15 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

}  // namespace

InHandEstimator::InHandEstimator(const HandModel& hand, double ball_radius) : hand_(hand), radius_(ball_radius) {
  if (!(ball_radius > 0) || !std::isfinite(ball_radius))
    throw std::invalid_argument("InHandEstimator: ball_radius must be a finite value > 0 (m)");
}

void InHandEstimator::check_links(const std::vector<int>& links) const {
  const int n = static_cast<int>(hand_.links().size());
  for (int l : links)
    if (l < 0 || l >= n)
      throw std::invalid_argument("InHandEstimator: touching link " + std::to_string(l) + " is not one of the hand's " +
                                  std::to_string(n) + " links");
}

const InHandEstimate& InHandEstimator::reset(const Eigen::VectorXd& q, const std::vector<int>& touching_links,
                                             const Eigen::Vector3d& guess) {
  hand_.check_q(q);
  check_links(touching_links);
  e_ = InHandEstimate{};
  Eigen::Vector3d start = guess;
  if (!guess.allFinite()) {
    start.setZero();
    int fingers = 0;
    std::vector<bool> seen(hand_.n_fingers(), false);
    for (int l : touching_links) {
      const int f = hand_.links()[l].finger;
      if (f < 0 || seen[f]) continue;
      seen[f] = true;
      start += hand_.fingertip_center(q, f);
      ++fingers;
    }
    if (fingers == 0) return e_;  // nothing touches and no guess: no estimate
    start /= fingers;
  }
  if (touching_links.empty()) {
    e_.position = start;
    return e_;
  }
  fit(q, touching_links, start);
  return e_;
}

const InHandEstimate& InHandEstimator::update(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                              const std::vector<int>& touching_links, double dt) {
  hand_.check_q(q);
  hand_.check_q(qd, "qd");
  check_links(touching_links);
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("InHandEstimator::update: dt must be > 0 (s)");
  if (!e_.position.allFinite()) return reset(q, touching_links);  // nothing yet to move
  Eigen::Vector3d prior = e_.position;
  if (!e_.contacts.empty()) {
    // The object twist that moves the last contacts as the joints move them.
    Eigen::MatrixXd P(e_.contacts.size(), 3), N(e_.contacts.size(), 3);
    std::vector<ContactModel> models;
    for (std::size_t i = 0; i < e_.contacts.size(); ++i) {
      P.row(i) = e_.contacts[i].point.transpose();
      N.row(i) = e_.contacts[i].normal.transpose();
      models.push_back(e_.contacts[i].model);
    }
    const Eigen::MatrixXd G = grasp_matrix(P, N, models, e_.position);
    const Eigen::VectorXd v = hand_.hand_jacobian(q, e_.contacts) * qd;
    const Eigen::VectorXd nu = G.transpose().completeOrthogonalDecomposition().solve(v);
    prior += dt * nu.head<3>();
    e_.rotation = turn(dt * nu.tail<3>()) * e_.rotation;
  }
  if (touching_links.empty()) {
    e_.contacts.clear();
    return e_;
  }
  fit(q, touching_links, prior);
  return e_;
}

void InHandEstimator::fit(const Eigen::VectorXd& q, const std::vector<int>& links, const Eigen::Vector3d& prior) {
  const auto T = hand_.link_poses(q);
  Eigen::Vector3d c = prior;
  const double w2 = kPriorWeight * kPriorWeight;
  double sq = 0;
  int used = 0;
  for (int it = 0; it < kIterations; ++it) {
    Eigen::Matrix3d H = w2 * Eigen::Matrix3d::Identity();
    Eigen::Vector3d g = w2 * (c - prior);
    sq = 0, used = 0;
    for (int l : links) {
      const Eigen::Vector3d p = closest_point_on_link(hand_, T, l, c);
      const Eigen::Vector3d d = c - p;
      const double dist = d.norm();
      if (!p.allFinite() || dist < 1e-12) continue;  // a link without a solid, or the centre on it
      const Eigen::Vector3d n = d / dist;
      const double r = dist - radius_;
      H += n * n.transpose();
      g += n * r;
      sq += r * r;
      ++used;
    }
    const Eigen::Vector3d step = -H.ldlt().solve(g);
    c += step;
    if (step.norm() < kStep) break;
  }
  e_.position = c;
  e_.rms_residual = used ? std::sqrt(sq / used) : NAN;
  // The contacts, one per finger, at the fitted centre.
  e_.contacts.clear();
  for (int f = 0; f < hand_.n_fingers(); ++f) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    int k = 0;
    for (int l : links) {
      if (hand_.links()[l].finger != f) continue;
      const Eigen::Vector3d x = closest_point_on_link(hand_, T, l, c);
      if (!x.allFinite() || (c - x).norm() < 1e-12) continue;
      p += x;
      n += (c - x).normalized();
      ++k;
    }
    if (k == 0 || n.norm() < 1e-9) continue;
    e_.contacts.push_back({f, p / k, n.normalized(), ContactModel::HardFinger});
  }
}

}  // namespace ndacatch
