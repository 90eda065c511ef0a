#include "convert.hpp"
#include "ndacatch/vision/triangulation.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_triangulation(py::module_& m) {
  m.def(
      "triangulate",
      [](const Camera& camera_a, const py::handle& uv_a, const Camera& camera_b, const py::handle& uv_b) {
        return triangulate(camera_a, py_convert::vector(uv_a, "uv_a", 2), camera_b, py_convert::vector(uv_b, "uv_b", 2));
      },
      py::arg("camera_a"), py::arg("uv_a"), py::arg("camera_b"), py::arg("uv_b"),
      "World point (3,) seen at pixel uv_a by camera_a and uv_b by camera_b: the midpoint of the\n"
      "shortest segment between the two rays. ValueError for (nearly) parallel rays, rays meeting\n"
      "behind a camera, or non-finite input.");
}
