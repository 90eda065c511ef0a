#include <algorithm>
#include <iterator>
#include <optional>
#include <utility>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "ndacatch/trial/manipulation_run.hpp"

namespace py = pybind11;
using namespace ndacatch;

namespace {

py::dict task_dict(const TaskResult& t) {
  py::dict d;
  d["name"] = t.name;
  d["attempted"] = t.attempted;
  d["success"] = t.success;
  d["held"] = t.held;
  d["planned_duration"] = t.planned_duration;
  d["task_time"] = t.task_time;
  d["tracking_error"] = t.tracking_error;
  d["tracking_error_deg"] = t.tracking_error_deg;
  d["final_error"] = t.final_error;
  d["final_error_deg"] = t.final_error_deg;
  d["slip"] = t.slip;
  d["friction_margin"] = t.friction_margin;
  return d;
}

py::dict result_dict(const ManipulationResult& r) {
  py::list tasks;
  for (const auto& t : r.tasks) tasks.append(task_dict(t));
  py::dict log;
  log["t"] = r.log.t;
  log["commanded"] = r.log.commanded;
  log["achieved"] = r.log.achieved;
  log["estimated"] = r.log.estimated;
  log["task"] = r.log.task;
  py::dict d;
  d["tasks"] = tasks;
  d["sigma_start"] = r.sigma_start;
  d["estimate_error"] = r.estimate_error;
  d["estimate_error_deg"] = r.estimate_error_deg;
  d["log"] = log;
  return d;
}

// The settings' numbers by name: what keyword overrides set and settings_dict reports.
constexpr std::pair<const char*, double ManipulationSettings::*> kNumbers[] = {
    {"translation", &ManipulationSettings::translation},   {"rotation_deg", &ManipulationSettings::rotation_deg},
    {"budget", &ManipulationSettings::budget},             {"tolerance", &ManipulationSettings::tolerance},
    {"tolerance_deg", &ManipulationSettings::tolerance_deg}, {"speed_fraction", &ManipulationSettings::speed_fraction},
    {"feedback_hz", &ManipulationSettings::feedback_hz},   {"squeeze_deg", &ManipulationSettings::squeeze_deg},
    {"grip_force", &ManipulationSettings::grip_force},     {"settle", &ManipulationSettings::settle},
};

// ManipulationSettings from keyword overrides (tasks=[...], budget=0.3, ...).
ManipulationSettings settings_from(ManipulationSettings s, const py::dict& kw) {
  for (const auto& [key, value] : kw) {
    const std::string k = py::str(key);
    const auto number = std::find_if(std::begin(kNumbers), std::end(kNumbers), [&](const auto& n) { return k == n.first; });
    if (number != std::end(kNumbers)) s.*(number->second) = py_convert::scalar(value, number->first);
    else if (k == "tasks") s.tasks = value.cast<std::vector<std::string>>();
    else if (k == "grasps") s.grasps = value.cast<std::vector<std::string>>();
    else if (k == "sensing") s.sensing = value.cast<std::string>();
    else if (k == "one_task_per_trial") {
      if (!py::isinstance<py::bool_>(value)) throw py::value_error("manipulation: one_task_per_trial must be True or False");
      s.one_task_per_trial = value.cast<bool>();
    }
    else throw py::value_error("manipulation: unknown setting '" + k + "'");
  }
  validate(s);
  return s;
}

py::dict settings_dict(const ManipulationSettings& s) {
  py::dict d;
  d["tasks"] = s.tasks;
  d["grasps"] = s.grasps;
  for (const auto& [name, member] : kNumbers) d[name] = s.*member;
  d["one_task_per_trial"] = s.one_task_per_trial;
  d["sensing"] = s.sensing;
  return d;
}

}  // namespace

void init_manipulation_run(py::module_& m) {
  auto scenario = py::reinterpret_borrow<py::class_<Scenario>>(m.attr("Scenario"));
  scenario.def_property_readonly(
      "manipulation", [](const Scenario& s) { return settings_dict(s.manipulation); },
      "The [manipulation] section: tasks, grasps, translation, rotation_deg, budget, tolerances, ...");

  m.def(
      "_manipulate",
      [](World& world, const py::dict& settings, bool log, std::optional<Eigen::Vector3d> ball_guess) {
        const ManipulationSettings s = settings_from(ManipulationSettings{}, settings);
        const Eigen::Vector3d guess = ball_guess.value_or(Eigen::Vector3d::Constant(NAN));
        if (ball_guess && !guess.allFinite()) throw py::value_error("manipulate: ball_guess contains NaN or infinite values");
        ManipulationResult r;
        {
          py::gil_scoped_release release;
          r = manipulate(world, s, log, guess);
        }
        return result_dict(r);
      },
      py::arg("world"), py::arg("settings"), py::arg("log") = true, py::arg("ball_guess") = py::none(),
      "The C++ manipulation; use ndacatch.manipulate.");
  m.def(
      "_run_manipulation_trial",
      [](const Scenario& sc, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed, const py::dict& settings,
         bool log) {
        Scenario s = sc;
        s.manipulation = settings_from(sc.manipulation, settings);
        TrialOptions o;
        o.log = log;
        ManipulationTrial r;
        {
          py::gil_scoped_release release;
          r = run_manipulation_trial(s, hand, plan, seed, o);
        }
        return py::make_tuple(r.trial, r.manipulated ? py::object(result_dict(r.manipulation)) : py::object(py::none()));
      },
      py::arg("scenario"), py::arg("hand"), py::arg("plan"), py::arg("seed"), py::arg("settings"), py::arg("log") = true,
      "A catching trial and, if caught, the manipulation on its world: (TrialResult, dict or None).\n"
      "Use ndacatch.run_trial(..., manipulate=...).");
}
