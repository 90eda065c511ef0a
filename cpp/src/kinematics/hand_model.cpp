#include "ndacatch/kinematics/hand_model.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "ndacatch/grasp/jacobian.hpp"

namespace ndacatch {
namespace {

// urdfdom reports why a parse failed only through console_bridge; collect
// those messages so the exception can name the problem.
class CollectErrors : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) text_ += (text_.empty() ? "" : "; ") + text;
  }
  std::string text_;
};

// TinyXML (under urdfdom) parses elements recursively: a few hundred
// thousand nested tags overflow the stack. A URDF nests about six deep, so
// deeper input is rejected before it reaches the parser, as is any DOCTYPE
// (entity declarations: URDF has no use for them, and they are the stuff of
// "billion laughs" documents).
constexpr int kMaxXmlDepth = 100;

void check_xml_shape(const std::string& xml) {
  int depth = 0;
  const auto skip_to = [&](std::size_t from, const char* end) {
    const std::size_t e = xml.find(end, from);
    return e == std::string::npos ? xml.size() : e + std::char_traits<char>::length(end);
  };
  for (std::size_t i = xml.find('<'); i < xml.size(); i = xml.find('<', i)) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skip_to(i + 4, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skip_to(i + 9, "]]>");
    } else if (xml.compare(i, 2, "<?") == 0) {
      i = skip_to(i + 2, "?>");
    } else if (xml.compare(i, 2, "<!") == 0) {
      throw std::invalid_argument("malformed URDF: DOCTYPE and entity declarations are not supported");
    } else if (xml.compare(i, 2, "</") == 0) {
      --depth;
      i = skip_to(i + 2, ">");
    } else {
      // An opening tag: find its end outside quoted attribute values.
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < xml.size(); ++j) {
        const char c = xml[j];
        if (quote) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          break;
        }
      }
      if (j >= xml.size()) return;  // unterminated: the parser reports it
      if (xml[j - 1] != '/' && ++depth > kMaxXmlDepth)
        throw std::invalid_argument("malformed URDF: elements nested more than " + std::to_string(kMaxXmlDepth) +
                                    " deep");
      i = j + 1;
    }
  }
}

urdf::ModelInterfaceSharedPtr parse_reporting_errors(const std::string& xml) {
  check_xml_shape(xml);
  static std::mutex mutex;  // console_bridge's handler is process-wide
  std::lock_guard<std::mutex> lock(mutex);
  CollectErrors errors;
  console_bridge::useOutputHandler(&errors);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    errors.text_ += e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model)
    throw std::invalid_argument("malformed URDF: " +
                                (errors.text_.empty() ? std::string("urdfdom could not parse it") : errors.text_));
  // urdfdom logs some errors and carries on with a default in place of the
  // bad value (a mass of "abc" became 0): an error is an error.
  if (!errors.text_.empty()) throw std::invalid_argument("malformed URDF: " + errors.text_);
  return model;
}

// Lengths beyond this are not a hand (and, squared in the kinematics, could
// overflow to inf): origins and sizes must be finite and below it, in metres.
constexpr double kMaxLength = 1e3;

void check_length(double v, const std::string& what, bool positive) {
  if (!std::isfinite(v) || std::abs(v) > kMaxLength || (positive && !(v > 0)))
    throw std::invalid_argument("URDF " + what + " must be " + (positive ? "positive and " : "") + "at most " +
                                std::to_string(static_cast<int>(kMaxLength)) + " m in size, got " + (std::ostringstream() << v).str());
}

void check_origin(const urdf::Pose& p, const std::string& what) {
  for (double v : {p.position.x, p.position.y, p.position.z}) check_length(v, what + " origin", false);
}

Eigen::Isometry3d to_iso(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return T;
}

