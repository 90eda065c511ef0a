#include "ndacatch/planning/catch_planner.hpp"

#include <nlopt.hpp>

#include <cmath>
#include <stdexcept>

#include "ndacatch/kinematics/fingertip_ik.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/grasp/grasp_quality.hpp"
#include "ndacatch/kinematics/hand_collision.hpp"
#include "ndacatch/grasp/manipulability.hpp"

namespace ndacatch {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kIkTol = 1e-10;  // m

// One grasp evaluated: contacts from the offsets, IK per finger, clearance,
// sigma. `violation` <= 0 means feasible.
struct Evaluation {
  Eigen::VectorXd x;
  Eigen::VectorXd q;
  Eigen::Matrix3Xd points, normals;
  double ik_residual = 0, clearance = INFINITY, sigma = 0, violation = INFINITY;
  double objective = 0;
  std::string reason;
};

class GraspProblem {
 public:
  // `starts`: IK starts per finger and evaluation (the warm start first).
  GraspProblem(const HandModel& hand, const PlannerOptions& o, const Eigen::Vector3d& center,
               Eigen::VectorXd q_start, int starts)
      : hand_(hand), o_(o), center_(center), q_warm_(std::move(q_start)), starts_(starts) {}

  const Evaluation& evaluate(const Eigen::VectorXd& x) {
    if (last_.x.size() == x.size() && last_.x == x) return last_;
    const int m = hand_.n_fingers();
    Evaluation e;
    e.x = x;
    e.q = q_warm_;
    e.points.resize(3, m);
    e.normals.resize(3, m);
    std::vector<FingerContact> contacts(m);
    std::vector<int> touching;
    for (int f = 0; f < m; ++f) {
      Eigen::Vector3d p, n;
      offset_contact(center_, o_.ball_radius, o_.primary_angles_deg[f] * kDeg, x(2 * f), x(2 * f + 1), p, n);
      e.points.col(f) = p;
      e.normals.col(f) = n;
      const IkResult ik = fingertip_ik(hand_, f, p, n, e.q, kIkTol, starts_);
      e.q = ik.q;
      e.ik_residual = std::max(e.ik_residual, ik.residual);
      if (!ik.ok && e.reason.empty()) e.reason = ik.reason;
      contacts[f] = {f, p, n, o_.model};
      touching.push_back(f);
    }
    const Clearance c = hand_clearance(hand_, e.q, center_, o_.ball_radius, touching);
    e.clearance = c.distance;
    if (e.reason.empty() && c.distance < o_.min_clearance - 1e-9)
      e.reason = "interpenetration: " + c.pair + " overlap by " + std::to_string(-c.distance * 1e3) + " mm";
    // Metres for both: an IK miss and an overlap are the same kind of error.
    e.violation = std::max(e.ik_residual - kIkTol, o_.min_clearance - c.distance);
    const Eigen::MatrixXd G = grasp_matrix(e.points.transpose(), e.normals.transpose(),
                                           std::vector<ContactModel>(m, o_.model), center_);
    try {
      e.sigma = manipulability(G, hand_.hand_jacobian(e.q, contacts)).sigma;
    } catch (const std::invalid_argument& err) {
      e.sigma = 0.0;
      if (e.reason.empty()) e.reason = err.what();
      e.violation = std::max(e.violation, 1e-3);
    }
    score(e);
    if (e.ik_residual <= kIkTol) q_warm_ = e.q;  // warm start the next evaluation
    ++evaluations_;
    last_ = e;
    return last_;
  }
  int evaluations() const { return evaluations_; }
  const Eigen::VectorXd& warm() const { return q_warm_; }

  // The options' objective at e (sigma alone by default: no hull is built then).
  void score(Evaluation& e) const {
    const bool wrench_space = o_.objective != PlannerObjective::Sigma;
    GraspQuality q;
    if (wrench_space) {
      // Only the L1 volume needs qhull's whole hull; epsilon alone has a faster exact path.
      const QualitySpaces spaces = o_.objective == PlannerObjective::EpsilonLinf ? QualitySpaces::Both
                                   : o_.objective == PlannerObjective::VolumeL1 ? QualitySpaces::L1
                                                                                : QualitySpaces::L1Epsilon;
      q = grasp_quality(e.points.transpose(), e.normals.transpose(), center_, o_.model, o_.friction, o_.cone_edges,
                        std::nullopt, std::nullopt, spaces);
    }
    switch (o_.objective) {
      case PlannerObjective::Sigma: e.objective = e.sigma; break;
      case PlannerObjective::EpsilonL1: e.objective = q.epsilon_l1; break;
      case PlannerObjective::EpsilonLinf: e.objective = q.epsilon_linf; break;
      case PlannerObjective::VolumeL1: e.objective = q.volume_l1; break;
      case PlannerObjective::Weighted: e.objective = o_.sigma_weight * e.sigma + o_.epsilon_weight * q.epsilon_l1; break;
    }
    if (o_.poorest) e.objective = -e.objective;
  }

