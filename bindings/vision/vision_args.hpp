// Python arguments of the vision bindings: 3-vectors, 4 x 4 poses, colours.
#pragma once

#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ndacatch::py_vision {

namespace py = pybind11;

Eigen::Vector3d vec3(const py::handle& h, const char* name);

// A 4 x 4 homogeneous transform (last row 0 0 0 1).
Eigen::Isometry3d pose_arg(const py::handle& h, const char* name);

// A gray level (one number) or an RGB triple, each in [0, 255].
Eigen::Vector3d color_arg(const py::handle& h, const char* name);

}  // namespace ndacatch::py_vision
