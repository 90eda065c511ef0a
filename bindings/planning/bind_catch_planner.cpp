#include <pybind11/stl.h>

#include "convert.hpp"
#include "ndacatch/planning/catch_planner.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_catch_planner(py::module_& m) {
  py::class_<PlannerOptions>(m, "PlannerOptions", "Options of plan_catch_grasps (see ndacatch.planning).")
      .def(py::init<>())
      .def_readwrite("ball_radius", &PlannerOptions::ball_radius)
      .def_readwrite("x_c", &PlannerOptions::x_c)
      .def_readwrite("y_c", &PlannerOptions::y_c)
      .def_readwrite("z_c", &PlannerOptions::z_c)
      .def_readwrite("y_extra", &PlannerOptions::y_extra)
      .def_readwrite("primary_angles_deg", &PlannerOptions::primary_angles_deg)
      .def_readwrite("offset_limit_deg", &PlannerOptions::offset_limit_deg)
      .def_readwrite("model", &PlannerOptions::model)
      .def_readwrite("min_clearance", &PlannerOptions::min_clearance)
      .def_readwrite("standby_open_deg", &PlannerOptions::standby_open_deg)
      .def_readwrite("ball_speed_x", &PlannerOptions::ball_speed_x)
      .def_readwrite("x2", &PlannerOptions::x2)
      .def_readwrite("max_evaluations", &PlannerOptions::max_evaluations);

  py::class_<CatchCandidate>(m, "_CatchCandidate")
      .def_readonly("y_c", &CatchCandidate::y_c)
      .def_readonly("z_c", &CatchCandidate::z_c)
      .def_readonly("ball_center", &CatchCandidate::ball_center)
      .def_readonly("feasible", &CatchCandidate::feasible)
      .def_readonly("primary_feasible", &CatchCandidate::primary_feasible)
      .def_readonly("reason", &CatchCandidate::reason)
      .def_readonly("sigma_primary", &CatchCandidate::sigma_primary)
      .def_readonly("sigma", &CatchCandidate::sigma)
      .def_readonly("offsets_deg", &CatchCandidate::offsets_deg)
      .def_readonly("contact_points", &CatchCandidate::contact_points)
      .def_readonly("contact_normals", &CatchCandidate::contact_normals)
      .def_readonly("q_goal", &CatchCandidate::q_goal)
      .def_readonly("clearance", &CatchCandidate::clearance)
      .def_readonly("evaluations", &CatchCandidate::evaluations);

  py::class_<CatchPlan>(m, "_CatchPlan")
      .def_readonly("options", &CatchPlan::options)
      .def_readonly("candidates", &CatchPlan::candidates)
      .def_readonly("q_standby", &CatchPlan::q_standby)
      .def_readonly("transition_times", &CatchPlan::transition_times)
      .def_readonly("dt_max", &CatchPlan::dt_max)
      .def_readonly("x1", &CatchPlan::x1)
      .def_readonly("x2", &CatchPlan::x2)
      .def_readonly("x3", &CatchPlan::x3);

  m.def("_plan_catch_grasps", &plan_catch_grasps, py::arg("hand"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>(), "The C++ planner; use ndacatch.plan_catch_grasps.");
  m.def("line1_position", &line1_position, py::arg("v_x"), py::arg("dt_max"), py::arg("x_c"),
        "Seed 000 eq. (6): x1 = -v_x * dt_max + x_c.");
}
