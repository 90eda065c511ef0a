#include <pybind11/stl.h>

#include <algorithm>

#include "convert.hpp"
#include "ndacatch/sim/world.hpp"

namespace py = pybind11;
using namespace ndacatch;

namespace {

// motors={"joint1": {"stall_torque": ..., "no_load_speed": ..., "peak_torque": ...,
// "viscous_friction": ..., "coulomb_friction": ...}, "joint2": ..., "joint3": ..., and for an
// arm "arm_y", "arm_z", "arm_roll"}: the motor model on, every group given.
MotorOptions motors_from_dict(const HandModel& hand, const py::dict& d) {
  MotorOptions o;
  o.enabled = true;
  const std::pair<const char*, MotorParams*> groups[] = {{"joint1", &o.joint1}, {"joint2", &o.joint2},
                                                         {"joint3", &o.joint3}, {"arm_y", &o.arm_y},
                                                         {"arm_z", &o.arm_z},   {"arm_roll", &o.arm_roll}};
  for (const auto& item : d) {
    const std::string k = py::str(item.first);
    if (std::none_of(std::begin(groups), std::end(groups), [&](const auto& g) { return k == g.first; }))
      throw py::type_error("motors: unknown joint group '" + k + "'");
  }
  for (const auto& [name, p] : groups) {
    const bool arm_group = std::string(name).rfind("arm_", 0) == 0;
    if (!d.contains(name)) {
      if (arm_group && hand.n_arm_joints() == 0) continue;
      throw py::type_error(std::string("motors: missing the joint group '") + name + "'");
    }
    const py::dict g = d[name].cast<py::dict>();
    const std::pair<const char*, double*> fields[] = {{"stall_torque", &p->stall_torque},
                                                      {"no_load_speed", &p->no_load_speed},
                                                      {"peak_torque", &p->peak_torque},
                                                      {"viscous_friction", &p->viscous_friction},
                                                      {"coulomb_friction", &p->coulomb_friction}};
    for (const auto& item : g) {
      const std::string k = py::str(item.first);
      const auto f = std::find_if(std::begin(fields), std::end(fields), [&](const auto& x) { return k == x.first; });
      if (f == std::end(fields)) throw py::type_error(std::string("motors.") + name + ": unknown key '" + k + "'");
      *f->second = py_convert::scalar(item.second, (std::string("motors.") + name + "." + k).c_str());
    }
  }
  return o;
}

// Keyword overrides of WorldOptions, e.g. World(ball_mass=0.06, release_velocity=(-2, 0, 0)).
WorldOptions options_from_kwargs(const HandModel& hand, const py::kwargs& kw) {
  WorldOptions o;
  auto num = [&](const char* key, double& field) {
    if (kw.contains(key)) field = py_convert::scalar(kw[key], key);
  };
  auto vec3 = [&](const char* key, Eigen::Vector3d& field) {
    if (kw.contains(key)) field = py_convert::vector(kw[key], key, 3);
  };
  static const char* known[] = {"ball_radius", "ball_mass", "ball_restitution", "ball_friction",
                                "ball_rolling_friction", "ball_spinning_friction", "table_top_z",
                                "table_restitution", "table_friction", "release_position", "release_velocity",
                                "release_spin", "dt", "gravity", "q_initial", "servo_bandwidth_hz", "servo_damping_ratio",
                                "joint1_acceleration", "flexion_acceleration", "arm_q_initial",
                                "arm_linear_acceleration", "arm_angular_acceleration", "ball_inertia_factor",
                                "fingertip_restitution", "fingertip_friction", "link_restitution", "link_friction",
                                "air_density", "drag_coefficient", "lift_slope", "lift_max", "motors", "arm_added_mass",
                                "arm_mode"};
  for (const auto& item : kw) {
    const std::string k = py::str(item.first);
    if (std::find_if(std::begin(known), std::end(known), [&](const char* s) { return k == s; }) == std::end(known))
      throw py::type_error("World() got an unknown option '" + k + "'");
  }
  num("ball_radius", o.ball.radius);
  num("ball_mass", o.ball.mass);
  num("ball_restitution", o.ball.restitution);
  num("ball_friction", o.ball.friction);
  num("ball_rolling_friction", o.ball.rolling_friction);
  num("ball_spinning_friction", o.ball.spinning_friction);
  num("ball_inertia_factor", o.ball.inertia_factor);
  num("fingertip_restitution", o.contact.fingertip.restitution);
  num("fingertip_friction", o.contact.fingertip.friction);
  num("link_restitution", o.contact.link.restitution);
  num("link_friction", o.contact.link.friction);
  num("air_density", o.air.density);
  num("drag_coefficient", o.air.drag_coefficient);
  num("lift_slope", o.air.lift_slope);
  num("lift_max", o.air.lift_max);
  num("table_top_z", o.table.top_z);
  num("table_restitution", o.table.restitution);
  num("table_friction", o.table.friction);
  vec3("release_position", o.release.position);
  vec3("release_velocity", o.release.velocity);
  vec3("release_spin", o.release.spin);
  num("dt", o.dt);
  vec3("gravity", o.gravity);
  num("servo_bandwidth_hz", o.servo.bandwidth_hz);
  num("servo_damping_ratio", o.servo.damping_ratio);
  num("joint1_acceleration", o.servo.joint1_acceleration);
  num("flexion_acceleration", o.servo.flexion_acceleration);
  num("arm_linear_acceleration", o.servo.arm_linear_acceleration);
  num("arm_angular_acceleration", o.servo.arm_angular_acceleration);
  if (kw.contains("motors")) o.motor = motors_from_dict(hand, kw["motors"].cast<py::dict>());
  if (kw.contains("arm_added_mass")) {
    const Eigen::VectorXd m = py_convert::vector(kw["arm_added_mass"], "arm_added_mass", 2);
    o.arm.enabled = true;
    o.arm.y_added_mass = m(0);
    o.arm.z_added_mass = m(1);
  }
  if (kw.contains("arm_mode")) {  // (hz, damping[, input_shaping])
    const py::tuple t = py::tuple(kw["arm_mode"]);
    if (t.size() < 2 || t.size() > 3) throw py::type_error("arm_mode must be (mode_hz, damping[, input_shaping])");
    o.arm.enabled = true;
    o.arm.mode_hz = py_convert::scalar(t[0], "arm_mode[0]");
    o.arm.mode_damping = py_convert::scalar(t[1], "arm_mode[1]");
    if (t.size() == 3) o.arm.input_shaping = t[2].cast<bool>();
  }
  if (kw.contains("q_initial")) o.q_initial = py_convert::vector(kw["q_initial"], "q_initial", hand.n_joints());
  if (kw.contains("arm_q_initial")) o.arm_q_initial = py_convert::vector(kw["arm_q_initial"], "arm_q_initial", hand.n_arm_joints());
  return o;
}

}  // namespace

