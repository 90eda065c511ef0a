// The 1 kHz Bullet world of seed 000, section IV-A: a table and a backdrop, a
// rubber ball released from a stand, and the hand as a fixed-base btMultiBody
// built from the same HandModel as the kinematics, its joints position
// servoed within the URDF's torque and velocity limits.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ndacatch/sim/actuator.hpp"
#include "ndacatch/sim/aerodynamics.hpp"
#include "ndacatch/sim/contact_materials.hpp"
#include "ndacatch/sim/motor.hpp"
#include "ndacatch/sim/table_bounce.hpp"
#include "ndacatch/kinematics/hand_model.hpp"

namespace ndacatch {

struct BallParams {
  double radius = 0.031;       // 62 mm (seed IV-A)
  double mass = 0.05;          // a hollow rubber ball of that size
  double restitution = 0.85;   // times the table's (the hand's are pair values: ContactParams)
  double friction = 0.9;       // times the table's
  double rolling_friction = 1e-4;
  double spinning_friction = 1e-4;
  double inertia_factor = 0.4;  // I / (m r^2): 0.4 a solid sphere, 2/3 a thin shell
};

struct TableParams {
  double top_z = -0.235;   // the ball bounces here, rising to the hand at z ~ 0
  double x_min = 0.15, x_max = 1.2, y_half = 0.3;
  double restitution = 1.0;
  double friction = 0.9;
  double backdrop_y = 0.25;  // a wall behind the flight (for the camera), facing -y
};

// The analytic table the ball bounces on, as the world resolves it: the
// ball's and the table's restitution and friction multiplied, as Bullet
// combines them. The estimator predicts the bounce with the same surface.
TableSurface table_surface(const BallParams& ball, const TableParams& table);

// The stand: where and how the ball is released at t = 0. The default stand
// is a chute the ball leaves rolling (spin = -v_x / r about y), so the bounce
// keeps v_x: after it the ball rises at about (-2.0, 0, 2.0) m/s (2.8 m/s, the
// seed's "at most 3 m/s") and peaks near the hand at x ~ 0.07 m, z ~ 0.
struct Release {
  Eigen::Vector3d position{0.958, 0.0, 0.078};
  Eigen::Vector3d velocity{-2.0, 0.0, 0.0};
  Eigen::Vector3d spin{0.0, -2.0 / 0.031, 0.0};
};

// A position loop's gains: its bandwidth (Hz) and damping ratio.
struct ServoGains {
  double bandwidth_hz = 0.0, damping_ratio = 0.0;
};

struct ServoParams {
  // Joint-1 acceleration limit from docs/nda_hand.md (180 deg in 0.3 s); the
  // flexion joints are lighter and get there ten times faster.
  double joint1_acceleration = 314.0;  // rad/s^2
  double flexion_acceleration = 3000.0;
  // PD torques tau = I (w^2 e + 2 zeta w de + qdd_ref), clamped to the URDF
  // effort, with I each joint's effective inertia: the same bandwidth for
  // every joint, and w dt small enough for explicit 1 kHz integration.
  double bandwidth_hz = 40.0;
  double damping_ratio = 1.0;
  // Arm joints (docs/nda_arm.md): linear-motor stages and a wrist roll.
  double arm_linear_acceleration = 50.0;    // m/s^2
  double arm_angular_acceleration = 300.0;  // rad/s^2
};

// The drives behind the joints (docs/realism.md (Actuators)). Off: the servo's
// torque is clamped to the URDF effort only, so a joint can run past its
// velocity limit. On: each joint's torque is what its motor gives at the
// joint's speed (motor.hpp), and the servo limits the speed it asks for.
struct MotorOptions {
  bool enabled = false;
  MotorParams joint1, joint2, joint3;  // every finger's, the thumb's too
  MotorParams arm_y, arm_z, arm_roll;  // the arm joints of those names
  // Bandwidth of the drives' velocity loops (first order); 0: each drive
  // reaches its velocity target within a tick, as far as its torque allows.
  double velocity_loop_hz = 0.0;
};

// The catching stage's real build (docs/nda_arm.md). Off: the URDF's light,
// rigid stages. On: each stage carries the moving mass of a real stage of its
// class (carriage, forcer, rails of the stage above, cable chain), added to
// its carriage link; and with mode_hz > 0 the hand sits on the z stage
// through the stage's first structural mode: the z drive's moving mass (the
// carriage its motor pushes and its encoder reads, z_added_mass) is joined to
// the hand's side (the simulated arm_z joint, what World::arm_q() reports) by
// a spring-damper giving the hand that frequency and damping ratio on a held
// carriage. The kinematics and
// the planner never see it. The z drive then shapes its reference with a ZV
// input shaper for the mode (input_shaping), as a stage's motion controller does.
struct ArmStructure {
  bool enabled = false;
  double y_added_mass = 0.0;  // kg added to arm_y_carriage
  double z_added_mass = 0.0;  // kg added to arm_z_carriage (the drive side of the mode)
  double mode_hz = 0.0;       // first structural mode between the z stage and the hand (0: rigid)
  double mode_damping = 0.02;  // its damping ratio
  bool input_shaping = true;   // the arm's reference shaped for the mode
};

// The defaults are the ideal world (no air, a hand the ball cannot bounce
// off); python/ndacatch/data/scenarios/paper.toml is the realistic one.
struct WorldOptions {
  BallParams ball;
  TableParams table;
  ContactParams contact;  // the ball on the hand
  AirParams air;
  Release release;
  ServoParams servo;
  MotorOptions motor;
  ArmStructure arm;
  double dt = 1e-3;  // one Bullet step per tick
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  Eigen::VectorXd q_initial;  // empty: the middle of the joint ranges
  Eigen::VectorXd arm_q_initial;  // empty: the model's arm_q (home)
  // Sideways velocity (m/s, along y) the first table bounce gives the ball: the
  // seed's failure cause, a rubber ball's bounce leaving the vertical plane.
  double bounce_lateral_velocity = 0.0;
  // A hand (and arm) at rest on its reference, with the ball far from it,
  // sleeps in Bullet: not integrated, its servo and motor rows not solved,
  // until the reference moves or the ball comes within reach. It freezes a
  // residual drift of ~1e-13 rad/s; the ball's flight is the same bit for bit.
  bool sleep_settled_hand = true;
};

// Throws std::invalid_argument naming the first quantity out of its limits by
// its scenario key (ball.radius, table.restitution, release.spin,
// servo.bandwidth_hz, ...), prefixed with key_prefix.
void validate(const WorldOptions& options, const std::string& key_prefix = "");

// The highest servo bandwidth the explicit PD law stays stable at with step dt.
double max_servo_bandwidth_hz(double dt);

struct WorldContact {
  std::string body;   // "table", "backdrop" or a hand link name (the ball is the other body)
  int link = -1;      // hand link index, -1 for table / backdrop
  int finger = -1;    // finger of that link, -1 for the palm, table, backdrop
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // on the ball's surface (world)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // into the ball (the inward normal of seed 001)
  double normal_force = 0.0;                          // N, from the last step's impulse
  Eigen::Vector3d tangential_force = Eigen::Vector3d::Zero();  // N, on the ball: the friction impulses / dt
  double depth = 0.0;                                 // penetration (m, >= 0)
};

class World {
 public:
  explicit World(const HandModel& hand, WorldOptions options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  void step(int n = 1);
  void reset();  // back to t = 0: the ball on its stand, the hand at q_initial
  double time() const { return steps_ * options_.dt; }
  bool hand_asleep() const;  // WorldOptions::sleep_settled_hand
  long steps() const { return steps_; }

  void set_ball(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                const Eigen::Vector3d& spin = Eigen::Vector3d::Zero());
  Eigen::Vector3d ball_position() const;
  Eigen::Vector3d ball_velocity() const;
  Eigen::Vector3d ball_spin() const;

  Eigen::VectorXd q() const;
  Eigen::VectorXd qd() const;
  void set_joint_targets(const Eigen::VectorXd& q);  // followed within the limits
  void set_hand_state(const Eigen::VectorXd& q);     // teleport, at rest
  const JointReference& reference() const { return reference_; }
  // The fingers' position loop from now on (an impedance the controller
  // chooses: a lower bandwidth is a softer finger); (0, 0): the options'.
  // Throws for a bandwidth outside (0, max_servo_bandwidth_hz] or a damping ratio <= 0.
  void set_hand_impedance(double bandwidth_hz, double damping_ratio);
  ServoGains hand_gains() const;
  // Per hand joint, the position servo's stiffness at the present pose, I w^2
  // with w the bandwidth in force (hand_gains(): set_hand_impedance's, else
  // the servo's) (N m/rad): the torque a unit steady error asks for, before
  // the drive's limits.
  Eigen::VectorXd servo_stiffness() const;
  // The arm carrying the hand (none for a hand alone): servoed like the fingers.
  Eigen::VectorXd arm_q() const;
  Eigen::VectorXd arm_qd() const;
  void set_arm_targets(const Eigen::VectorXd& q_a);  // followed within the limits
  void set_arm_state(const Eigen::VectorXd& q_a);    // teleport, at rest
  const JointReference& arm_reference() const { return arm_reference_; }
  std::vector<WorldContact> contacts() const;
  // The pairs of bodies whose bounding boxes overlap (names as in
  // WorldContact, the ball "ball"): what Bullet's narrowphase examines next
  // step. The hand's links pair with the ball only (self-collision is off).
  std::vector<std::pair<std::string, std::string>> overlapping_pairs() const;

  const HandModel& hand() const { return hand_; }
  const WorldOptions& options() const { return options_; }

 private:
  struct Bullet;  // the Bullet objects, kept out of this header
  void build();  // a fresh Bullet world: the steps below
  void build_hand();
  std::vector<double> arm_masses();  // per link: the mass beyond the URDF's (ArmStructure)
  void build_colliders();
  void build_joint_limits();
  void choose_motors();  // hand_motors_, arm_motors_ from options_.motor (empty when off)
  void build_arm_mode();  // arm_compliance_, arm_shaper_ from options_.arm
  void add_motor_rows();  // Bullet's velocity loops of the motor-driven joints
  void build_ball_and_backdrop();
  void resolve_table();
  // The settled hand's sleep (WorldOptions::sleep_settled_hand), decided per step.
  bool settled(const std::vector<Eigen::Isometry3d>& T) const;
  bool ball_far(const std::vector<Eigen::Isometry3d>& T) const;
  void set_hand_asleep(bool asleep);
  void drive(const std::vector<Eigen::Isometry3d>& T);  // the servos, this step
  HandModel hand_;  // a copy: the world owns everything it steps
  WorldOptions options_;
  std::unique_ptr<Bullet> bt_;
  void sync_arm();  // the model's arm_q follows the simulated arm
  JointReference reference_, arm_reference_;
  std::vector<int> joint_link_;  // bullet link index of each hand joint
  std::vector<int> arm_link_;    // bullet link index of each arm joint
  std::vector<MotorParams> hand_motors_, arm_motors_;  // per joint; empty: no motor model
  std::vector<double> arm_added_mass_;                 // per arm joint: the stage's mass beyond the URDF's
  InputShaper arm_shaper_;                             // passes through unless the mode is shaped for
  std::vector<SeriesCompliance> arm_compliance_;       // per arm joint (mass 0: rigid)
  ServoGains hand_impedance_;  // bandwidth 0: the options' servo
  long steps_ = 0;
  bool bounced_ = false;  // the first table impact happened
  int rest_steps_ = 0;  // awake steps in a row the hand was settled
  std::vector<Eigen::Isometry3d> asleep_poses_;  // the links' poses the hand sleeps in
  double link_reach_ = 0;  // m: the farthest a link's colliders reach from its frame
};

}  // namespace ndacatch
