// The held ball's pose and contacts as the hand itself senses them after a
// catch, for the manipulation controller: from the joint encoders, from which
// links touch the ball (binary contact sensing per link, as a tactile skin or
// a joint-torque threshold gives it) and from the ball's nominal radius;
// never from the simulator's ball.
//
// Each tick the estimate is first moved by the object twist the measured
// joint rates give through sticking hard-finger contacts, nu = (G^T)^+ J qdot
// (seed 001, eqs. 2.2 and 2.4: G^T nu = J qdot, one contact per touching
// link, each with its own link's Jacobian); that integrates the rotation,
// which drifts by whatever the ball rolls or slips, as a real hand's estimate
// does. Then the centre is fitted one ball radius from the solid of every
// touching link (Gauss-Newton on the distance residuals) in the directions
// the contacts' normals observe; in the others (across the plane of three
// contacts near one great circle, along a pinch's axis) it stays where the
// twist put it.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "ndacatch/kinematics/hand_model.hpp"

namespace ndacatch {

struct InHandEstimate {
  Eigen::Vector3d position = Eigen::Vector3d::Constant(NAN);  // the ball's centre (m, world)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();     // its turn since reset()
  // One per touching finger (ascending), in the form of the referee's
  // held_contacts (which reads the simulator's): the point on the finger's solid nearest the
  // centre and the inward normal (from that point to the centre), averaged
  // over the finger's touching links.
  std::vector<FingerContact> contacts;
  double rms_residual = NAN;  // m: RMS of (distance - radius) over the touching links after the fit
};

class InHandEstimator {
 public:
  // The hand must outlive the estimator; ball_radius > 0 (m).
  InHandEstimator(const HandModel& hand, double ball_radius);

  // Starts an estimate from `guess`, the caller's belief of the centre (the
  // planned grasp's, say): the fit moves it where the contacts observe it and
  // leaves it where they do not. A NaN guess: the mean of the touching
  // fingers' fingertip centres (of every finger's, if none touches). The
  // rotation starts at identity. Throws std::invalid_argument for a bad q or link.
  const InHandEstimate& reset(const Eigen::VectorXd& q, const std::vector<int>& touching_links,
                              const Eigen::Vector3d& guess = Eigen::Vector3d::Constant(NAN));
  // One tick (dt s): the twist of the last tick's contacts at the measured
  // joint rates qd moves the estimate, then the fit corrects its position.
  // Without a touching link there is no fit (the estimate stays where the
  // twist left it) and no contact to move it by on the next tick.
  const InHandEstimate& update(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               const std::vector<int>& touching_links, double dt);
  const InHandEstimate& estimate() const { return e_; }

 private:
  void fit(const Eigen::VectorXd& q, const std::vector<int>& links);
  void check_links(const std::vector<int>& links) const;
  struct LinkContact {
    int link;
    Eigen::Vector3d local;  // the contact point in its link's frame, at the last fit
  };
  const HandModel& hand_;
  double radius_;
  InHandEstimate e_;
  std::vector<LinkContact> links_;  // one per touching link: what the next tick's twist moves
};

}  // namespace ndacatch
