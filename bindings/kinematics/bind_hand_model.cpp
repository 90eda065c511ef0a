#include <pybind11/stl.h>

#include "convert.hpp"
#include "ndacatch/kinematics/fingertip_ik.hpp"
#include "ndacatch/kinematics/hand_collision.hpp"
#include "ndacatch/kinematics/hand_model.hpp"
#include "ndacatch/grasp/jacobian.hpp"

namespace py = pybind11;
using namespace ndacatch;

namespace {

int link_arg(const HandModel& h, const py::handle& link) {
  if (py::isinstance<py::str>(link)) return h.link_index(link.cast<std::string>());
  if (py::isinstance<py::int_>(link) && !py::isinstance<py::bool_>(link)) {
    const int i = py_convert::integer(link, "link index");
    if (i < 0 || i >= static_cast<int>(h.links().size()))
      throw py::value_error("link index " + std::to_string(i) + " out of range");
    return i;
  }
  throw py::type_error("link must be a link name or index");
}

int finger_arg(const HandModel& h, const py::handle& finger) {
  if (py::isinstance<py::str>(finger)) return h.finger_index(finger.cast<std::string>());
  if (py::isinstance<py::int_>(finger) && !py::isinstance<py::bool_>(finger)) {
    const int i = py_convert::integer(finger, "finger index");
    if (i < 0 || i >= h.n_fingers()) throw py::value_error("finger index " + std::to_string(i) + " out of range");
    return i;
  }
  throw py::type_error("finger must be a finger name or index");
}

Eigen::VectorXd q_arg(const HandModel& h, const py::handle& q, const char* name = "q") {
  return py_convert::vector(q, name, h.n_joints());
}

Eigen::VectorXd mid_range(const HandModel& h) {
  const Eigen::MatrixX2d L = h.joint_limits();
  return (L.col(0) + L.col(1)) / 2;
}

std::vector<FingerContact> contacts_arg(const HandModel& h, const py::handle& fingers, const py::handle& points,
                                        const py::handle& normals, const py::handle& models) {
  const Eigen::MatrixXd P = py_convert::matrix(points, "points", 2, -1, 3);
  const Eigen::MatrixXd N = py_convert::matrix(normals, "normals", 2, P.rows(), 3);
  const auto mods = py_convert::models(models, P.rows());
  if (!py::isinstance<py::sequence>(fingers) || py::isinstance<py::str>(fingers) ||
      py::len(fingers) != static_cast<std::size_t>(P.rows()))
    throw py::value_error("fingers must list one finger per contact (" + std::to_string(P.rows()) + ")");
  std::vector<FingerContact> cs;
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    cs.push_back({finger_arg(h, fingers.cast<py::sequence>()[i]), P.row(i).transpose(), N.row(i).transpose(),
                  mods[i]});
  return cs;
}

// The Python ArmHand: a Hand known to sit on an arm (n_arm_joints > 0).
struct ArmHandModel : HandModel {
  explicit ArmHandModel(HandModel h) : HandModel(std::move(h)) {
    if (n_arm_joints() == 0)
      throw std::invalid_argument("the URDF has no arm: no revolute or prismatic joint between its root link and "
                                  "the palm (where the fingers branch)");
  }
};

template <class F>
std::vector<std::string> names(const std::vector<F>& items) {
  std::vector<std::string> out;
  for (const auto& x : items) out.push_back(x.name);
  return out;
}

}  // namespace

