// Joint actuators of the simulated hand: a rate-limited reference per joint
// (velocity and acceleration limits) that a position servo follows.
#pragma once

#include <Eigen/Core>

namespace ndacatch {

// Online time-optimal reference: each tick the reference velocity moves by at
// most a_max * dt toward sign(e) * min(v_max, sqrt(2 a_max |e|)), e the
// distance left to the target, so the reference arrives without overshoot
// (a trapezoidal profile for a step). Targets are clamped to [lower, upper].
class JointReference {
 public:
  JointReference() = default;
  JointReference(Eigen::VectorXd lower, Eigen::VectorXd upper, Eigen::VectorXd v_max, Eigen::VectorXd a_max);

  void reset(const Eigen::VectorXd& q);               // at rest at q
  void set_target(const Eigen::VectorXd& target);     // throws for NaN or wrong size
  void step(double dt);

  const Eigen::VectorXd& position() const { return q_; }
  const Eigen::VectorXd& velocity() const { return qd_; }
  const Eigen::VectorXd& target() const { return target_; }

 private:
  Eigen::VectorXd lower_, upper_, v_max_, a_max_;
  Eigen::VectorXd q_, qd_, target_;
};

}  // namespace ndacatch
