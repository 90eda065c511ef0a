"""ndacatch: grasp analysis for multi-fingered hands and high-manipulability catching.

The grasp-analysis core (seed 001: grasp matrix, hand Jacobian, null-space grasp properties,
arm + hand conditions; seed 000: the manipulability measure) is C++; this package re-exports
it with numpy arrays in and out. Conventions: twist [v; w], wrench [f; tau], contact frame
x-axis along the inward normal, contact blocks stacked contact by contact, G^T v = v_s,
J qdot = v_s, J_AHO = [J_HO J_a].
"""

from ndacatch._core import (
    DEFAULT_RTOL,
    ArmHandAnalysis,
    ContactModel,
    GraspAnalysis,
    Manipulability,
    __version__,
    analyze_arm_hand,
    analyze_grasp,
    arm_hand_jacobian,
    contact_frame,
    contact_rows,
    grasp_matrix,
    hand_jacobian,
    manipulability,
    planar_grasp_matrix,
)
from ndacatch import examples

__all__ = [
    "DEFAULT_RTOL",
    "ArmHandAnalysis",
    "ContactModel",
    "GraspAnalysis",
    "Manipulability",
    "__version__",
    "analyze_arm_hand",
    "analyze_grasp",
    "arm_hand_jacobian",
    "contact_frame",
    "contact_rows",
    "examples",
    "grasp_matrix",
    "hand_jacobian",
    "manipulability",
    "planar_grasp_matrix",
]
