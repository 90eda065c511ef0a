#include <pybind11/stl.h>

#include "convert.hpp"
#include "kinematics/hand_args.hpp"
#include "ndacatch/grasp/jacobian.hpp"
#include "ndacatch/kinematics/hand_model.hpp"

namespace py = pybind11;
using namespace ndacatch;
using namespace ndacatch::py_hand;

namespace {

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
      .def("__repr__", [](const HandModel& h) {
        return "Hand('" + h.name() + "', fingers=" + std::to_string(h.n_fingers()) +
               ", joints=" + std::to_string(h.n_joints()) + ", arm_joints=" + std::to_string(h.n_arm_joints()) + ")";
      });
}
