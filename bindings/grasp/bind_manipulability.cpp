#include "convert.hpp"
#include "ndacatch/grasp/manipulability.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_manipulability(py::module_& m) {
  py::class_<Manipulability>(m, "Manipulability",
                             "The manipulability ellipsoid of seed 000 (eqs. 1-11).")
      .def_readonly("eigenvalues", &Manipulability::eigenvalues,
                    "(n_v,) descending: squared semi-axes of {object twists with |theta_dot| <= 1}.")
      .def_readonly("sigma", &Manipulability::sigma,
                    "The smallest eigenvalue d_p (eq. 5): 0 when some object direction cannot be "
                    "moved.")
      .def_readonly("axes", &Manipulability::axes,
                    "(n_v, n_v): column i is the principal direction of eigenvalues[i].")
      .def("__repr__", [](const Manipulability& r) {
        return "Manipulability(sigma=" + std::to_string(r.sigma) + ", n_v=" +
               std::to_string(r.eigenvalues.size()) + ")";
      });

  m.def(
      "manipulability",
      [](const py::handle& G, const py::handle& J, const py::handle& rtol) {
        return manipulability(py_convert::matrix(G, "G"), py_convert::matrix(J, "J"),
                              py_convert::scalar(rtol, "rtol"));
      },
      py::arg("G"), py::arg("J"), py::arg("rtol") = kDefaultRtol,
      "Seed 000's manipulability of G (n_v, l) and J (l, n_q).\n\n"
      "With C = [C_V; C_theta] an orthonormal basis of N([G^T -J]), the object twists reachable\n"
      "with |theta_dot| <= 1 form {C_V z : |C_theta z| <= 1}; its squared semi-axes are the\n"
      "eigenvalues of Q = P^-T C_V^T C_V P^-1 (C_theta^T C_theta = P^T P), padded with zeros.\n"
      "Returns eigenvalues (descending), sigma (the smallest) and axes. Independent of the basis C.\n"
      "Raises ValueError when C_theta^T C_theta is singular (not kinematically identical).");
}
