// Python -> Eigen conversion at the boundary: every array argument goes
// through here, so a wrong dtype, shape or a NaN is a TypeError/ValueError
// that names the argument, whatever the function.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ndacatch/grasp/contact.hpp"

namespace ndacatch::py_convert {

namespace py = pybind11;

// A real-valued (float or integer) array-like of exactly `ndim` dimensions,
// copied into a double matrix (a 1-D array becomes one column). `rows` /
// `cols` of -1 accept any size. Rejects bool, complex, object and string data.
Eigen::MatrixXd matrix(const py::handle& obj, const char* name, int ndim = 2,
                       Eigen::Index rows = -1, Eigen::Index cols = -1);

// A 1-D array of length n.
Eigen::VectorXd vector(const py::handle& obj, const char* name, Eigen::Index n);

// One ContactModel or a name, applied to all m contacts, or a sequence of m.
std::vector<ContactModel> models(const py::handle& obj, Eigen::Index m);

// A finite float (rejects bool and non-numbers).
double scalar(const py::handle& obj, const char* name);

// A Python or numpy integer (not bool) that fits an int: TypeError / ValueError naming `name`.
int integer(const py::handle& obj, const std::string& name);

// A Python or numpy bool: TypeError naming `name` otherwise.
bool boolean(const py::handle& obj, const std::string& name);

}  // namespace ndacatch::py_convert
