"""ndacatch: grasp analysis for multi-fingered hands and high-manipulability catching.

The grasp-analysis core (seed 001: grasp matrix, hand Jacobian, null-space grasp properties,
arm + hand conditions; seed 000: the manipulability measure) is C++; this package re-exports
it with numpy arrays in and out. Conventions: twist [v; w], wrench [f; tau], contact frame
x-axis along the inward normal, contact blocks stacked contact by contact, G^T v = v_s,
J qdot = v_s, J_AHO = [J_HO J_a].

The subpackages follow the C++ layers: `grasp` (the analysis, worked examples, reports),
`planning` (catching grasps for the hand and for the arm + hand), `catching` (scenarios, one
trial, its summary and pictures), `campaign` (many trials: runner, records, statistics,
report) and `cli` (the `ndacatch` and `ndacatch-run` commands); `_core` is the C++ module
(typed in _core.pyi), `data` the URDFs and scenarios.
"""

from ndacatch._core import (
    ArmHand,
    BallMeasurement,
    BlobTracker,
    Camera,
    Hand,
    Mode,
    Outcome,
    PlannerOptions,
    Renderer,
    Scenario,
    Scene,
    TrialResult,
    World,
    WorldContact,
    __version__,
    compose_urdf,
    line1_position,
    render,
    scene_at,
    triangulate,
    world_scene,
)
from ndacatch.grasp import (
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
    examples,
    grasp_matrix,
    hand_jacobian,
    manipulability,
    planar_grasp_matrix,
    report,
)
from ndacatch.data import NDA_ARM_URDF, NDA_HAND_URDF
from ndacatch.planning import ArmHandGrasp, Candidate, Plan, arm_planning, plan_arm_hand_grasp, plan_catch_grasps
from ndacatch.catching import OUTCOMES, load_scenario, run_trial, trial_summary


__all__ = [
    "BallMeasurement",
    "BlobTracker",
    "Camera",
    "OUTCOMES",
    "Renderer",
    "Scenario",
    "Scene",
    "TrialResult",
    "load_scenario",
    "render",
    "run_trial",
    "scene_at",
    "trial_summary",
    "triangulate",
    "world_scene",
    "DEFAULT_RTOL",
    "ArmHandAnalysis",
    "ContactModel",
    "Candidate",
    "GraspAnalysis",
    "Hand",
    "ArmHand",
    "ArmHandGrasp",
    "plan_arm_hand_grasp",
    "compose_urdf",
    "Manipulability",
    "Mode",
    "Outcome",
    "NDA_HAND_URDF",
    "Plan",
    "PlannerOptions",
    "World",
    "WorldContact",
    "__version__",
    "analyze_arm_hand",
    "analyze_grasp",
    "arm_hand_jacobian",
    "contact_frame",
    "contact_rows",
    "examples",
    "grasp_matrix",
    "hand_jacobian",
    "line1_position",
    "manipulability",
    "plan_catch_grasps",
    "planar_grasp_matrix",
]
