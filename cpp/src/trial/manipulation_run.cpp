#include "ndacatch/trial/manipulation_run.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "ndacatch/control/manipulation_controller.hpp"
#include "ndacatch/estimation/in_hand_estimator.hpp"
#include "ndacatch/trial/referee.hpp"

namespace ndacatch {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kReachable = 0.98;  // of a drive's no-load speed: the world's servo asks no more (world.cpp)

// The joints' speed limits as the world's drives have them, and the servo's
// acceleration limits (joint 1 of each finger, the flexion joints).
JointRateLimits rate_limits(const World& world) {
  const HandModel& hand = world.hand();
  const WorldOptions& o = world.options();
  JointRateLimits L{hand.velocity_limits(), Eigen::VectorXd(hand.n_joints())};
  for (const Finger& F : hand.fingers())
    for (std::size_t k = 0; k < F.joints.size(); ++k) {
      const int j = F.joints[k];
      L.acceleration(j) = k == 0 ? o.servo.joint1_acceleration : o.servo.flexion_acceleration;
      if (o.motor.enabled) {
        const MotorParams& m = k == 0 ? o.motor.joint1 : k == 1 ? o.motor.joint2 : o.motor.joint3;
        L.speed(j) = std::min(L.speed(j), kReachable * m.no_load_speed);
      }
    }
  return L;
}

// What one tick of the world shows of the held ball.
struct Contact {
  std::vector<FingerContact> fingers;  // one per touching finger (referee's held_contacts)
  std::vector<int> links;              // the hand links pressing on the ball (what touch sensing reports)
  bool held = false;                   // the thumb and another finger, off the table
  // Per finger: normal force (N), friction force on the ball (N, world), friction coefficient.
  std::vector<double> fn, mu;
  std::vector<Eigen::Vector3d> ft;
  Eigen::VectorXd slip_speed;          // per finger: the largest sliding speed of its contacts (m/s)
};

Contact look(const World& world, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const HandModel& hand = world.hand();
  const std::vector<WorldContact> all = world.contacts();
  Contact c;
  c.fingers = held_contacts(hand, all);
  c.slip_speed = Eigen::VectorXd::Zero(hand.n_fingers());
  const Eigen::Vector3d center = world.ball_position(), v = world.ball_velocity(), w = world.ball_spin();
  std::vector<double>& fn = c.fn;
  std::vector<Eigen::Vector3d>& ft = c.ft;
  fn.assign(hand.n_fingers(), 0.0);
  ft.assign(hand.n_fingers(), Eigen::Vector3d::Zero());
  std::vector<bool> on_pad(hand.n_fingers(), false);
  std::set<int> touching;
  bool table = false;
  const auto link_poses = hand.link_poses(q);
  for (const WorldContact& k : all) {
    table |= k.body == "table";
    // A touch sensor reports force, not Bullet's speculative points within its margin.
    if (k.link >= 0 && k.normal_force > 0 && std::find(c.links.begin(), c.links.end(), k.link) == c.links.end())
      c.links.push_back(k.link);
    if (k.finger < 0) continue;
    touching.insert(k.finger);
    on_pad[k.finger] = on_pad[k.finger] || k.link == hand.fingers()[k.finger].tip_link;
    fn[k.finger] += k.normal_force;
    ft[k.finger] += k.tangential_force;
    // The ball's surface against the finger's at the contact: the sliding speed in the tangent plane.
    const Eigen::Vector3d local = link_poses[k.link].inverse() * k.point;
    const Eigen::Vector3d v_rel = v + w.cross(k.point - center) - hand.point_jacobian(q, k.link, local) * qd;
    const Eigen::Vector3d v_t = v_rel - v_rel.dot(k.normal) * k.normal;
    c.slip_speed(k.finger) = std::max(c.slip_speed(k.finger), v_t.norm());
  }
  c.held = !table && touching.count(0) > 0 && touching.size() >= 2;
  const ContactParams& p = world.options().contact;  // the trial's true (drawn) frictions
  c.mu.assign(hand.n_fingers(), p.link.friction);
  for (int f = 0; f < hand.n_fingers(); ++f)
    if (on_pad[f]) c.mu[f] = p.fingertip.friction;
  return c;
}

// The running sums of one task's measures.
struct TaskMeter {
  TaskResult r;
  double sq_p = 0, sq_r = 0, t_in = NAN;
  int ticks = 0;
  Eigen::VectorXd slip;
  // Per finger, the contact forces averaged over kForceWindow: Bullet's friction
  // impulse sits on the cone's edge tick by tick while a contact sticks on average.
  std::vector<double> fn;
  std::vector<Eigen::Vector3d> ft;