void init_hand_model(py::module_& m) {
  py::class_<HandModel>(m, "Hand",
                        "A multi-fingered hand read from URDF: fingers are the chains from the root link to\n"
                        "each leaf link (ordered by the leaf's name), whose sphere collision is the fingertip.\n"
                        "Joints are ordered finger by finger, base to tip. Positions in metres, angles in\n"
                        "radians, everything in the world frame (the hand's base at the origin).")
      .def_static("from_urdf", &HandModel::from_urdf_file, py::arg("path"),
                  "Load a hand from a URDF file. Raises ValueError naming what is wrong with it.")
      .def_static("from_urdf_string", &HandModel::from_urdf_string, py::arg("xml"),
                  "Load a hand from URDF text.")
      .def_property_readonly("name", &HandModel::name)
      .def_property_readonly("n_joints", &HandModel::n_joints)
      .def_property_readonly("n_fingers", &HandModel::n_fingers)
      .def_property_readonly("joint_names", [](const HandModel& h) { return names(h.joints()); })
      .def_property_readonly("finger_names", [](const HandModel& h) { return names(h.fingers()); })
      .def_property_readonly("link_names", [](const HandModel& h) { return names(h.links()); })
      .def_property_readonly("fingertip_links",
                             [](const HandModel& h) {
                               std::vector<std::string> out;
                               for (const auto& f : h.fingers()) out.push_back(h.links()[f.tip_link].name);
                               return out;
                             })
      .def_property_readonly("finger_joints",
                             [](const HandModel& h) {
                               std::vector<std::vector<int>> out;
                               for (const auto& f : h.fingers()) out.push_back(f.joints);
                               return out;
                             },
                             "Per finger, the indices of its joints in q.")
      .def_property_readonly("fingertip_radii",
                             [](const HandModel& h) {
                               std::vector<double> out;
                               for (const auto& f : h.fingers()) out.push_back(f.tip_radius);
                               return out;
                             })
      .def_property_readonly("joint_limits", &HandModel::joint_limits, "(n_joints, 2): lower, upper (rad).")
      .def_property_readonly("velocity_limits", &HandModel::velocity_limits, "(n_joints,) rad/s.")
      .def_property_readonly("effort_limits", &HandModel::effort_limits, "(n_joints,) N m.")
      .def_property_readonly("total_mass", &HandModel::total_mass, "kg.")
      .def("mid_range", &mid_range, "The middle of every joint's range.")
      .def_property_readonly("palm_link", [](const HandModel& h) { return h.links()[h.palm_link()].name; },
                             "The link where the fingers branch; the arm ends there.")
      .def_property_readonly("n_arm_joints", &HandModel::n_arm_joints, "Arm joints (0 for a hand alone).")
      .def_property_readonly("arm_joint_names", [](const HandModel& h) { return names(h.arm_joints()); },
                             "The arm's joints, root to palm (the order of arm_q).")
      .def_property_readonly("arm_joint_types",
                             [](const HandModel& h) {
                               std::vector<std::string> out;
                               for (const auto& j : h.arm_joints()) out.push_back(j.prismatic ? "prismatic" : "revolute");
                               return out;
                             })
      .def_property_readonly("arm_joint_limits", &HandModel::arm_joint_limits,
                             "(n_arm_joints, 2): lower, upper (m or rad).")
      .def_property_readonly("arm_velocity_limits", &HandModel::arm_velocity_limits, "(n_arm_joints,) m/s or rad/s.")
      .def_property_readonly("arm_effort_limits", &HandModel::arm_effort_limits, "(n_arm_joints,) N or N m.")
      .def_property(
          "arm_q", [](const HandModel& h) { return h.arm_q(); },
          [](HandModel& h, const py::handle& q_a) { h.set_arm_q(py_convert::vector(q_a, "arm_q", h.n_arm_joints())); },
          "The arm's coordinates (n_arm_joints,): every kinematic function uses them (home: 0).\n"
          "Setting a value outside the limits raises ValueError.")
      .def(
          "link_pose",
          [](const HandModel& h, const py::handle& q, const py::handle& link) {
            return Eigen::Matrix4d(h.link_pose(q_arg(h, q), link_arg(h, link)).matrix());
          },
          py::arg("q"), py::arg("link"), "World pose (4, 4) of a link (name or index).")
      .def(
          "point_position",
          [](const HandModel& h, const py::handle& q, const py::handle& link, const py::handle& point) {
            return h.point_position(q_arg(h, q), link_arg(h, link), py_convert::vector(point, "point", 3));
          },
          py::arg("q"), py::arg("link"), py::arg("point"),
          "World position (3,) of a point given in the link's own frame.")
      .def(
          "point_jacobian",
          [](const HandModel& h, const py::handle& q, const py::handle& link, const py::handle& point) {
            return Eigen::MatrixXd(
                h.point_jacobian(q_arg(h, q), link_arg(h, link), py_convert::vector(point, "point", 3)));
          },
          py::arg("q"), py::arg("link"), py::arg("point"),
          "World-frame Jacobian (3, n_joints) of a point given in the link's own frame.")
      .def(
          "angular_jacobian",
          [](const HandModel& h, const py::handle& q, const py::handle& link) {
            return Eigen::MatrixXd(h.angular_jacobian(q_arg(h, q), link_arg(h, link)));
          },
          py::arg("q"), py::arg("link"), "World-frame angular-velocity Jacobian (3, n_joints) of a link.")
      .def(
          "fingertip_center",
          [](const HandModel& h, const py::handle& q, const py::handle& finger) {
            return h.fingertip_center(q_arg(h, q), finger_arg(h, finger));
          },
          py::arg("q"), py::arg("finger"), "World centre (3,) of a finger's fingertip sphere.")
      .def(
          "fingertip_ik",
          [](const HandModel& h, const py::handle& finger, const py::handle& point, const py::handle& normal,
             const py::handle& q0) {
            const int f = finger_arg(h, finger);
            const Eigen::VectorXd start = q0.is_none() ? mid_range(h) : q_arg(h, q0, "q0");
            const IkResult r = fingertip_ik(h, f, py_convert::vector(point, "contact_point", 3),
                                            py_convert::vector(normal, "normal", 3), start);
            if (!r.ok) throw py::value_error(r.reason);
            return r.q;
          },
          py::arg("finger"), py::arg("contact_point"), py::arg("normal"), py::arg("q0") = py::none(),
          "Joint angles (n_joints,) that put the finger's fingertip sphere on contact_point with the\n"
          "given inward normal (the sphere's centre at contact_point - r * normal), within the joint\n"
          "limits; the other fingers keep q0 (default: the middle of the ranges). Raises ValueError\n"
          "when the point is unreachable.")
      .def(
          "hand_jacobian",
          [](const HandModel& h, const py::handle& q, const py::handle& fingers, const py::handle& points,
             const py::handle& normals, const py::handle& models) {
            return h.hand_jacobian(q_arg(h, q), contacts_arg(h, fingers, points, normals, models));
          },
          py::arg("q"), py::arg("fingers"), py::arg("points"), py::arg("normals"),
          py::arg("models") = ContactModel::HardFinger,
          "Hand Jacobian J (l, n_joints) in the contact frames of grasp_matrix(): J qdot = v_s for\n"
          "contacts of `fingers` at world `points` (m, 3) with inward `normals` (m, 3).")
      .def(
          "arm_jacobian",
          [](const HandModel& h, const py::handle& q, const py::handle& fingers, const py::handle& points,
             const py::handle& normals, const py::handle& models) {
            return h.arm_jacobian(q_arg(h, q), contacts_arg(h, fingers, points, normals, models));
          },
          py::arg("q"), py::arg("fingers"), py::arg("points"), py::arg("normals"),
          py::arg("models") = ContactModel::HardFinger,
          "Arm Jacobian J_a (l, n_arm_joints) at the current arm_q, rows as hand_jacobian():\n"
          "J_a qdot_a = v_s, the contact points carried rigidly with the palm (seed 001, section 4).")
      .def(
          "arm_hand_jacobian",
          [](const HandModel& h, const py::handle& q, const py::handle& fingers, const py::handle& points,
             const py::handle& normals, const py::handle& models) {
            const auto cs = contacts_arg(h, fingers, points, normals, models);
            const Eigen::VectorXd qv = q_arg(h, q);
            const Eigen::MatrixXd J_hand = h.hand_jacobian(qv, cs);
            if (h.n_arm_joints() == 0) return J_hand;  // a hand alone: J_AHO is J_HO
            return ndacatch::arm_hand_jacobian(J_hand, h.arm_jacobian(qv, cs));
          },
          py::arg("q"), py::arg("fingers"), py::arg("points"), py::arg("normals"),
          py::arg("models") = ContactModel::HardFinger,
          "J_AHO = [J_HO J_a] (seed 001, eq. 4.1) from the model: (l, n_joints + n_arm_joints).")
      .def(
          "clearance",
          [](const HandModel& h, const py::handle& q, const py::handle& center, const py::handle& ball_radius,
             const py::handle& touching) {
            // An infinite radius came back as a gap of -inf.
            const double radius = py_convert::scalar(ball_radius, "ball_radius");
            if (!(radius > 0)) throw py::value_error("ball_radius must be positive");
            std::vector<int> t;
            if (touching.is_none())
              for (int f = 0; f < h.n_fingers(); ++f) t.push_back(f);
            else if (!py::isinstance<py::sequence>(touching) || py::isinstance<py::str>(touching))
              throw py::type_error("touching must be a sequence of fingers (names or indices) or None");
            else
              for (const auto& f : touching.cast<py::sequence>()) t.push_back(finger_arg(h, f));
            const Clearance c = hand_clearance(h, q_arg(h, q), py_convert::vector(center, "ball_center", 3), radius, t);
            return py::make_tuple(c.distance, c.pair);
          },
          py::arg("q"), py::arg("ball_center"), py::arg("ball_radius"), py::arg("touching") = py::none(),
          "(gap, pair): the smallest gap (m, negative: penetration) between bodies that must not touch:\n"
          "the ball and every hand primitive but the fingertips of `touching` (default: all fingers),\n"
          "different fingers, and fingers and palm.")
      .def(
          "collision_primitives",
          [](const HandModel& h, const py::handle& q) {
            const auto T = h.link_poses(q_arg(h, q));
            py::list out;
            const char* kinds[] = {"sphere", "cylinder", "box"};
            for (std::size_t l = 0; l < h.links().size(); ++l)
              for (const auto& p : h.links()[l].collisions) {
                py::dict d;
                d["link"] = h.links()[l].name;
                d["finger"] = h.links()[l].finger;
                d["kind"] = kinds[static_cast<int>(p.kind)];
                d["pose"] = Eigen::Matrix4d((T[l] * p.origin).matrix());
                d["radius"] = p.radius;
                d["length"] = p.length;
                d["size"] = p.size;
                out.append(d);
              }
            return out;
          },
          py::arg("q"), "The collision primitives placed in the world at q (dicts: link, kind, pose, sizes).")
      .def("__repr__", [](const HandModel& h) {
        return "Hand('" + h.name() + "', fingers=" + std::to_string(h.n_fingers()) +
               ", joints=" + std::to_string(h.n_joints()) + ", arm_joints=" + std::to_string(h.n_arm_joints()) + ")";
      });

  py::class_<ArmHandModel, HandModel>(m, "ArmHand",
                                      "A hand on an arm (seed 001, section 4): the Hand interface (q = the finger\n"
                                      "joints) plus the arm's joints root -> palm, whose coordinates arm_q every\n"
                                      "kinematic function uses. ArmHand.default() is the NDA Hand on its catching\n"
                                      "stage (docs/nda_arm.md).")
      .def_static(
          "from_urdf",
          [](const std::string& path, const py::object& hand_path) {
            return ArmHandModel(hand_path.is_none()
                                    ? HandModel::from_urdf_file(path)
                                    : HandModel::from_arm_and_hand_files(path, hand_path.cast<std::string>()));
          },
          py::arg("path"), py::arg("hand_path") = py::none(),
          "Load from one URDF of arm and hand, or from an arm URDF whose last fixed joint's child is\n"
          "the root link of the hand URDF `hand_path` (the two are composed). Raises ValueError.")
      .def_static(
          "from_urdf_string",
          [](const std::string& xml, const py::object& hand_xml) {
            return ArmHandModel(HandModel::from_urdf_string(
                hand_xml.is_none() ? xml : compose_urdf(xml, hand_xml.cast<std::string>())));
          },
          py::arg("xml"), py::arg("hand_xml") = py::none(), "As from_urdf, from URDF text.")
      .def("__repr__", [](const ArmHandModel& h) {
        return "ArmHand('" + h.name() + "', fingers=" + std::to_string(h.n_fingers()) +
               ", joints=" + std::to_string(h.n_joints()) + ", arm_joints=" + std::to_string(h.n_arm_joints()) + ")";
      });
  m.def("compose_urdf", &compose_urdf, py::arg("arm_xml"), py::arg("hand_xml"),
        "The URDF text of a hand on an arm: the hand's links and joints appended to the arm's robot.");
}