 private:
  const HandModel& hand_;
  const PlannerOptions& o_;
  Eigen::Vector3d center_;
  Eigen::VectorXd q_warm_;
  int starts_;
  Evaluation last_;
  int evaluations_ = 0;
};

void fill(CatchCandidate& c, const Evaluation& e, const PlannerOptions& o) {
  c.sigma = e.sigma;
  c.objective = e.objective;
  // The reported epsilon is the optimum's whatever the objective (one hull per candidate).
  c.epsilon_l1 = grasp_quality(e.points.transpose(), e.normals.transpose(), c.ball_center, o.model, o.friction,
                               o.cone_edges, std::nullopt, std::nullopt, QualitySpaces::L1Epsilon)
                     .epsilon_l1;
  c.offsets_deg.resize(e.x.size() / 2, 2);
  for (int f = 0; f < e.x.size() / 2; ++f) c.offsets_deg.row(f) << e.x(2 * f) / kDeg, e.x(2 * f + 1) / kDeg;
  c.contact_points = e.points;
  c.contact_normals = e.normals;
  c.q_goal = e.q;
  c.clearance = e.clearance;
}

void check_options(const HandModel& hand, const PlannerOptions& o) {
  auto finite_pos = [](double v, const char* n) {
    if (!std::isfinite(v) || v <= 0) throw std::invalid_argument(std::string(n) + " must be positive and finite");
  };
  finite_pos(o.ball_radius, "ball_radius");
  // A ball this hand can hold is well under a metre; far larger ones leave the IK without a start.
  if (o.ball_radius > 1.0) throw std::invalid_argument("ball_radius must be at most 1 m");
  if (!std::isfinite(o.x_c) || !std::isfinite(o.y_c) || !std::isfinite(o.x2) || !std::isfinite(o.ball_speed_x))
    throw std::invalid_argument("x_c, y_c, x2 and ball_speed_x must be finite");
  if (!(o.ball_speed_x < 0)) throw std::invalid_argument("ball_speed_x must be negative (toward the hand)");
  if (!std::isfinite(o.offset_limit_deg) || o.offset_limit_deg < 0 || o.offset_limit_deg >= 90)
    throw std::invalid_argument("offset_limit_deg must be in [0, 90)");
  if (!std::isfinite(o.standby_open_deg)) throw std::invalid_argument("standby_open_deg must be finite");
  if (!std::isfinite(o.min_clearance)) throw std::invalid_argument("min_clearance must be finite");
  if (o.max_evaluations < 1) throw std::invalid_argument("max_evaluations must be at least 1");
  if (!std::isfinite(o.friction) || o.friction < 0) throw std::invalid_argument("friction must be finite and >= 0");
  if (o.cone_edges < 3) throw std::invalid_argument("cone_edges must be at least 3");
  if (!std::isfinite(o.sigma_weight) || !std::isfinite(o.epsilon_weight))
    throw std::invalid_argument("sigma_weight and epsilon_weight must be finite");
  if (static_cast<int>(o.primary_angles_deg.size()) != hand.n_fingers())
    throw std::invalid_argument("primary_angles_deg needs one angle per finger (" +
                                std::to_string(hand.n_fingers()) + ")");
  for (double a : o.primary_angles_deg)
    if (!std::isfinite(a)) throw std::invalid_argument("primary_angles_deg must be finite");
  // Catching points more than 10 m from the palm leave the IK without a start.
  if (std::abs(o.x_c) > 10 || std::abs(o.y_c) > 10 || std::abs(o.x2) > 10)
    throw std::invalid_argument("x_c, y_c and x2 must be within 10 m");
  for (double v : o.z_c)
    if (std::abs(v) > 10) throw std::invalid_argument("z_c values must be within 10 m");
  for (double v : o.y_extra)
    if (std::abs(v) > 10) throw std::invalid_argument("y_extra values must be within 10 m");
  // The scenario parser's limits, here too: z_c of 10^6 heights planned for ever (and 2 GB).
  if (o.z_c.size() > 1000) throw std::invalid_argument("z_c must hold at most 1000 heights (empty: the default 21)");
  if (o.y_extra.size() > 50) throw std::invalid_argument("y_extra must hold at most 50 lateral rows");
  for (double z : o.z_c)
    if (!std::isfinite(z)) throw std::invalid_argument("z_c values must be finite");
  for (double y : o.y_extra)
    if (!std::isfinite(y)) throw std::invalid_argument("y_extra values must be finite");
}

// Maximise the objective from x0 within the box |x_i| <= bound, subject to violation <= 0.
Eigen::VectorXd run_cobyla(GraspProblem& problem, const Eigen::VectorXd& x0, double bound, int max_evaluations) {
  const int n = static_cast<int>(x0.size());
  nlopt::opt opt(nlopt::LN_COBYLA, n);
  opt.set_lower_bounds(std::vector<double>(n, -bound));
  opt.set_upper_bounds(std::vector<double>(n, bound));
  opt.set_maxeval(max_evaluations);
  opt.set_xtol_abs(1e-6);
  opt.set_ftol_rel(1e-9);
  opt.set_initial_step(std::vector<double>(n, bound / 3));
  using Fn = double (*)(unsigned, const double*, double*, void*);
  Fn objective = [](unsigned k, const double* x, double*, void* data) {
    return -static_cast<GraspProblem*>(data)->evaluate(Eigen::Map<const Eigen::VectorXd>(x, k)).objective;
  };
  Fn constraint = [](unsigned k, const double* x, double*, void* data) {
    return static_cast<GraspProblem*>(data)->evaluate(Eigen::Map<const Eigen::VectorXd>(x, k)).violation;
  };
  opt.set_min_objective(objective, &problem);
  opt.add_inequality_constraint(constraint, &problem, 1e-10);
  std::vector<double> x(x0.data(), x0.data() + n);
  double f = 0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception&) {
    // NLopt signals round-off limits by exceptions; x still holds its best point.
  }
  return Eigen::Map<const Eigen::VectorXd>(x.data(), n);
}

}  // namespace

