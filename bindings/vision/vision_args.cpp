#include "vision/vision_args.hpp"

#include <string>

#include "convert.hpp"

namespace ndacatch::py_vision {

Eigen::Vector3d vec3(const py::handle& h, const char* name) { return py_convert::vector(h, name, 3); }

Eigen::Isometry3d pose_arg(const py::handle& h, const char* name) {
  const Eigen::Matrix4d M = py_convert::matrix(h, name, 2, 4, 4);
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
    throw py::value_error(std::string(name) + " must be a 4 x 4 homogeneous transform (last row 0 0 0 1)");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = M;
  return T;
}

Eigen::Vector3d color_arg(const py::handle& h, const char* name) {
  if (py::isinstance<py::float_>(h) || py::isinstance<py::int_>(h)) {
    const double g = py_convert::scalar(h, name);
    return Eigen::Vector3d::Constant(g);
  }
  return vec3(h, name);
}

}  // namespace ndacatch::py_vision
