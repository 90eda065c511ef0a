// One trial stepped from Python (environments, recordings), the observation
// vector a policy gets, and the phase controller as a policy of that vector.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/observation_vector.hpp"
#include "ndacatch/trial/trial.hpp"
#include "ndacatch/vision/blob_tracker.hpp"
#include "ndacatch/vision/camera.hpp"

namespace py = pybind11;
using namespace ndacatch;

namespace {

using ConstVector = Eigen::Ref<const Eigen::VectorXd>;

// The phase controller of a scenario deciding from observation vectors
// (observation_vector.hpp), as it decides inside a Trial from the same values.
class ObservationController {
 public:
  ObservationController(const Scenario& sc, const HandModel& hand, const CatchPlan& plan)
      : controller_(plan, hand, sc.control, sc.mode), n_(hand.n_joints()), n_arm_(hand.n_arm_joints()) {}
  Eigen::VectorXd act(const ConstVector& observation) {
    if (observation.size() != observation_size(n_, n_arm_))
      throw std::invalid_argument("observation must have " + std::to_string(observation_size(n_, n_arm_)) +
                                  " values, got " + std::to_string(observation.size()));
    const Eigen::VectorXd& q = controller_.update(read_ball_observation(observation));
    Eigen::VectorXd action(n_ + n_arm_);
    action << q, controller_.arm_targets();
    return action;
  }
  void reset() { controller_.reset(); }
  const PhaseController& controller() const { return controller_; }

 private:
  PhaseController controller_;
  int n_, n_arm_;
};

// A camera's image now, (height, width) or (height, width, 3) for colour.
py::array_t<std::uint8_t> image_array(const Trial& t, int camera) {
  const std::vector<std::uint8_t>& img = t.image(camera);
  const Camera& c = t.camera(camera);
  std::vector<py::ssize_t> shape{c.height(), c.width()};
  if (c.channels() > 1) shape.push_back(c.channels());
  py::array_t<std::uint8_t> out(shape);
  std::copy(img.begin(), img.end(), out.mutable_data());
  return out;
}

void def_trial_stepping(py::class_<Trial>& c) {
  c.def("tick", &Trial::tick, py::call_guard<py::gil_scoped_release>(),
        "One 1 kHz tick with the phase controller's command; False once the trial has ended.")
      .def("begin_tick", &Trial::begin_tick, py::call_guard<py::gil_scoped_release>(),
           "The first half of a tick: physics, cameras, tracker, estimate (the observation is then this tick's).")
      .def("end_tick", py::overload_cast<>(&Trial::end_tick), py::call_guard<py::gil_scoped_release>(),
           "The second half with the phase controller's command: record and judge; False once ended.")
      .def(
          "end_tick",
          [](Trial& t, const ConstVector& q_target, const ConstVector& arm_target) {
            const Eigen::VectorXd q = q_target, arm = arm_target;
            py::gil_scoped_release release;
            return t.end_tick(q, arm);
          },
          py::arg("q_target"), py::arg("arm_target"),
          "The second half with the caller's joint targets (n_joints rad) and arm targets (n_arm_joints; empty "
          "for a hand alone) in place of the controller's, after the same latency; False once ended.")
      .def_property_readonly("done", &Trial::done, "True once the referee decided or the duration ran out.")
      .def_property_readonly("ticks", &Trial::ticks, "Ticks run so far.")
      .def("result", &Trial::result, "The TrialResult so far (the outcome as judged now).")
      .def_property_readonly("world", py::overload_cast<>(&Trial::world), py::return_value_policy::reference_internal,
                             "The trial's World (its true state).")
      .def_property_readonly("phase", [](const Trial& t) { return static_cast<int>(t.controller().phase()); },
                             "The phase controller's phase: 0 standby, 1 pre-shape, 2 catching, 3 holding.");
}

void def_trial_sensing(py::class_<Trial>& c) {
  c.def(
       "observation_vector",
       [](const Trial& t, py::object out) {
         const HandModel& h = t.world().hand();
         const int n = observation_size(h.n_joints(), h.n_arm_joints());
         if (out.is_none()) out = py::array_t<double>(n);
         auto a = out.cast<py::array_t<double, py::array::c_style>>();
         if (a.ndim() != 1 || a.shape(0) != n || !a.writeable() || !out.is(a))
           throw py::type_error("out must be a writable float64 array of shape (" + std::to_string(n) + ",)");
         write_observation(t.observation(), t.world(), Eigen::Map<Eigen::VectorXd>(a.mutable_data(), n));
         return out;
       },
       py::arg("out") = py::none(),
       "This tick's observation vector (see ndacatch/trial/observation_vector.hpp: t, found, ball estimate, "
       "prediction_valid, t_cross, y, z, vx at line 3, q, qd, arm_q, arm_qd), written into `out` if given.")
      .def_property_readonly("cameras", &Trial::cameras, "1, or 2 for the stereo pair of the predictive modes.")
      .def("image", &image_array, py::arg("camera") = 0,
           "This tick's image of a camera (height, width) uint8, a copy.")
      .def("camera", &Trial::camera, py::arg("camera") = 0, py::return_value_policy::copy,
           "A camera's nominal model (the tracker's; the images include the drawn calibration error).")
      .def("measurement", &Trial::measurement, py::arg("camera") = 0,
           "What the tracker measured in this tick's image of a camera (a BallMeasurement).");
}

}  // namespace