void offset_contact(const Eigen::Vector3d& center, double radius, double phi, double u, double v,
                    Eigen::Vector3d& point, Eigen::Vector3d& normal) {
  // Latitude u toward the +x pole of the ring, longitude v along it.
  const Eigen::Vector3d d(std::sin(u), std::cos(u) * std::cos(phi + v), std::cos(u) * std::sin(phi + v));
  point = center + radius * d;
  normal = -d;
}

Eigen::VectorXd standby_configuration(const HandModel& hand, const std::vector<Eigen::VectorXd>& goals,
                                      double open_rad) {
  if (goals.empty()) throw std::invalid_argument("standby needs at least one grasp configuration");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(hand.n_joints());
  for (const auto& g : goals) {
    hand.check_q(g, "q_goal");
    q += g;
  }
  q /= static_cast<double>(goals.size());
  for (const auto& F : hand.fingers())
    if (F.joints.size() >= 2) q(F.joints[1]) -= open_rad;  // positive closes, so opening subtracts
  const Eigen::MatrixX2d L = hand.joint_limits();
  return q.cwiseMax(L.col(0)).cwiseMin(L.col(1));
}

double line1_position(double v_x, double dt_max, double x_c) { return -v_x * dt_max + x_c; }

namespace {

// The standby between the feasible goals, the transition times from it and
// the lines; left undefined when nothing is catchable.
void plan_standby_and_lines(const HandModel& hand, CatchPlan& plan) {
  const PlannerOptions& o = plan.options;
  std::vector<Eigen::VectorXd> goals;
  for (const auto& c : plan.candidates)
    if (c.feasible) goals.push_back(c.q_goal);
  plan.x2 = o.x2;
  plan.x3 = o.x_c;
  if (goals.empty()) return;
  plan.q_standby = standby_configuration(hand, goals, o.standby_open_deg * kDeg);
  const Eigen::VectorXd vmax = hand.velocity_limits();
  plan.transition_times = Eigen::MatrixXd::Constant(plan.candidates.size(), hand.n_joints(), NAN);
  plan.dt_max = 0;
  for (std::size_t i = 0; i < plan.candidates.size(); ++i) {
    if (!plan.candidates[i].feasible) continue;
    const Eigen::VectorXd t = (plan.candidates[i].q_goal - plan.q_standby).cwiseAbs().cwiseQuotient(vmax);
    plan.transition_times.row(i) = t.transpose();
    plan.dt_max = std::max(plan.dt_max, t.maxCoeff());
  }
  plan.x1 = line1_position(o.ball_speed_x, plan.dt_max, o.x_c);
}

}  // namespace

