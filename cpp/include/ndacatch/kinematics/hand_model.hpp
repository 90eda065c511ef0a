// A multi-fingered hand (parsers/urdf.hpp reads it from URDF): fingers as chains from the
// palm to each fingertip, forward kinematics, point Jacobians, and the hand
// Jacobian in the contact frames of given contacts.
//
// The hand may sit on an arm (seed 001, section 4): the palm is the link where
// the fingers branch, and the movable joints between the URDF root and the
// palm (revolute or prismatic) are the arm's. q always means the finger
// joints; the arm's coordinates q_a are the model's state (set_arm_q), like
// the base pose, so every finger-level function works unchanged on an arm.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "ndacatch/grasp/contact.hpp"

namespace ndacatch {

// A collision primitive in its link's frame. Cylinders have their axis along
// the primitive's local z (URDF convention), centred on `origin`.
struct Primitive {
  enum class Kind { Sphere, Cylinder, Box } kind = Kind::Sphere;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  double radius = 0.0;                                // sphere, cylinder
  double length = 0.0;                                // cylinder
  Eigen::Vector3d size = Eigen::Vector3d::Zero();     // box (full extents)
};

struct HandLink {
  std::string name;
  int parent = -1;  // parent link index (-1: the root)
  int joint = -1;   // index into q of the joint to the parent (-1: fixed, root or arm)
  int arm_joint = -1;  // index into q_a of the arm joint to the parent (-1: none)
  int finger = -1;  // finger index (-1: the palm / root side)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // joint axis in the joint frame
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about com, in the link frame
  std::vector<Primitive> collisions;
};

struct HandJoint {
  std::string name;
  int link = -1;    // child link index
  int finger = -1;
  double lower = 0, upper = 0, velocity = 0, effort = 0;  // rad or m; rad/s or m/s; N m or N
  bool prismatic = false;  // a sliding joint (m, N) rather than a revolute one
};

struct Finger {
  std::string name;
  int tip_link = -1;
  std::vector<int> joints;          // indices into q, base to tip
  Eigen::Vector3d tip_center;       // fingertip sphere centre in the tip link frame
  double tip_radius = 0.0;
};

// One contact of a finger with the object: world point and inward normal.
struct FingerContact {
  int finger = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  ContactModel model = ContactModel::HardFinger;
};

// A hand's links and joints as a file describes them. Links: the root first,
// parents before children; a link's `joint` indexes `joints` (its movable
// joint to the parent, -1: fixed). `finger` and `arm_joint` are the model's
// to fill, as are the joints' `link` and `finger`.
struct HandDescription {
  std::string name;
  std::vector<HandLink> links;
  std::vector<HandJoint> joints;
};

class HandModel {
 public:
  // The fingers are the leaves (in order of name), each ending in a link
  // with a sphere collision (the fingertip); the palm is where they branch.
  // Throws std::invalid_argument for links out of order, no fingers, a
  // finger without a fingertip sphere or without a joint, fingers that share
  // a link.
  explicit HandModel(HandDescription description);

  const std::string& name() const { return name_; }
  int n_joints() const { return static_cast<int>(joints_.size()); }
  int n_fingers() const { return static_cast<int>(fingers_.size()); }
  const std::vector<HandLink>& links() const { return links_; }
  const std::vector<HandJoint>& joints() const { return joints_; }
  const std::vector<Finger>& fingers() const { return fingers_; }
  int link_index(const std::string& name) const;    // throws for unknown names
  int finger_index(const std::string& name) const;  // throws for unknown names
  Eigen::MatrixX2d joint_limits() const;             // n_joints x 2: lower, upper
  Eigen::VectorXd velocity_limits() const;
  Eigen::VectorXd effort_limits() const;
  double total_mass() const;
  int palm_link() const { return palm_; }

  // The arm (empty for a hand alone): joints root -> palm, and their coordinates.
  int n_arm_joints() const { return static_cast<int>(arm_joints_.size()); }
  const std::vector<HandJoint>& arm_joints() const { return arm_joints_; }
  Eigen::MatrixX2d arm_joint_limits() const;
  Eigen::VectorXd arm_velocity_limits() const;
  Eigen::VectorXd arm_effort_limits() const;
  void set_arm_q(const Eigen::Ref<const Eigen::VectorXd>& q_a);  // throws: size, NaN, outside the limits
  const Eigen::VectorXd& arm_q() const { return arm_q_; }

  // The hand's base pose in the world (default identity).
  void set_base(const Eigen::Isometry3d& base) { base_ = base; }
  const Eigen::Isometry3d& base() const { return base_; }

  // World pose of every link (index as links()). q must have n_joints finite values.
  std::vector<Eigen::Isometry3d> link_poses(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  Eigen::Isometry3d link_pose(const Eigen::Ref<const Eigen::VectorXd>& q, int link) const;

  // World position and world-frame Jacobians (3 x n_joints) of a point given
  // in a link's own frame.
  Eigen::Vector3d point_position(const Eigen::Ref<const Eigen::VectorXd>& q, int link,
                                 const Eigen::Vector3d& point) const;
  Eigen::Matrix3Xd point_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, int link,
                                  const Eigen::Vector3d& point) const;
  Eigen::Matrix3Xd angular_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, int link) const;

  // Fingertip sphere centre of a finger in the world.
  Eigen::Vector3d fingertip_center(const Eigen::Ref<const Eigen::VectorXd>& q, int finger) const;

  // The hand Jacobian J (l x n_joints) for the contacts: the rows of contact i
  // are R_i^T times the world velocity Jacobian of the finger point at the
  // contact (plus n_i^T times the angular Jacobian for a soft finger), so that
  // J qdot = v_s in the contact frames of grasp_matrix(). Contacts grouped by
  // finger make J the block diagonal of seed 001 eq. (2.6).
  Eigen::MatrixXd hand_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                const std::vector<FingerContact>& contacts) const;
  // J_a (l x n_arm_joints): the same contact rows for the arm's joint rates at
  // the current q_a (seed 001, section 4); [hand_jacobian arm_jacobian] is J_AHO.
  Eigen::MatrixXd arm_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const std::vector<FingerContact>& contacts) const;

  void check_q(const Eigen::Ref<const Eigen::VectorXd>& q, const char* name = "q") const;

 private:
  void place_link(const Eigen::Ref<const Eigen::VectorXd>& q, int l, std::vector<Eigen::Isometry3d>& T) const;
  std::vector<Eigen::Isometry3d> chain_poses(const Eigen::Ref<const Eigen::VectorXd>& q, int link) const;
  void add_finger(int tip, std::size_t palm_depth, const std::vector<HandJoint>& joints, std::vector<int>& remap);

  std::string name_;
  std::vector<HandLink> links_;  // parents before children
  std::vector<HandJoint> joints_;
  std::vector<Finger> fingers_;
  std::vector<std::vector<int>> chain_;  // per link: finger joint indices from the palm
  std::vector<HandJoint> arm_joints_;    // root to palm
  Eigen::VectorXd arm_q_;
  int palm_ = 0;
  Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
};

}  // namespace ndacatch
