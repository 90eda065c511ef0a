#include <pybind11/stl.h>

#include "convert.hpp"
#include "ndacatch/grasp/jacobian.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_jacobian(py::module_& m) {
  m.def(
      "hand_jacobian",
      [](const py::handle& finger_jacobians) {
        if (!py::isinstance<py::sequence>(finger_jacobians) || py::isinstance<py::str>(finger_jacobians) ||
            (py::isinstance<py::array>(finger_jacobians) && finger_jacobians.cast<py::array>().ndim() == 0))
          throw py::type_error("finger_jacobians must be a sequence of 2-D arrays");
        std::vector<Eigen::MatrixXd> blocks;
        int i = 0;
        for (const auto& h : finger_jacobians.cast<py::sequence>()) {
          const std::string name = "finger_jacobians[" + std::to_string(i++) + "]";
          blocks.push_back(py_convert::matrix(h, name.c_str()));
        }
        return hand_jacobian(blocks);
      },
      py::arg("finger_jacobians"),
      "Hand Jacobian J = diag(J_1, ..., J_m) (seed 001, eq. 2.6): J qdot = v_s, with J_i mapping\n"
      "finger i's joint rates to its contact rows (in its contact frame).");

  m.def(
      "arm_hand_jacobian",
      [](const py::handle& J_hand, const py::handle& J_arm) {
        return arm_hand_jacobian(py_convert::matrix(J_hand, "J_hand"),
                                 py_convert::matrix(J_arm, "J_arm"));
      },
      py::arg("J_hand"), py::arg("J_arm"),
      "J_AHO = [J_HO J_a] (seed 001, eq. 4.1): J_arm (l, n_qa) maps the arm's joint rates to\n"
      "the same stacked contact velocities as J_hand (l, n_qs).");
}