Primitive to_primitive(const urdf::Collision& c, const std::string& link) {
  Primitive p;
  check_origin(c.origin, "link '" + link + "' collision");
  p.origin = to_iso(c.origin);
  if (!c.geometry) throw std::invalid_argument("malformed URDF: link '" + link + "' has a collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::SPHERE:
      p.kind = Primitive::Kind::Sphere;
      p.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& g = static_cast<const urdf::Cylinder&>(*c.geometry);
      p.kind = Primitive::Kind::Cylinder;
      p.radius = g.radius;
      p.length = g.length;
      break;
    }
    case urdf::Geometry::BOX: {
      const auto& g = static_cast<const urdf::Box&>(*c.geometry);
      p.kind = Primitive::Kind::Box;
      p.size = Eigen::Vector3d(g.dim.x, g.dim.y, g.dim.z);
      break;
    }
    default:
      throw std::invalid_argument("URDF link '" + link +
                                  "' has a mesh collision: only box, cylinder and sphere are supported");
  }
  const std::string what = "link '" + link + "' collision size";
  if (p.kind != Primitive::Kind::Box) check_length(p.radius, what, true);
  if (p.kind == Primitive::Kind::Cylinder) check_length(p.length, what, true);
  if (p.kind == Primitive::Kind::Box)
    for (int k = 0; k < 3; ++k) check_length(p.size(k), what, true);
  return p;
}

// The finger name of a tip link: its name without a trailing "_tip".
std::string finger_name_of(const std::string& tip) {
  const std::string suffix = "_tip";
  if (tip.size() > suffix.size() && tip.compare(tip.size() - suffix.size(), suffix.size(), suffix) == 0)
    return tip.substr(0, tip.size() - suffix.size());
  return tip;
}

std::string read_urdf_text(const std::string& path) {
  // A directory opens as a stream on Linux and reads as empty ("Error document empty").
  if (std::filesystem::is_directory(path)) throw std::invalid_argument("cannot read URDF file '" + path + "': is a directory");
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read URDF file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

}  // namespace

HandModel HandModel::from_urdf_file(const std::string& path) { return from_urdf_string(read_urdf_text(path)); }

