#include <pybind11/stl.h>

#include "convert.hpp"
#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/parsers/scenario_toml.hpp"
#include "ndacatch/trial/scenario.hpp"
#include "ndacatch/trial/trial.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/world_scene.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_trial(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "A catching scenario read from TOML (see python/ndacatch/data/scenarios/paper.toml).")
      .def_readonly("name", &Scenario::name)
      .def_readonly("mode", &Scenario::mode)
      .def_readonly("hand_urdf", &Scenario::hand_urdf)
      .def_readonly("arm_urdf", &Scenario::arm_urdf, "Arm mode: the arm URDF (empty: the built-in catching stage).")
      .def_readonly("duration", &Scenario::duration)
      .def_property_readonly("planner", &planner_options,
                             "PlannerOptions of the catching grasps in this mode (predictive adds the lateral rows).")
      .def_property_readonly("lines", [](const Scenario& s) {
        return py::make_tuple(s.control.x1, s.control.x2, s.planner.x_c);
      }, "(x1, x2, x3) in m.")
      .def_property_readonly("ball_radius", [](const Scenario& s) { return s.world.ball.radius; })
      .def_property_readonly("table_top_z", [](const Scenario& s) { return s.world.table.top_z; })
      .def_property_readonly("release", [](const Scenario& s) {
        return py::make_tuple(s.world.release.position, s.world.release.velocity, s.world.release.spin);
      }, "(position, velocity, spin) of the ball at t = 0.")
      .def_property_readonly("camera", [](const Scenario& s) {
        py::dict d;
        d["width"] = s.camera.width;
        d["height"] = s.camera.height;
        d["rate_hz"] = s.camera.rate_hz;
        d["noise_std"] = s.camera.noise_std;
        d["exposure"] = s.camera.exposure;
        return d;
      })
      .def_property_readonly("control", [](const Scenario& s) {
        py::dict d;
        d["rate_hz"] = s.control.rate_hz;
        d["latency_ticks"] = s.control.latency_ticks;
        d["preshape_open_deg"] = s.control.preshape_open_deg;
        d["close_lead"] = s.control.close_lead;
        d["squeeze_deg"] = s.control.squeeze_deg;
        d["hold_time"] = s.control.hold_time;
        d["reach_tolerance"] = s.control.reach_tolerance;
        return d;
      })
      .def_property_readonly("perturbations", [](const Scenario& s) {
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
        return d;
      })
      .def(
          "with_mode",
          [](const Scenario& s, const std::string& mode) {
            Scenario c = s;
            c.mode = mode;
            validate(c);
            return c;
          },
          py::arg("mode"), "A copy in another mode ('paper', 'predictive' or 'arm').")
      .def("__repr__", [](const Scenario& s) { return "Scenario('" + s.name + "', mode='" + s.mode + "')"; });

  py::class_<TrialDraw>(m, "TrialDraw", "What one trial drew from its seed (the scenario's perturbations).")
      .def_readonly("lateral_velocity", &TrialDraw::lateral_velocity)
      .def_readonly("release_offset", &TrialDraw::release_offset)
      .def_readonly("speed_scale", &TrialDraw::speed_scale)
      .def_readonly("spin_offset", &TrialDraw::spin_offset)
      .def_readonly("restitution", &TrialDraw::restitution)
      .def_readonly("friction", &TrialDraw::friction)
      .def_readonly("camera_noise_std", &TrialDraw::camera_noise_std)
      .def_readonly("extra_latency", &TrialDraw::extra_latency)
      .def("to_dict", [](const TrialDraw& d) {
        py::dict o;
        o["lateral_velocity"] = d.lateral_velocity;
        o["release_offset"] = std::vector<double>(d.release_offset.data(), d.release_offset.data() + 3);
        o["speed_scale"] = d.speed_scale;
        o["spin_offset"] = std::vector<double>(d.spin_offset.data(), d.spin_offset.data() + 3);
        o["restitution"] = d.restitution;
        o["friction"] = d.friction;
        o["camera_noise_std"] = d.camera_noise_std;
        o["extra_latency"] = d.extra_latency;
        return o;
      });
  m.def("draw_perturbations", &draw_perturbations, py::arg("scenario"), py::arg("seed"),
        "The perturbations trial `seed` of `scenario` draws.");

  m.def("_load_scenario_file", &load_scenario_file, py::arg("path"));
  m.def("_load_scenario_string", &load_scenario_string, py::arg("text"), py::arg("source") = "<string>");

  py::class_<TrialResult>(m, "TrialResult", "The result of one catching trial (see ndacatch.run_trial).")
      .def_readonly("outcome", &TrialResult::outcome,
                    "'caught', 'missed', 'bounced_off', 'dropped', 'late', 'lost_track' or 'out_of_reach'.")
      .def_readonly("detail", &TrialResult::detail)
      .def_readonly("seed", &TrialResult::seed)
      .def_readonly("t_line1", &TrialResult::t_line1)
      .def_readonly("t_line2", &TrialResult::t_line2)
      .def_readonly("t_contact", &TrialResult::t_contact)
      .def_readonly("t_close", &TrialResult::t_close)
      .def_readonly("t_arrival", &TrialResult::t_arrival, "Arrival at line 3 predicted at line 2.")
      .def_readonly("z1", &TrialResult::z1)
      .def_readonly("z2", &TrialResult::z2)
      .def_readonly("candidate", &TrialResult::candidate)
      .def_readonly("candidate_line1", &TrialResult::candidate_line1)
      .def_readonly("sigma_planned", &TrialResult::sigma_planned)
      .def_readonly("sigma_achieved", &TrialResult::sigma_achieved)
      .def_readonly("catch_point", &TrialResult::catch_point)
      .def_readonly("fingers_holding", &TrialResult::fingers_holding)
      .def_readonly("duration", &TrialResult::duration)
      .def_readonly("draw", &TrialResult::draw, "The perturbations this trial drew.")
      .def_readonly("lateral_deviation", &TrialResult::lateral_deviation,
                    "True y where the ball's free flight crosses line 3 (m), extrapolated from line 2.")
      .def_readonly("dropped_frames", &TrialResult::dropped_frames)
      .def_readonly("reach_error", &TrialResult::reach_error,
                    "Arm mode: distance (m) of the chosen grasp from the predicted crossing at line 2.")
      .def_readonly("arm_limit_excess", &TrialResult::arm_limit_excess,
                    "Largest excess of an arm joint beyond its position limit over the trial (m or rad).")
      .def_readonly("arm_speed_ratio", &TrialResult::arm_speed_ratio,
                    "Largest |arm joint velocity| / its velocity limit over the trial.")
      .def_property_readonly("arm_q", [](const TrialResult& r) { return r.log.arm_q; },
                             "1 kHz log of the arm's coordinates (N, n_arm_joints).")
      .def_property_readonly("arm_q_target", [](const TrialResult& r) { return r.log.arm_q_target; })
      .def_property_readonly("t", [](const TrialResult& r) { return r.log.t; }, "1 kHz log: time (s).")
      .def_property_readonly("ball_true", [](const TrialResult& r) { return r.log.ball_true; })
      .def_property_readonly("ball_measured", [](const TrialResult& r) { return r.log.ball_measured; },
                             "The tracker's estimate on y = 0 (NaN while lost).")
      .def_property_readonly("confidence", [](const TrialResult& r) { return r.log.confidence; })
      .def_property_readonly("q", [](const TrialResult& r) { return r.log.q; })
      .def_property_readonly("q_target", [](const TrialResult& r) { return r.log.q_target; })
      .def_property_readonly("phase", [](const TrialResult& r) { return r.log.phase; },
                             "0 standby, 1 pre-shape, 2 catching, 3 holding.")
      .def_property_readonly("stage_times_us", [](const TrialResult& r) {
        py::dict d;
        d["physics"] = r.times.physics;
        d["render"] = r.times.render;
        d["track"] = r.times.track;
        d["control"] = r.times.control;
        return d;
      });

  m.def(
      "world_scene",
      [](const World& w) {
        return make_scene(w.hand(), w.q(), w.ball_position(), w.ball_velocity(), w.options());
      },
      py::arg("world"), "The render Scene of a World now (ball bright, hand, table and backdrop dark).");
  m.def(
      "scene_at",
      [](const Scenario& s, const HandModel& hand, const py::handle& q, const py::handle& ball, bool presentation) {
        SceneColors colors;
        if (presentation) colors = SceneColors{245, 160, 130, 110, 70};  // lighter, for people rather than the tracker
        return make_scene(hand, py_convert::vector(q, "q", hand.n_joints()), py_convert::vector(ball, "ball", 3),
                          Eigen::Vector3d::Zero(), s.world, colors);
      },
      py::arg("scenario"), py::arg("hand"), py::arg("q"), py::arg("ball"), py::arg("presentation") = false,
      "The render Scene of a scenario's world with the hand at q and the ball at `ball` (to redraw logs);\n"
      "presentation=True uses lighter colours for pictures.");

  m.def(
      "_run_trial",
      [](const Scenario& s, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed, bool log,
         bool time_stages) {
        TrialOptions o;
        o.log = log;
        o.time_stages = time_stages;
        return run_trial(s, hand, plan, seed, o);
      },
      py::arg("scenario"), py::arg("hand"), py::arg("plan"), py::arg("seed"), py::arg("log") = true,
      py::arg("time_stages") = false, py::call_guard<py::gil_scoped_release>());
}
