// N trials stepped in one call with the GIL released: the core of
// ndacatch.envs.CatchVectorEnv.
#include <pybind11/eigen.h>

#include "ndacatch/trial/trial_batch.hpp"

namespace py = pybind11;
using namespace ndacatch;

void init_trial_batch(py::module_& m) {
  py::class_<TrialBatch>(m, "TrialBatch",
                         "N trials of one scenario stepped together by a pool of C++ threads (see "
                         "ndacatch/trial/trial_batch.hpp); the scenario, hand and plan are kept alive by it.")
      .def(py::init([](const Scenario& sc, const HandModel& hand, const CatchPlan& plan, int size, int threads,
                       bool skip_hold_vision, bool skip_unread_vision) {
             TrialOptions o;
             o.skip_hold_vision = skip_hold_vision;
             o.skip_unread_vision = skip_unread_vision;
             return std::make_unique<TrialBatch>(sc, hand, plan, size, threads, o);
           }),
           py::arg("scenario"), py::arg("hand"), py::arg("plan"), py::arg("size"), py::arg("threads"),
           py::arg("skip_hold_vision") = false, py::arg("skip_unread_vision") = false, py::keep_alive<1, 2>(),
           py::keep_alive<1, 3>(), py::keep_alive<1, 4>(),
           "`size` trials, none started, stepped by `threads` threads in all (the caller's among them). The\n"
           "cameras run on every tick, but not in the built-in controller's hold with skip_hold_vision, nor\n"
           "where it reads no frame with skip_unread_vision (run_trial's cameras; see Trial).")
      .def_property_readonly("size", &TrialBatch::size, "Trials in the batch.")
      .def_property_readonly("threads", &TrialBatch::threads, "Threads stepping them.")
      .def_property_readonly("observation_size", &TrialBatch::observation_size, "Length of one observation row.")
      .def_property_readonly("action_size", &TrialBatch::action_size, "n_joints + n_arm_joints.")
      .def("step", &TrialBatch::step, py::arg("actions"), py::arg("restart"), py::arg("seeds"),
           py::arg("observations"), py::arg("outcomes"), py::call_guard<py::gil_scoped_release>(),
           "One tick of every trial. actions (size, action_size) float64; restart (size,) bool: start that trial "
           "anew on seeds[i] (uint64), its action ignored; writes observations (size, observation_size) float64 "
           "C-contiguous and outcomes (size,) int32: -1 running, else the int of its ndacatch.Outcome.")
      .def(
          "result",
          [](TrialBatch& b, int i) {
            if (i < 0 || i >= b.size())
              throw std::invalid_argument("i must be in [0, " + std::to_string(b.size()) + "), got " + std::to_string(i));
            Trial* t = b.trial(i);
            if (!t) throw std::invalid_argument("trial " + std::to_string(i) + " has not started");
            return t->result();
          },
          py::arg("i"), "The TrialResult of trial i so far (without logs).");
}
