#include <pybind11/native_enum.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "sim/contact_dict.hpp"
#include "ndacatch/trial/scenario.hpp"
#include "ndacatch/trial/trial.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/world_scene.hpp"
#include "vision/vision_args.hpp"

namespace py = pybind11;
using namespace ndacatch;

namespace {
void init_outcome(py::module_& m) {
  py::native_enum<Outcome>(m, "Outcome", "enum.Enum",
                           "How a catching trial ended (see ndacatch/trial/referee.hpp); .name is its JSON string.")
      .value("caught", Outcome::Caught, "Held by two fingers, the thumb among them, hold_time after first contact.")
      .value("missed", Outcome::Missed, "Never between two fingers: flew past or glanced off.")
      .value("bounced_off", Outcome::BouncedOff, "Between two fingers, then away from the hand.")
      .value("dropped", Outcome::Dropped, "Touched the hand, then fell onto the table.")
      .value("late", Outcome::Late, "The hand was not on its planned motion when the ball arrived.")
      .value("lost_track", Outcome::LostTrack, "The tracker lost the ball before the line-2 decision.")
      .value("out_of_reach", Outcome::OutOfReach, "Arm mode: no reachable grasp near the predicted crossing.")
      .value("slipped", Outcome::Slipped, "Held by the thumb and another finger, then lost before the judging time.")
      .finalize();
}
}  // namespace

