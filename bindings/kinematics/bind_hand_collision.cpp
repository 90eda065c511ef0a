#include <pybind11/stl.h>

#include "convert.hpp"
#include "kinematics/hand_args.hpp"
#include "ndacatch/kinematics/hand_collision.hpp"

namespace py = pybind11;
using namespace ndacatch;
using namespace ndacatch::py_hand;

void init_hand_collision(py::module_& m) {
  hand_class(m)
      .def(
          "clearance",
          [](const HandModel& h, const py::handle& q, const py::handle& center, const py::handle& ball_radius,
             const py::handle& touching) {
            // An infinite radius would give a gap of -inf.
            const double radius = py_convert::scalar(ball_radius, "ball_radius");
            if (!(radius > 0)) throw py::value_error("ball_radius must be positive");
            std::vector<int> t;
            if (touching.is_none())
              for (int f = 0; f < h.n_fingers(); ++f) t.push_back(f);
            else if (!py::isinstance<py::sequence>(touching) || py::isinstance<py::str>(touching))
              throw py::type_error("touching must be a sequence of fingers (names or indices) or None");
            else
              for (const auto& f : touching.cast<py::sequence>()) t.push_back(finger_arg(h, f));
            const Clearance c = hand_clearance(h, q_arg(h, q), py_convert::vector(center, "ball_center", 3), radius, t);
            return py::make_tuple(c.distance, c.pair);
          },
          py::arg("q"), py::arg("ball_center"), py::arg("ball_radius"), py::arg("touching") = py::none(),
          "(gap, pair): the smallest gap (m, negative: penetration) between bodies that must not touch:\n"
          "the ball and every hand primitive but the fingertips of `touching` (default: all fingers),\n"
          "different fingers, and fingers and palm.")
      .def(
          "collision_primitives",
          [](const HandModel& h, const py::handle& q) {
            const auto T = h.link_poses(q_arg(h, q));
            py::list out;
            const char* kinds[] = {"sphere", "cylinder", "box"};
            for (std::size_t l = 0; l < h.links().size(); ++l)
              for (const auto& p : h.links()[l].collisions) {
                py::dict d;
                d["link"] = h.links()[l].name;
                d["finger"] = h.links()[l].finger;
                d["kind"] = kinds[static_cast<int>(p.kind)];
                d["pose"] = Eigen::Matrix4d((T[l] * p.origin).matrix());
                d["radius"] = p.radius;
                d["length"] = p.length;
                d["size"] = p.size;
                out.append(d);
              }
            return out;
          },
          py::arg("q"), "The collision primitives placed in the world at q (dicts: link, kind, pose, sizes).");
}
