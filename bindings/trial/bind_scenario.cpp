#include <pybind11/native_enum.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "sim/contact_dict.hpp"
#include "ndacatch/control/mode.hpp"
#include "ndacatch/parsers/scenario_toml.hpp"
#include "ndacatch/trial/hand_eye.hpp"
#include "ndacatch/trial/scenario.hpp"

namespace py = pybind11;
using namespace ndacatch;

namespace {

Scenario with_mode(const Scenario& s, Mode mode) {
  Scenario c = s;
  c.mode = mode;
  validate(c);
  return c;
}

// The scenario's settings as plain dicts, for reports and plots.
void def_setting_dicts(py::class_<Scenario>& c) {
  c.def_property_readonly("camera", [](const Scenario& s) {
    py::dict d;
    d["width"] = s.camera.width;
    d["height"] = s.camera.height;
    d["rate_hz"] = s.camera.rate_hz;
    d["noise_std"] = s.camera.noise_std;
    d["noise_model"] = s.camera.noise_model == NoiseModel::Independent ? "independent" : "fixed_field";
    d["exposure"] = s.camera.exposure;
    d["subframes"] = s.camera.subframes;
    d["pixel_area"] = s.camera.pixel_area;
    const CalibrationSpread& k = s.camera.calibration;
    py::dict cal;
    cal["seed"] = s.camera.calibration_seed;
    cal["focal_std"] = k.focal;
    cal["principal_point_std"] = k.principal_point;
    cal["rotation_std"] = k.rotation;
    cal["translation_std"] = k.translation;
    cal["k1_std"] = k.k1;
    cal["hand_eye"] = s.camera.hand_eye;
    d["calibration"] = cal;
    return d;
  }, "The camera settings (width, height, rate_hz, noise_std, noise_model, exposure, subframes, pixel_area, and "
     "calibration: "
     "seed, the spreads focal_std, principal_point_std (px), rotation_std (rad), translation_std (m), k1_std, and "
     "hand_eye: the stereo points corrected by the rig's hand-eye calibration).");
  c.def_property_readonly("control", [](const Scenario& s) {
    py::dict d;
    d["rate_hz"] = s.control.rate_hz;
    d["latency_ticks"] = s.control.latency_ticks;
    d["preshape_open_deg"] = s.control.preshape_open_deg;
    d["close_lead"] = s.control.close_lead;
    d["squeeze_deg"] = s.control.squeeze_deg;
    d["hold_time"] = s.control.hold_time;
    d["reach_tolerance"] = s.control.reach_tolerance;
    d["squeeze_delay"] = s.control.squeeze_delay;
    d["close_sigma"] = s.control.close_sigma;
    d["replan_while_closing"] = s.control.replan_while_closing;
    d["grasp_margin"] = s.control.grasp_margin;
    d["catch_bandwidth_hz"] = s.control.catch_bandwidth_hz;
    d["catch_damping_ratio"] = s.control.catch_damping_ratio;
    d["catch_impedance_delay"] = s.control.catch_impedance_delay;
    d["catch_squeeze_deg"] = s.control.catch_squeeze_deg;
    d["catch_impedance_in_predictive"] = s.control.catch_impedance_in_predictive;
    d["arm_aim_offset_y"] = s.control.arm_aim_offset_y;
    d["arm_aim_offset_z"] = s.control.arm_aim_offset_z;
    return d;
  }, "The controller's settings (the catching levers close_sigma, replan_while_closing, grasp_margin, "
     "catch_bandwidth_hz, catch_damping_ratio, catch_impedance_delay, catch_squeeze_deg and the arm's "
     "arm_aim_offset_y, arm_aim_offset_z: docs/catching.md).");
  c.def_property_readonly("perturbations", [](const Scenario& s) {
    const Perturbations& P = s.perturbations;
    py::dict d;
    d["lateral_velocity_std"] = P.lateral_velocity_std;
    d["release_position_std"] = P.release_position_std;
    d["release_speed_std"] = P.release_speed_std;
    d["release_spin_std"] = P.release_spin_std;
    d["restitution_std"] = P.restitution_std;
    d["friction_std"] = P.friction_std;
    d["camera_noise_std"] = P.camera_noise_std;
    d["dropped_frames"] = P.dropped_frames;
    d["extra_latency_max"] = P.extra_latency_max;
    d["lateral_velocity_max"] = P.lateral_velocity_max;
    d["hand_restitution_std"] = P.hand_restitution_std;
    d["hand_friction_std"] = P.hand_friction_std;
    d["drag_coefficient_std"] = P.drag_coefficient_std;
    d["lift_std"] = P.lift_std;
    return d;
  }, "The per-trial random spreads.");
}

// The world's physics as plain dicts: the ball on the hand, the air, the drives, the arm.
void def_world_dicts(py::class_<Scenario>& c) {
  c.def_property_readonly("contact", [](const Scenario& s) { return contact_dict(s.world.contact); }, "The ball on the hand, nominal pair values (fingertip_/link_ restitution and friction).");
  c.def_property_readonly("air", [](const Scenario& s) {
    const AirParams& a = s.world.air;
    py::dict d;
    d["density"] = a.density;
    d["drag_coefficient"] = a.drag_coefficient;
    d["lift_slope"] = a.lift_slope;
    d["lift_max"] = a.lift_max;
    return d;
  }, "The air, nominal (density kg/m^3, drag_coefficient, lift_slope, lift_max).");
  c.def_property_readonly("motor", [](const Scenario& s) {
    const MotorOptions& m = s.world.motor;
    py::dict d;
    d["enabled"] = m.enabled;
    d["velocity_loop_hz"] = m.velocity_loop_hz;
    for (const auto& [name, p] : {std::pair<const char*, const MotorParams*>{"joint1", &m.joint1},
                                  {"joint2", &m.joint2}, {"joint3", &m.joint3}, {"arm_y", &m.arm_y},
                                  {"arm_z", &m.arm_z}, {"arm_roll", &m.arm_roll}}) {
      py::dict g;
      g["stall_torque"] = p->stall_torque;
      g["no_load_speed"] = p->no_load_speed;
      g["peak_torque"] = p->peak_torque;
      g["viscous_friction"] = p->viscous_friction;
      g["coulomb_friction"] = p->coulomb_friction;
      d[name] = g;
    }
    return d;
  }, "The [motor] section: enabled, and per joint group the drive's output-side figures.");
  c.def_property_readonly("arm_structure", [](const Scenario& s) {
    py::dict d;
    d["enabled"] = s.world.arm.enabled;
    d["y_added_mass"] = s.world.arm.y_added_mass;
    d["z_added_mass"] = s.world.arm.z_added_mass;
    d["mode_hz"] = s.world.arm.mode_hz;
    d["mode_damping"] = s.world.arm.mode_damping;
    d["input_shaping"] = s.world.arm.input_shaping;
    return d;
  }, "The [arm] section: enabled, the mass (kg) each stage carries beyond the URDF's, the structural mode.");
}

}  // namespace

