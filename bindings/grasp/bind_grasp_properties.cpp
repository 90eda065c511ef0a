#include "convert.hpp"
#include "ndacatch/grasp/grasp_properties.hpp"

namespace py = pybind11;
using namespace ndacatch;

namespace {

py::dict analysis_dict(const GraspAnalysis& a) {
  py::dict d;
  for (const auto& [k, v] : {std::pair<const char*, bool>{"sufficient", a.sufficient},
                             {"indeterminate", a.indeterminate},
                             {"defective", a.defective},
                             {"redundant", a.redundant},
                             {"motion_controllable", a.motion_controllable},
                             {"internal_forces_controllable", a.internal_forces_controllable}})
    d[k] = v;
  for (const auto& [k, v] : {std::pair<const char*, int>{"n_v", a.n_v},
                             {"l", a.l},
                             {"n_q", a.n_q},
                             {"rank_G", a.rank_G},
                             {"rank_J", a.rank_J},
                             {"rank_GJ", a.rank_GJ},
                             {"dim_null_G", a.dim_null_G},
                             {"dim_null_Gt", a.dim_null_Gt},
                             {"dim_null_J", a.dim_null_J},
                             {"dim_null_Jt", a.dim_null_Jt}})
    d[k] = v;
  d["dim_uncontrollable_internal"] = a.uncontrollable_internal.cols();
  return d;
}

std::string analysis_repr(const GraspAnalysis& a) {
  auto yn = [](bool b) { return b ? "True" : "False"; };
  return std::string("GraspAnalysis(sufficient=") + yn(a.sufficient) +
         ", indeterminate=" + yn(a.indeterminate) + ", defective=" + yn(a.defective) +
         ", redundant=" + yn(a.redundant) + ", motion_controllable=" + yn(a.motion_controllable) +
         ", internal_forces_controllable=" + yn(a.internal_forces_controllable) +
         ", rank_G=" + std::to_string(a.rank_G) + ", rank_GJ=" + std::to_string(a.rank_GJ) + ")";
}

}  // namespace

