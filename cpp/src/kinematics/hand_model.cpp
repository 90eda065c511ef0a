#include "ndacatch/kinematics/hand_model.hpp"

#include <algorithm>
#include <stdexcept>

#include "ndacatch/grasp/jacobian.hpp"

namespace ndacatch {
namespace {

// The finger name of a tip link: its name without a trailing "_tip".
std::string finger_name_of(const std::string& tip) {
  const std::string suffix = "_tip";
  if (tip.size() > suffix.size() && tip.compare(tip.size() - suffix.size(), suffix.size(), suffix) == 0)
    return tip.substr(0, tip.size() - suffix.size());
  return tip;
}

// The contact rows of `contacts` (seed 001's l), after checking them.
int checked_rows(const std::vector<FingerContact>& contacts, int n_fingers) {
  int l = 0;
  for (const auto& c : contacts) {
    if (c.finger < 0 || c.finger >= n_fingers)
      throw std::invalid_argument("contact finger index " + std::to_string(c.finger) + " out of range");
    if (!c.point.allFinite() || !c.normal.allFinite())
      throw std::invalid_argument("contact point or normal contains NaN or infinite values");
    l += contact_rows(c.model);
  }
  return l;
}

// A movable joint's limits as the servos and the planner rely on them.
void check_joint(const HandJoint& J, const HandLink& L) {
  const std::string name = "hand description: joint '" + J.name + "'";
  if (!(std::isfinite(J.lower) && std::isfinite(J.upper) && J.lower < J.upper))
    throw std::invalid_argument(name + " needs finite limits with lower < upper");
  if (!(std::isfinite(J.velocity) && J.velocity > 0 && std::isfinite(J.effort) && J.effort > 0))
    throw std::invalid_argument(name + " needs positive, finite velocity and effort limits");
  if (!(L.axis.allFinite() && std::abs(L.axis.norm() - 1.0) < 1e-9))
    throw std::invalid_argument(name + ": the axis of link '" + L.name + "' must be a unit vector");
}

// The links have their root first and parents before children; each movable
// joint belongs to exactly one link and has sound limits and a unit axis.
void check_description(const std::vector<HandLink>& links, const std::vector<HandJoint>& joints) {
  if (links.empty()) throw std::invalid_argument("hand description has no links");
  const int n_joints = static_cast<int>(joints.size());
  std::vector<int> owner(n_joints, -1);
  for (int l = 0; l < static_cast<int>(links.size()); ++l) {
    const HandLink& L = links[l];
    if (l == 0 ? L.parent != -1 : (L.parent < 0 || L.parent >= l))
      throw std::invalid_argument("hand description: link '" + L.name + "' must come after its parent, the root first");
    if (L.joint < -1 || L.joint >= n_joints || (L.joint >= 0 && owner[L.joint] >= 0))
      throw std::invalid_argument("hand description: link '" + L.name + "' has an invalid joint index");
    if (L.joint >= 0) owner[L.joint] = l;
  }
  for (int j = 0; j < n_joints; ++j) {
    if (owner[j] < 0) throw std::invalid_argument("hand description: joint '" + joints[j].name + "' belongs to no link");
    check_joint(joints[j], links[owner[j]]);
  }
}

// The fingertips: every leaf but the root, in order of name.
std::vector<int> leaves_by_name(const std::vector<HandLink>& links) {
  std::vector<bool> has_child(links.size(), false);
  for (const HandLink& L : links)
    if (L.parent >= 0) has_child[L.parent] = true;
  std::vector<int> leaves;
  for (int i = 1; i < static_cast<int>(links.size()); ++i)
    if (!has_child[i]) leaves.push_back(i);
  std::sort(leaves.begin(), leaves.end(), [&](int a, int b) { return links[a].name < links[b].name; });
  return leaves;
}

std::vector<int> root_path(const std::vector<HandLink>& links, int l) {  // root ... l
  std::vector<int> path;
  for (; l >= 0; l = links[l].parent) path.push_back(l);
  std::reverse(path.begin(), path.end());
  return path;
}

// Root ... palm, the palm being where the fingers branch (their deepest
// common link); a single finger hangs from the root.
std::vector<int> arm_path_of(const std::vector<HandLink>& links, const std::vector<int>& leaves) {
  if (leaves.size() < 2) return {0};
  std::vector<int> arm_path = root_path(links, leaves[0]);
  for (int leaf : leaves) {
    const std::vector<int> p = root_path(links, leaf);
    std::size_t k = 0;
    while (k < arm_path.size() && k < p.size() && arm_path[k] == p[k]) ++k;
    arm_path.resize(k);
  }
  return arm_path;
}

}  // namespace

HandModel::HandModel(HandDescription description)
    : name_(std::move(description.name)), links_(std::move(description.links)) {
  check_description(links_, description.joints);
  for (HandLink& L : links_) L.finger = L.arm_joint = -1;
  const std::vector<int> leaves = leaves_by_name(links_);
  if (leaves.empty()) throw std::invalid_argument("URDF hand has no fingers (no links beyond the root)");
  const std::vector<int> arm_path = arm_path_of(links_, leaves);
  palm_ = arm_path.back();
  for (int l : arm_path) {  // everything root -> palm is the arm
    HandLink& L = links_[l];
    if (L.joint < 0) continue;
    HandJoint J = description.joints[L.joint];
    J.link = l;
    L.arm_joint = static_cast<int>(arm_joints_.size());
    L.joint = -1;
    arm_joints_.push_back(J);
  }
  std::vector<int> remap(description.joints.size(), -1);
  for (int f = 0; f < static_cast<int>(leaves.size()); ++f)
    add_finger(leaves[f], arm_path.size(), description.joints, remap);
  for (auto& L : links_)
    if (L.joint >= 0) L.joint = remap[L.joint];
  arm_q_ = Eigen::VectorXd::Zero(n_arm_joints());
  for (int k = 0; k < n_arm_joints(); ++k)  // home: 0, or the nearest limit
    arm_q_(k) = std::clamp(0.0, arm_joints_[k].lower, arm_joints_[k].upper);
  chain_.resize(links_.size());  // per link, the joints between it and the root (for Jacobians)
  for (int l = 1; l < static_cast<int>(links_.size()); ++l) {
    chain_[l] = chain_[links_[l].parent];
    if (links_[l].joint >= 0) chain_[l].push_back(links_[l].joint);
  }
}

// The finger ending in `tip`: its links from the palm (exclusive) to the
// tip, its joints appended to joints_ in that order (remap: description
// joint index -> index into q).
void HandModel::add_finger(int tip, std::size_t palm_depth, const std::vector<HandJoint>& joints,
                           std::vector<int>& remap) {
  const int f = n_fingers();
  Finger F;
  F.tip_link = tip;
  F.name = finger_name_of(links_[tip].name);
  const auto& collisions = links_[tip].collisions;
  const auto sphere = std::find_if(collisions.begin(), collisions.end(),
                                   [](const Primitive& p) { return p.kind == Primitive::Kind::Sphere; });
  if (sphere == collisions.end())
    throw std::invalid_argument("URDF finger ending in link '" + links_[tip].name +
                                "' has no fingertip: its last link needs a sphere collision");
  F.tip_center = sphere->origin.translation();
  F.tip_radius = sphere->radius;
  const std::vector<int> full = root_path(links_, tip);
  for (std::size_t k = palm_depth; k < full.size(); ++k) {
    HandLink& L = links_[full[k]];
    if (L.finger >= 0)
      throw std::invalid_argument("URDF fingers '" + fingers_[L.finger].name + "' and '" + F.name + "' share link '" +
                                  L.name + "': fingers must branch at the palm");
    L.finger = f;
    if (L.joint < 0) continue;
    HandJoint J = joints[L.joint];
    remap[L.joint] = n_joints();
    J.link = full[k];
    J.finger = f;
    F.joints.push_back(n_joints());
    joints_.push_back(J);
  }
  if (F.joints.empty()) throw std::invalid_argument("URDF finger '" + F.name + "' has no revolute joint");
  fingers_.push_back(F);
}


int HandModel::link_index(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(links_.size()); ++i)
    if (links_[i].name == name) return i;
  throw std::invalid_argument("unknown link '" + name + "'");
}