HandModel HandModel::from_urdf_string(const std::string& xml) {
  const urdf::ModelInterfaceSharedPtr model = parse_reporting_errors(xml);
  // A loop makes urdfdom's child_links a shared_ptr cycle that never frees (LeakSanitizer
  // found it): break every link's child list when done, on success or error.
  struct BreakCycles {
    const urdf::ModelInterfaceSharedPtr& m;
    ~BreakCycles() {
      for (auto& [name, link] : m->links_) link->child_links.clear();
    }
  } break_cycles{model};
  HandModel hand;
  hand.name_ = model->getName();

  // Walk the tree from the root, parents before children; a link reached
  // twice means the "tree" has a loop (urdfdom does not check this).
  struct Item { urdf::LinkConstSharedPtr link; int parent; };
  std::vector<Item> stack{{model->getRoot(), -1}};
  std::set<std::string> seen;
  std::vector<std::vector<int>> children;
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    const std::string& lname = it.link->name;
    if (!seen.insert(lname).second)
      throw std::invalid_argument("malformed URDF: link '" + lname + "' is reached twice (a kinematic loop)");
    HandLink L;
    L.name = lname;
    L.parent = it.parent;
    if (it.link->inertial) {
      const auto& in = *it.link->inertial;
      if (!(std::isfinite(in.mass) && in.mass >= 0))
        throw std::invalid_argument("URDF link '" + lname + "' has a negative mass (" + (std::ostringstream() << in.mass).str() + ")");
      for (double v : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz})
        if (!std::isfinite(v)) throw std::invalid_argument("URDF link '" + lname + "' has a non-finite inertia");
      if (in.ixx < 0 || in.iyy < 0 || in.izz < 0)
        throw std::invalid_argument("URDF link '" + lname + "' has a negative moment of inertia");
      check_origin(in.origin, "link '" + lname + "' inertial");
      L.mass = in.mass;
      const Eigen::Isometry3d o = to_iso(in.origin);
      L.com = o.translation();
      Eigen::Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      L.inertia = o.linear() * I * o.linear().transpose();
    }
    for (const auto& c : it.link->collision_array) L.collisions.push_back(to_primitive(*c, lname));
    if (const auto& j = it.link->parent_joint) {
      check_origin(j->parent_to_joint_origin_transform, "joint '" + j->name + "'");
      L.origin = to_iso(j->parent_to_joint_origin_transform);
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS ||
          j->type == urdf::Joint::PRISMATIC) {
        L.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
        if (!(L.axis.norm() > 1e-12)) throw std::invalid_argument("URDF joint '" + j->name + "' has a zero axis");
        L.axis.normalize();
        if (!j->limits)
          throw std::invalid_argument("URDF joint '" + j->name + "' has no <limit>: joint limits are required");
        HandJoint J;
        J.name = j->name;
        J.prismatic = j->type == urdf::Joint::PRISMATIC;
        J.lower = j->limits->lower;
        J.upper = j->limits->upper;
        J.velocity = j->limits->velocity;
        J.effort = j->limits->effort;
        if (!(J.lower < J.upper))
          throw std::invalid_argument("URDF joint '" + j->name + "' has lower limit >= upper limit");
        if (!(J.velocity > 0) || !(J.effort > 0))
          throw std::invalid_argument("URDF joint '" + j->name + "' needs positive velocity and effort limits");
        hand.joints_.push_back(J);  // re-ordered by finger below
        L.joint = static_cast<int>(hand.joints_.size()) - 1;
      } else if (j->type != urdf::Joint::FIXED) {
        const char* kinds[] = {"unknown", "revolute", "continuous", "prismatic", "floating", "planar", "fixed"};
        throw std::invalid_argument("URDF joint '" + j->name + "' is " + kinds[j->type] +
                                    ": a hand or arm joint must be revolute, prismatic or fixed");
      }
    }
    const int index = static_cast<int>(hand.links_.size());
    hand.links_.push_back(L);
    children.emplace_back();
    if (it.parent >= 0) children[it.parent].push_back(index);
    // Push children in reverse so that they are visited in URDF order.
    for (auto c = it.link->child_links.rbegin(); c != it.link->child_links.rend(); ++c)
      stack.push_back({*c, index});
  }

  // A loop that does not pass through the root leaves its links unreachable
  // from it; urdfdom accepts that, the walk above would silently drop them.
  if (seen.size() != model->links_.size()) {
    std::string lost;
    for (const auto& [name, link] : model->links_)
      if (!seen.count(name)) lost += (lost.empty() ? "'" : ", '") + name + "'";
    throw std::invalid_argument("malformed URDF: link(s) " + lost +
                                " not connected to the root link (a kinematic loop?)");
  }

  // Fingers: the leaves, in order of name; the tip must carry a sphere.
  std::vector<int> leaves;
  for (int i = 0; i < static_cast<int>(hand.links_.size()); ++i)
    if (children[i].empty() && i != 0) leaves.push_back(i);
  std::sort(leaves.begin(), leaves.end(),
            [&](int a, int b) { return hand.links_[a].name < hand.links_[b].name; });
  if (leaves.empty()) throw std::invalid_argument("URDF hand has no fingers (no links beyond the root)");
  auto root_path = [&](int l) {  // root ... l
    std::vector<int> path;
    for (; l >= 0; l = hand.links_[l].parent) path.push_back(l);
    std::reverse(path.begin(), path.end());
    return path;
  };
  // The palm: where the fingers branch (their deepest common link); a single
  // finger hangs from the root. Everything root -> palm is the arm.
  std::vector<int> arm_path{0};
  if (leaves.size() > 1) {
    arm_path = root_path(leaves[0]);
    for (int leaf : leaves) {
      const std::vector<int> p = root_path(leaf);
      std::size_t k = 0;
      while (k < arm_path.size() && k < p.size() && arm_path[k] == p[k]) ++k;
      arm_path.resize(k);
    }
  }
  hand.palm_ = arm_path.back();
  std::vector<HandJoint> ordered;
  std::vector<int> remap(hand.joints_.size(), -1);
  for (int l : arm_path) {
    HandLink& L = hand.links_[l];
    if (L.joint < 0) continue;
    HandJoint J = hand.joints_[L.joint];
    J.link = l;
    L.arm_joint = static_cast<int>(hand.arm_joints_.size());
    L.joint = -1;
    hand.arm_joints_.push_back(J);
  }
  for (int f = 0; f < static_cast<int>(leaves.size()); ++f) {
    const int tip = leaves[f];
    Finger F;
    F.tip_link = tip;
    F.name = finger_name_of(hand.links_[tip].name);
    const auto sphere = std::find_if(hand.links_[tip].collisions.begin(), hand.links_[tip].collisions.end(),
                                     [](const Primitive& p) { return p.kind == Primitive::Kind::Sphere; });
    if (sphere == hand.links_[tip].collisions.end())
      throw std::invalid_argument("URDF finger ending in link '" + hand.links_[tip].name +
                                  "' has no fingertip: its last link needs a sphere collision");
    F.tip_center = sphere->origin.translation();
    F.tip_radius = sphere->radius;
    const std::vector<int> full = root_path(tip);
    for (std::size_t k = arm_path.size(); k < full.size(); ++k) {  // palm (exclusive) to tip
      HandLink& L = hand.links_[full[k]];
      if (L.finger >= 0)
        throw std::invalid_argument("URDF fingers '" + hand.fingers_[L.finger].name + "' and '" + F.name +
                                    "' share link '" + L.name + "': fingers must branch at the palm");
      L.finger = f;
      if (L.joint >= 0) {
        HandJoint J = hand.joints_[L.joint];
        remap[L.joint] = static_cast<int>(ordered.size());
        J.link = full[k];
        J.finger = f;
        F.joints.push_back(static_cast<int>(ordered.size()));
        ordered.push_back(J);
      }
    }
    if (F.joints.empty()) throw std::invalid_argument("URDF finger '" + F.name + "' has no revolute joint");
    hand.fingers_.push_back(F);
  }
  for (auto& L : hand.links_)
    if (L.joint >= 0) L.joint = remap[L.joint];
  hand.joints_ = ordered;
  hand.arm_q_ = Eigen::VectorXd::Zero(hand.n_arm_joints());
  for (int k = 0; k < hand.n_arm_joints(); ++k)  // home: 0, or the nearest limit
    hand.arm_q_(k) = std::clamp(0.0, hand.arm_joints_[k].lower, hand.arm_joints_[k].upper);

  // Per link, the joints between it and the root (for Jacobians).
  hand.chain_.resize(hand.links_.size());
  for (int l = 1; l < static_cast<int>(hand.links_.size()); ++l) {
    hand.chain_[l] = hand.chain_[hand.links_[l].parent];
    if (hand.links_[l].joint >= 0) hand.chain_[l].push_back(hand.links_[l].joint);
  }
  return hand;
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