void init_trial_stepping(py::module_& m) {
  py::class_<Trial> c(m, "Trial",
                      "One catching trial stepped a tick at a time (what run_trial runs to the end); the scenario, "
                      "hand and plan are kept alive by it. See ndacatch.envs for the Gymnasium environment.");
  c.def(py::init([](const Scenario& sc, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed, bool log,
                    bool time_stages, bool skip_hold_vision, bool skip_unread_vision) {
          TrialOptions o;
          o.log = log;
          o.time_stages = time_stages;
          o.skip_hold_vision = skip_hold_vision;
          o.skip_unread_vision = skip_unread_vision;  // off by default: a policy sees the ball on every tick
          return std::make_unique<Trial>(sc, hand, plan, seed, o);
        }),
        py::arg("scenario"), py::arg("hand"), py::arg("plan"), py::arg("seed"), py::arg("log") = true,
        py::arg("time_stages") = false, py::arg("skip_hold_vision") = false, py::arg("skip_unread_vision") = false,
        py::keep_alive<1, 2>(), py::keep_alive<1, 3>(), py::keep_alive<1, 4>(),
        "Trial `seed` of `scenario` with its hand and plan (ndacatch.catching.scenario_hand / scenario_plan), "
        "before its first tick. The cameras run on every tick; skip_hold_vision stops them for the built-in "
        "controller's hold (from the ball's planned arrival on), skip_unread_vision wherever that controller "
        "reads no frame (run_trial's cameras). Skipped ticks see nothing: found 0, images as last rendered.");
  def_trial_stepping(c);
  def_trial_sensing(c);

  m.attr("OBSERVATION_BALL_SIZE") = kBallObservationSize;
  // The controller's phases by value (a Trial's phase, the logs' phase column).
  py::tuple phases(kPhaseCount);
  for (int p = 0; p < kPhaseCount; ++p) phases[p] = to_string(static_cast<Phase>(p));
  m.attr("PHASES") = phases;
  m.def("observation_size", &observation_size, py::arg("n_joints"), py::arg("n_arm"),
        "Length of a Trial's observation vector for a hand with n_joints and an arm with n_arm joints.");

  py::class_<ObservationController>(m, "PhaseController",
                                    "The seed's phase controller (ndacatch/control/phase_controller.hpp) of a "
                                    "scenario, deciding from Trial observation vectors.")
      .def(py::init<const Scenario&, const HandModel&, const CatchPlan&>(), py::arg("scenario"), py::arg("hand"),
           py::arg("plan"), py::keep_alive<1, 2>(), py::keep_alive<1, 3>(), py::keep_alive<1, 4>(),
           "The controller a Trial of this scenario, hand and plan runs.")
      .def("act", &ObservationController::act, py::arg("observation"),
           "One tick: the observation vector in, the command out (n_joints joint targets, then the arm's).")
      .def("reset", &ObservationController::reset, "Back to standby, as before a trial.")
      .def_property_readonly("phase",
                             [](const ObservationController& c) { return static_cast<int>(c.controller().phase()); },
                             "0 standby, 1 pre-shape, 2 catching, 3 holding.");
}