  static TaskMeter start(const std::string& name, int fingers) {
    TaskMeter m;
    m.r.name = name;
    m.r.planned_duration = 0;
    m.slip = Eigen::VectorXd::Zero(fingers);
    return m;
  }
};

TaskResult not_attempted(const std::string& name) {
  TaskResult r;
  r.name = name;
  r.attempted = false;
  return r;
}

constexpr double kForceWindow = 0.01;  // s

// The smallest f_n - |f_t| / mu over the fingers that press (averaged forces).
void meter_friction(TaskMeter& m, const Contact& c, double dt) {
  const double a = dt / kForceWindow;
  if (m.fn.empty()) m.fn = c.fn, m.ft = c.ft;
  for (std::size_t f = 0; f < c.fn.size(); ++f) {
    m.fn[f] += a * (c.fn[f] - m.fn[f]);
    m.ft[f] += a * (c.ft[f] - m.ft[f]);
    if (c.fn[f] <= 0 || m.fn[f] <= 0) continue;  // not pressing now: not part of the grip
    const double margin = m.fn[f] - m.ft[f].norm() / c.mu[f];
    m.r.friction_margin = std::isnan(m.r.friction_margin) ? margin : std::min(m.r.friction_margin, margin);
  }
}

// Which parts of the pose a task commands: a translation is judged on the
// position (1 mm), a rotation on the orientation (1 deg), a sequence on what its steps move.
struct Judged {
  bool position = false, rotation = false;
};

Judged judged(const ManipulationTask& task) {
  Judged j;
  for (const ObjectMotion& m : task.steps) {
    j.position |= m.translation.norm() > 0;
    j.rotation |= m.rotation.norm() > 0;
  }
  return j;
}

void meter(TaskMeter& m, const Judged& judge, const ObjectPose& commanded, const ObjectPose& goal,
           const ObjectPose& pose, const Contact& c, double t, double dt, const ManipulationSettings& s) {
  const auto e = pose_error(commanded, pose), g = pose_error(goal, pose);
  m.sq_p += e.head<3>().squaredNorm();
  m.sq_r += e.tail<3>().squaredNorm();
  ++m.ticks;
  const bool within = (!judge.position || g.head<3>().norm() <= s.tolerance) &&
                      (!judge.rotation || g.tail<3>().norm() <= s.tolerance_deg * kDeg);
  if (!within || !c.held) m.t_in = NAN;
  else if (std::isnan(m.t_in)) m.t_in = t;
  m.slip += dt * c.slip_speed;
  meter_friction(m, c, dt);
  m.r.final_error = g.head<3>().norm();
  m.r.final_error_deg = g.tail<3>().norm() / kDeg;
  m.r.held = c.held;
}

void finish(TaskMeter& m, double t_start) {
  m.r.tracking_error = std::sqrt(m.sq_p / std::max(1, m.ticks));
  m.r.tracking_error_deg = std::sqrt(m.sq_r / std::max(1, m.ticks)) / kDeg;
  m.r.slip = m.slip.size() ? m.slip.maxCoeff() : 0.0;
  m.r.success = !std::isnan(m.t_in);
  if (m.r.success) m.r.task_time = m.t_in - t_start;
}

// What the controller is given of the held ball: the hand's estimate or, with
// sensing = "true", the simulator's ball and contacts.
struct Sensed {
  ObjectPose pose;
  std::vector<FingerContact> contacts;
};

Sensed sensed(const InHandEstimate& e) { return {{e.position, e.rotation}, e.contacts}; }

// The controller's poses carried to the true ball's: the same displacement
// from where the true ball was when the tasks began (a task moves the ball
// by its steps from there; an estimate's offset is no part of the task).
struct TrueFrame {
  ObjectPose sensed_start, true_start;
  ObjectPose operator()(const ObjectPose& p) const {
    return {true_start.position + (p.position - sensed_start.position),
            p.rotation * sensed_start.rotation.transpose() * true_start.rotation};
  }
};

// The RMS of the controller's estimate from the true ball over the ticks it is held.
struct EstimateMeter {
  double sq = 0, sq_deg = 0;
  int ticks = 0;
  void add(const ObjectPose& seen, const ObjectPose& truth) {
    ++ticks;
    sq += (seen.position - truth.position).squaredNorm();
    sq_deg += std::pow(rotation_vector(seen.rotation * truth.rotation.transpose()).norm() / kDeg, 2);
  }
  void write(ManipulationResult& out) const {
    if (ticks == 0) return;  // NaN: the ball was never held
    out.estimate_error = std::sqrt(sq / ticks);
    out.estimate_error_deg = std::sqrt(sq_deg / ticks);
  }
};

// A pose relative to the origin as a log row: position (m), rotation vector (rad).
Eigen::Matrix<double, 1, 6> relative(const ObjectPose& p, const ObjectPose& origin) {
  Eigen::Matrix<double, 1, 6> row;
  row << (p.position - origin.position).transpose(), rotation_vector(p.rotation * origin.rotation.transpose()).transpose();
  return row;
}

ManipulationLog sized_log(int n) {
  return {Eigen::VectorXd(n), Eigen::MatrixXd(n, 6), Eigen::MatrixXd(n, 6), Eigen::MatrixXd(n, 6), Eigen::VectorXi(n)};
}

void trim(ManipulationLog& log, int n) {  // to the ticks run
  log.t.conservativeResize(n);
  log.commanded.conservativeResize(n, 6);
  log.achieved.conservativeResize(n, 6);
  log.estimated.conservativeResize(n, 6);
  log.task.conservativeResize(n);
}

// Where the hand believes the ball to be after the catch: at the planned
// grasp's centre, carried with the palm from where the plan put it to where
// the palm is now (the arm moves it). planner_hand: the model the plan was made with.
Eigen::Vector3d planned_ball(const HandModel& planner_hand, const CatchPlan& plan, int candidate,
                             const HandModel& now) {
  if (candidate < 0 || candidate >= static_cast<int>(plan.candidates.size())) return Eigen::Vector3d::Constant(NAN);
  const CatchCandidate& c = plan.candidates[candidate];
  const int palm = planner_hand.palm_link();
  const Eigen::Isometry3d planned = planner_hand.link_pose(c.q_goal, palm), palm_now = now.link_pose(c.q_goal, palm);
  return palm_now * (planned.inverse() * c.ball_center);
}

}  // namespace