void init_trial(py::module_& m) {
  init_outcome(m);

  py::class_<TrialDraw>(m, "TrialDraw", "What one trial drew from its seed (the scenario's perturbations).")
      .def_readonly("lateral_velocity", &TrialDraw::lateral_velocity, "m/s along y at the bounce.")
      .def_readonly("release_offset", &TrialDraw::release_offset, "m, added to the release position.")
      .def_readonly("speed_scale", &TrialDraw::speed_scale, "Scales the release velocity and spin.")
      .def_readonly("spin_offset", &TrialDraw::spin_offset, "rad/s, added to the release spin.")
      .def_readonly("restitution", &TrialDraw::restitution, "Of the ball.")
      .def_readonly("friction", &TrialDraw::friction, "Of the ball (on the table).")
      .def_property_readonly("contact", [](const TrialDraw& d) { return contact_dict(d.contact); },
                             "The ball on the hand (pair values), as drawn.")
      .def_readonly("drag_coefficient", &TrialDraw::drag_coefficient, "Of the air, as drawn.")
      .def_readonly("lift_max", &TrialDraw::lift_max, "The Magnus lift's plateau, as drawn.")
      .def_readonly("camera_noise_std", &TrialDraw::camera_noise_std, "Gray levels.")
      .def_readonly("extra_latency", &TrialDraw::extra_latency, "Ticks added to the control latency.")
      .def("to_dict", [](const TrialDraw& d) {
        py::dict o;
        o["lateral_velocity"] = d.lateral_velocity;
        o["release_offset"] = std::vector<double>(d.release_offset.data(), d.release_offset.data() + 3);
        o["speed_scale"] = d.speed_scale;
        o["spin_offset"] = std::vector<double>(d.spin_offset.data(), d.spin_offset.data() + 3);
        o["restitution"] = d.restitution;
        o["friction"] = d.friction;
        o["contact"] = contact_dict(d.contact);
        o["drag_coefficient"] = d.drag_coefficient;
        o["lift_max"] = d.lift_max;
        o["camera_noise_std"] = d.camera_noise_std;
        o["extra_latency"] = d.extra_latency;
        return o;
      }, "The draw as a JSON-ready dict.");
  m.def("draw_perturbations", &draw_perturbations, py::arg("scenario"), py::arg("seed"),
        "The perturbations trial `seed` of `scenario` draws.");

  py::class_<TrialResult>(m, "TrialResult", "The result of one catching trial (see ndacatch.run_trial).")
      .def_readonly("outcome", &TrialResult::outcome, "An ndacatch.Outcome.")
      .def_readonly("detail", &TrialResult::detail, "Why, for some outcomes (else empty).")
      .def_readonly("seed", &TrialResult::seed, "The trial's seed.")
      .def_readonly("t_line1", &TrialResult::t_line1, "The controller's line-1 decision (s; NaN: none).")
      .def_readonly("t_line2", &TrialResult::t_line2, "The controller's line-2 decision (s; NaN: none).")
      .def_readonly("t_contact", &TrialResult::t_contact, "First contact of the ball with the hand (s).")
      .def_readonly("t_close", &TrialResult::t_close, "Start of the closing (s).")
      .def_readonly("t_arrival", &TrialResult::t_arrival, "Arrival at line 3 predicted at line 2.")
      .def_readonly("z1", &TrialResult::z1, "Measured height at line 1 (m).")
      .def_readonly("z2", &TrialResult::z2, "Measured height at line 2 (m).")
      .def_readonly("candidate", &TrialResult::candidate, "The plan's candidate used (-1: none).")
      .def_readonly("candidate_line1", &TrialResult::candidate_line1, "The candidate picked at line 1.")
      .def_readonly("sigma_planned", &TrialResult::sigma_planned, "sigma of the candidate used.")
      .def_readonly("sigma_achieved", &TrialResult::sigma_achieved, "Caught: sigma of the grasp held.")
      .def_readonly("epsilon_achieved", &TrialResult::epsilon_achieved,
                    "Caught: epsilon (L1, hard fingers, 8-edge cones, nominal fingertip friction) of the grasp "
                    "held; 0 without force closure.")
      .def_readonly("catch_point", &TrialResult::catch_point, "The ball's centre when judged (m).")
      .def_readonly("fingers_holding", &TrialResult::fingers_holding, "Fingers touching the ball when judged.")
      .def_readonly("duration", &TrialResult::duration, "Simulated seconds run.")
      .def_readonly("draw", &TrialResult::draw, "The perturbations this trial drew.")
      .def_readonly("lateral_deviation", &TrialResult::lateral_deviation,
                    "True y where the ball's free flight crosses line 3 (m), extrapolated from line 2.")
      .def_readonly("dropped_frames", &TrialResult::dropped_frames, "Camera frames dropped.")
      .def_readonly("reach_error", &TrialResult::reach_error,
                    "Arm mode: distance (m) of the chosen grasp from the predicted crossing at line 2.")
      .def_readonly("arm_limit_excess", &TrialResult::arm_limit_excess,
                    "Largest excess of an arm joint beyond its position limit over the trial (m or rad).")
      .def_readonly("arm_speed_ratio", &TrialResult::arm_speed_ratio,
                    "Largest |arm joint velocity| / its velocity limit over the trial.")
      .def_readonly("arm_peak_acceleration", &TrialResult::arm_peak_acceleration,
                    "Largest acceleration of a linear arm stage over the trial, averaged over 10 ms (m/s^2).")
      .def_readonly("arm_acceleration_ratio", &TrialResult::arm_acceleration_ratio,
                    "Largest 10 ms-averaged arm joint acceleration / its limit over the trial.")
      .def_readonly("first_link", &TrialResult::first_link, "The hand link the ball touched first ('' without contact).")
      .def_readonly("contact_speed", &TrialResult::contact_speed,
                    "Relative speed of the ball and the touched link's point at first contact (m/s; NaN without).")
      .def_readonly("contact_normal_speed", &TrialResult::contact_normal_speed,
                    "The speed at which they approached along the contact normal (m/s, > 0).")
      .def_readonly("peak_impact_force", &TrialResult::peak_impact_force,
                    "Largest total ball-hand normal force of any tick after first contact (N).")
      .def_readonly("held_time", &TrialResult::held_time,
                    "First contact to the ball leaving the hand, or to the judging time (s).")
      .def_property_readonly("arm_q", [](const TrialResult& r) { return r.log.arm_q; },
                             "1 kHz log of the arm's coordinates (N, n_arm_joints).")
      .def_property_readonly("arm_q_target", [](const TrialResult& r) { return r.log.arm_q_target; },
                             "1 kHz log of the arm's targets.")
      .def_property_readonly("t", [](const TrialResult& r) { return r.log.t; }, "1 kHz log: time (s).")
      .def_property_readonly("ball_true", [](const TrialResult& r) { return r.log.ball_true; },
                             "1 kHz log: the ball's centre (m).")
      .def_property_readonly("ball_measured", [](const TrialResult& r) { return r.log.ball_measured; },
                             "The tracker's estimate on y = 0 (NaN while lost).")
      .def_property_readonly("confidence", [](const TrialResult& r) { return r.log.confidence; },
                             "1 kHz log: the tracker's confidence.")
      .def_property_readonly("q", [](const TrialResult& r) { return r.log.q; }, "1 kHz log: joint angles (rad).")
      .def_property_readonly("q_target", [](const TrialResult& r) { return r.log.q_target; },
                             "1 kHz log: joint targets (rad).")
      .def_property_readonly("phase", [](const TrialResult& r) { return r.log.phase; },
                             "0 standby, 1 pre-shape, 2 catching, 3 holding.")
      .def_property_readonly("stage_times_us", [](const TrialResult& r) {
        py::dict d;
        d["physics"] = r.times.physics;
        d["render"] = r.times.render;
        d["track"] = r.times.track;
        d["control"] = r.times.control;
        d["phase"] = r.times.phase;
        return d;
      }, "Per-tick durations (us) of each stage, and each tick's phase (as `phase`), when run with time_stages=True.");

  // Camera (vision) meets a World's scene (trial) here, so the method is added to the class now.
  py::object camera = m.attr("Camera");
  camera.attr("render") = py::cpp_function(
      [](const Camera& c, const World& w, double noise_std, std::uint64_t seed) {
        return py_vision::render_image(
            c, make_scene(w.hand(), w.q(), w.ball_position(), w.ball_velocity(), w.options()), noise_std, seed);
      },
      py::name("render"), py::is_method(camera), py::arg("world"), py::arg("noise_std") = 0.0, py::arg("seed") = 0,
      "The image this camera sees of a World now (H x W uint8, H x W x 3 for colour).");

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
        o.skip_unread_vision = !log;  // logs show what the cameras saw on every tick
        return run_trial(s, hand, plan, seed, o);
      },
      py::arg("scenario"), py::arg("hand"), py::arg("plan"), py::arg("seed"), py::arg("log") = true,
      py::arg("time_stages") = false, py::call_guard<py::gil_scoped_release>(),
      "The C++ trial loop; use ndacatch.run_trial. With log=True the cameras run on every tick (the\n"
      "logs hold every measurement); without logs they stop once the controller reads them no more\n"
      "(the same outcome).");
}
