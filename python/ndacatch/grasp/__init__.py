"""The grasp-analysis layer (seed 001, seed 000's manipulability), from the C++ core.

Contact models and frames, the grasp matrix G, hand and arm Jacobians, the null-space
grasp properties, the arm + hand conditions and the manipulability measure, with numpy
arrays in and out; `examples` holds worked grasps (seed 001's two-finger example) and
`report` the JSON and text reports of an analysis (what `ndacatch analyze` prints).
"""

from ndacatch._core import (
    DEFAULT_RTOL,
    ArmHandAnalysis,
    ContactModel,
    GraspAnalysis,
    Manipulability,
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
from ndacatch.grasp import examples
from ndacatch.grasp.report import format_report, grasp_report

__all__ = [
    "DEFAULT_RTOL",
    "ArmHandAnalysis",
    "ContactModel",
    "GraspAnalysis",
    "Manipulability",
    "analyze_arm_hand",
    "analyze_grasp",
    "arm_hand_jacobian",
    "contact_frame",
    "contact_rows",
    "examples",
    "format_report",
    "grasp_matrix",
    "grasp_report",
    "hand_jacobian",
    "manipulability",
    "planar_grasp_matrix",
]
