// Python arguments of the Hand's methods: a link or finger by name or index,
// joint vectors of the hand's size, contacts from parallel arrays.
#pragma once

#include <pybind11/pybind11.h>

#include <vector>

#include "ndacatch/kinematics/hand_model.hpp"

namespace ndacatch::py_hand {

namespace py = pybind11;

int link_arg(const HandModel& h, const py::handle& link);
int finger_arg(const HandModel& h, const py::handle& finger);
Eigen::VectorXd q_arg(const HandModel& h, const py::handle& q, const char* name = "q");
Eigen::VectorXd mid_range(const HandModel& h);  // the middle of every joint's range
std::vector<FingerContact> contacts_arg(const HandModel& h, const py::handle& fingers, const py::handle& points,
                                        const py::handle& normals, const py::handle& models);

// The class bound by init_hand_model, for the files that add methods to it.
inline py::class_<HandModel> hand_class(py::module_& m) {
  return py::reinterpret_borrow<py::class_<HandModel>>(m.attr("Hand"));
}

}  // namespace ndacatch::py_hand
