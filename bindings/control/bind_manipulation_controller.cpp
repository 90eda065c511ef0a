#include "convert.hpp"
#include "ndacatch/control/manipulation_controller.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_manipulation_controller(py::module_& m) {
  m.def(
      "joint_rates_for_twist",
      [](const py::handle& G, const py::handle& J, const py::handle& nu) {
        const Eigen::MatrixXd g = py_convert::matrix(G, "G"), j = py_convert::matrix(J, "J");
        return joint_rates_for_twist(g, j, py_convert::vector(nu, "nu", g.rows()));
      },
      py::arg("G"), py::arg("J"), py::arg("nu"),
      "qdot = J^+ G^T nu (seed 001, eqs. 2.2, 2.4, 3.4): the least-squares joint rates that give the\n"
      "contacts the velocities of the object twist nu = [v; w]. G (n_v, l), J (l, n_q), nu (n_v,).");
  m.def(
      "controllable_internal_force",
      [](const py::handle& G, const py::handle& J, const py::handle& lam, const py::handle& rtol) {
        const Eigen::MatrixXd g = py_convert::matrix(G, "G"), j = py_convert::matrix(J, "J");
        return controllable_internal_force(g, j, py_convert::vector(lam, "lam", g.cols()),
                                           py_convert::scalar(rtol, "rtol"));
      },
      py::arg("G"), py::arg("J"), py::arg("lam"), py::arg("rtol") = kDefaultRtol,
      "The controllable internal force nearest lam (l,): its projection onto N(G) less its component\n"
      "in N(G) ∩ N(J^T) (seed 001, section 3, point 3). G @ result = 0.");
  m.def("normal_squeeze", &normal_squeeze, py::arg("contacts"),
        "A unit inward push at each of `contacts` hard-finger contacts (contact-frame x rows = 1).");
}
