#include <pybind11/stl.h>

#include "convert.hpp"
#include "ndacatch/planning/catch_planner.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_catch_planner(py::module_& m) {
  py::enum_<PlannerObjective>(m, "PlannerObjective", "What plan_catch_grasps maximises at each catching point.")
      .value("SIGMA", PlannerObjective::Sigma, "Seed 000's manipulability sigma (the default).")
      .value("EPSILON_L1", PlannerObjective::EpsilonL1, "Ferrari-Canny epsilon of the L1 wrench space.")
      .value("EPSILON_LINF", PlannerObjective::EpsilonLinf, "Epsilon of the L-infinity wrench space.")
      .value("VOLUME_L1", PlannerObjective::VolumeL1, "Volume of the L1 wrench space.")
      .value("WEIGHTED", PlannerObjective::Weighted, "sigma_weight * sigma + epsilon_weight * epsilon_l1.");

  py::class_<PlannerOptions>(m, "PlannerOptions", "Options of plan_catch_grasps (see ndacatch.planning).")
      .def(py::init<>(), "The defaults of the seed's set-up.")
      .def_readwrite("ball_radius", &PlannerOptions::ball_radius, "m.")
      .def_readwrite("x_c", &PlannerOptions::x_c, "Line 3 (m).")
      .def_readwrite("y_c", &PlannerOptions::y_c, "The vertical plane of the flight (m).")
      .def_readwrite("z_c", &PlannerOptions::z_c, "Catching heights (m); empty: -0.020 ... 0.020 every 2 mm.")
      .def_readwrite("y_extra", &PlannerOptions::y_extra, "Lateral rows beyond y_c (m), for the predictive modes.")
      .def_readwrite("primary_angles_deg", &PlannerOptions::primary_angles_deg,
                     "Each finger's primary contact angle on the ring, from +y toward +z.")
      .def_readwrite("offset_limit_deg", &PlannerOptions::offset_limit_deg, "Bound on the contact offsets |u|, |v|.")
      .def_readwrite("poorest", &PlannerOptions::poorest,
                     "Minimise the objective instead (deliberately poor grasps, for experiments; default False).")
      .def_readwrite("model", &PlannerOptions::model, "The contact model.")
      .def_readwrite("min_clearance", &PlannerOptions::min_clearance,
                     "Required gap between bodies not meant to touch (m).")
      .def_readwrite("standby_open_deg", &PlannerOptions::standby_open_deg,
                     "Joint 2 of every finger opened this much at standby.")
      .def_readwrite("ball_speed_x", &PlannerOptions::ball_speed_x, "v_x of eq. (6) (m/s, toward the hand).")
      .def_readwrite("x2", &PlannerOptions::x2, "Line 2 (m).")
      .def_readwrite("max_evaluations", &PlannerOptions::max_evaluations,
                     "Per COBYLA start (two starts per candidate).")
      .def_readwrite("objective", &PlannerOptions::objective, "What is maximised (PlannerObjective; default SIGMA).")
      .def_readwrite("friction", &PlannerOptions::friction,
                     "Friction coefficient of the wrench-space objectives and of the reported epsilon_l1.")
      .def_readwrite("cone_edges", &PlannerOptions::cone_edges, "Edges of each linearised friction cone.")
      .def_readwrite("sigma_weight", &PlannerOptions::sigma_weight, "Weight of sigma in WEIGHTED.")
      .def_readwrite("epsilon_weight", &PlannerOptions::epsilon_weight, "Weight of epsilon_l1 in WEIGHTED.");

  py::class_<CatchCandidate>(m, "_CatchCandidate", "One catching point's grasp (see ndacatch.Candidate).")
      .def_readonly("y_c", &CatchCandidate::y_c, "m.")
      .def_readonly("z_c", &CatchCandidate::z_c, "m.")
      .def_readonly("ball_center", &CatchCandidate::ball_center, "(x_c, y_c, z_c) in m.")
      .def_readonly("feasible", &CatchCandidate::feasible,
                    "A grasp within the bounds exists (IK, limits, no penetration).")
      .def_readonly("primary_feasible", &CatchCandidate::primary_feasible, "The primary grasp itself is feasible.")
      .def_readonly("reason", &CatchCandidate::reason, "Why not, when infeasible (or why the primary is not).")
      .def_readonly("sigma_primary", &CatchCandidate::sigma_primary,
                    "sigma at the primary grasp (NaN when infeasible).")
      .def_readonly("sigma", &CatchCandidate::sigma, "sigma at the optimum.")
      .def_readonly("epsilon_l1", &CatchCandidate::epsilon_l1,
                    "Ferrari-Canny epsilon (L1) at the optimum, with the options' friction (NaN when infeasible).")
      .def_readonly("objective", &CatchCandidate::objective, "The maximised objective at the optimum.")
      .def_readonly("offsets_deg", &CatchCandidate::offsets_deg, "Per contact: latitude u, longitude v.")
      .def_readonly("contact_points", &CatchCandidate::contact_points, "3 x m, world (m).")
      .def_readonly("contact_normals", &CatchCandidate::contact_normals, "3 x m, inward.")
      .def_readonly("q_goal", &CatchCandidate::q_goal, "The grasp configuration (rad).")
      .def_readonly("clearance", &CatchCandidate::clearance, "Smallest gap at the optimum (m).")
      .def_readonly("evaluations", &CatchCandidate::evaluations, "Grasp evaluations spent.");

  py::class_<CatchPlan>(m, "_CatchPlan", "The C++ catching-grasp plan (see ndacatch.Plan).")
      .def_readonly("options", &CatchPlan::options, "The options planned with.")
      .def_readonly("candidates", &CatchPlan::candidates, "One per catching point.")
      .def_readonly("q_standby", &CatchPlan::q_standby, "Mean of the feasible q_goal, joint 2 opened.")
      .def_readonly("transition_times", &CatchPlan::transition_times,
                    "Candidates x joints: |q_goal - q_standby| / velocity limit (s).")
      .def_readonly("dt_max", &CatchPlan::dt_max, "The largest transition time (s).")
      .def_readonly("x1", &CatchPlan::x1, "Line 1 from eq. (6) (m).")
      .def_readonly("x2", &CatchPlan::x2, "Line 2 (m).")
      .def_readonly("x3", &CatchPlan::x3, "Line 3 (m).");

  m.def("_plan_catch_grasps", &plan_catch_grasps, py::arg("hand"), py::arg("options"),
        py::call_guard<py::gil_scoped_release>(), "The C++ planner; use ndacatch.plan_catch_grasps.");
  m.def("line1_position", &line1_position, py::arg("v_x"), py::arg("dt_max"), py::arg("x_c"),
        "Seed 000 eq. (6): x1 = -v_x * dt_max + x_c.");
}
