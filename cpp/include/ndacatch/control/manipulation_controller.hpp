// The manipulation controller of the phase after a catch (issue 17), built on
// seed 001's quantities: the object twist nu becomes joint rates through G and
// J (eqs. 2.2, 2.4, 3.4: qdot = J^+ G^T nu), and the squeeze is an internal
// force from N(G) that the joints can exert (N(G) minus N(G) ∩ N(J^T), the
// controllable internal forces of section 3), mapped to joint torques
// mu = J^T lambda (eq. 2.3) and, since the world's joints take position targets,
// to a target offset along mu that the drives turn into torque within their
// motor limits (sim/motor.hpp).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "ndacatch/control/manipulation_task.hpp"
#include "ndacatch/grasp/grasp_properties.hpp"
#include "ndacatch/kinematics/hand_model.hpp"

namespace ndacatch {

// qdot = J^+ G^T nu: the least-squares joint rates that give the contacts the
// velocities of the object twist nu = [v; w] (G: n_v x l, J: l x n_q).
Eigen::VectorXd joint_rates_for_twist(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                      const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& nu);

// The part of lambda (stacked contact forces) that is a controllable internal
// force: its projection onto N(G), less its component in N(G) ∩ N(J^T)
// (internal forces no joint torque produces). G lambda = 0 for the result.
Eigen::VectorXd controllable_internal_force(const Eigen::Ref<const Eigen::MatrixXd>& G,
                                            const Eigen::Ref<const Eigen::MatrixXd>& J,
                                            const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                            double rtol = kDefaultRtol);

// A unit inward push at every hard-finger contact (1 N along each contact
// frame's x axis, the inward normal): the squeeze the internal force is drawn from.
Eigen::VectorXd normal_squeeze(int contacts);

struct ObjectPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

// The rotation vector of R (axis times angle, |angle| <= pi), and its inverse.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R);
Eigen::Matrix3d rotation_from_vector(const Eigen::Vector3d& w);
// [position error; rotation-vector error] of `pose` from `target` (target - pose).
Eigen::Matrix<double, 6, 1> pose_error(const ObjectPose& target, const ObjectPose& pose);

// Joint limits the reference respects: per joint speed (rad/s) and acceleration (rad/s^2).
struct JointRateLimits {
  Eigen::VectorXd speed, acceleration;
};

// One motion at a time: a straight path from the reference pose where the
// motion starts to its goal, timed as a trapezoid at speed_fraction of the
// fastest speed and acceleration the joints allow through J^+ G^T (the
// fastest feasible motion of this grasp), with pose feedback on top, and the
// squeeze kept throughout. The hand must outlive the controller.
class ManipulationController {
 public:
  ManipulationController(const HandModel& hand, const ManipulationSettings& settings, JointRateLimits limits);

  // Start holding: the joint reference at the measured q, the object's reference at `pose`.
  void hold(const Eigen::VectorXd& q, const ObjectPose& pose, double t);
  // The object's reference restarts at `pose` (the ball where the handover left it).
  void rebase(const ObjectPose& pose);
  // A motion from the present reference goal; returns its planned duration (s).
  double start(const ObjectMotion& motion, const std::vector<FingerContact>& contacts, const Eigen::VectorXd& q,
               double t);
  // This tick's joint targets, from the measured pose, joints and contacts (dt: the tick),
  // with `stiffness` the servo's per joint (N m/rad).
  const Eigen::VectorXd& update(double t, double dt, const ObjectPose& pose, const Eigen::VectorXd& q,
                                const std::vector<FingerContact>& contacts, const Eigen::VectorXd& stiffness);

  ObjectPose reference(double t) const;  // the commanded pose at t
  const ObjectPose& goal() const { return goal_; }

 private:
  double path(double t, double* rate) const;  // s in [0, 1] along the motion, and ds/dt
  const HandModel& hand_;
  ManipulationSettings settings_;
  JointRateLimits limits_;
  ObjectPose start_, goal_;
  Eigen::Matrix<double, 6, 1> displacement_ = Eigen::Matrix<double, 6, 1>::Zero();
  double t0_ = 0.0, s_rate_ = 0.0, s_accel_ = 0.0, duration_ = 0.0;
  Eigen::VectorXd q_ref_, targets_;
};

}  // namespace ndacatch
