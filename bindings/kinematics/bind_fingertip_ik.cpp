#include <pybind11/stl.h>

#include "convert.hpp"
#include "kinematics/hand_args.hpp"
#include "ndacatch/kinematics/fingertip_ik.hpp"

namespace py = pybind11;
using namespace ndacatch;
using namespace ndacatch::py_hand;

void init_fingertip_ik(py::module_& m) {
  hand_class(m)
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
          "when the point is unreachable.");
}
