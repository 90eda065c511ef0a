#include "convert.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_grasp_matrix(py::module_& m) {
  m.def(
      "grasp_matrix",
      [](const py::handle& points, const py::handle& normals, const py::handle& models,
         const py::handle& center) {
        const Eigen::MatrixXd P = py_convert::matrix(points, "points", 2, -1, 3);
        const Eigen::MatrixXd N = py_convert::matrix(normals, "normals", 2, P.rows(), 3);
        return grasp_matrix(P, N, py_convert::models(models, P.rows()),
                            py_convert::vector(center, "center", 3));
      },
      py::arg("points"), py::arg("normals"), py::arg("models"), py::arg("center"),
      "Grasp matrix G (6, l) of a spatial grasp, with G^T v = v_s and G lambda = -psi.\n\n"
      "points, normals: (m, 3) world contact points and inward normals (into the object).\n"
      "models: one ContactModel (or name) for all contacts, or one per contact.\n"
      "center: (3,) the point whose twist v = [v; w] is the object velocity.\n"
      "Columns are stacked contact by contact in each contact_frame(normal).");

  m.def(
      "planar_grasp_matrix",
      [](const py::handle& points, const py::handle& normals, const py::handle& models,
         const py::handle& center, bool rotation) {
        const Eigen::MatrixXd P = py_convert::matrix(points, "points", 2, -1, 2);
        const Eigen::MatrixXd N = py_convert::matrix(normals, "normals", 2, P.rows(), 2);
        return planar_grasp_matrix(P, N, py_convert::models(models, P.rows()),
                                   py_convert::vector(center, "center", 2), rotation);
      },
      py::arg("points"), py::arg("normals"), py::arg("models"), py::arg("center") = py::make_tuple(0.0, 0.0),
      py::arg("rotation") = true,
      "Grasp matrix of a planar grasp in the x-y plane: (3, l) for v = [v_x, v_y, w_z], or\n"
      "(2, l) with rotation=False (a translating object, as in seed 001's example).\n\n"
      "Contact frame: x the inward normal, y the normal turned +90 degrees. Rows per contact:\n"
      "FRICTIONLESS 1, HARD_FINGER 2, SOFT_FINGER 3 (adds the moment about z).");
}
