#include "ndacatch/sim/actuator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ndacatch {

JointReference::JointReference(Eigen::VectorXd lower, Eigen::VectorXd upper, Eigen::VectorXd v_max,
                               Eigen::VectorXd a_max)
    : lower_(std::move(lower)), upper_(std::move(upper)), v_max_(std::move(v_max)), a_max_(std::move(a_max)) {
  const auto n = lower_.size();
  if (upper_.size() != n || v_max_.size() != n || a_max_.size() != n)
    throw std::invalid_argument("JointReference: limits of different sizes");
  if ((v_max_.array() <= 0).any() || (a_max_.array() <= 0).any())
    throw std::invalid_argument("JointReference: velocity and acceleration limits must be positive");
  reset(((lower_ + upper_) / 2).eval());
}

void JointReference::reset(const Eigen::VectorXd& q) {
  if (q.size() != lower_.size() || !q.allFinite())
    throw std::invalid_argument("joint positions must be " + std::to_string(lower_.size()) + " finite values");
  q_ = q.cwiseMax(lower_).cwiseMin(upper_);
  qd_ = Eigen::VectorXd::Zero(q.size());
  target_ = q_;
}

void JointReference::set_target(const Eigen::VectorXd& target) {
  if (target.size() != lower_.size())
    throw std::invalid_argument("joint targets must have " + std::to_string(lower_.size()) + " values, got " +
                                std::to_string(target.size()));
  if (!target.allFinite()) throw std::invalid_argument("joint targets contain NaN or infinite values");
  target_ = target.cwiseMax(lower_).cwiseMin(upper_);
}

namespace {
// The strict reference's velocity for the next tick: the largest w within
// a_max dt of v (and within v_max) from which a full-deceleration profile,
// integrated as the reference is (trapezoidal), still stops exactly on the
// target. Braking from w at a per tick covers D(w) = h ((n - 1/2) w - a h
// n (n - 1) / 2) for w in ((n - 1) a h, n a h], so this tick's step plus
// D(w) equals the distance e left where w = (G + a h n (n - 1) / 2) / n,
// G = e / h - v / 2, n the smallest with a h n (n + 1) / 2 >= G. Where no
// such w is reachable (the target moved inside the braking distance) it
// brakes at a and comes back: it never passes a target it can stop on.
double strict_velocity(double e, double v, double a, double v_max, double h) {
  const double s = e > 0 || (e == 0 && v < 0) ? 1.0 : -1.0;  // toward the target
  const double E = s * e, u = s * v, ah = a * h;
  // Reachable this tick: within a h of u, and within v_max where that is (above it: back by a h).
  const double lo = std::min(std::max(u - ah, -v_max), u + ah), hi = std::max(std::min(u + ah, v_max), u - ah);
  double G = E / h - 0.5 * u;  // what is left for the braking, in velocity units
  if (G < 0 && G > -1e-9 * ah) G = 0;  // on the profile, to rounding
  if (G < 0) return s * lo;            // it cannot stop on the target: brake, pass, come back
  double n = std::max(1.0, std::ceil(0.5 * (std::sqrt(1.0 + 8.0 * G / ah) - 1.0)));
  while (n > 1 && ah * 0.5 * (n - 1) * n >= G) n -= 1;  // the square root's rounding
  while (ah * 0.5 * n * (n + 1) < G) n += 1;
  const double w = (G + ah * 0.5 * n * (n - 1)) / n;
  return s * std::clamp(w, lo, hi);
}
}  // namespace

void JointReference::step(double dt) {
  if (!(dt > 0)) throw std::invalid_argument("JointReference::step: dt must be > 0");
  for (Eigen::Index i = 0; i < q_.size(); ++i) {
    const double e = target_(i) - q_(i), a = a_max_(i);
    if (strict_) {
      const double v_new = strict_velocity(e, qd_(i), a, v_max_(i), dt);
      const double q_new = q_(i) + 0.5 * (qd_(i) + v_new) * dt;
      // On the target to rounding (the profile's last step): rest there.
      const bool arrived = std::abs(v_new) <= 1e-9 * a * dt && std::abs(target_(i) - q_new) <= 1e-9 * a * dt * dt;
      q_(i) = arrived ? target_(i) : q_new;
      qd_(i) = arrived ? 0.0 : v_new;
      continue;
    }
    // Fastest velocity that can still stop at the target within the acceleration limit.
    const double v_stop = std::sqrt(2.0 * a * std::abs(e));
    const double v_des = std::copysign(std::min(v_max_(i), v_stop), e);
    const double dv = std::clamp(v_des - qd_(i), -a * dt, a * dt);
    const double v_new = qd_(i) + dv;
    double q_new = q_(i) + 0.5 * (qd_(i) + v_new) * dt;
    // Land exactly on the target instead of dithering around it.
    const bool passes = (e > 0 && q_new >= target_(i)) || (e < 0 && q_new <= target_(i)) || e == 0;
    if (passes) {
      q_new = target_(i);
      qd_(i) = 0.0;
    } else {
      qd_(i) = v_new;
    }
    q_(i) = q_new;
  }
}

InputShaper::InputShaper(double mode_hz, double damping, double dt) {
  if (!(mode_hz > 0) || !(damping >= 0 && damping < 1) || !(dt > 0))
    throw std::invalid_argument("InputShaper: needs mode_hz > 0, 0 <= damping < 1, dt > 0");
  const double root = std::sqrt(1.0 - damping * damping);
  const double K = std::exp(-damping * M_PI / root);
  a1_ = 1.0 / (1.0 + K);
  a2_ = K / (1.0 + K);
  // A delay between whole ticks n and n + 1 splits the second impulse
  // between them: the ZV shaper's frequency kept exact on the 1 ms grid.
  const double ticks = 0.5 / (mode_hz * root) / dt;
  const int n = std::max(1, static_cast<int>(std::floor(ticks)));
  late_ = std::clamp(ticks - n, 0.0, 1.0);
  delay_ = late_ > 0 ? n + 1 : n;
}

void InputShaper::reset(const Eigen::VectorXd& q) {
  past_.assign(delay_, {q, Eigen::VectorXd::Zero(q.size())});
  last_qd_ = Eigen::VectorXd::Zero(q.size());
}

std::pair<Eigen::VectorXd, Eigen::VectorXd> InputShaper::shape(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  if (delay_ == 0) return {q, qd};
  past_.emplace_back(q, qd);
  auto [q_old, qd_old] = past_.front();  // delay_ ticks ago
  past_.pop_front();
  if (late_ > 0) {  // between delay_ - 1 (now the front) and delay_ ticks ago
    q_old = late_ * q_old + (1.0 - late_) * past_.front().first;
    qd_old = late_ * qd_old + (1.0 - late_) * past_.front().second;
  }
  last_qd_ = a1_ * qd + a2_ * qd_old;
  return {a1_ * q + a2_ * q_old, last_qd_};
}

}  // namespace ndacatch
