// Joint actuators of the simulated hand: a rate-limited reference per joint
// (velocity and acceleration limits) that a position servo follows, and the
// input shaper a stage's drive puts after it to leave its structural mode at rest.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <utility>

namespace ndacatch {

// Online time-optimal reference: a trapezoidal profile for a step, within
// v_max and a_max, toward the target (clamped to [lower, upper]). Lenient
// (the default): the velocity moves by at most a_max * dt toward sign(e) *
// min(v_max, sqrt(2 a_max |e|)), e the distance left, and lands on a target
// it would pass. Strict (set_strict): planned on the tick grid, below.
class JointReference {
 public:
  JointReference() = default;
  JointReference(Eigen::VectorXd lower, Eigen::VectorXd upper, Eigen::VectorXd v_max, Eigen::VectorXd a_max);

  // Strict: the velocity never changes by more than a_max dt in a tick, and
  // the profile is planned on the tick grid so that it stops exactly on the
  // target (a target moved inside its braking distance it passes and comes
  // back to). The lenient default's landing breaks the acceleration limit
  // whenever the target moves toward the reference (a stage chasing a noisy
  // prediction then shakes at half the tick rate).
  void set_strict(bool strict) { strict_ = strict; }

  void reset(const Eigen::VectorXd& q);               // at rest at q
  void set_target(const Eigen::VectorXd& target);     // throws for NaN or wrong size
  void step(double dt);

  const Eigen::VectorXd& position() const { return q_; }
  const Eigen::VectorXd& velocity() const { return qd_; }
  const Eigen::VectorXd& target() const { return target_; }

 private:
  Eigen::VectorXd lower_, upper_, v_max_, a_max_;
  Eigen::VectorXd q_, qd_, target_;
  bool strict_ = false;
};

// Zero-vibration (ZV) input shaper (Singer and Seering 1990): the reference
// convolved with two impulses, A1 = 1 / (1 + K) now and A2 = K / (1 + K) half
// a damped period later, K = exp(-zeta pi / sqrt(1 - zeta^2)), so that a mode
// of that frequency and damping is left without residual vibration. A convex
// combination of the reference: its velocity and acceleration stay within the
// reference's limits. A delay between ticks is split between the two ticks
// around it (linear interpolation of the delayed reference).
class InputShaper {
 public:
  InputShaper() = default;  // passes the reference through
  InputShaper(double mode_hz, double damping, double dt);

  void reset(const Eigen::VectorXd& q);  // at rest at q
  // The shaped position and velocity for this tick's reference.
  std::pair<Eigen::VectorXd, Eigen::VectorXd> shape(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  int delay_ticks() const { return delay_; }
  const Eigen::VectorXd& last_velocity() const { return last_qd_; }  // the last shaped velocity

 private:
  int delay_ = 0;      // ticks of reference kept (the interpolated delay rounded up)
  double late_ = 0.0;  // the delay's fraction of a tick beyond delay_ - 1 (0: exactly delay_)
  double a1_ = 1.0, a2_ = 0.0;
  Eigen::VectorXd last_qd_;
  std::deque<std::pair<Eigen::VectorXd, Eigen::VectorXd>> past_;  // the last delay_ references, oldest first
};

}  // namespace ndacatch