std::vector<Eigen::Isometry3d> HandModel::link_poses(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  check_q(q);
  std::vector<Eigen::Isometry3d> T(links_.size());
  T[0] = base_;
  for (std::size_t l = 1; l < links_.size(); ++l) {
    const HandLink& L = links_[l];
    T[l] = T[L.parent] * L.origin;
    const HandJoint* J = L.joint >= 0 ? &joints_[L.joint] : L.arm_joint >= 0 ? &arm_joints_[L.arm_joint] : nullptr;
    if (J) {
      const double a = L.joint >= 0 ? q(L.joint) : arm_q_(L.arm_joint);
      if (J->prismatic) T[l].translation() += T[l].linear() * (a * L.axis);
      else T[l].linear() = T[l].linear() * Eigen::AngleAxisd(a, L.axis).toRotationMatrix();
    }
  }
  return T;
}

Eigen::Isometry3d HandModel::link_pose(const Eigen::Ref<const Eigen::VectorXd>& q, int link) const {
  if (link < 0 || link >= static_cast<int>(links_.size())) throw std::invalid_argument("link index out of range");
  return link_poses(q)[link];
}

Eigen::Vector3d HandModel::point_position(const Eigen::Ref<const Eigen::VectorXd>& q, int link,
                                          const Eigen::Vector3d& point) const {
  return link_pose(q, link) * point;
}

Eigen::Matrix3Xd HandModel::point_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, int link,
                                           const Eigen::Vector3d& point) const {
  const auto T = link_poses(q);
  const Eigen::Vector3d p = T.at(link) * point;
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

HandModel HandModel::from_arm_and_hand_files(const std::string& arm_path, const std::string& hand_path) {
  return from_urdf_string(compose_urdf(read_urdf_text(arm_path), read_urdf_text(hand_path)));
}

std::string compose_urdf(const std::string& arm_xml, const std::string& hand_xml) {
  // The body of each <robot>: after the end of its opening tag, before </robot>.
  auto body = [](const std::string& xml, const char* which, std::size_t& open_end, std::size_t& close) {
    const std::size_t open = xml.find("<robot");
    open_end = open == std::string::npos ? open : xml.find('>', open);
    close = xml.rfind("</robot>");
    if (open_end == std::string::npos || close == std::string::npos || close < open_end)
      throw std::invalid_argument(std::string("malformed URDF: the ") + which +
                                  " URDF has no <robot> ... </robot> element");
  };
  std::size_t arm_open, arm_close, hand_open, hand_close;
  body(arm_xml, "arm", arm_open, arm_close);
  body(hand_xml, "hand", hand_open, hand_close);
  return arm_xml.substr(0, arm_close) + hand_xml.substr(hand_open + 1, hand_close - hand_open - 1) +
         arm_xml.substr(arm_close);
}

}  // namespace ndacatch
