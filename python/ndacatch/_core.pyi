"""
ndacatch C++ core: grasp analysis (seed 001), manipulability (seed 000), the hand model and the catching-grasp planner.
"""
from __future__ import annotations
import collections.abc
import enum
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArmHand', 'ArmHandAnalysis', 'BallMeasurement', 'BlobTracker', 'Camera', 'ContactForces', 'ContactModel', 'DEFAULT_RTOL', 'ForceClosureTest', 'GraspAnalysis', 'GraspQuality', 'Hand', 'Manipulability', 'Mode', 'OBSERVATION_BALL_SIZE', 'Outcome', 'PHASES', 'PhaseController', 'PlannerObjective', 'PlannerOptions', 'QuasistaticResponse', 'Renderer', 'RobustQuality', 'Scenario', 'Scene', 'Trial', 'TrialBatch', 'TrialDraw', 'TrialResult', 'World', 'WorldContact', 'analyze_arm_hand', 'analyze_grasp', 'arm_hand_jacobian', 'compose_urdf', 'contact_frame', 'contact_rows', 'controllable_internal_force', 'draw_perturbations', 'force_closure_lp', 'grasp_matrix', 'grasp_quality', 'hand_eye_correction', 'hand_jacobian', 'joint_rates_for_twist', 'line1_position', 'manipulability', 'normal_squeeze', 'observation_size', 'optimal_contact_forces', 'planar_grasp_matrix', 'primitive_wrenches', 'quasistatic_response', 'render', 'robust_grasp_quality', 'scene_at', 'synergy_jacobian', 'triangulate', 'world_scene']
class ContactModel:
    """
    Contact model of one finger contact (seed 001, section 2). The value is the number of rows it contributes in a spatial grasp.
    
    Members:
    
      FRICTIONLESS : Frictionless point contact: 1 row.
    
      HARD_FINGER : Point contact with friction: 3 rows.
    
      SOFT_FINGER : Soft finger: friction plus the moment about the normal: 4 rows.
    """
    FRICTIONLESS: typing.ClassVar[ContactModel]
    HARD_FINGER: typing.ClassVar[ContactModel]
    SOFT_FINGER: typing.ClassVar[ContactModel]
    __members__: typing.ClassVar[dict[str, ContactModel]]
    @typing.overload
    def __eq__(self, other: ContactModel) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ContactModel) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GraspAnalysis:
    """
    Grasp properties of (G, J) read from null spaces (seed 001, section 3).
    """
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The booleans and dimensions as a dict (JSON-ready).
        """
    @property
    def defective(self) -> bool:
        """
        N(J^T) != 0: contact forces that no joint torque produces or balances.
        """
    @property
    def dim_null_G(self) -> int:
        ...
    @property
    def dim_null_Gt(self) -> int:
        ...
    @property
    def dim_null_J(self) -> int:
        ...
    @property
    def dim_null_Jt(self) -> int:
        ...
    @property
    def indeterminate(self) -> bool:
        """
        N(G^T) != 0: the object can move while the contacts stay still.
        """
    @property
    def internal_forces_controllable(self) -> bool:
        """
        N(G) ∩ N(J^T) = 0 (true also when N(G) = 0: there is nothing to control).
        """
    @property
    def l(self) -> int:
        """
        Contact rows (columns of G, rows of J).
        """
    @property
    def motion_controllable(self) -> bool:
        """
        rank GJ = rank G = n_v.
        """
    @property
    def n_q(self) -> int:
        """
        Joints (columns of J).
        """
    @property
    def n_v(self) -> int:
        """
        Object twist dimension (rows of G).
        """
    @property
    def null_G(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Orthonormal basis of N(G), (l, dim).
        """
    @property
    def null_Gt(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Orthonormal basis of N(G^T), (n_v, dim).
        """
    @property
    def null_J(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Orthonormal basis of N(J), (n_q, dim).
        """
    @property
    def null_Jt(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Orthonormal basis of N(J^T), (l, dim).
        """
    @property
    def rank_G(self) -> int:
        ...
    @property
    def rank_GJ(self) -> int:
        ...
    @property
    def rank_J(self) -> int:
        ...
    @property
    def redundant(self) -> bool:
        """
        N(J) != 0: joint motions that do not move the contacts.
        """
    @property
    def sufficient(self) -> bool:
        """
        N(G) != 0: internal (squeezing) forces exist.
        """
    @property
    def uncontrollable_internal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Orthonormal basis of N(G) ∩ N(J^T), (l, dim): internal forces the joints cannot control.
        """
class ArmHandAnalysis:
    """
    HO and AHO grasp properties and seed 001's conditions (5.5), (6.2), (6.3).
    """
    def to_dict(self) -> dict:
        """
        Everything as a dict (JSON-ready).
        """
    @property
    def arm_hand(self) -> GraspAnalysis:
        """
        GraspAnalysis of (G, [J_HO J_a]).
        """
    @property
    def condition_5_5(self) -> bool:
        """
        lhs_5_5 == n_qa, the exact form of (5.5), equivalent to dim N(J_AHO^T) = 0. The seed writes '= 1', which is the case n_qa = 1 of its example.
        """
    @property
    def condition_6_2(self) -> bool:
        """
        N(J_HO^T) ∩ N(J_a^T) = 0: the AHO grasp is not defective.
        """
    @property
    def condition_6_3(self) -> bool:
        """
        N(J_HO^T G^T) ∩ N(J_a^T G^T) = 0: rank G J_AHO = n_v.
        """
    @property
    def dim_intersection_6_2(self) -> int:
        """
        dim N(J_HO^T) ∩ N(J_a^T).
        """
    @property
    def dim_intersection_6_3(self) -> int:
        """
        dim N(J_HO^T G^T) ∩ N(J_a^T G^T).
        """
    @property
    def dim_null_GJ_arm_t(self) -> int:
        """
        dim N((G J_a)^T).
        """
    @property
    def dim_null_GJ_hand_t(self) -> int:
        """
        dim N((G J_HO)^T).
        """
    @property
    def dim_null_Jt_arm(self) -> int:
        """
        dim N(J_a^T).
        """
    @property
    def hand(self) -> GraspAnalysis:
        """
        GraspAnalysis of (G, J_HO).
        """
    @property
    def lhs_5_5(self) -> int:
        """
        dim N(J_AHO) - dim N(J_HO) + dim N(J_HO^T).
        """
    @property
    def n_qa(self) -> int:
        """
        Arm joints.
        """
    @property
    def null_GJ_arm_t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def null_GJ_hand_t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def null_Jt_arm(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Orthonormal basis of N(J_a^T).
        """
class Manipulability:
    """
    The manipulability ellipsoid of seed 000 (eqs. 1-11).
    """
    def __repr__(self) -> str:
        ...
    @property
    def axes(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (n_v, n_v): column i is the principal direction of eigenvalues[i].
        """
    @property
    def eigenvalues(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n_v,) descending: squared semi-axes of {object twists with |theta_dot| <= 1}.
        """
    @property
    def sigma(self) -> float:
        """
        The smallest eigenvalue d_p (eq. 5): 0 when some object direction cannot be moved.
        """
class GraspQuality:
    """
    Wrench-space quality of a grasp (Ferrari and Canny 1992).
    """
    def __repr__(self) -> str:
        ...
    def to_dict(self) -> dict:
        """
        The figures as a dict (JSON-ready).
        """
    @property
    def epsilon_l1(self) -> float:
        """
        Epsilon of the L1 space (sum of normal forces <= 1).
        """
    @property
    def epsilon_linf(self) -> float:
        """
        Epsilon of the L-infinity space (each normal force <= 1); NaN when not computed.
        """
    @property
    def force_closure(self) -> bool:
        """
        The origin strictly inside the L1 wrench space (epsilon_l1 > 0).
        """
    @property
    def linf_reason(self) -> str:
        """
        Why the L-infinity figures are 0 or NaN (empty when that space was built).
        """
    @property
    def rank(self) -> int:
        """
        Dimension spanned by the primitive wrenches (6: a full hull).
        """
    @property
    def reason(self) -> str:
        """
        Why there is no force closure (empty with it).
        """
    @property
    def torque_scale(self) -> float:
        """
        The torque scale s used (1/m).
        """
    @property
    def torsional_friction(self) -> float:
        """
        The soft-finger spin moment per newton of normal force used (m; 0 for other models).
        """
    @property
    def volume_l1(self) -> float:
        """
        6-D volume of the L1 space.
        """
    @property
    def volume_linf(self) -> float:
        """
        6-D volume of the L-infinity space.
        """
class ForceClosureTest:
    """
    The exact force-closure test by linear programming.
    """
    def __repr__(self) -> str:
        ...
    @property
    def force_closure(self) -> bool:
        """
        The wrenches positively span R^6 (the origin strictly inside their hull).
        """
    @property
    def margin(self) -> float:
        """
        t* of max t s.t. W alpha = 0, sum alpha = 1, alpha >= t (alpha free; > 0 with force closure).
        """
    @property
    def rank(self) -> int:
        """
        rank W.
        """
    @property
    def reason(self) -> str:
        """
        Why not, without force closure.
        """
class ContactForces:
    """
    Contact forces inside the friction cones that balance a wrench with the least total normal force.
    """
    def __repr__(self) -> str:
        ...
    @property
    def alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (d,) internal = internal_basis @ alpha.
        """
    @property
    def feasible(self) -> bool:
        """
        A balancing lambda inside the cones exists.
        """
    @property
    def internal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (l,) lambda - particular: the internal (squeezing) part.
        """
    @property
    def internal_basis(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (l, d) N_c: N(G), or its part the joints control when J was given.
        """
    @property
    def lambda_(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (l,) contact forces in contact frames, G lambda = -psi.
        """
    @property
    def normal_forces(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (m,) the normal force of each contact.
        """
    @property
    def particular(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (l,) -G^+ psi.
        """
    @property
    def reason(self) -> str:
        """
        Why not, when infeasible.
        """
    @property
    def total_normal_force(self) -> float:
        """
        Their sum (the LP's objective).
        """
class QuasistaticResponse:
    """
    SynGrasp's quasistatic response of a compliant grasp to an external wrench.
    """
    @property
    def K(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (6, 6) grasp stiffness G K_eq G^T.
        """
    @property
    def K_contact(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (l, l) equivalent contact stiffness (K_c^-1 + J K_q^-1 J^T [+ J S K_z^-1 S^T J^T])^-1.
        """
    @property
    def displacement(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (6,) object displacement u, K u = psi.
        """
    @property
    def force_change(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (l,) contact-force change -K_eq G^T u (G dlambda = -psi).
        """
    @property
    def joint_torque_change(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n_q,) J^T dlambda.
        """
    @property
    def rigid_motion_free(self) -> bool:
        """
        K is singular: some wrench moves the object without bound (u is then least-norm).
        """
class RobustQuality:
    """
    Epsilon (L1) under contact uncertainty, by Monte Carlo.
    """
    def __repr__(self) -> str:
        ...
    @property
    def epsilons(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (samples,) every sample's epsilon_l1.
        """
    @property
    def mean_epsilon(self) -> float:
        """
        Mean epsilon_l1 over the samples.
        """
    @property
    def nominal_epsilon(self) -> float:
        """
        epsilon_l1 of the unperturbed grasp.
        """
    @property
    def percentile_epsilon(self) -> float:
        """
        The requested low percentile of epsilon_l1 (numpy's linear interpolation).
        """
    @property
    def probability_force_closure(self) -> float:
        """
        Fraction of the samples in force closure.
        """
class Hand:
    """
    A multi-fingered hand read from URDF: fingers are the chains from the root link to
    each leaf link (ordered by the leaf's name), whose sphere collision is the fingertip.
    Joints are ordered finger by finger, base to tip. Positions in metres, angles in
    radians, everything in the world frame (the hand's base at the origin).
    """
    @staticmethod
    def from_urdf(path: str) -> Hand:
        """
        Load a hand from a URDF file. Raises ValueError naming what is wrong with it.
        """
    @staticmethod
    def from_urdf_string(xml: str) -> Hand:
        """
        Load a hand from URDF text.
        """
    @staticmethod
    def nda() -> Hand:
        """
        The NDA Hand of seed 000 (python/ndacatch/data/nda_hand.urdf).
        """
    def __repr__(self) -> str:
        ...
    def angular_jacobian(self, q: typing.Any, link: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        World-frame angular-velocity Jacobian (3, n_joints) of a link.
        """
    def arm_hand_jacobian(self, q: typing.Any, fingers: typing.Any, points: typing.Any, normals: typing.Any, models: typing.Any = ContactModel.HARD_FINGER) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        J_AHO = [J_HO J_a] (seed 001, eq. 4.1) from the model: (l, n_joints + n_arm_joints).
        """
    def arm_jacobian(self, q: typing.Any, fingers: typing.Any, points: typing.Any, normals: typing.Any, models: typing.Any = ContactModel.HARD_FINGER) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Arm Jacobian J_a (l, n_arm_joints) at the current arm_q, rows as hand_jacobian():
        J_a qdot_a = v_s, the contact points carried rigidly with the palm (seed 001, section 4).
        """
    def clearance(self, q: typing.Any, ball_center: typing.Any, ball_radius: typing.Any, touching: typing.Any = None) -> tuple[float, str]:
        """
        (gap, pair): the smallest gap (m, negative: penetration) between bodies that must not touch:
        the ball and every hand primitive but the fingertips of `touching` (default: all fingers),
        different fingers, and fingers and palm.
        """
    def collision_primitives(self, q: typing.Any) -> list:
        """
        The collision primitives placed in the world at q (dicts: link, kind, pose, sizes).
        """
    def fingertip_center(self, q: typing.Any, finger: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        World centre (3,) of a finger's fingertip sphere.
        """
    def fingertip_ik(self, finger: typing.Any, contact_point: typing.Any, normal: typing.Any, q0: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Joint angles (n_joints,) that put the finger's fingertip sphere on contact_point with the
        given inward normal (the sphere's centre at contact_point - r * normal), within the joint
        limits; the other fingers keep q0 (default: the middle of the ranges). Raises ValueError
        when the point is unreachable.
        """
    def hand_jacobian(self, q: typing.Any, fingers: typing.Any, points: typing.Any, normals: typing.Any, models: typing.Any = ContactModel.HARD_FINGER) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Hand Jacobian J (l, n_joints) in the contact frames of grasp_matrix(): J qdot = v_s for
        contacts of `fingers` at world `points` (m, 3) with inward `normals` (m, 3).
        """
    def link_pose(self, q: typing.Any, link: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        World pose (4, 4) of a link (name or index).
        """
    def mid_range(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The middle of every joint's range.
        """
    def point_jacobian(self, q: typing.Any, link: typing.Any, point: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        World-frame Jacobian (3, n_joints) of a point given in the link's own frame.
        """
    def point_position(self, q: typing.Any, link: typing.Any, point: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        World position (3,) of a point given in the link's own frame.
        """
    @property
    def arm_effort_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n_arm_joints,) N or N m.
        """
    @property
    def arm_joint_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (n_arm_joints, 2): lower, upper (m or rad).
        """
    @property
    def arm_joint_names(self) -> list[str]:
        """
        The arm's joints, root to palm (the order of arm_q).
        """
    @property
    def arm_joint_types(self) -> list[str]:
        ...
    @property
    def arm_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The arm's coordinates (n_arm_joints,): every kinematic function uses them (home: 0).
        Setting a value outside the limits raises ValueError.
        """
    @arm_q.setter
    def arm_q(self, arg1: typing.Any) -> None:
        ...
    @property
    def arm_velocity_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n_arm_joints,) m/s or rad/s.
        """
    @property
    def effort_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n_joints,) N m.
        """
    @property
    def finger_joints(self) -> list[list[int]]:
        """
        Per finger, the indices of its joints in q.
        """
    @property
    def finger_names(self) -> list[str]:
        ...
    @property
    def fingertip_links(self) -> list[str]:
        ...
    @property
    def fingertip_radii(self) -> list[float]:
        ...
    @property
    def joint_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (n_joints, 2): lower, upper (rad).
        """
    @property
    def joint_names(self) -> list[str]:
        ...
    @property
    def link_names(self) -> list[str]:
        ...
    @property
    def n_arm_joints(self) -> int:
        """
        Arm joints (0 for a hand alone).
        """
    @property
    def n_fingers(self) -> int:
        ...
    @property
    def n_joints(self) -> int:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def palm_link(self) -> str:
        """
        The link where the fingers branch; the arm ends there.
        """
    @property
    def total_mass(self) -> float:
        """
        kg.
        """
    @property
    def velocity_limits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (n_joints,) rad/s.
        """
class ArmHand(Hand):
    """
    A hand on an arm (seed 001, section 4): the Hand interface (q = the finger
    joints) plus the arm's joints root -> palm, whose coordinates arm_q every
    kinematic function uses. ArmHand.default() is the NDA Hand on its catching
    stage (docs/nda_arm.md).
    """
    @staticmethod
    def default() -> ArmHand:
        """
        The NDA Hand on its catching stage: nda_arm.urdf composed with nda_hand.urdf (arm joints arm_y,
        arm_z (prismatic, m) and arm_roll (rad); docs/nda_arm.md).
        """
    @staticmethod
    def from_urdf(path: str, hand_path: typing.Any = None) -> ArmHand:
        """
        Load from one URDF of arm and hand, or from an arm URDF whose last fixed joint's child is
        the root link of the hand URDF `hand_path` (the two are composed). Raises ValueError.
        """
    @staticmethod
    def from_urdf_string(xml: str, hand_xml: typing.Any = None) -> ArmHand:
        """
        As from_urdf, from URDF text.
        """
    def __repr__(self) -> str:
        ...
class PlannerObjective:
    """
    What plan_catch_grasps maximises at each catching point.
    
    Members:
    
      SIGMA : Seed 000's manipulability sigma (the default).
    
      EPSILON_L1 : Ferrari-Canny epsilon of the L1 wrench space.
    
      EPSILON_LINF : Epsilon of the L-infinity wrench space.
    
      VOLUME_L1 : Volume of the L1 wrench space.
    
      WEIGHTED : sigma_weight * sigma + epsilon_weight * epsilon_l1.
    """
    EPSILON_L1: typing.ClassVar[PlannerObjective]
    EPSILON_LINF: typing.ClassVar[PlannerObjective]
    SIGMA: typing.ClassVar[PlannerObjective]
    VOLUME_L1: typing.ClassVar[PlannerObjective]
    WEIGHTED: typing.ClassVar[PlannerObjective]
    __members__: typing.ClassVar[dict[str, PlannerObjective]]
    @typing.overload
    def __eq__(self, other: PlannerObjective) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: PlannerObjective) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class PlannerOptions:
    """
    Options of plan_catch_grasps (see ndacatch.planning).
    """
    def __init__(self) -> None:
        """
        The defaults of the seed's set-up.
        """
    @property
    def ball_radius(self) -> float:
        """
        m.
        """
    @ball_radius.setter
    def ball_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ball_speed_x(self) -> float:
        """
        v_x of eq. (6) (m/s, toward the hand).
        """
    @ball_speed_x.setter
    def ball_speed_x(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cone_edges(self) -> int:
        """
        Edges of each linearised friction cone.
        """
    @cone_edges.setter
    def cone_edges(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def epsilon_weight(self) -> float:
        """
        Weight of epsilon_l1 in WEIGHTED.
        """
    @epsilon_weight.setter
    def epsilon_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def friction(self) -> float:
        """
        Friction coefficient of the wrench-space objectives and of the reported epsilon_l1.
        """
    @friction.setter
    def friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        Per COBYLA start (two starts per candidate).
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def min_clearance(self) -> float:
        """
        Required gap between bodies not meant to touch (m).
        """
    @min_clearance.setter
    def min_clearance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def model(self) -> ContactModel:
        """
        The contact model.
        """
    @model.setter
    def model(self, arg0: ContactModel) -> None:
        ...
    @property
    def objective(self) -> PlannerObjective:
        """
        What is maximised (PlannerObjective; default SIGMA).
        """
    @objective.setter
    def objective(self, arg0: PlannerObjective) -> None:
        ...
    @property
    def offset_limit_deg(self) -> float:
        """
        Bound on the contact offsets |u|, |v|.
        """
    @offset_limit_deg.setter
    def offset_limit_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def poorest(self) -> bool:
        """
        Minimise the objective instead (deliberately poor grasps, for experiments; default False).
        """
    @poorest.setter
    def poorest(self, arg0: bool) -> None:
        ...
    @property
    def primary_angles_deg(self) -> list[float]:
        """
        Each finger's primary contact angle on the ring, from +y toward +z.
        """
    @primary_angles_deg.setter
    def primary_angles_deg(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def sigma_weight(self) -> float:
        """
        Weight of sigma in WEIGHTED.
        """
    @sigma_weight.setter
    def sigma_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def standby_open_deg(self) -> float:
        """
        Joint 2 of every finger opened this much at standby.
        """
    @standby_open_deg.setter
    def standby_open_deg(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x2(self) -> float:
        """
        Line 2 (m).
        """
    @x2.setter
    def x2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x_c(self) -> float:
        """
        Line 3 (m).
        """
    @x_c.setter
    def x_c(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y_c(self) -> float:
        """
        The vertical plane of the flight (m).
        """
    @y_c.setter
    def y_c(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y_extra(self) -> list[float]:
        """
        Lateral rows beyond y_c (m), for the predictive modes.
        """
    @y_extra.setter
    def y_extra(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def z_c(self) -> list[float]:
        """
        Catching heights (m); empty: -0.020 ... 0.020 every 2 mm.
        """
    @z_c.setter
    def z_c(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
class _CatchCandidate:
    """
    One catching point's grasp (see ndacatch.Candidate).
    """
    @property
    def ball_center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (x_c, y_c, z_c) in m.
        """
    @property
    def clearance(self) -> float:
        """
        Smallest gap at the optimum (m).
        """
    @property
    def contact_normals(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, n]"]:
        """
        3 x m, inward.
        """
    @property
    def contact_points(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, n]"]:
        """
        3 x m, world (m).
        """
    @property
    def epsilon_l1(self) -> float:
        """
        Ferrari-Canny epsilon (L1) at the optimum, with the options' friction (NaN when infeasible).
        """
    @property
    def evaluations(self) -> int:
        """
        Grasp evaluations spent.
        """
    @property
    def feasible(self) -> bool:
        """
        A grasp within the bounds exists (IK, limits, no penetration).
        """
    @property
    def objective(self) -> float:
        """
        The maximised objective at the optimum.
        """
    @property
    def offsets_deg(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        Per contact: latitude u, longitude v.
        """
    @property
    def primary_feasible(self) -> bool:
        """
        The primary grasp itself is feasible.
        """
    @property
    def q_goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The grasp configuration (rad).
        """
    @property
    def reason(self) -> str:
        """
        Why not, when infeasible (or why the primary is not).
        """
    @property
    def sigma(self) -> float:
        """
        sigma at the optimum.
        """
    @property
    def sigma_primary(self) -> float:
        """
        sigma at the primary grasp (NaN when infeasible).
        """
    @property
    def y_c(self) -> float:
        """
        m.
        """
    @property
    def z_c(self) -> float:
        """
        m.
        """
class _CatchPlan:
    """
    The C++ catching-grasp plan (see ndacatch.Plan).
    """
    @property
    def candidates(self) -> list[_CatchCandidate]:
        """
        One per catching point.
        """
    @property
    def dt_max(self) -> float:
        """
        The largest transition time (s).
        """
    @property
    def options(self) -> PlannerOptions:
        """
        The options planned with.
        """
    @property
    def q_standby(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Mean of the feasible q_goal, joint 2 opened.
        """
    @property
    def transition_times(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Candidates x joints: |q_goal - q_standby| / velocity limit (s).
        """
    @property
    def x1(self) -> float:
        """
        Line 1 from eq. (6) (m).
        """
    @property
    def x2(self) -> float:
        """
        Line 2 (m).
        """
    @property
    def x3(self) -> float:
        """
        Line 3 (m).
        """
class WorldContact:
    """
    One contact of the ball with the hand, the table or the backdrop.
    """
    def __repr__(self) -> str:
        ...
    @property
    def body(self) -> str:
        """
        'table', 'backdrop' or the hand link's name.
        """
    @property
    def depth(self) -> float:
        """
        Penetration depth (m).
        """
    @property
    def finger(self) -> int:
        """
        Finger index of that link (-1: palm or not the hand).
        """
    @property
    def link(self) -> int:
        """
        Hand link index (-1: not the hand).
        """
    @property
    def normal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Unit normal from the other body into the ball.
        """
    @property
    def normal_force(self) -> float:
        """
        Normal force of the last step (N).
        """
    @property
    def point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Contact point on the ball (world, m).
        """
    @property
    def tangential_force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Friction force on the ball of the last step (N, world).
        """
class World:
    """
    The 1 kHz Bullet world: table, backdrop, a 62 mm rubber ball released from a stand, and the
    hand as a fixed-base multibody built from the hand model, position servoed within its
    URDF torque and velocity limits. Keyword options: ball_radius, ball_mass, ball_restitution,
    ball_friction, ball_rolling_friction, ball_spinning_friction, table_top_z, table_restitution,
    table_friction, release_position, release_velocity, release_spin, dt, gravity, q_initial,
    servo_bandwidth_hz, servo_damping_ratio, joint1_acceleration, flexion_acceleration,
    arm_q_initial, arm_linear_acceleration, arm_angular_acceleration; motors (a dict of joint
    groups joint1, joint2, joint3 [, arm_y, arm_z, arm_roll] -> dict of stall_torque,
    no_load_speed, peak_torque, viscous_friction, coulomb_friction: the motor model on) and
    arm_added_mass ((y, z) kg added to the stages' carriages), arm_mode ((mode_hz, damping[,
    input_shaping]): the z stage's structural mode); ball_inertia_factor, fingertip_restitution,
    fingertip_friction, link_restitution, link_friction, air_density, drag_coefficient, lift_slope,
    lift_max. The defaults are the ideal world; scenarios/paper.toml is realistic.
    """
    def __init__(self, hand: typing.Any = None, **kwargs) -> None:
        ...
    def contacts(self) -> list[WorldContact]:
        """
        Every contact of the ball now.
        """
    def reset(self) -> None:
        """
        Back to t = 0: the ball on its stand, the hand at q_initial.
        """
    def set_arm_state(self, arm_q: typing.Any) -> None:
        """
        Teleport the arm to arm_q, at rest (ValueError outside the limits).
        """
    def set_arm_targets(self, arm_q: typing.Any) -> None:
        """
        Arm targets, reached within the velocity and acceleration limits (clamped to the range).
        """
    def set_ball(self, position: typing.Any, velocity: typing.Any, spin: typing.Any = (0.0, 0.0, 0.0)) -> None:
        """
        Place the ball with a velocity (m/s) and spin (rad/s).
        """
    def set_hand_state(self, q: typing.Any) -> None:
        """
        Teleport the hand to q, at rest.
        """
    def set_joint_targets(self, q: typing.Any) -> None:
        """
        Joint targets (rad), reached along a reference within the velocity and acceleration limits.
        """
    def step(self, n: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        Advance n ticks of dt (default 1 ms), one Bullet step each.
        """
    @property
    def arm_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Arm joint positions (m or rad; empty for a hand alone).
        """
    @property
    def arm_qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Arm joint velocities (m/s or rad/s).
        """
    @property
    def arm_targets(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def ball_position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def ball_radius(self) -> float:
        ...
    @property
    def ball_spin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def ball_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def dt(self) -> float:
        ...
    @property
    def hand(self) -> Hand:
        ...
    @property
    def joint_targets(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Joint positions (rad).
        """
    @property
    def q_reference(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The rate-limited reference the servos follow.
        """
    @property
    def qd(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Joint velocities (rad/s).
        """
    @property
    def steps(self) -> int:
        ...
    @property
    def time(self) -> float:
        """
        Simulated time (s).
        """
class Camera:
    """
    Pinhole camera. Camera frame: x right, y down, z forward (optical axis). Pixel (i, j)
    covers [i, i+1) x [j, j+1) in (u, v); its centre is (i + 0.5, j + 0.5). pose is the
    camera frame in the world (4 x 4). Camera() is the seed's 1 kHz camera: 256 x 256
    gray, 1 m in front of the flight plane y = 0 on the -y side, world +x to the right
    of the image, +z up; it sees x in [-0.09, 0.64] and z in [-0.43, 0.29] m at y = 0.
    """
    @staticmethod
    def camcorder() -> Camera:
        """
        A 480 x 360 RGB camera viewing hand, table and flight obliquely from the front right.
        """
    @staticmethod
    def high_speed(width: typing.SupportsInt | typing.SupportsIndex = 256, height: typing.SupportsInt | typing.SupportsIndex = 256) -> Camera:
        """
        The seed's 1 kHz camera (same as Camera()), at any resolution with the same view.
        """
    @staticmethod
    def look_at(eye: typing.Any, target: typing.Any, up: typing.Any = ..., width: typing.SupportsInt | typing.SupportsIndex = 256, height: typing.SupportsInt | typing.SupportsIndex = 256, fov_y: typing.SupportsFloat | typing.SupportsIndex = 0.6981317007977318, color: bool = False) -> Camera:
        """
        A camera at eye looking at target with up up in the image; fov_y: full vertical field
        of view (rad); square pixels, principal point at the image centre.
        """
    def __init__(self, *, fx: typing.Any = None, fy: typing.Any = None, cx: typing.Any = None, cy: typing.Any = None, width: typing.Any = None, height: typing.Any = None, pose: typing.Any = None, color: typing.Any = None) -> None:
        """
        The default high-speed camera, with any of the given keywords replacing its values
        (fx, fy, cx, cy in px; width, height; pose 4 x 4 camera -> world; color: RGB images).
        """
    def __repr__(self) -> str:
        ...
    def in_front(self, points: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
        """
        Whether each world point (N, 3) is in front of the camera (N,).
        """
    def project(self, points: typing.Any) -> typing.Any:
        """
        Pixel coordinates (N, 2) [u, v] of world points (N, 3) (a single (3,) point gives (2,)).
        Points not in front of the camera give NaN: see in_front().
        """
    def ray(self, u: typing.SupportsFloat | typing.SupportsIndex, v: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
        """
        (origin, unit direction) in the world of the ray through pixel (u, v).
        """
    def render(self, world: World, noise_std: typing.SupportsFloat | typing.SupportsIndex = 0.0, seed: typing.SupportsInt | typing.SupportsIndex = 0) -> numpy.typing.NDArray[numpy.uint8]:
        """
        The image this camera sees of a World now (H x W uint8, H x W x 3 for colour).
        """
    def sphere_image(self, center: typing.Any, radius: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        The analytic image of a sphere: the ellipse (p - center)^T shape (p - center) <= 1 in px,
        its area, and center_image, the projection of the sphere's centre (they differ off axis).
        valid is False unless the sphere is entirely in front of the camera.
        """
    @property
    def K(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        Intrinsic matrix (3, 3).
        """
    @property
    def channels(self) -> int:
        ...
    @property
    def color(self) -> bool:
        """
        True for RGB images.
        """
    @property
    def cx(self) -> float:
        ...
    @property
    def cy(self) -> float:
        ...
    @property
    def fx(self) -> float:
        ...
    @property
    def fy(self) -> float:
        ...
    @property
    def height(self) -> int:
        ...
    @property
    def pose(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        Camera frame in the world (4, 4).
        """
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Camera centre in the world (3,).
        """
    @property
    def width(self) -> int:
        ...
class Scene:
    """
    World-frame primitives for render(): spheres, capsules, boxes. Colours are a gray
    level or an RGB triple in [0, 255]. Primitives marked dynamic are re-cast every frame
    by a Renderer; the others are cached (table, backdrop, a hand that does not move).
    """
    @staticmethod
    def from_dict(d: dict) -> Scene:
        """
        A scene from {'background', 'light_direction', 'ambient', 'spheres': [{'center',
        'radius', 'color', 'id', 'dynamic', 'velocity'}], 'capsules': [{'a', 'b', 'radius', ...}],
        'boxes': [{'pose' (4 x 4), 'size' (full extents), ...}]}. Unknown keys raise ValueError.
        """
    def __init__(self, background: typing.Any = 20, light_direction: typing.Any = None, ambient: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> None:
        """
        An empty scene. light_direction: towards the light (world, default (0, -1, 1)/sqrt 2);
        shade = ambient + (1 - ambient) max(0, n . light_direction).
        """
    def __repr__(self) -> str:
        ...
    def add_box(self, pose: typing.Any, size: typing.Any, color: typing.Any = 128, id: typing.SupportsInt | typing.SupportsIndex = 0, dynamic: bool = False) -> None:
        """
        Add a box: pose (4 x 4) of its centre and axes, size (full extents).
        """
    def add_capsule(self, a: typing.Any, b: typing.Any, radius: typing.SupportsFloat | typing.SupportsIndex, color: typing.Any = 128, id: typing.SupportsInt | typing.SupportsIndex = 0, dynamic: bool = False) -> None:
        """
        Add a capsule: points within radius of segment a-b.
        """
    def add_sphere(self, center: typing.Any, radius: typing.SupportsFloat | typing.SupportsIndex = 0.031, color: typing.Any = 255, id: typing.SupportsInt | typing.SupportsIndex = 0, dynamic: bool = False, velocity: typing.Any = None) -> None:
        """
        Add a sphere (m); velocity (m/s) is used for exposure blur.
        """
    def move_sphere(self, index: typing.SupportsInt | typing.SupportsIndex, center: typing.Any, velocity: typing.Any = None) -> None:
        """
        Move sphere `index` (e.g. the ball, each frame).
        """
    @property
    def ambient(self) -> float:
        ...
    @ambient.setter
    def ambient(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def background(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @background.setter
    def background(self, arg1: typing.Any) -> None:
        ...
    @property
    def light_direction(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @light_direction.setter
    def light_direction(self, arg1: typing.Any) -> None:
        ...
    @property
    def n_boxes(self) -> int:
        ...
    @property
    def n_capsules(self) -> int:
        ...
    @property
    def n_spheres(self) -> int:
        ...
class Renderer:
    """
    A renderer for a sequence of frames: caches the static primitives (rendered again
    only when they change) and owns a noise generator seeded once.
    """
    def __init__(self, camera: Camera, seed: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        """
        Renderer for camera; noise drawn from a generator seeded with seed.
        """
    def render(self, scene: typing.Any, noise_std: typing.SupportsFloat | typing.SupportsIndex = 0.0, exposure: typing.SupportsFloat | typing.SupportsIndex = 0.0, subframes: typing.SupportsInt | typing.SupportsIndex = 4, noise_model: str = 'fixed_field', pixel_area: bool = False) -> numpy.typing.NDArray[numpy.uint8]:
        """
        Render the next frame (as ndacatch.render; the noise continues the generator's stream).
        """
    @property
    def camera(self) -> Camera:
        ...
    @property
    def static_renders(self) -> int:
        """
        How many times the static layer was rendered.
        """
class BallMeasurement:
    """
    One tracker result: found, state ('lost', 'acquired', 'tracking'), reason when
    lost ('not_found', 'occluded', 'out_of_view', 'misshapen', 'off_plane'), u, v (image
    of the ball's centre, NaN when lost), blob_u, blob_v (raw centroid), confidence in
    [0, 1], area and expected_area (px), world ((3,) on the plane, None when lost).
    """
    def __repr__(self) -> str:
        ...
    @property
    def area(self) -> float:
        ...
    @property
    def blob_u(self) -> float:
        ...
    @property
    def blob_v(self) -> float:
        ...
    @property
    def confidence(self) -> float:
        ...
    @property
    def expected_area(self) -> float:
        ...
    @property
    def found(self) -> bool:
        ...
    @property
    def reason(self) -> str:
        ...
    @property
    def state(self) -> str:
        ...
    @property
    def u(self) -> float:
        ...
    @property
    def v(self) -> float:
        ...
    @property
    def world(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"] | None:
        ...
class BlobTracker:
    """
    Ball tracker for one camera: whole-frame acquisition (threshold + contours), then a
    window around the constant-velocity prediction (threshold + moments). The blob must
    match the ellipse the camera model predicts for a ball of ball_radius centred on the
    plane (plane_point, plane_normal; default y = 0); else it is reported lost.
    """
    def __init__(self, camera: Camera, ball_radius: typing.SupportsFloat | typing.SupportsIndex = 0.031, *, threshold: typing.SupportsFloat | typing.SupportsIndex = 80.0, polarity: str = 'bright', plane_point: typing.Any = ..., plane_normal: typing.Any = ..., min_area_ratio: typing.SupportsFloat | typing.SupportsIndex = 0.85, max_area_ratio: typing.SupportsFloat | typing.SupportsIndex = 1.2, min_confidence: typing.SupportsFloat | typing.SupportsIndex = 0.5, window_margin: typing.SupportsInt | typing.SupportsIndex = 6, correct_bias: bool = True) -> None:
        """
        threshold: gray level between the background and the ball's darkest shade; polarity
        'bright' (ball above it) or 'dark'. correct_bias: report the image of the ball's centre
        rather than the (off-axis, slightly displaced) centroid of its elliptic image.
        """
    def reset(self) -> None:
        """
        Forget the track: the next update searches the whole frame.
        """
    def update(self, image: typing.Any) -> BallMeasurement:
        """
        Measure the ball in the next image (uint8, H x W or H x W x 3): a BallMeasurement.
        """
    @property
    def camera(self) -> Camera:
        ...
    @property
    def state(self) -> str:
        ...
class Mode(enum.Enum):
    """
    The catching strategy of a scenario; .name is its TOML/JSON string.
    """
    arm: typing.ClassVar[Mode]
    paper: typing.ClassVar[Mode]
    predictive: typing.ClassVar[Mode]
    @classmethod
    def __new__(cls, value):
        ...
class Scenario:
    """
    A catching scenario read from TOML (see python/ndacatch/data/scenarios/paper.toml).
    """
    def __repr__(self) -> str:
        ...
    @typing.overload
    def with_mode(self, mode: Mode) -> Scenario:
        """
        A copy in another mode (an ndacatch.Mode).
        """
    @typing.overload
    def with_mode(self, mode: str) -> Scenario:
        """
        A copy in another mode, named as in TOML: 'paper', 'predictive' or 'arm'.
        """
    @property
    def air(self) -> dict:
        """
        The air, nominal (density kg/m^3, drag_coefficient, lift_slope, lift_max).
        """
    @property
    def arm_structure(self) -> dict:
        """
        The [arm] section: enabled, the mass (kg) each stage carries beyond the URDF's, the structural mode.
        """
    @property
    def arm_urdf(self) -> str:
        """
        Arm mode: the arm URDF (empty: the built-in catching stage).
        """
    @property
    def ball_radius(self) -> float:
        """
        m.
        """
    @property
    def camera(self) -> dict:
        """
        The camera settings (width, height, rate_hz, noise_std, noise_model, exposure, subframes, pixel_area, and calibration: seed, the spreads focal_std, principal_point_std (px), rotation_std (rad), translation_std (m), k1_std, and hand_eye: the stereo points corrected by the rig's hand-eye calibration).
        """
    @property
    def contact(self) -> dict:
        """
        The ball on the hand, nominal pair values (fingertip_/link_ restitution and friction).
        """
    @property
    def control(self) -> dict:
        """
        The controller's settings (the catching levers close_sigma, replan_while_closing, grasp_margin, catch_bandwidth_hz, catch_damping_ratio, catch_impedance_delay, catch_squeeze_deg and the arm's arm_aim_offset_y, arm_aim_offset_z: docs/catching.md).
        """
    @property
    def duration(self) -> float:
        """
        Simulated seconds per trial.
        """
    @property
    def hand_urdf(self) -> str:
        """
        The hand URDF (empty: the built-in NDA Hand).
        """
    @property
    def lines(self) -> tuple[float, float, float]:
        """
        (x1, x2, x3) in m.
        """
    @property
    def manipulation(self) -> dict:
        """
        The [manipulation] section: tasks, grasps, translation, rotation_deg, budget, tolerances, ...
        """
    @property
    def mode(self) -> Mode:
        """
        The catching strategy (an ndacatch.Mode).
        """
    @property
    def motor(self) -> dict:
        """
        The [motor] section: enabled, and per joint group the drive's output-side figures.
        """
    @property
    def name(self) -> str:
        """
        The scenario's name.
        """
    @property
    def perturbations(self) -> dict:
        """
        The per-trial random spreads.
        """
    @property
    def planner(self) -> PlannerOptions:
        """
        PlannerOptions of the catching grasps in this mode (predictive adds the lateral rows).
        """
    @property
    def release(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
        """
        (position, velocity, spin) of the ball at t = 0.
        """
    @property
    def table_top_z(self) -> float:
        """
        m.
        """
class Outcome(enum.Enum):
    """
    How a catching trial ended (see ndacatch/trial/referee.hpp); .name is its JSON string.
    """
    bounced_off: typing.ClassVar[Outcome]
    caught: typing.ClassVar[Outcome]
    dropped: typing.ClassVar[Outcome]
    late: typing.ClassVar[Outcome]
    lost_track: typing.ClassVar[Outcome]
    missed: typing.ClassVar[Outcome]
    out_of_reach: typing.ClassVar[Outcome]
    slipped: typing.ClassVar[Outcome]
    @classmethod
    def __new__(cls, value):
        ...
class TrialDraw:
    """
    What one trial drew from its seed (the scenario's perturbations).
    """
    def to_dict(self) -> dict:
        """
        The draw as a JSON-ready dict.
        """
    @property
    def camera_noise_std(self) -> float:
        """
        Gray levels.
        """
    @property
    def contact(self) -> dict:
        """
        The ball on the hand (pair values), as drawn.
        """
    @property
    def drag_coefficient(self) -> float:
        """
        Of the air, as drawn.
        """
    @property
    def extra_latency(self) -> int:
        """
        Ticks added to the control latency.
        """
    @property
    def friction(self) -> float:
        """
        Of the ball (on the table).
        """
    @property
    def lateral_velocity(self) -> float:
        """
        m/s along y at the bounce.
        """
    @property
    def lift_max(self) -> float:
        """
        The Magnus lift's plateau, as drawn.
        """
    @property
    def release_offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, added to the release position.
        """
    @property
    def restitution(self) -> float:
        """
        Of the ball.
        """
    @property
    def speed_scale(self) -> float:
        """
        Scales the release velocity and spin.
        """
    @property
    def spin_offset(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad/s, added to the release spin.
        """
class TrialResult:
    """
    The result of one catching trial (see ndacatch.run_trial).
    """
    @property
    def arm_acceleration_ratio(self) -> float:
        """
        Largest 10 ms-averaged arm joint acceleration / its limit over the trial.
        """
    @property
    def arm_limit_excess(self) -> float:
        """
        Largest excess of an arm joint beyond its position limit over the trial (m or rad).
        """
    @property
    def arm_peak_acceleration(self) -> float:
        """
        Largest acceleration of a linear arm stage over the trial, averaged over 10 ms (m/s^2).
        """
    @property
    def arm_q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        1 kHz log of the arm's coordinates (N, n_arm_joints).
        """
    @property
    def arm_q_target(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        1 kHz log of the arm's targets.
        """
    @property
    def arm_speed_ratio(self) -> float:
        """
        Largest |arm joint velocity| / its velocity limit over the trial.
        """
    @property
    def ball_measured(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        The tracker's estimate on y = 0 (NaN while lost).
        """
    @property
    def ball_true(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        """
        1 kHz log: the ball's centre (m).
        """
    @property
    def candidate(self) -> int:
        """
        The plan's candidate used (-1: none).
        """
    @property
    def candidate_line1(self) -> int:
        """
        The candidate picked at line 1.
        """
    @property
    def catch_point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        The ball's centre when judged (m).
        """
    @property
    def confidence(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        1 kHz log: the tracker's confidence.
        """
    @property
    def contact_normal_speed(self) -> float:
        """
        The speed at which they approached along the contact normal (m/s, > 0).
        """
    @property
    def contact_speed(self) -> float:
        """
        Relative speed of the ball and the touched link's point at first contact (m/s; NaN without).
        """
    @property
    def detail(self) -> str:
        """
        Why, for some outcomes (else empty).
        """
    @property
    def draw(self) -> TrialDraw:
        """
        The perturbations this trial drew.
        """
    @property
    def dropped_frames(self) -> int:
        """
        Camera frames dropped.
        """
    @property
    def duration(self) -> float:
        """
        Simulated seconds run.
        """
    @property
    def epsilon_achieved(self) -> float:
        """
        Caught: epsilon (L1, hard fingers, 8-edge cones, nominal fingertip friction) of the grasp held; 0 without force closure.
        """
    @property
    def fingers_holding(self) -> list[int]:
        """
        Fingers touching the ball when judged.
        """
    @property
    def first_link(self) -> str:
        """
        The hand link the ball touched first ('' without contact).
        """
    @property
    def held_time(self) -> float:
        """
        First contact to the ball leaving the hand, or to the judging time (s).
        """
    @property
    def lateral_deviation(self) -> float:
        """
        True y where the ball's free flight crosses line 3 (m), extrapolated from line 2.
        """
    @property
    def outcome(self) -> Outcome:
        """
        An ndacatch.Outcome.
        """
    @property
    def peak_impact_force(self) -> float:
        """
        Largest total ball-hand normal force of any tick after first contact (N).
        """
    @property
    def phase(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        0 standby, 1 pre-shape, 2 catching, 3 holding.
        """
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        1 kHz log: joint angles (rad).
        """
    @property
    def q_target(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        1 kHz log: joint targets (rad).
        """
    @property
    def reach_error(self) -> float:
        """
        Arm mode: distance (m) of the chosen grasp from the predicted crossing at line 2.
        """
    @property
    def seed(self) -> int:
        """
        The trial's seed.
        """
    @property
    def sigma_achieved(self) -> float:
        """
        Caught: sigma of the grasp held.
        """
    @property
    def sigma_planned(self) -> float:
        """
        sigma of the candidate used.
        """
    @property
    def stage_times_us(self) -> dict:
        """
        Per-tick durations (us) of each stage, and each tick's phase (as `phase`), when run with time_stages=True.
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        1 kHz log: time (s).
        """
    @property
    def t_arrival(self) -> float:
        """
        Arrival at line 3 predicted at line 2.
        """
    @property
    def t_close(self) -> float:
        """
        Start of the closing (s).
        """
    @property
    def t_contact(self) -> float:
        """
        First contact of the ball with the hand (s).
        """
    @property
    def t_line1(self) -> float:
        """
        The controller's line-1 decision (s; NaN: none).
        """
    @property
    def t_line2(self) -> float:
        """
        The controller's line-2 decision (s; NaN: none).
        """
    @property
    def z1(self) -> float:
        """
        Measured height at line 1 (m).
        """
    @property
    def z2(self) -> float:
        """
        Measured height at line 2 (m).
        """
class Trial:
    """
    One catching trial stepped a tick at a time (what run_trial runs to the end); the scenario, hand and plan are kept alive by it. See ndacatch.envs for the Gymnasium environment.
    """
    def __init__(self, scenario: Scenario, hand: Hand, plan: _CatchPlan, seed: typing.SupportsInt | typing.SupportsIndex, log: bool = True, time_stages: bool = False, skip_hold_vision: bool = False, skip_unread_vision: bool = False) -> None:
        """
        Trial `seed` of `scenario` with its hand and plan (ndacatch.catching.scenario_hand / scenario_plan), before its first tick. The cameras run on every tick; skip_hold_vision stops them for the built-in controller's hold (from the ball's planned arrival on), skip_unread_vision wherever that controller reads no frame (run_trial's cameras). Skipped ticks see nothing: found 0, images as last rendered.
        """
    def begin_tick(self) -> None:
        """
        The first half of a tick: physics, cameras, tracker, estimate (the observation is then this tick's).
        """
    def camera(self, camera: typing.SupportsInt | typing.SupportsIndex = 0) -> Camera:
        """
        A camera's nominal model (the tracker's; the images include the drawn calibration error).
        """
    @typing.overload
    def end_tick(self) -> bool:
        """
        The second half with the phase controller's command: record and judge; False once ended.
        """
    @typing.overload
    def end_tick(self, q_target: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], arm_target: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> bool:
        """
        The second half with the caller's joint targets (n_joints rad) and arm targets (n_arm_joints; empty for a hand alone) in place of the controller's, after the same latency; False once ended.
        """
    def image(self, camera: typing.SupportsInt | typing.SupportsIndex = 0) -> numpy.typing.NDArray[numpy.uint8]:
        """
        This tick's image of a camera (height, width) uint8, a copy.
        """
    def measurement(self, camera: typing.SupportsInt | typing.SupportsIndex = 0) -> BallMeasurement:
        """
        What the tracker measured in this tick's image of a camera (a BallMeasurement).
        """
    def observation_vector(self, out: typing.Any = None) -> typing.Any:
        """
        This tick's observation vector (see ndacatch/trial/observation_vector.hpp: t, found, ball estimate, prediction_valid, t_cross, y, z, vx at line 3, q, qd, arm_q, arm_qd), written into `out` if given.
        """
    def result(self) -> TrialResult:
        """
        The TrialResult so far (the outcome as judged now).
        """
    def tick(self) -> bool:
        """
        One 1 kHz tick with the phase controller's command; False once the trial has ended.
        """
    @property
    def cameras(self) -> int:
        """
        1, or 2 for the stereo pair of the predictive modes.
        """
    @property
    def done(self) -> bool:
        """
        True once the referee decided or the duration ran out.
        """
    @property
    def phase(self) -> int:
        """
        The phase controller's phase: 0 standby, 1 pre-shape, 2 catching, 3 holding.
        """
    @property
    def ticks(self) -> int:
        """
        Ticks run so far.
        """
    @property
    def world(self) -> World:
        """
        The trial's World (its true state).
        """
class PhaseController:
    """
    The seed's phase controller (ndacatch/control/phase_controller.hpp) of a scenario, deciding from Trial observation vectors.
    """
    def __init__(self, scenario: Scenario, hand: Hand, plan: _CatchPlan) -> None:
        """
        The controller a Trial of this scenario, hand and plan runs.
        """
    def act(self, observation: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        One tick: the observation vector in, the command out (n_joints joint targets, then the arm's).
        """
    def reset(self) -> None:
        """
        Back to standby, as before a trial.
        """
    @property
    def phase(self) -> int:
        """
        0 standby, 1 pre-shape, 2 catching, 3 holding.
        """
class TrialBatch:
    """
    N trials of one scenario stepped together by a pool of C++ threads (see ndacatch/trial/trial_batch.hpp); the scenario, hand and plan are kept alive by it.
    """
    def __init__(self, scenario: Scenario, hand: Hand, plan: _CatchPlan, size: typing.SupportsInt | typing.SupportsIndex, threads: typing.SupportsInt | typing.SupportsIndex, skip_hold_vision: bool = False, skip_unread_vision: bool = False) -> None:
        """
        `size` trials, none started, stepped by `threads` threads in all (the caller's among them). The
        cameras run on every tick, but not in the built-in controller's hold with skip_hold_vision, nor
        where it reads no frame with skip_unread_vision (run_trial's cameras; see Trial).
        """
    def result(self, i: typing.SupportsInt | typing.SupportsIndex) -> TrialResult:
        """
        The TrialResult of trial i so far (without logs).
        """
    def step(self, actions: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], restart: typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"], seeds: typing.Annotated[numpy.typing.NDArray[numpy.uint64], "[m, 1]"], observations: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.writeable", "flags.c_contiguous"], outcomes: typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]", "flags.writeable"]) -> None:
        """
        One tick of every trial. actions (size, action_size) float64; restart (size,) bool: start that trial anew on seeds[i] (uint64), its action ignored; writes observations (size, observation_size) float64 C-contiguous and outcomes (size,) int32: -1 running, else the int of its ndacatch.Outcome.
        """
    @property
    def action_size(self) -> int:
        """
        n_joints + n_arm_joints.
        """
    @property
    def observation_size(self) -> int:
        """
        Length of one observation row.
        """
    @property
    def size(self) -> int:
        """
        Trials in the batch.
        """
    @property
    def threads(self) -> int:
        """
        Threads stepping them.
        """
def _load_scenario_file(path: str) -> Scenario:
    """
    The Scenario of a TOML file.
    """
def _load_scenario_string(text: str, source: str = '<string>') -> Scenario:
    """
    The Scenario of TOML text (`source` names it in error messages).
    """
def _manipulate(world: World, settings: dict, log: bool = True, ball_guess: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] | None = None) -> dict:
    """
    The C++ manipulation; use ndacatch.manipulate.
    """
def _plan_catch_grasps(hand: Hand, options: PlannerOptions) -> _CatchPlan:
    """
    The C++ planner; use ndacatch.plan_catch_grasps.
    """
def _run_manipulation_trial(scenario: Scenario, hand: Hand, plan: _CatchPlan, seed: typing.SupportsInt | typing.SupportsIndex, settings: dict, log: bool = True) -> tuple[TrialResult, typing.Any]:
    """
    A catching trial and, if caught, the manipulation on its world: (TrialResult, dict or None).
    Use ndacatch.run_trial(..., manipulate=...).
    """
def _run_trial(scenario: Scenario, hand: Hand, plan: _CatchPlan, seed: typing.SupportsInt | typing.SupportsIndex, log: bool = True, time_stages: bool = False) -> TrialResult:
    """
    The C++ trial loop; use ndacatch.run_trial. With log=True the cameras run on every tick (the
    logs hold every measurement); without logs they stop once the controller reads them no more
    (the same outcome).
    """
def analyze_arm_hand(G: typing.Any, J_hand: typing.Any, J_arm: typing.Any, rtol: typing.Any = 1e-09) -> ArmHandAnalysis:
    """
    Analyse the hand alone (HO) and the arm + hand (AHO, J_AHO = [J_hand J_arm]) with the
    same G, and decide seed 001's conditions (5.5), (6.2) and (6.3).
    """
def analyze_grasp(G: typing.Any, J: typing.Any, rtol: typing.Any = 1e-09) -> GraspAnalysis:
    """
    Grasp properties of G (n_v, l) and J (l, n_q).
    
    A singular value counts toward a rank when it exceeds rtol times the largest one.
    Returns a GraspAnalysis: sufficient, indeterminate, defective, redundant,
    motion_controllable, internal_forces_controllable, ranks, null-space dimensions and
    orthonormal bases (null_G, null_Gt, null_J, null_Jt, uncontrollable_internal).
    """
def arm_hand_jacobian(J_hand: typing.Any, J_arm: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    J_AHO = [J_HO J_a] (seed 001, eq. 4.1): J_arm (l, n_qa) maps the arm's joint rates to
    the same stacked contact velocities as J_hand (l, n_qs).
    """
def compose_urdf(arm_xml: str, hand_xml: str) -> str:
    """
    The URDF text of a hand on an arm: the hand's links and joints appended to the arm's robot.
    """
def contact_frame(normal: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Contact frame (3, 3) as columns [x, y, z]: x the unit inward normal (into the object),
    y and z in the tangent plane, right-handed; the same normal always gives the same frame.
    Raises ValueError for a zero, NaN or infinite normal.
    """
def contact_rows(model: typing.Any, planar: bool = False) -> int:
    """
    Rows of lambda_i / v_si for a contact model: 1, 3, 4 spatially; 1, 2, 3 in the plane.
    """
def controllable_internal_force(G: typing.Any, J: typing.Any, lam: typing.Any, rtol: typing.Any = 1e-09) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    The controllable internal force nearest lam (l,): its projection onto N(G) less its component
    in N(G) ∩ N(J^T) (seed 001, section 3, point 3). G @ result = 0.
    """
def draw_perturbations(scenario: Scenario, seed: typing.SupportsInt | typing.SupportsIndex) -> TrialDraw:
    """
    The perturbations trial `seed` of `scenario` draws.
    """
def force_closure_lp(wrenches: typing.Any) -> ForceClosureTest:
    """
    Exact force-closure test of the wrenches (6, N) by an LP (GLPK), independent of the hull:
    force closure iff rank W = 6 and max t s.t. W alpha = 0, sum alpha = 1, alpha >= t has t* > 0.
    """
def grasp_matrix(points: typing.Any, normals: typing.Any, models: typing.Any, center: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Grasp matrix G (6, l) of a spatial grasp, with G^T v = v_s and G lambda = -psi.
    
    points, normals: (m, 3) world contact points and inward normals (into the object).
    models: one ContactModel (or name) for all contacts, or one per contact.
    center: (3,) the point whose twist v = [v; w] is the object velocity.
    Columns are stacked contact by contact in each contact_frame(normal).
    """
def grasp_quality(points: typing.Any, normals: typing.Any, center: typing.Any, *, model: typing.Any = ContactModel.HARD_FINGER, friction: typing.Any = 0.5, cone_edges: typing.Any = 8, torque_scale: typing.Any = None, torsional_friction: typing.Any = None, spaces: str = 'both') -> GraspQuality:
    """
    Wrench-space quality of a grasp: force closure, epsilon and volume of the L1
    and L-infinity grasp wrench spaces (qhull).
    
    points, normals: (m, 3) contact points and inward normals; center: (3,) the point
    torques are taken about. model: one ContactModel (or name) for every contact.
    spaces: 'both', 'l1' (fast: skips the k^m sums), 'linf', or 'l1_epsilon' (epsilon_l1
    and force closure only, volume_l1 NaN: for three hard fingers the facets are
    enumerated without a hull, exactly, ~50x faster than qhull).
    Conventions: cone edges f = n + mu (cos t t1 + sin t t2), t = 2 pi j / k (unit normal
    component); primitive wrench [f; s (p - c) x f], s = torque_scale (default 1 / the largest
    |p - c|); soft fingers add [n; s (p - c) x n +- s gamma n] with gamma = torsional_friction (m,
    default (2/3) friction 0.01: a 1 cm uniform-pressure patch); frictionless contacts their normal
    alone. L1 space: hull of all primitives; L-infinity: hull of the k^m sums of one primitive per
    contact. epsilon: signed distance from the origin to the nearest facet (<= 0 without force
    closure); a hull of fewer than 6 dimensions gives epsilon 0, volume 0 and a reason.
    """
def hand_eye_correction(scenario: Scenario) -> dict:
    """
    The hand-eye calibration of a predictive-mode scenario's stereo pair (docs/realism.md, Sensing):
    known = A @ triangulated + b, fitted over the points a held ball is imaged at, with the RMS error
    (m) of those points before and after. The identity (no points) in paper mode. The trials apply it
    when [camera.calibration] hand_eye = true.
    """
def hand_jacobian(finger_jacobians: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Hand Jacobian J = diag(J_1, ..., J_m) (seed 001, eq. 2.6): J qdot = v_s, with J_i mapping
    finger i's joint rates to its contact rows (in its contact frame).
    """
def joint_rates_for_twist(G: typing.Any, J: typing.Any, nu: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    qdot = J^+ G^T nu (seed 001, eqs. 2.2, 2.4, 3.4): the least-squares joint rates that give the
    contacts the velocities of the object twist nu = [v; w]. G (n_v, l), J (l, n_q), nu (n_v,).
    """
def line1_position(v_x: typing.SupportsFloat | typing.SupportsIndex, dt_max: typing.SupportsFloat | typing.SupportsIndex, x_c: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Seed 000 eq. (6): x1 = -v_x * dt_max + x_c.
    """
def manipulability(G: typing.Any, J: typing.Any, rtol: typing.Any = 1e-09) -> Manipulability:
    """
    Seed 000's manipulability of G (n_v, l) and J (l, n_q).
    
    With C = [C_V; C_theta] an orthonormal basis of N([G^T -J]), the object twists reachable
    with |theta_dot| <= 1 form {C_V z : |C_theta z| <= 1}; its squared semi-axes are the
    eigenvalues of Q = P^-T C_V^T C_V P^-1 (C_theta^T C_theta = P^T P), padded with zeros.
    Returns eigenvalues (descending), sigma (the smallest) and axes. Independent of the basis C.
    Raises ValueError when C_theta^T C_theta is singular (not kinematically identical).
    """
def normal_squeeze(contacts: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    A unit inward push at each of `contacts` hard-finger contacts (contact-frame x rows = 1).
    """
def observation_size(n_joints: typing.SupportsInt | typing.SupportsIndex, n_arm: typing.SupportsInt | typing.SupportsIndex) -> int:
    """
    Length of a Trial's observation vector for a hand with n_joints and an arm with n_arm joints.
    """
def optimal_contact_forces(G: typing.Any, models: typing.Any, wrench: typing.Any, *, friction: typing.Any = 0.5, cone_edges: typing.Any = 8, torsional_friction: typing.Any = None, J: typing.Any = None) -> ContactForces:
    """
    Contact forces balancing the external wrench psi (6,) on the object (G lambda = -psi) inside the
    linearised friction cones (edges [1, mu cos t, mu sin t] in each contact frame; soft fingers also
    [1, 0, 0, +-gamma]), with the least total normal force, by an LP (GLPK).
    
    G: (6, l) from grasp_matrix with `models` (one for all, or one per contact). lambda is
    -G^+ psi plus an internal force in N(G); with J (l, n_q) only in the part of N(G) the joints
    control (N(G) less N(G) ∩ N(J^T)). torsional_friction: gamma in m (default (2/3) friction 0.01).
    """
def planar_grasp_matrix(points: typing.Any, normals: typing.Any, models: typing.Any, center: typing.Any = (0.0, 0.0), rotation: bool = True) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Grasp matrix of a planar grasp in the x-y plane: (3, l) for v = [v_x, v_y, w_z], or
    (2, l) with rotation=False (a translating object, as in seed 001's example).
    
    Contact frame: x the inward normal, y the normal turned +90 degrees. Rows per contact:
    FRICTIONLESS 1, HARD_FINGER 2, SOFT_FINGER 3 (adds the moment about z).
    """
def primitive_wrenches(points: typing.Any, normals: typing.Any, center: typing.Any, *, model: typing.Any = ContactModel.HARD_FINGER, friction: typing.Any = 0.5, cone_edges: typing.Any = 8, torque_scale: typing.Any = None, torsional_friction: typing.Any = None) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]]:
    """
    The primitive wrenches of grasp_quality: (W (6, N), contact (N,)), column j
    of W belonging to contact[j].
    Conventions: cone edges f = n + mu (cos t t1 + sin t t2), t = 2 pi j / k (unit normal
    component); primitive wrench [f; s (p - c) x f], s = torque_scale (default 1 / the largest
    |p - c|); soft fingers add [n; s (p - c) x n +- s gamma n] with gamma = torsional_friction (m,
    default (2/3) friction 0.01: a 1 cm uniform-pressure patch); frictionless contacts their normal
    alone. L1 space: hull of all primitives; L-infinity: hull of the k^m sums of one primitive per
    contact. epsilon: signed distance from the origin to the nearest facet (<= 0 without force
    closure); a hull of fewer than 6 dimensions gives epsilon 0, volume 0 and a reason.
    """
def quasistatic_response(G: typing.Any, J: typing.Any, K_c: typing.Any, K_q: typing.Any, wrench: typing.Any, *, S: typing.Any = None, K_z: typing.Any = None) -> QuasistaticResponse:
    """
    SynGrasp's quasistatic analysis (Malvezzi et al. 2015; Prattichizzo et al. 2013): grasp stiffness
    K = G (K_c^-1 + J K_q^-1 J^T)^-1 G^T, with synergies S (n_q, n_z) and their stiffness K_z adding
    J S K_z^-1 S^T J^T in series; the object displacement u = K^-1 psi and the contact-force change
    -K_eq G^T u under the external wrench psi. K_c (l, l), K_q (n_q, n_q): symmetric positive definite.
    """
def render(camera: Camera, scene: typing.Any, noise_std: typing.SupportsFloat | typing.SupportsIndex = 0.0, seed: typing.SupportsInt | typing.SupportsIndex = 0, exposure: typing.SupportsFloat | typing.SupportsIndex = 0.0, subframes: typing.SupportsInt | typing.SupportsIndex = 4, noise_model: str = 'fixed_field', pixel_area: bool = False) -> numpy.typing.NDArray[numpy.uint8]:
    """
    Render a Scene (or a dict, see Scene.from_dict) with the camera: uint8 array H x W (gray)
    or H x W x 3 (RGB). noise_std: Gaussian sensor noise (gray levels) from a generator seeded
    with seed (same seed, same image). exposure (s): blur moving spheres along their velocity
    by averaging `subframes` sub-frame renders. noise_model: 'fixed_field' (one stored field
    read at a random offset per frame) or 'independent' (per pixel and per frame). pixel_area:
    integrate each pixel over its area (dynamic primitives, `subframes` points per pixel).
    """
def robust_grasp_quality(points: typing.Any, normals: typing.Any, center: typing.Any, *, model: typing.Any = ContactModel.HARD_FINGER, friction: typing.SupportsFloat | typing.SupportsIndex = 0.5, cone_edges: typing.SupportsInt | typing.SupportsIndex = 8, samples: typing.SupportsInt | typing.SupportsIndex = 200, position_sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, normal_sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, friction_sigma: typing.SupportsFloat | typing.SupportsIndex = 0.0, percentile: typing.SupportsFloat | typing.SupportsIndex = 5.0, seed: typing.SupportsInt | typing.SupportsIndex = 0, torque_scale: typing.Any = None, torsional_friction: typing.Any = None) -> RobustQuality:
    """
    Robust epsilon as Dex-Net's (Mahler et al. 2016): each sample moves every contact point by an
    isotropic Gaussian (position_sigma, m), tilts every normal in its tangent plane (normal_sigma, rad)
    and draws the friction from N(friction, friction_sigma^2) clamped at 0; the torque scale stays the
    nominal grasp's. Returns the mean, the `percentile`-th percentile and the probability of force
    closure of epsilon_l1. The same seed gives the same samples.
    """
def scene_at(scenario: Scenario, hand: Hand, q: typing.Any, ball: typing.Any, presentation: bool = False) -> Scene:
    """
    The render Scene of a scenario's world with the hand at q and the ball at `ball` (to redraw logs);
    presentation=True uses lighter colours for pictures.
    """
def synergy_jacobian(J: typing.Any, S: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    J_z = J S: contact velocities of postural-synergy rates (S: n_q x n_z). analyze_grasp(G, J_z)
    gives the grasp properties of the hand driven by its synergies.
    """
def triangulate(camera_a: Camera, uv_a: typing.Any, camera_b: Camera, uv_b: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    World point (3,) seen at pixel uv_a by camera_a and uv_b by camera_b: the midpoint of the
    shortest segment between the two rays. ValueError for (nearly) parallel rays, rays meeting
    behind a camera, or non-finite input.
    """
def world_scene(world: World) -> Scene:
    """
    The render Scene of a World now (ball bright, hand, table and backdrop dark).
    """
DEFAULT_RTOL: float = 1e-09
OBSERVATION_BALL_SIZE: int = 10
PHASES: tuple = ('standby', 'preshape', 'catching', 'holding')
__version__: str = '0.1.0'
