"""The planning layer in Python: catching grasps for the fixed hand and for the arm + hand.

- `catch_grasps`: `plan_catch_grasps`, seed 000's catching-grasp table (the C++ planner),
  as a `Plan` of `Candidate`s with JSON/CSV I/O;
- `arm_planning`: `plan_arm_hand_grasp`, the arm coordinates and the grasp chosen together
  (seed 001's arm + hand + object system);
- `plots`: pictures of a plan and of the hand at its grasps.
"""

from ndacatch.planning import arm_planning
from ndacatch.planning.arm_planning import (
    ArmHandGrasp,
    analyze_planned_grasp,
    centering_arm_q,
    plan_arm_hand_grasp,
)
from ndacatch.planning.catch_grasps import SEED_X1, Candidate, Plan, contact_model, plan_catch_grasps

__all__ = [
    "ArmHandGrasp",
    "Candidate",
    "Plan",
    "SEED_X1",
    "analyze_planned_grasp",
    "arm_planning",
    "centering_arm_q",
    "contact_model",
    "plan_arm_hand_grasp",
    "plan_catch_grasps",
]