void init_world(py::module_& m) {
  py::class_<WorldContact>(m, "WorldContact", "One contact of the ball with the hand, the table or the backdrop.")
      .def_readonly("body", &WorldContact::body, "'table', 'backdrop' or the hand link's name.")
      .def_readonly("link", &WorldContact::link, "Hand link index (-1: not the hand).")
      .def_readonly("finger", &WorldContact::finger, "Finger index of that link (-1: palm or not the hand).")
      .def_readonly("point", &WorldContact::point, "Contact point on the ball (world, m).")
      .def_readonly("normal", &WorldContact::normal, "Unit normal from the other body into the ball.")
      .def_readonly("normal_force", &WorldContact::normal_force, "Normal force of the last step (N).")
      .def_readonly("tangential_force", &WorldContact::tangential_force, "Friction force on the ball of the last step (N, world).")
      .def_readonly("depth", &WorldContact::depth, "Penetration depth (m).")
      .def("__repr__", [](const WorldContact& c) {
        return "WorldContact(" + c.body + ", force=" + std::to_string(c.normal_force) + " N)";
      });

  py::class_<World>(m, "World",
                    "The 1 kHz Bullet world: table, backdrop, a 62 mm rubber ball released from a stand, and the\n"
                    "hand as a fixed-base multibody built from the hand model, position servoed within its\n"
                    "URDF torque and velocity limits. Keyword options: ball_radius, ball_mass, ball_restitution,\n"
                    "ball_friction, ball_rolling_friction, ball_spinning_friction, table_top_z, table_restitution,\n"
                    "table_friction, release_position, release_velocity, release_spin, dt, gravity, q_initial,\n"
                    "servo_bandwidth_hz, servo_damping_ratio, joint1_acceleration, flexion_acceleration,\n"
                    "arm_q_initial, arm_linear_acceleration, arm_angular_acceleration; motors (a dict of joint\n"
                    "groups joint1, joint2, joint3 [, arm_y, arm_z, arm_roll] -> dict of stall_torque,\n"
                    "no_load_speed, peak_torque, viscous_friction, coulomb_friction: the motor model on) and\n"
                    "arm_added_mass ((y, z) kg added to the stages' carriages), arm_mode ((mode_hz, damping[,\n"
                    "input_shaping]): the z stage's structural mode); ball_inertia_factor, fingertip_restitution,\n"
                    "fingertip_friction, link_restitution, link_friction, air_density, drag_coefficient, lift_slope,\n"
                    "lift_max. The defaults are the ideal world; scenarios/paper.toml is realistic.")
      .def(py::init([](const py::object& hand, const py::kwargs& kw) {
             if (hand.is_none()) {
               const py::object nda = py::module_::import("ndacatch").attr("Hand").attr("nda")();
               const HandModel& h = nda.cast<const HandModel&>();
               return std::make_unique<World>(h, options_from_kwargs(h, kw));
             }
             if (!py::isinstance<HandModel>(hand)) throw py::type_error("hand must be an ndacatch.Hand");
             const HandModel& h = hand.cast<const HandModel&>();
             return std::make_unique<World>(h, options_from_kwargs(h, kw));
           }),
           py::arg("hand") = py::none())
      .def("step", &World::step, py::arg("n") = 1, py::call_guard<py::gil_scoped_release>(),
           "Advance n ticks of dt (default 1 ms), one Bullet step each.")
      .def("reset", &World::reset, "Back to t = 0: the ball on its stand, the hand at q_initial.")
      .def_property_readonly("time", &World::time, "Simulated time (s).")
      .def_property_readonly("steps", &World::steps)
      .def_property_readonly("dt", [](const World& w) { return w.options().dt; })
      .def(
          "set_ball",
          [](World& w, const py::handle& p, const py::handle& v, const py::handle& s) {
            w.set_ball(py_convert::vector(p, "position", 3), py_convert::vector(v, "velocity", 3),
                       py_convert::vector(s, "spin", 3));
          },
          py::arg("position"), py::arg("velocity"), py::arg("spin") = py::make_tuple(0.0, 0.0, 0.0),
          "Place the ball with a velocity (m/s) and spin (rad/s).")
      .def_property_readonly("ball_position", &World::ball_position)
      .def_property_readonly("ball_velocity", &World::ball_velocity)
      .def_property_readonly("ball_spin", &World::ball_spin)
      .def_property_readonly("ball_radius", [](const World& w) { return w.options().ball.radius; })
      .def_property_readonly("q", &World::q, "Joint positions (rad).")
      .def_property_readonly("qd", &World::qd, "Joint velocities (rad/s).")
      .def_property_readonly("q_reference", [](const World& w) { return w.reference().position(); },
                             "The rate-limited reference the servos follow.")
      .def_property_readonly("joint_targets", [](const World& w) { return w.reference().target(); })
      .def(
          "set_joint_targets",
          [](World& w, const py::handle& q) {
            w.set_joint_targets(py_convert::vector(q, "q", w.hand().n_joints()));
          },
          py::arg("q"),
          "Joint targets (rad), reached along a reference within the velocity and acceleration limits.")
      .def(
          "set_hand_state",
          [](World& w, const py::handle& q) { w.set_hand_state(py_convert::vector(q, "q", w.hand().n_joints())); },
          py::arg("q"), "Teleport the hand to q, at rest.")
      .def_property_readonly("arm_q", &World::arm_q, "Arm joint positions (m or rad; empty for a hand alone).")
      .def_property_readonly("arm_qd", &World::arm_qd, "Arm joint velocities (m/s or rad/s).")
      .def_property_readonly("arm_targets", [](const World& w) { return w.arm_reference().target(); })
      .def(
          "set_arm_targets",
          [](World& w, const py::handle& q) {
            w.set_arm_targets(py_convert::vector(q, "arm_q", w.hand().n_arm_joints()));
          },
          py::arg("arm_q"), "Arm targets, reached within the velocity and acceleration limits (clamped to the range).")
      .def(
          "set_arm_state",
          [](World& w, const py::handle& q) { w.set_arm_state(py_convert::vector(q, "arm_q", w.hand().n_arm_joints())); },
          py::arg("arm_q"), "Teleport the arm to arm_q, at rest (ValueError outside the limits).")
      .def("contacts", &World::contacts, "Every contact of the ball now.")
      .def_property_readonly("hand", &World::hand, py::return_value_policy::reference_internal);
}