CatchPlan plan_catch_grasps(const HandModel& hand, const PlannerOptions& options) {
  check_options(hand, options);
  CatchPlan plan;
  plan.options = options;
  if (plan.options.z_c.empty())
    for (int i = 0; i <= 20; ++i) plan.options.z_c.push_back(-0.020 + 0.002 * i);
  const PlannerOptions& o = plan.options;
  const int m = hand.n_fingers(), n = 2 * m;
  const double bound = o.offset_limit_deg * kDeg;
  const Eigen::MatrixX2d L = hand.joint_limits();
  std::vector<double> ys{o.y_c};
  ys.insert(ys.end(), o.y_extra.begin(), o.y_extra.end());
  Eigen::VectorXd warm, previous_best;

  for (std::size_t row = 0; row < ys.size() * o.z_c.size(); ++row) {
    const double y = ys[row / o.z_c.size()], z = o.z_c[row % o.z_c.size()];
    if (row % o.z_c.size() == 0) {  // each lateral row starts from the middle of the joint ranges
      warm = (L.col(0) + L.col(1)) / 2;
      previous_best.resize(0);
    }
    CatchCandidate c;
    c.y_c = y;
    c.z_c = z;
    c.ball_center = Eigen::Vector3d(o.x_c, y, z);
    // The primary grasp gets every IK start; the optimiser's steps are small,
    // so the warm start (and one spare) suffice there.
    GraspProblem first(hand, o, c.ball_center, warm, -1);
    const Evaluation primary = first.evaluate(Eigen::VectorXd::Zero(n));
    GraspProblem problem(hand, o, c.ball_center, primary.ik_residual <= kIkTol ? primary.q : warm, 2);
    c.primary_feasible = primary.violation <= 0;
    if (c.primary_feasible) c.sigma_primary = primary.sigma;
    else c.reason = "primary grasp: " + primary.reason;

    // COBYLA is local: start it from the primary grasp and from the previous
    // candidate's optimum (neighbouring heights have similar optima), keep the better.
    // The best evaluation is kept as it was compared: evaluating its x again
    // after the other start could land on another IK solution (the warm start moved).
    bool found = false;
    Evaluation opt_eval;
    if (bound > 0) {
      std::vector<Eigen::VectorXd> starts{Eigen::VectorXd::Zero(n)};
      if (previous_best.size() == n && previous_best.norm() > 0) starts.push_back(previous_best);
      for (const auto& x0 : starts) {
        const Evaluation& e = problem.evaluate(run_cobyla(problem, x0, bound, o.max_evaluations));
        if (e.violation <= 0 && (!found || e.objective > opt_eval.objective)) {
          opt_eval = e;
          found = true;
        }
      }
    }
    if (!found) opt_eval = problem.evaluate(Eigen::VectorXd::Zero(n));
    // The optimum must be feasible and no worse than the primary grasp.
    if (c.primary_feasible && (opt_eval.violation > 0 || opt_eval.objective < primary.objective)) opt_eval = primary;
    c.feasible = opt_eval.violation <= 0;
    if (c.feasible && c.primary_feasible) c.reason.clear();
    if (c.feasible) {
      fill(c, opt_eval, o);
      warm = opt_eval.q;
      previous_best = opt_eval.x;
    } else {
      c.reason = "no feasible grasp within the offset bounds: " + opt_eval.reason;
    }
    c.evaluations = first.evaluations() + problem.evaluations();
    plan.candidates.push_back(c);
  }

  plan_standby_and_lines(hand, plan);
  return plan;
}

}  // namespace ndacatch
