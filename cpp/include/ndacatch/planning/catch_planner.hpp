// The catching-grasp planner of seed 000, section IV-B: for candidate catching
// points on line 3, the grasp near the primary one (three contacts 120 degrees
// apart on the ball's equator) that maximises the manipulability sigma; the
// standby configuration; the transition times and line 1 (eq. 6).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ndacatch/grasp/contact.hpp"
#include "ndacatch/kinematics/hand_model.hpp"

namespace ndacatch {

// What the planner maximises at each catching point. Sigma keeps seed 000's programme; the
// wrench-space figures come from grasp_quality with the options' friction and cone_edges;
// Weighted is sigma_weight * sigma + epsilon_weight * epsilon_l1 (choose the weights for the
// units: sigma is in (m/s)^2 per (rad/s)^2, epsilon is dimensionless).
enum class PlannerObjective { Sigma, EpsilonL1, EpsilonLinf, VolumeL1, Weighted };

struct PlannerOptions {
  double ball_radius = 0.031;  // 62 mm ball
  double x_c = 0.07;           // line 3
  double y_c = 0.0;            // the vertical plane of the flight
  std::vector<double> z_c;     // catching heights; empty: -0.020 ... 0.020 every 2 mm
  // Further lateral positions of the catching points (beyond y_c), for the 3D
  // grasp choice of the predictive mode: the candidates are every (y, z_c).
  std::vector<double> y_extra;
  // Primary grasp: the equator perpendicular to the flight direction (x), so the
  // ball flies into the open hand toward the palm; angle of each finger's contact
  // around that ring in the y-z plane, measured from +y toward +z, in finger order.
  std::vector<double> primary_angles_deg = {-90.0, 30.0, 150.0};
  double offset_limit_deg = 15.0;  // |u|, |v| bound of the seed's programme
  ContactModel model = ContactModel::HardFinger;
  double min_clearance = 0.0;      // required gap between bodies not meant to touch (m)
  double standby_open_deg = 30.0;  // added to every joint 2 in the opening direction
  double ball_speed_x = -3.0;      // v_x of eq. (6) (m/s, toward the hand)
  double x2 = 0.15;                // line 2
  int max_evaluations = 300;       // per COBYLA start (two starts per candidate)
  PlannerObjective objective = PlannerObjective::Sigma;
  double friction = 0.5;           // of the wrench-space objectives (and of the reported epsilon)
  int cone_edges = 8;
  double sigma_weight = 1.0, epsilon_weight = 0.0;  // Weighted only
  // Deliberately poor grasps, for experiments over a range of sigma (issue 17):
  // the offsets that minimise the objective within the bounds (the candidates'
  // `objective` is then its negative).
  bool poorest = false;
};

struct CatchCandidate {
  double y_c = 0.0;
  double z_c = 0.0;
  Eigen::Vector3d ball_center = Eigen::Vector3d::Zero();
  bool feasible = false;          // a grasp within the bounds exists (IK, limits, no penetration)
  bool primary_feasible = false;  // the primary grasp itself is feasible
  std::string reason;             // why not, when !feasible (or why the primary is not)
  double sigma_primary = NAN;     // sigma at the primary grasp (NaN when infeasible)
  double sigma = NAN;             // sigma at the optimum
  double epsilon_l1 = NAN;        // Ferrari-Canny epsilon (L1) of the optimum, with the options' friction
  double objective = NAN;         // the maximised objective at the optimum (sigma by default)
  Eigen::Matrix<double, Eigen::Dynamic, 2> offsets_deg;  // per contact: latitude u, longitude v
  Eigen::Matrix3Xd contact_points;   // 3 x m (world); rows of the Python (m x 3)
  Eigen::Matrix3Xd contact_normals;  // 3 x m inward
  Eigen::VectorXd q_goal;
  double clearance = NAN;  // smallest gap at the optimum (m)
  int evaluations = 0;
};

struct CatchPlan {
  PlannerOptions options;
  std::vector<CatchCandidate> candidates;
  Eigen::VectorXd q_standby;          // mean of the feasible q_goal, joint 2 opened
  Eigen::MatrixXd transition_times;   // candidates x joints: |q_goal - q_standby| / velocity limit
  double dt_max = NAN;                // the largest of them
  double x1 = NAN, x2 = NAN, x3 = NAN;  // line positions; x1 from eq. (6)
};

// Contact point and inward normal of contact i with latitude/longitude offsets
// (u, v) in radians from the primary point at angle phi on the ring.
void offset_contact(const Eigen::Vector3d& center, double radius, double phi, double u, double v,
                    Eigen::Vector3d& point, Eigen::Vector3d& normal);

// Standby from goals (seed IV-B2): the mean, then joint 2 of every finger moved
// by `open` radians in the opening (negative) direction; clamped to the limits.
Eigen::VectorXd standby_configuration(const HandModel& hand, const std::vector<Eigen::VectorXd>& goals,
                                      double open_rad);

// Eq. (6): x1 = -v_x * dt_max + x_c.
double line1_position(double v_x, double dt_max, double x_c);

CatchPlan plan_catch_grasps(const HandModel& hand, const PlannerOptions& options);

}  // namespace ndacatch
