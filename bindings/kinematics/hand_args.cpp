#include "kinematics/hand_args.hpp"

#include "convert.hpp"

namespace ndacatch::py_hand {

int link_arg(const HandModel& h, const py::handle& link) {
  if (py::isinstance<py::str>(link)) return h.link_index(link.cast<std::string>());
  if (py::isinstance<py::int_>(link) && !py::isinstance<py::bool_>(link)) {
    const int i = py_convert::integer(link, "link index");
    if (i < 0 || i >= static_cast<int>(h.links().size()))
      throw py::value_error("link index " + std::to_string(i) + " out of range");
    return i;
  }
  throw py::type_error("link must be a link name or index");
}

int finger_arg(const HandModel& h, const py::handle& finger) {
  if (py::isinstance<py::str>(finger)) return h.finger_index(finger.cast<std::string>());
  if (py::isinstance<py::int_>(finger) && !py::isinstance<py::bool_>(finger)) {
    const int i = py_convert::integer(finger, "finger index");
    if (i < 0 || i >= h.n_fingers()) throw py::value_error("finger index " + std::to_string(i) + " out of range");
    return i;
  }
  throw py::type_error("finger must be a finger name or index");
}

Eigen::VectorXd q_arg(const HandModel& h, const py::handle& q, const char* name) {
  return py_convert::vector(q, name, h.n_joints());
}

Eigen::VectorXd mid_range(const HandModel& h) {
  const Eigen::MatrixX2d L = h.joint_limits();
  return (L.col(0) + L.col(1)) / 2;
}

std::vector<FingerContact> contacts_arg(const HandModel& h, const py::handle& fingers, const py::handle& points,
                                        const py::handle& normals, const py::handle& models) {
  const Eigen::MatrixXd P = py_convert::matrix(points, "points", 2, -1, 3);
  const Eigen::MatrixXd N = py_convert::matrix(normals, "normals", 2, P.rows(), 3);
  const auto mods = py_convert::models(models, P.rows());
  // Either side may be the wrong one: the message names both.
  if (!py::isinstance<py::sequence>(fingers) || py::isinstance<py::str>(fingers))
    throw py::value_error("fingers must be a list of one finger per contact (points has " +
                          std::to_string(P.rows()) + " rows)");
  if (py::len(fingers) != static_cast<std::size_t>(P.rows()))
    throw py::value_error("fingers must list one finger per contact: points and normals have " +
                          std::to_string(P.rows()) + " rows, fingers has " + std::to_string(py::len(fingers)));
  std::vector<FingerContact> cs;
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    cs.push_back({finger_arg(h, fingers.cast<py::sequence>()[i]), P.row(i).transpose(), N.row(i).transpose(),
                  mods[i]});
  return cs;
}

}  // namespace ndacatch::py_hand
