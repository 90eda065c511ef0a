#include "ndacatch/parsers/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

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
  // bad value (a mass of "abc" reads as 0): an error is an error.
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

std::string read_urdf_text(const std::string& path) {
  // A directory opens as a stream on Linux and reads as empty ("Error document empty").
  if (std::filesystem::is_directory(path)) throw std::invalid_argument("cannot read URDF file '" + path + "': is a directory");
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read URDF file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A link heavier than this is not a hand's (or an arm stage's), and finite
// values far beyond it overflow in the simulator's dynamics (weight and
// inertia forces reach inf, the state NaN): masses in kg, moments of inertia in kg m^2.
constexpr double kMaxMass = 1e3, kMaxInertia = 1e3;

void read_inertial(const urdf::Inertial& in, HandLink& L) {
  const std::string& lname = L.name;
  const auto text = [](double v) { return (std::ostringstream() << v).str(); };
  if (!(std::isfinite(in.mass) && in.mass >= 0))
    throw std::invalid_argument("URDF link '" + lname + "' has a negative mass (" + text(in.mass) + ")");
  if (in.mass > kMaxMass)
    throw std::invalid_argument("URDF link '" + lname + "' has a mass of " + text(in.mass) + " kg, above " +
                                text(kMaxMass) + " kg");
  for (double v : {in.ixx, in.ixy, in.ixz, in.iyy, in.iyz, in.izz}) {
    if (!std::isfinite(v)) throw std::invalid_argument("URDF link '" + lname + "' has a non-finite inertia");
    if (std::abs(v) > kMaxInertia)
      throw std::invalid_argument("URDF link '" + lname + "' has an inertia entry of " + text(v) + " kg m^2, beyond " +
                                  text(kMaxInertia));
  }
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

// The joint from L's parent: its origin and axis into L; a movable joint
// (revolute, continuous or prismatic) is appended to `joints`.
void read_joint(const urdf::Joint& j, HandLink& L, std::vector<HandJoint>& joints) {
  check_origin(j.parent_to_joint_origin_transform, "joint '" + j.name + "'");
  L.origin = to_iso(j.parent_to_joint_origin_transform);
  if (j.type == urdf::Joint::FIXED) return;
  if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS && j.type != urdf::Joint::PRISMATIC) {
    const char* kinds[] = {"unknown", "revolute", "continuous", "prismatic", "floating", "planar", "fixed"};
    throw std::invalid_argument("URDF joint '" + j.name + "' is " + kinds[j.type] +
                                ": a hand or arm joint must be revolute, prismatic or fixed");
  }
  L.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
  if (!(L.axis.norm() > 1e-12)) throw std::invalid_argument("URDF joint '" + j.name + "' has a zero axis");
  L.axis.normalize();
  if (!j.limits) throw std::invalid_argument("URDF joint '" + j.name + "' has no <limit>: joint limits are required");
  HandJoint J;
  J.name = j.name;
  J.prismatic = j.type == urdf::Joint::PRISMATIC;
  J.lower = j.limits->lower;
  J.upper = j.limits->upper;
  J.velocity = j.limits->velocity;
  J.effort = j.limits->effort;
  if (!(J.lower < J.upper)) throw std::invalid_argument("URDF joint '" + j.name + "' has lower limit >= upper limit");
  if (!(J.velocity > 0) || !(J.effort > 0))
    throw std::invalid_argument("URDF joint '" + j.name + "' needs positive velocity and effort limits");
  joints.push_back(J);
  L.joint = static_cast<int>(joints.size()) - 1;
}

// A loop that does not pass through the root leaves its links unreachable
// from it; urdfdom accepts that, the walk would silently drop them.
void check_all_reached(const urdf::ModelInterface& model, const std::set<std::string>& seen) {
  if (seen.size() == model.links_.size()) return;
  std::string lost;
  for (const auto& [name, link] : model.links_)
    if (!seen.count(name)) lost += (lost.empty() ? "'" : ", '") + name + "'";
  throw std::invalid_argument("malformed URDF: link(s) " + lost + " not connected to the root link (a kinematic loop?)");
}

// The links from the root, parents before children (children in URDF
// order); a link reached twice means the "tree" has a loop (urdfdom does not
// check this).
HandDescription describe(const urdf::ModelInterface& model) {
  HandDescription d;
  d.name = model.getName();
  struct Item { urdf::LinkConstSharedPtr link; int parent; };
  std::vector<Item> stack{{model.getRoot(), -1}};
  std::set<std::string> seen;
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    if (!seen.insert(it.link->name).second)
      throw std::invalid_argument("malformed URDF: link '" + it.link->name + "' is reached twice (a kinematic loop)");
    HandLink L;
    L.name = it.link->name;
    L.parent = it.parent;
    if (it.link->inertial) read_inertial(*it.link->inertial, L);
    for (const auto& c : it.link->collision_array) L.collisions.push_back(to_primitive(*c, L.name));
    if (it.link->parent_joint) read_joint(*it.link->parent_joint, L, d.joints);
    const int index = static_cast<int>(d.links.size());
    d.links.push_back(L);
    for (auto c = it.link->child_links.rbegin(); c != it.link->child_links.rend(); ++c)
      stack.push_back({*c, index});
  }
  check_all_reached(model, seen);
  return d;
}

}  // namespace

HandModel load_hand_urdf_string(const std::string& xml) {
  const urdf::ModelInterfaceSharedPtr model = parse_reporting_errors(xml);
  // A loop makes urdfdom's child_links a shared_ptr cycle that is never freed:
  // break every link's child list when done, on success or error.
  struct BreakCycles {
    const urdf::ModelInterfaceSharedPtr& m;
    ~BreakCycles() {
      for (auto& [name, link] : m->links_) link->child_links.clear();
    }
  } break_cycles{model};
  return HandModel(describe(*model));
}

HandModel load_hand_urdf_file(const std::string& path) { return load_hand_urdf_string(read_urdf_text(path)); }

HandModel load_arm_hand_urdf_files(const std::string& arm_path, const std::string& hand_path) {
  return load_hand_urdf_string(compose_urdf(read_urdf_text(arm_path), read_urdf_text(hand_path)));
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
