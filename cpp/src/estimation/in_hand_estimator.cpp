#include "ndacatch/estimation/in_hand_estimator.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ndacatch/kinematics/hand_collision.hpp"

namespace ndacatch {
namespace {

// A direction of the centre counts as observed by the contacts when their
// normals span it with at least this weight (an eigenvalue of sum n n^T; a
// direction along one contact's normal has 1). Three contacts tilted by u
// from one plane see that plane's normal with 3 sin^2 u (0.2 at 15 deg), and
// a squeeze that presses each d into the ball moves the fit along it by
// d / sin u (1.2 mm for 0.3 mm at 15 deg; sqrt(2 r d) when u = 0): there,
// and along a pinch's free axes, the prediction is the better estimate and
// the fit leaves the centre where the twist put it.
constexpr double kObserved = 0.3;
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
  links_.clear();
  Eigen::Vector3d start = guess;
  if (!guess.allFinite()) {  // the mean of the touching fingers' tips, or of every tip
    std::vector<int> fingers;
    for (int l : touching_links) {
      const int f = hand_.links()[l].finger;
      if (f >= 0 && std::find(fingers.begin(), fingers.end(), f) == fingers.end()) fingers.push_back(f);
    }
    if (fingers.empty())
      for (int f = 0; f < hand_.n_fingers(); ++f) fingers.push_back(f);
    start.setZero();
    for (int f : fingers) start += hand_.fingertip_center(q, f);
    start /= static_cast<double>(fingers.size());
  }
  e_.position = start;
  fit(q, touching_links);
  return e_;
}

const InHandEstimate& InHandEstimator::update(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                              const std::vector<int>& touching_links, double dt) {
  hand_.check_q(q);
  hand_.check_q(qd, "qd");
  check_links(touching_links);
  if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("InHandEstimator::update: dt must be > 0 (s)");
  if (!e_.position.allFinite()) return reset(q, touching_links);  // never started
  if (!links_.empty()) {
    // The object twist nu = [v; w] whose rigid motion, v + w x (p - c), best
    // matches the velocities the joints give the last tick's contact points
    // (each on its own link: hard-finger contacts that stick, G^T nu = J qd).
    const auto T = hand_.link_poses(q);
    const int k = static_cast<int>(links_.size());
    Eigen::MatrixXd A(3 * k, 6);
    Eigen::VectorXd v(3 * k);
    for (int i = 0; i < k; ++i) {
      const Eigen::Vector3d& local = links_[i].local;
      const Eigen::Vector3d r = T[links_[i].link] * local - e_.position;
      Eigen::Matrix3d rx;
      rx << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
      A.block<3, 3>(3 * i, 0).setIdentity();
      A.block<3, 3>(3 * i, 3) = -rx;
      v.segment<3>(3 * i) = hand_.point_jacobian(q, links_[i].link, local) * qd;
    }
    const Eigen::Matrix<double, 6, 1> nu = A.completeOrthogonalDecomposition().solve(v);
    e_.position += dt * nu.head<3>();
    e_.rotation = turn(dt * nu.tail<3>()) * e_.rotation;
  }
  fit(q, touching_links);
  return e_;
}

void InHandEstimator::fit(const Eigen::VectorXd& q, const std::vector<int>& links) {
  const auto T = hand_.link_poses(q);
  Eigen::Vector3d c = e_.position;
  // Each touching link's nearest point to the centre, and the unit normal
  // from it to the centre (none for a link without a solid or on the centre).
  struct Touch {
    int link;
    Eigen::Vector3d point, normal;
    double distance;
  };
  const auto touches = [&](const Eigen::Vector3d& centre) {
    std::vector<Touch> out;
    for (int l : links) {
      const Eigen::Vector3d p = closest_point_on_link(hand_, T, l, centre);
      const double d = (centre - p).norm();
      if (p.allFinite() && d > 1e-12) out.push_back({l, p, (centre - p) / d, d});
    }
    return out;
  };
  std::vector<Touch> now = touches(c);
  for (int it = 0; it < kIterations && !now.empty(); ++it) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const Touch& t : now) {
      H += t.normal * t.normal.transpose();
      g += t.normal * (t.distance - radius_);
    }
    // Gauss-Newton within the observed directions only.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(H);
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const double lambda = eig.eigenvalues()(k);
      const Eigen::Vector3d u = eig.eigenvectors().col(k);
      if (lambda >= kObserved) step -= u * (u.dot(g) / lambda);
    }
    c += step;
    now = touches(c);
    if (step.norm() < kStep) break;
  }
  e_.position = c;
  double sq = 0;
  for (const Touch& t : now) sq += (t.distance - radius_) * (t.distance - radius_);
  e_.rms_residual = now.empty() ? NAN : std::sqrt(sq / static_cast<double>(now.size()));
  // The contacts: one per touching link (for the next tick's twist) and one
  // per finger, its links' averaged (for the controller).
  links_.clear();
  e_.contacts.clear();
  for (const Touch& t : now) links_.push_back({t.link, T[t.link].inverse() * t.point});
  for (int f = 0; f < hand_.n_fingers(); ++f) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    int k = 0;
    for (const Touch& t : now)
      if (hand_.links()[t.link].finger == f) p += t.point, n += t.normal, ++k;
    if (k == 0 || n.norm() < 1e-9) continue;
    e_.contacts.push_back({f, p / k, n.normalized(), ContactModel::HardFinger});
  }
}

}  // namespace ndacatch
