#include "ndacatch/kinematics/fingertip_ik.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ndacatch {
namespace {

// Levenberg-Marquardt from one start; returns the residual norm reached.
double solve_from(const HandModel& hand, const Finger& F, const Eigen::Vector3d& target,
                  Eigen::VectorXd& q, double tol) {
  const auto& joints = hand.joints();
  const int k = static_cast<int>(F.joints.size());
  double lambda = 1e-3;
  auto residual_at = [&](const Eigen::VectorXd& qq) {
    return (target - hand.fingertip_center(qq, &F - hand.fingers().data())).eval();
  };
  Eigen::Vector3d e = residual_at(q);
  for (int it = 0; it < 200 && e.norm() > tol; ++it) {
    const Eigen::Matrix3Xd Jfull = hand.point_jacobian(q, F.tip_link, F.tip_center);
    Eigen::Matrix3Xd Jf(3, k);
    for (int i = 0; i < k; ++i) Jf.col(i) = Jfull.col(F.joints[i]);
    const Eigen::MatrixXd A = Jf.transpose() * Jf + lambda * Eigen::MatrixXd::Identity(k, k);
    const Eigen::VectorXd step = A.ldlt().solve(Jf.transpose() * e);
    Eigen::VectorXd trial = q;
    for (int i = 0; i < k; ++i) {
      const auto& J = joints[F.joints[i]];
      trial(F.joints[i]) = std::clamp(q(F.joints[i]) + step(i), J.lower, J.upper);
    }
    const Eigen::Vector3d e_trial = residual_at(trial);
    if (e_trial.norm() < e.norm()) {
      // Stagnation at a joint limit or the workspace edge: stop early.
      const bool stalled = e.norm() - e_trial.norm() < 1e-9 * e.norm() && e_trial.norm() > 1e3 * tol;
      q = trial;
      e = e_trial;
      lambda = std::max(lambda * 0.1, 1e-12);
      if (stalled) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e6) break;  // stuck at a limit or at the edge of the workspace
    }
  }
  return e.norm();
}

}  // namespace

IkResult fingertip_ik(const HandModel& hand, int finger, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& normal, const Eigen::Ref<const Eigen::VectorXd>& q0,
                      double tol, int max_starts) {
  if (finger < 0 || finger >= hand.n_fingers())
    throw std::invalid_argument("finger index " + std::to_string(finger) + " out of range");
  hand.check_q(q0, "q0");
  if (!point.allFinite()) throw std::invalid_argument("contact_point contains NaN or infinite values");
  // Far targets overflow the solver's q to NaN; no hand reaches 1 km.
  if (point.norm() > 1e3) throw std::invalid_argument("contact_point is unreachable: more than 1 km away");
  if (!normal.allFinite()) throw std::invalid_argument("normal contains NaN or infinite values");
  if (!(normal.norm() > 1e-12)) throw std::invalid_argument("normal has zero length");
  if (!(tol > 0) || !std::isfinite(tol)) throw std::invalid_argument("tol must be positive");
  const Finger& F = hand.fingers()[finger];
  const Eigen::Vector3d target = point - F.tip_radius * normal.normalized();

  IkResult best;
  best.residual = INFINITY;
  // Starts: q0 (clamped into the limits), then spread fractions of each
  // joint's range (the last column repeats for fingers with more joints).
  static const double kStarts[][3] = {{.5, .5, .5},   {.5, .25, .75}, {.5, .75, .25},
                                      {.25, .5, .5},  {.75, .5, .5},  {.25, .75, .75},
                                      {.75, .25, .25}, {.1, .9, .9},   {.9, .1, .1}};
  const int k = static_cast<int>(F.joints.size());
  int n_starts = 1 + static_cast<int>(sizeof kStarts / sizeof kStarts[0]);
  if (max_starts > 0) n_starts = std::min(n_starts, max_starts);
  for (int s = 0; s < n_starts; ++s) {
    Eigen::VectorXd q = q0;
    for (int i = 0; i < k; ++i) {
      const auto& J = hand.joints()[F.joints[i]];
      q(F.joints[i]) = s == 0 ? std::clamp(q0(F.joints[i]), J.lower, J.upper)
                              : J.lower + kStarts[s - 1][std::min(i, 2)] * (J.upper - J.lower);
    }
    const double r = solve_from(hand, F, target, q, tol);
    if (r < best.residual) {
      best.residual = r;
      best.q = q;
    }
    if (r <= tol) break;
  }
  best.ok = best.residual <= tol;
  if (!best.ok) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "unreachable: finger '%s' gets its fingertip no closer than %.3g m to the target",
                  F.name.c_str(), best.residual);
    best.reason = buf;
  }
  return best;
}

}  // namespace ndacatch