int HandModel::finger_index(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(fingers_.size()); ++i)
    if (fingers_[i].name == name) return i;
  throw std::invalid_argument("unknown finger '" + name + "'");
}



double HandModel::total_mass() const {
  double m = 0;
  for (const auto& L : links_) m += L.mass;
  return m;
}

namespace {
Eigen::MatrixX2d limits_of(const std::vector<HandJoint>& joints) {
  Eigen::MatrixX2d L(joints.size(), 2);
  for (std::size_t i = 0; i < joints.size(); ++i) L.row(i) << joints[i].lower, joints[i].upper;
  return L;
}

Eigen::VectorXd field_of(const std::vector<HandJoint>& joints, double HandJoint::*field) {
  Eigen::VectorXd v(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) v(i) = joints[i].*field;
  return v;
}
}  // namespace

Eigen::VectorXd HandModel::velocity_limits() const { return field_of(joints_, &HandJoint::velocity); }
Eigen::VectorXd HandModel::effort_limits() const { return field_of(joints_, &HandJoint::effort); }
Eigen::MatrixX2d HandModel::arm_joint_limits() const { return limits_of(arm_joints_); }
Eigen::VectorXd HandModel::arm_velocity_limits() const { return field_of(arm_joints_, &HandJoint::velocity); }
Eigen::VectorXd HandModel::arm_effort_limits() const { return field_of(arm_joints_, &HandJoint::effort); }