void init_scenario(py::module_& m) {
  py::native_enum<Mode>(m, "Mode", "enum.Enum", "The catching strategy of a scenario; .name is its TOML/JSON string.")
      .value("paper", Mode::Paper, "The seed's strategy: one camera, the plane y = 0.")
      .value("predictive", Mode::Predictive, "Stereo, a ballistic estimator and lateral candidates.")
      .value("arm", Mode::Arm, "Predictive, with the hand on an arm carried to the predicted crossing.")
      .finalize();

  py::class_<Scenario> c(m, "Scenario",
                         "A catching scenario read from TOML (see python/ndacatch/data/scenarios/paper.toml).");
  c.def_readonly("name", &Scenario::name, "The scenario's name.")
      .def_readonly("mode", &Scenario::mode, "The catching strategy (an ndacatch.Mode).")
      .def_readonly("hand_urdf", &Scenario::hand_urdf, "The hand URDF (empty: the built-in NDA Hand).")
      .def_readonly("arm_urdf", &Scenario::arm_urdf, "Arm mode: the arm URDF (empty: the built-in catching stage).")
      .def_readonly("duration", &Scenario::duration, "Simulated seconds per trial.")
      .def_property_readonly("planner", &planner_options,
                             "PlannerOptions of the catching grasps in this mode (predictive adds the lateral rows).")
      .def_property_readonly("lines", [](const Scenario& s) {
        return py::make_tuple(s.control.x1, s.control.x2, s.planner.x_c);
      }, "(x1, x2, x3) in m.")
      .def_property_readonly("ball_radius", [](const Scenario& s) { return s.world.ball.radius; }, "m.")
      .def_property_readonly("table_top_z", [](const Scenario& s) { return s.world.table.top_z; }, "m.")
      .def_property_readonly("release", [](const Scenario& s) {
        return py::make_tuple(s.world.release.position, s.world.release.velocity, s.world.release.spin);
      }, "(position, velocity, spin) of the ball at t = 0.");
  def_setting_dicts(c);
  def_world_dicts(c);
  c.def("with_mode", &with_mode, py::arg("mode"), "A copy in another mode (an ndacatch.Mode).")
      .def(
          "with_mode",
          [](const Scenario& s, const std::string& mode) {
            Mode parsed;
            try {
              parsed = mode_from_string(mode);
            } catch (const std::invalid_argument& e) {
              throw std::invalid_argument(std::string("scenario: ") + e.what());
            }
            return with_mode(s, parsed);
          },
          py::arg("mode"), "A copy in another mode, named as in TOML: 'paper', 'predictive' or 'arm'.")
      .def("__repr__", [](const Scenario& s) {
        return "Scenario('" + s.name + "', mode='" + to_string(s.mode) + "')";
      });

  m.def("_load_scenario_file", &load_scenario_file, py::arg("path"), "The Scenario of a TOML file.");
  m.def("_load_scenario_string", &load_scenario_string, py::arg("text"), py::arg("source") = "<string>",
        "The Scenario of TOML text (`source` names it in error messages).");
  m.def(
      "hand_eye_correction",
      [](const Scenario& s) {
        const HandEyeCorrection& c = hand_eye_correction(s);  // the map the trials apply
        py::dict d;
        d["A"] = c.A;
        d["b"] = c.b;
        d["points"] = c.points;
        d["rms_before"] = c.rms_before;
        d["rms_after"] = c.rms_after;
        return d;
      },
      py::arg("scenario"),
      "The hand-eye calibration of a predictive-mode scenario's stereo pair (docs/realism.md, Sensing):\n"
      "known = A @ triangulated + b, fitted over the points a held ball is imaged at, with the RMS error\n"
      "(m) of those points before and after. The identity (no points) in paper mode. The trials apply it\n"
      "when [camera.calibration] hand_eye = true.");
}
