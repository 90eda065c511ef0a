// The commanded object motions of the manipulation phase after a catch
// (issue 17): small translations and rotations of the held ball, alone or in
// sequence, each within a time budget, and the settings of a scenario's
// [manipulation] section.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace ndacatch {

// One commanded displacement of the object from where it is when the motion
// starts: a translation (m, world frame) and a rotation vector (rad, world
// frame, about the object's centre).
struct ObjectMotion {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
};

// A task: its name as written ("+x", "-rz", "+x +rz -z") and its motions, run
// one after another within one time budget.
struct ManipulationTask {
  std::string name;
  std::vector<ObjectMotion> steps;
};

struct ManipulationSettings {
  // Each task is one or more steps separated by spaces; a step is a sign and an
  // axis: "+x" / "-y" / "+z" translate by `translation`, "+rx" ... "-rz" rotate
  // by `rotation_deg`. The default covers the set: +-5 mm along x, y, z,
  // +-10 deg about x, y, z (in pairs, so the ball ends where it began), and a sequence.
  std::vector<std::string> tasks = {"+x", "-x", "+y", "-y", "+z", "-z", "+rx", "-rx",
                                    "+ry", "-ry", "+rz", "-rz", "+x +rz -z"};
  double translation = 0.005;   // m per translation step (issue 17)
  double rotation_deg = 10.0;   // per rotation step (issue 17)
  double budget = 0.3;          // s per task (issue 17's default)
  double tolerance = 0.001;     // m: reached (issue 17: 1 mm)
  double tolerance_deg = 1.0;   // reached (issue 17: 1 deg)
  // The reference runs at this share of the fastest speed and acceleration the
  // joints allow for the grasp (the drives' velocity limits and the servo's
  // acceleration limits through qdot = J^+ G^T nu): margin for the feedback.
  double speed_fraction = 0.5;
  double feedback_hz = 5.0;     // bandwidth of the object-pose feedback
  // Squeeze: the controllable internal force nearest an inward push of
  // grip_force at every contact. Its joint torques mu = J^T lambda become
  // target offsets mu / k through the servo's stiffness k, each at most
  // squeeze_deg (the catch's own squeeze: control.squeeze_deg); the drives
  // bound the torque within their motor limits. The loads it must carry: the
  // 0.49 N weight of the 50 g ball over friction 1.0 across two contacts, and
  // ~1.5 N to accelerate it through 5 mm in 25 ms: 3 N holds them twice over;
  // 5 N did best of 3, 5 and 10 N on seeds 1 and 4 (docs/manipulation.md).
  double grip_force = 5.0;
  double squeeze_deg = 10.0;
  // s held still before the first task, while the targets pass from the catch's
  // squeeze to this one; the object's reference starts where the ball is then.
  double settle = 0.05;
  // The grasps a campaign catches with, trial i using grasps[i % n]:
  // "planned" (seed 000's optimised offsets), "primary" (the primary grasp,
  // offsets 0), "poorest" (the offsets that minimise sigma within the bounds).
  std::vector<std::string> grasps = {"planned"};
  // A campaign's trial i runs only task tasks[(i / n_grasps) % n_tasks] from a
  // fresh catch (every grasp set meets every task, and no task starts from
  // another's end); off: every task in turn after one catch.
  bool one_task_per_trial = false;
  // What the controller knows of the held ball: "kinematic", the hand's own
  // estimate from its joint encoders and per-link contact sensing
  // (estimation/in_hand_estimator.hpp); "true", the simulator's ball pose and
  // Bullet's contacts (an upper bound: no sensing error at all).
  std::string sensing = "kinematic";
};

// Throws std::invalid_argument naming the key ("manipulation.budget: ...").
void validate(const ManipulationSettings& s);

// Parses a task written as in ManipulationSettings::tasks; throws
// std::invalid_argument naming the task and the step it could not read.
ManipulationTask parse_task(const std::string& spec, double translation, double rotation_rad);
std::vector<ManipulationTask> parse_tasks(const ManipulationSettings& s);

}  // namespace ndacatch