Eigen::MatrixX2d HandModel::joint_limits() const { return limits_of(joints_); }

void HandModel::set_arm_q(const Eigen::Ref<const Eigen::VectorXd>& q_a) {
  if (q_a.size() != n_arm_joints())
    throw std::invalid_argument("q_a must have " + std::to_string(n_arm_joints()) + " arm joint values, got " +
                                std::to_string(q_a.size()));
  if (!q_a.allFinite()) throw std::invalid_argument("q_a contains NaN or infinite values");
  for (int k = 0; k < n_arm_joints(); ++k)
    if (q_a(k) < arm_joints_[k].lower - 1e-9 || q_a(k) > arm_joints_[k].upper + 1e-9)
      throw std::invalid_argument("q_a: arm joint '" + arm_joints_[k].name + "' = " + std::to_string(q_a(k)) +
                                  " is outside its limits [" + std::to_string(arm_joints_[k].lower) + ", " +
                                  std::to_string(arm_joints_[k].upper) + "]");
  arm_q_ = q_a;
}

void HandModel::check_q(const Eigen::Ref<const Eigen::VectorXd>& q, const char* name) const {
  if (q.size() != n_joints())
    throw std::invalid_argument(std::string(name) + " must have " + std::to_string(n_joints()) +
                                " joint values, got " + std::to_string(q.size()));
  if (!q.allFinite()) throw std::invalid_argument(std::string(name) + " contains NaN or infinite values");
}

// T[l] from its parent's pose (already in T) and its joint's value.
void HandModel::place_link(const Eigen::Ref<const Eigen::VectorXd>& q, int l, std::vector<Eigen::Isometry3d>& T) const {
  const HandLink& L = links_[l];
  T[l] = T[L.parent] * L.origin;
  const HandJoint* J = L.joint >= 0 ? &joints_[L.joint] : L.arm_joint >= 0 ? &arm_joints_[L.arm_joint] : nullptr;
  if (J) {
    const double a = L.joint >= 0 ? q(L.joint) : arm_q_(L.arm_joint);
    if (J->prismatic) T[l].translation() += T[l].linear() * (a * L.axis);
    else T[l].linear() = T[l].linear() * Eigen::AngleAxisd(a, L.axis).toRotationMatrix();
  }
}

std::vector<Eigen::Isometry3d> HandModel::link_poses(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  check_q(q);
  std::vector<Eigen::Isometry3d> T(links_.size());
  T[0] = base_;
  for (int l = 1; l < static_cast<int>(links_.size()); ++l) place_link(q, l, T);
  return T;
}

// The poses of `link` and its ancestors (the same products as link_poses;
// the other entries are left unset): what one point's kinematics needs.
std::vector<Eigen::Isometry3d> HandModel::chain_poses(const Eigen::Ref<const Eigen::VectorXd>& q, int link) const {
  if (link < 0 || link >= static_cast<int>(links_.size())) throw std::invalid_argument("link index out of range");
  check_q(q);
  std::vector<Eigen::Isometry3d> T(links_.size());
  T[0] = base_;
  std::vector<int> path;
  for (int l = link; l > 0; l = links_[l].parent) path.push_back(l);
  for (auto it = path.rbegin(); it != path.rend(); ++it) place_link(q, *it, T);
  return T;
}

