// The compiled core of ndacatch; python/ndacatch re-exports it.
#include <pybind11/pybind11.h>

namespace py = pybind11;

void init_contact(py::module_& m);
void init_grasp_matrix(py::module_& m);
void init_jacobian(py::module_& m);
void init_grasp_properties(py::module_& m);
void init_manipulability(py::module_& m);
void init_grasp_quality(py::module_& m);
void init_contact_forces(py::module_& m);
void init_grasp_stiffness(py::module_& m);
void init_robust_quality(py::module_& m);
void init_hand_model(py::module_& m);
void init_fingertip_ik(py::module_& m);
void init_hand_collision(py::module_& m);
void init_urdf(py::module_& m);
void init_catch_planner(py::module_& m);
void init_world(py::module_& m);
void init_camera(py::module_& m);
void init_render(py::module_& m);
void init_blob_tracker(py::module_& m);
void init_triangulation(py::module_& m);
void init_scenario(py::module_& m);
void init_trial(py::module_& m);
void init_trial_stepping(py::module_& m);
void init_trial_batch(py::module_& m);
void init_manipulation_controller(py::module_& m);
void init_manipulation_run(py::module_& m);

PYBIND11_MODULE(_core, m) {
  m.doc() = "ndacatch C++ core: grasp analysis (seed 001), manipulability (seed 000), the hand model and the catching-grasp planner.";
  m.attr("__version__") = NDACATCH_VERSION;
  init_contact(m);
  init_grasp_matrix(m);
  init_jacobian(m);
  init_grasp_properties(m);
  init_manipulability(m);
  init_grasp_quality(m);
  init_contact_forces(m);
  init_grasp_stiffness(m);
  init_robust_quality(m);
  init_hand_model(m);
  init_fingertip_ik(m);
  init_hand_collision(m);
  init_urdf(m);
  init_catch_planner(m);
  init_world(m);
  init_camera(m);
  init_render(m);
  init_blob_tracker(m);
  init_triangulation(m);
  init_scenario(m);
  init_trial(m);
  init_trial_stepping(m);
  init_trial_batch(m);
  init_manipulation_controller(m);
  init_manipulation_run(m);
}
