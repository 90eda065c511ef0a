#include "ndacatch/trial/observation_vector.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ndacatch {

int observation_size(int n_joints, int n_arm) { return kBallObservationSize + 2 * n_joints + 2 * n_arm; }

void write_observation(const BallObservation& b, const World& world, Eigen::Ref<Eigen::VectorXd> out) {
  const int n = world.hand().n_joints(), n_arm = world.hand().n_arm_joints();
  if (out.size() != observation_size(n, n_arm))
    throw std::invalid_argument("observation must have " + std::to_string(observation_size(n, n_arm)) +
                                " values, got " + std::to_string(out.size()));
  const bool found = b.found && b.position.allFinite();
  const bool predicted = b.prediction_valid && std::isfinite(b.t_cross) && b.yz_cross.allFinite() &&
                         std::isfinite(b.vx_cross);
  out(0) = b.t;
  out(1) = found ? 1.0 : 0.0;
  out.segment<3>(2) = found ? Eigen::Vector3d(b.position) : Eigen::Vector3d::Zero();
  out(5) = predicted ? 1.0 : 0.0;
  out(6) = predicted ? b.t_cross : 0.0;
  out.segment<2>(7) = predicted ? Eigen::Vector2d(b.yz_cross) : Eigen::Vector2d::Zero();
  out(9) = predicted ? b.vx_cross : 0.0;
  int k = kBallObservationSize;
  out.segment(k, n) = world.q();
  out.segment(k + n, n) = world.qd();
  if (n_arm > 0) {
    out.segment(k + 2 * n, n_arm) = world.arm_q();
    out.segment(k + 2 * n + n_arm, n_arm) = world.arm_qd();
  }
}

BallObservation read_ball_observation(const Eigen::Ref<const Eigen::VectorXd>& o) {
  if (o.size() < kBallObservationSize)
    throw std::invalid_argument("observation must have at least " + std::to_string(kBallObservationSize) +
                                " values, got " + std::to_string(o.size()));
  if (!o.head(kBallObservationSize).allFinite()) throw std::invalid_argument("observation is not finite");
  BallObservation b;
  b.t = o(0);
  b.found = o(1) > 0.5;
  if (b.found) b.position = o.segment<3>(2);
  b.prediction_valid = o(5) > 0.5;
  if (b.prediction_valid) {
    b.t_cross = o(6);
    b.yz_cross = o.segment<2>(7);
    b.vx_cross = o(9);
  }
  return b;
}

}  // namespace ndacatch