Eigen::Isometry3d HandModel::link_pose(const Eigen::Ref<const Eigen::VectorXd>& q, int link) const {
  return chain_poses(q, link)[link];
}

Eigen::Vector3d HandModel::point_position(const Eigen::Ref<const Eigen::VectorXd>& q, int link,
                                          const Eigen::Vector3d& point) const {
  return link_pose(q, link) * point;
}

Eigen::Matrix3Xd HandModel::point_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, int link,
                                           const Eigen::Vector3d& point) const {
  const auto T = chain_poses(q, link);
  const Eigen::Vector3d p = T[link] * point;
  Eigen::Matrix3Xd Jp = Eigen::Matrix3Xd::Zero(3, n_joints());
  for (int j : chain_[link]) {
    const int l = joints_[j].link;
    const Eigen::Vector3d z = T[l].linear() * links_[l].axis;
    Jp.col(j) = joints_[j].prismatic ? z : Eigen::Vector3d(z.cross(p - T[l].translation()));
  }
  return Jp;
}

Eigen::Matrix3Xd HandModel::angular_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, int link) const {
  const auto T = link_poses(q);
  Eigen::Matrix3Xd Jw = Eigen::Matrix3Xd::Zero(3, n_joints());
  for (int j : chain_.at(link))
    if (!joints_[j].prismatic) Jw.col(j) = T[joints_[j].link].linear() * links_[joints_[j].link].axis;
  return Jw;
}

Eigen::Vector3d HandModel::fingertip_center(const Eigen::Ref<const Eigen::VectorXd>& q, int finger) const {
  const Finger& F = fingers_.at(finger);
  return point_position(q, F.tip_link, F.tip_center);
}

Eigen::MatrixXd HandModel::hand_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const std::vector<FingerContact>& contacts) const {
  const auto T = link_poses(q);
  const int l = checked_rows(contacts, n_fingers());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(l, n_joints());
  int row = 0;
  for (const auto& c : contacts) {
    const Eigen::Matrix3d R = contact_frame(c.normal);
    const int rows = contact_rows(c.model);
    const int tip = fingers_[c.finger].tip_link;
    for (int j : chain_[tip]) {
      const int jl = joints_[j].link;
      const Eigen::Vector3d z = T[jl].linear() * links_[jl].axis;
      const bool slide = joints_[j].prismatic;
      const Eigen::Vector3d v = slide ? z : Eigen::Vector3d(z.cross(c.point - T[jl].translation()));  // finger point at the contact
      const Eigen::Vector3d local = R.transpose() * v;
      J.block(row, j, std::min(rows, 3), 1) = local.head(std::min(rows, 3));
      if (rows == 4) J(row + 3, j) = slide ? 0.0 : R.col(0).dot(z);
    }
    row += rows;
  }
  return J;
}

Eigen::MatrixXd HandModel::arm_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q,
                                        const std::vector<FingerContact>& contacts) const {
  const int l = checked_rows(contacts, n_fingers());
  const auto T = link_poses(q);
  Eigen::MatrixXd J(l, n_arm_joints());
  Eigen::Matrix3Xd Jp(3, n_arm_joints()), Jw(3, n_arm_joints());
  int row = 0;
  for (const auto& c : contacts) {
    // The contact point moves with the palm: a rigid-body motion per arm joint.
    for (int k = 0; k < n_arm_joints(); ++k) {
      const int l = arm_joints_[k].link;
      const Eigen::Vector3d z = T[l].linear() * links_[l].axis;
      if (arm_joints_[k].prismatic) {
        Jp.col(k) = z;
        Jw.col(k).setZero();
      } else {
        Jp.col(k) = z.cross(c.point - T[l].translation());
        Jw.col(k) = z;
      }
    }
    const int rows = contact_rows(c.model);
    J.middleRows(row, rows) = contact_jacobian(contact_frame(c.normal), Jp, Jw, rows);
    row += rows;
  }
  return J;
}

}  // namespace ndacatch