void init_grasp_properties(py::module_& m) {
  m.attr("DEFAULT_RTOL") = kDefaultRtol;

  py::class_<GraspAnalysis>(m, "GraspAnalysis",
                            "Grasp properties of (G, J) read from null spaces (seed 001, section 3).")
      .def_readonly("n_v", &GraspAnalysis::n_v, "Object twist dimension (rows of G).")
      .def_readonly("l", &GraspAnalysis::l, "Contact rows (columns of G, rows of J).")
      .def_readonly("n_q", &GraspAnalysis::n_q, "Joints (columns of J).")
      .def_readonly("rank_G", &GraspAnalysis::rank_G)
      .def_readonly("rank_J", &GraspAnalysis::rank_J)
      .def_readonly("rank_GJ", &GraspAnalysis::rank_GJ)
      .def_readonly("dim_null_G", &GraspAnalysis::dim_null_G)
      .def_readonly("dim_null_Gt", &GraspAnalysis::dim_null_Gt)
      .def_readonly("dim_null_J", &GraspAnalysis::dim_null_J)
      .def_readonly("dim_null_Jt", &GraspAnalysis::dim_null_Jt)
      .def_readonly("sufficient", &GraspAnalysis::sufficient,
                    "N(G) != 0: internal (squeezing) forces exist.")
      .def_readonly("indeterminate", &GraspAnalysis::indeterminate,
                    "N(G^T) != 0: the object can move while the contacts stay still.")
      .def_readonly("defective", &GraspAnalysis::defective,
                    "N(J^T) != 0: contact forces that no joint torque produces or balances.")
      .def_readonly("redundant", &GraspAnalysis::redundant,
                    "N(J) != 0: joint motions that do not move the contacts.")
      .def_readonly("motion_controllable", &GraspAnalysis::motion_controllable,
                    "rank GJ = rank G = n_v.")
      .def_readonly("internal_forces_controllable", &GraspAnalysis::internal_forces_controllable,
                    "N(G) ∩ N(J^T) = 0 (true also when N(G) = 0: there is nothing to control).")
      .def_readonly("null_G", &GraspAnalysis::null_G, "Orthonormal basis of N(G), (l, dim).")
      .def_readonly("null_Gt", &GraspAnalysis::null_Gt, "Orthonormal basis of N(G^T), (n_v, dim).")
      .def_readonly("null_J", &GraspAnalysis::null_J, "Orthonormal basis of N(J), (n_q, dim).")
      .def_readonly("null_Jt", &GraspAnalysis::null_Jt, "Orthonormal basis of N(J^T), (l, dim).")
      .def_readonly("uncontrollable_internal", &GraspAnalysis::uncontrollable_internal,
                    "Orthonormal basis of N(G) ∩ N(J^T), (l, dim): internal forces the joints "
                    "cannot control.")
      .def("to_dict", &analysis_dict, "The booleans and dimensions as a dict (JSON-ready).")
      .def("__repr__", &analysis_repr);

  m.def(
      "analyze_grasp",
      [](const py::handle& G, const py::handle& J, const py::handle& rtol) {
        return analyze_grasp(py_convert::matrix(G, "G"), py_convert::matrix(J, "J"),
                             py_convert::scalar(rtol, "rtol"));
      },
      py::arg("G"), py::arg("J"), py::arg("rtol") = kDefaultRtol,
      "Grasp properties of G (n_v, l) and J (l, n_q).\n\n"
      "A singular value counts toward a rank when it exceeds rtol times the largest one.\n"
      "Returns a GraspAnalysis: sufficient, indeterminate, defective, redundant,\n"
      "motion_controllable, internal_forces_controllable, ranks, null-space dimensions and\n"
      "orthonormal bases (null_G, null_Gt, null_J, null_Jt, uncontrollable_internal).");

  py::class_<ArmHandAnalysis>(m, "ArmHandAnalysis",
                              "HO and AHO grasp properties and seed 001's conditions (5.5), (6.2), "
                              "(6.3).")
      .def_readonly("hand", &ArmHandAnalysis::hand, "GraspAnalysis of (G, J_HO).")
      .def_readonly("arm_hand", &ArmHandAnalysis::arm_hand, "GraspAnalysis of (G, [J_HO J_a]).")
      .def_readonly("n_qa", &ArmHandAnalysis::n_qa, "Arm joints.")
      .def_readonly("lhs_5_5", &ArmHandAnalysis::lhs_5_5,
                    "dim N(J_AHO) - dim N(J_HO) + dim N(J_HO^T).")
      .def_readonly("condition_5_5", &ArmHandAnalysis::condition_5_5,
                    "lhs_5_5 == n_qa, the exact form of (5.5), equivalent to dim N(J_AHO^T) = 0. "
                    "The seed writes '= 1', which is the case n_qa = 1 of its example.")
      .def_readonly("dim_null_Jt_arm", &ArmHandAnalysis::dim_null_Jt_arm, "dim N(J_a^T).")
      .def_readonly("null_Jt_arm", &ArmHandAnalysis::null_Jt_arm, "Orthonormal basis of N(J_a^T).")
      .def_readonly("dim_intersection_6_2", &ArmHandAnalysis::dim_intersection_6_2,
                    "dim N(J_HO^T) ∩ N(J_a^T).")
      .def_readonly("condition_6_2", &ArmHandAnalysis::condition_6_2,
                    "N(J_HO^T) ∩ N(J_a^T) = 0: the AHO grasp is not defective.")
      .def_readonly("dim_null_GJ_hand_t", &ArmHandAnalysis::dim_null_GJ_hand_t,
                    "dim N((G J_HO)^T).")
      .def_readonly("dim_null_GJ_arm_t", &ArmHandAnalysis::dim_null_GJ_arm_t, "dim N((G J_a)^T).")
      .def_readonly("null_GJ_hand_t", &ArmHandAnalysis::null_GJ_hand_t)
      .def_readonly("null_GJ_arm_t", &ArmHandAnalysis::null_GJ_arm_t)
      .def_readonly("dim_intersection_6_3", &ArmHandAnalysis::dim_intersection_6_3,
                    "dim N(J_HO^T G^T) ∩ N(J_a^T G^T).")
      .def_readonly("condition_6_3", &ArmHandAnalysis::condition_6_3,
                    "N(J_HO^T G^T) ∩ N(J_a^T G^T) = 0: rank G J_AHO = n_v.")
      .def(
          "to_dict",
          [](const ArmHandAnalysis& r) {
            py::dict d;
            d["hand"] = analysis_dict(r.hand);
            d["arm_hand"] = analysis_dict(r.arm_hand);
            d["n_qa"] = r.n_qa;
            d["condition_5_5"] = py::dict(py::arg("holds") = r.condition_5_5,
                                          py::arg("lhs") = r.lhs_5_5, py::arg("n_qa") = r.n_qa);
            d["condition_6_2"] = py::dict(py::arg("holds") = r.condition_6_2,
                                          py::arg("dim_null_Jt_hand") = r.hand.dim_null_Jt,
                                          py::arg("dim_null_Jt_arm") = r.dim_null_Jt_arm,
                                          py::arg("dim_intersection") = r.dim_intersection_6_2);
            d["condition_6_3"] = py::dict(py::arg("holds") = r.condition_6_3,
                                          py::arg("dim_null_GJ_hand_t") = r.dim_null_GJ_hand_t,
                                          py::arg("dim_null_GJ_arm_t") = r.dim_null_GJ_arm_t,
                                          py::arg("dim_intersection") = r.dim_intersection_6_3);
            return d;
          },
          "Everything as a dict (JSON-ready).");

  m.def(
      "analyze_arm_hand",
      [](const py::handle& G, const py::handle& J_hand, const py::handle& J_arm,
         const py::handle& rtol) {
        return analyze_arm_hand(py_convert::matrix(G, "G"), py_convert::matrix(J_hand, "J_hand"),
                                py_convert::matrix(J_arm, "J_arm"),
                                py_convert::scalar(rtol, "rtol"));
      },
      py::arg("G"), py::arg("J_hand"), py::arg("J_arm"), py::arg("rtol") = kDefaultRtol,
      "Analyse the hand alone (HO) and the arm + hand (AHO, J_AHO = [J_hand J_arm]) with the\n"
      "same G, and decide seed 001's conditions (5.5), (6.2) and (6.3).");
}