ManipulationResult manipulate(World& world, const ManipulationSettings& s, bool log, const Eigen::Vector3d& ball_guess) {
  const std::vector<ManipulationTask> tasks = parse_tasks(s);
  const HandModel& hand = world.hand();
  const double dt = world.options().dt;
  ManipulationController ctrl(hand, s, rate_limits(world));
  ObjectPose pose{world.ball_position(), Eigen::Matrix3d::Identity()};  // the ball's turn is integrated from its spin
  ObjectPose origin = pose;
  const Eigen::VectorXd catch_targets = world.reference().target();
  Contact c = look(world, world.q(), world.qd());
  // The ball's radius is the scenario's nominal one: trials do not draw it.
  const bool true_sensing = s.sensing == "true";
  InHandEstimator estimator(hand, world.options().ball.radius);
  Sensed seen = true_sensing ? Sensed{pose, c.fingers} : sensed(estimator.reset(world.q(), c.links, ball_guess));
  ManipulationResult out;
  out.sigma_start = held_sigma(hand, world.q(), pose.position, c.fingers);
  ctrl.hold(world.q(), seen.pose, world.time());
  TrueFrame to_true{seen.pose, pose};
  EstimateMeter estimate;
  const int settle = static_cast<int>(std::lround(s.settle / dt)), per_task = static_cast<int>(std::lround(s.budget / dt));
  const int n = settle + per_task * static_cast<int>(tasks.size());
  if (log) out.log = sized_log(n);
  int task = -1, step = 0, next_step_tick = 0;
  TaskMeter m;
  double t_task = 0;
  int k = 0;
  bool lost = false;
  for (; k < n; ++k) {
    const int now_task = k < settle ? -1 : (k - settle) / per_task;
    if (now_task != task) {  // a new task: close the last one, start its first step
      if (task >= 0) finish(m, t_task), out.tasks.push_back(m.r);
      if (task >= 0 && !m.r.held) {
        lost = true;
        break;
      }
      if (task < 0) {  // the handover is over: the tasks start from here
        ctrl.rebase(seen.pose);
        origin = pose;
        to_true = {seen.pose, pose};
      }
      task = now_task, step = 0, t_task = world.time();
      m = TaskMeter::start(tasks[task].name, hand.n_fingers());
      next_step_tick = k;
    }
    if (task >= 0 && k == next_step_tick && step < static_cast<int>(tasks[task].steps.size())) {
      const double d = ctrl.start(tasks[task].steps[step++], seen.contacts, world.q(), world.time());
      m.r.planned_duration += d;
      next_step_tick = k + std::max(1, static_cast<int>(std::ceil(d / dt)));
    }
    Eigen::VectorXd targets =
        ctrl.update(world.time(), dt, seen.pose, world.q(), seen.contacts, world.servo_stiffness());
    if (k < settle) {  // the handover: from the catch's squeeze to this one
      const double a = (k + 1.0) / settle;
      targets = (1 - a) * catch_targets + a * targets;
    }
    world.set_joint_targets(targets);
    world.step();
    pose.position = world.ball_position();
    pose.rotation = rotation_from_vector(world.ball_spin() * dt) * pose.rotation;
    c = look(world, world.q(), world.qd());
    seen = true_sensing ? Sensed{pose, c.fingers}  // the estimator is not run: nothing reads it
                        : sensed(estimator.update(world.q(), world.qd(), c.links, dt));
    if (c.held && seen.pose.position.allFinite()) estimate.add(seen.pose, pose);
    const ObjectPose commanded = to_true(ctrl.reference(world.time()));
    if (task >= 0) meter(m, judged(tasks[task]), commanded, to_true(ctrl.goal()), pose, c, world.time(), dt, s);
    if (log) {
      out.log.t(k) = world.time();
      out.log.commanded.row(k) = relative(commanded, origin);
      out.log.achieved.row(k) = relative(pose, origin);
      out.log.estimated.row(k) = relative(to_true(seen.pose), origin);
      out.log.task(k) = task;
    }
  }
  if (task >= 0 && !lost) finish(m, t_task), out.tasks.push_back(m.r);
  estimate.write(out);
  for (std::size_t i = out.tasks.size(); i < tasks.size(); ++i) out.tasks.push_back(not_attempted(tasks[i].name));
  if (log) trim(out.log, k);
  return out;
}

ManipulationTrial run_manipulation_trial(const Scenario& scenario, const HandModel& hand, const CatchPlan& plan,
                                         std::uint64_t seed, const TrialOptions& options) {
  Trial trial(scenario, hand, plan, seed, options);
  while (trial.tick()) {
  }
  ManipulationTrial out;
  out.trial = trial.result();
  if (out.trial.outcome != Outcome::Caught) return out;
  out.manipulated = true;
  out.manipulation = manipulate(trial.world(), scenario.manipulation, options.log,
                                planned_ball(hand, plan, out.trial.candidate, trial.world().hand()));
  return out;
}

}  // namespace ndacatch
