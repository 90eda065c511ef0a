#include <pybind11/stl.h>

#include "kinematics/hand_args.hpp"
#include "ndacatch/parsers/urdf.hpp"

namespace py = pybind11;
using namespace ndacatch;

namespace {

// The Python ArmHand: a Hand known to sit on an arm (n_arm_joints > 0).
struct ArmHandModel : HandModel {
  explicit ArmHandModel(HandModel h) : HandModel(std::move(h)) {
    if (n_arm_joints() == 0)
      throw std::invalid_argument("the URDF has no arm: no revolute or prismatic joint between its root link and "
                                  "the palm (where the fingers branch)");
  }
};

// A URDF that ships with the package (ndacatch.data), by its attribute name there.
std::string shipped_urdf(const char* name) {
  return py::str(py::module_::import("ndacatch.data").attr(name)).cast<std::string>();
}

}  // namespace

void init_urdf(py::module_& m) {
  py_hand::hand_class(m)
      .def_static("from_urdf", &load_hand_urdf_file, py::arg("path"),
                  "Load a hand from a URDF file. Raises ValueError naming what is wrong with it.")
      .def_static("from_urdf_string", &load_hand_urdf_string, py::arg("xml"),
                  "Load a hand from URDF text.")
      .def_static(
          "nda", [] { return load_hand_urdf_file(shipped_urdf("NDA_HAND_URDF")); },
          "The NDA Hand of seed 000 (python/ndacatch/data/nda_hand.urdf).");

  py::class_<ArmHandModel, HandModel>(m, "ArmHand",
                                      "A hand on an arm (seed 001, section 4): the Hand interface (q = the finger\n"
                                      "joints) plus the arm's joints root -> palm, whose coordinates arm_q every\n"
                                      "kinematic function uses. ArmHand.default() is the NDA Hand on its catching\n"
                                      "stage (docs/nda_arm.md).")
      .def_static(
          "from_urdf",
          [](const std::string& path, const py::object& hand_path) {
            return ArmHandModel(hand_path.is_none()
                                    ? load_hand_urdf_file(path)
                                    : load_arm_hand_urdf_files(path, hand_path.cast<std::string>()));
          },
          py::arg("path"), py::arg("hand_path") = py::none(),
          "Load from one URDF of arm and hand, or from an arm URDF whose last fixed joint's child is\n"
          "the root link of the hand URDF `hand_path` (the two are composed). Raises ValueError.")
      .def_static(
          "default",
          [] { return ArmHandModel(load_arm_hand_urdf_files(shipped_urdf("NDA_ARM_URDF"), shipped_urdf("NDA_HAND_URDF"))); },
          "The NDA Hand on its catching stage: nda_arm.urdf composed with nda_hand.urdf (arm joints arm_y,\n"
          "arm_z (prismatic, m) and arm_roll (rad); docs/nda_arm.md).")
      .def_static(
          "from_urdf_string",
          [](const std::string& xml, const py::object& hand_xml) {
            return ArmHandModel(load_hand_urdf_string(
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
