#include "ndacatch/trial/trial.hpp"

#include <algorithm>
#include <chrono>
#include <deque>
#include <random>
#include <set>

#include "ndacatch/estimation/ball_estimator.hpp"
#include "ndacatch/vision/blob_tracker.hpp"
#include "ndacatch/vision/camera.hpp"
#include "ndacatch/grasp/grasp_matrix.hpp"
#include "ndacatch/grasp/manipulability.hpp"
#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/vision/render.hpp"
#include "ndacatch/vision/triangulation.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/world_scene.hpp"

namespace ndacatch {
namespace {

using Clock = std::chrono::steady_clock;
double us_since(Clock::time_point a) { return std::chrono::duration<double, std::micro>(Clock::now() - a).count(); }

// sigma of the grasp the hand actually holds: one hard-finger contact per
// touching finger (the mean of its contact points), G about the ball's centre.
double achieved_sigma(const HandModel& hand, const Eigen::VectorXd& q, const Eigen::Vector3d& center,
                      const std::vector<WorldContact>& contacts) {
  std::vector<FingerContact> fc;
  for (int f = 0; f < hand.n_fingers(); ++f) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    int k = 0;
    for (const auto& c : contacts)
      if (c.finger == f) {
        p += c.point;
        n += c.normal;
        ++k;
      }
    if (k == 0 || n.norm() < 1e-9) continue;
    fc.push_back({f, p / k, n.normalized(), ContactModel::HardFinger});
  }
  if (fc.empty()) return NAN;
  Eigen::MatrixXd P(fc.size(), 3), N(fc.size(), 3);
  for (std::size_t i = 0; i < fc.size(); ++i) {
    P.row(i) = fc[i].point.transpose();
    N.row(i) = fc[i].normal.transpose();
  }
  try {
    const Eigen::MatrixXd G = grasp_matrix(P, N, std::vector<ContactModel>(fc.size(), ContactModel::HardFinger), center);
    return manipulability(G, hand.hand_jacobian(q, fc)).sigma;
  } catch (const std::invalid_argument&) {
    return NAN;  // e.g. two contacts leave the object free to spin: not kinematically identical
  }
}

// One camera of the trial: its renderer, tracker, image and latest measurement.
struct Eye {
  // `off_plane`: the ball may fly well off y = 0 (predictive mode), where its
  // image is up to ~20 % larger or smaller than the plane model expects.
  Eye(const Camera& c, double ball_radius, bool off_plane)
      : camera(c), renderer(c), tracker(c, [&] {
          BlobTrackerOptions o;
          o.ball_radius = ball_radius;
          if (off_plane) {
            o.min_area_ratio = 0.7;
            o.max_area_ratio = 1.45;
          }
          return o;
        }()), image(renderer.image_size()) {}
  Camera camera;
  Renderer renderer;
  BlobTracker tracker;
  std::vector<std::uint8_t> image;
  BallMeasurement m;
};

}  // namespace

BallEstimatorOptions estimator_options(const Scenario& sc) {
  BallEstimatorOptions o;
  o.gravity = -sc.world.gravity.z();
  o.radius = sc.world.ball.radius;
  o.table = table_surface(sc.world.ball, sc.world.table);
  o.impact_step = sc.world.dt;  // the world resolves an impact at the end of its step
  o.restitution_std = std::max(o.restitution_std, sc.perturbations.restitution_std);
  return o;
}

TrialDraw draw_perturbations(const Scenario& sc, std::uint64_t seed) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), 0x70657274u};
  std::mt19937_64 rng(seq);
  std::normal_distribution<double> N(0.0, 1.0);
  const Perturbations& P = sc.perturbations;
  TrialDraw d;
  d.lateral_velocity = P.lateral_velocity_std * N(rng);
  for (int k = 0; k < 3; ++k) d.release_offset(k) = P.release_position_std * N(rng);
  d.speed_scale = 1.0 + P.release_speed_std * N(rng);
  for (int k = 0; k < 3; ++k) d.spin_offset(k) = P.release_spin_std * N(rng);
  d.restitution = std::clamp(sc.world.ball.restitution + P.restitution_std * N(rng), 0.0, 1.0);
  d.friction = std::max(0.0, sc.world.ball.friction + P.friction_std * N(rng));
  d.camera_noise_std = std::clamp(sc.camera.noise_std + P.camera_noise_std * N(rng), 0.0, 36.0);
  d.extra_latency = static_cast<int>(rng() % static_cast<std::uint64_t>(P.extra_latency_max + 1));
  // Appended after the others, so that older scenarios draw what they drew.
  d.lateral_velocity += P.lateral_velocity_max * std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  return d;
}

void TrialLog::resize(Eigen::Index n, Eigen::Index joints, Eigen::Index arm_joints) {
  arm_q.conservativeResize(n, arm_joints);
  arm_q_target.conservativeResize(n, arm_joints);
  t.conservativeResize(n);
  ball_true.conservativeResize(n, 3);
  ball_measured.conservativeResize(n, 3);
  confidence.conservativeResize(n);
  q.conservativeResize(n, joints);
  q_target.conservativeResize(n, joints);
  phase.conservativeResize(n);
}

TrialResult run_trial(const Scenario& sc, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed,
                      const TrialOptions& opt) {
  validate(sc);
  const TrialDraw draw = draw_perturbations(sc, seed);
  WorldOptions wo = sc.world;
  wo.q_initial = plan.q_standby;
  wo.release.position += draw.release_offset;
  wo.release.velocity *= draw.speed_scale;
  wo.release.spin = wo.release.spin * draw.speed_scale + draw.spin_offset;  // a chute's rolling spin scales too
  wo.ball.restitution = draw.restitution;
  wo.ball.friction = draw.friction;
  wo.bounce_lateral_velocity = draw.lateral_velocity;
  if (wo.release.position.z() < wo.table.top_z + wo.ball.radius)
    wo.release.position.z() = wo.table.top_z + wo.ball.radius;
  const bool predictive = sc.mode != "paper", with_arm = sc.mode == "arm";
  if (with_arm && hand.n_arm_joints() == 0)
    throw std::invalid_argument("mode \"arm\" needs a hand on an arm (an ArmHand), this hand has no arm joints");
  World world(hand, wo);
  HandModel shown_hand = hand;  // the hand as the cameras see it (the pose cache may lag the arm)
  // The seed's camera; the predictive mode adds the second of a stereo pair.
  std::vector<Eye> eyes;
  eyes.emplace_back(Camera::high_speed_default(sc.camera.width, sc.camera.height), sc.world.ball.radius, predictive);
  if (predictive)
    eyes.emplace_back(Camera::look_at(sc.camera.stereo_eye, sc.camera.stereo_target, Eigen::Vector3d::UnitZ(),
                                      sc.camera.width, sc.camera.height, sc.camera.stereo_fov_deg * M_PI / 180.0),
                      sc.world.ball.radius, true);
  BallEstimator estimator(estimator_options(sc));
  PhaseController controller(plan, hand, sc.control, predictive, with_arm);
  std::mt19937_64 rng(seed);                                       // sensor noise
  std::mt19937_64 drop_rng(seed ^ 0x64726f7066726d73ull);          // dropped frames
  std::uniform_real_distribution<double> U(0.0, 1.0);
  RenderOptions ro;
  ro.noise_std = draw.camera_noise_std;
  ro.rng = &rng;
  ro.exposure = sc.camera.exposure;
  HandPoseCache pose_cache;
  std::vector<Box> occluders;
  for (const auto& o : sc.camera.occluders) {
    Box b;
    b.pose = Eigen::Isometry3d(Eigen::Translation3d(o.center));
    b.size = o.size;
    b.color = Eigen::Vector3d::Constant(o.gray);
    b.id = 4;
    occluders.push_back(b);
  }

  const double dt = sc.world.dt;
  const int n = static_cast<int>(std::lround(sc.duration / dt));
  TrialResult r;
  r.seed = seed;
  r.draw = draw;
  const int n_arm = hand.n_arm_joints();
  if (opt.log) r.log.resize(n, hand.n_joints(), n_arm);
  struct Command { Eigen::VectorXd q, arm_q; };
  std::deque<Command> pending;  // commands waiting out the latency
  for (int i = 0; i < sc.control.latency_ticks + draw.extra_latency; ++i)
    pending.push_back({plan.q_standby, controller.arm_targets()});
  const Eigen::MatrixX2d arm_limits = hand.arm_joint_limits();
  const Eigen::VectorXd arm_speed = hand.arm_velocity_limits();
  Eigen::VectorXd pose(hand.n_joints() + n_arm);

  // Referee state.
  bool contact = false, crossed_line2 = false, between_fingers = false;
  Eigen::Vector3d p_contact = Eigen::Vector3d::Zero();
  double t_judge = INFINITY;
  bool decided = false;
  bool late_on_arrival = false, readiness_checked = false;

  int tick = 0;
  for (; tick < n && !decided; ++tick) {
    auto t0 = Clock::now();
    world.step();
    const double t = world.time();
    if (opt.time_stages) r.times.physics.push_back(us_since(t0));

    t0 = Clock::now();
    const Eigen::Vector3d ball = world.ball_position();
    const Eigen::VectorXd q_now = world.q(), arm_now = world.arm_q();
    pose << q_now, world.hand().arm_q();  // the model's arm_q: the simulated one, within the limits
    const Eigen::VectorXd& shown = pose_cache.update(pose);
    if (n_arm > 0) shown_hand.set_arm_q(shown.tail(n_arm));
    const Scene scene = make_scene(shown_hand, shown.head(hand.n_joints()), ball, world.ball_velocity(), wo, {}, occluders,
                                   pose_cache.moving());
    for (Eye& e : eyes) e.renderer.render(scene, e.image.data(), e.image.size(), ro);
    if (opt.time_stages) r.times.render.push_back(us_since(t0));

    t0 = Clock::now();
    for (Eye& e : eyes) {
      const bool dropped = sc.perturbations.dropped_frames > 0 && U(drop_rng) < sc.perturbations.dropped_frames;
      e.m = BallMeasurement{};  // a dropped frame never reaches the tracker
      if (dropped) ++r.dropped_frames;
      else e.m = e.tracker.update(e.image.data(), e.camera.width(), e.camera.height());
    }
    if (opt.time_stages) r.times.track.push_back(us_since(t0));

    t0 = Clock::now();
    BallObservation obs;
    obs.t = t;
    const BallMeasurement& m = eyes[0].m;
    if (!predictive) {
      obs.found = m.found && m.world.has_value();  // the seed's estimate on the plane y = 0
      if (obs.found) obs.position = *m.world;
    } else if (eyes[0].m.found && eyes[1].m.found) {
      try {
        obs.position = triangulate(eyes[0].camera, Eigen::Vector2d(eyes[0].m.u, eyes[0].m.v), eyes[1].camera,
                                   Eigen::Vector2d(eyes[1].m.u, eyes[1].m.v));
        obs.found = true;
        estimator.add(t, obs.position);
      } catch (const std::invalid_argument&) {
        obs.found = false;  // rays too close to parallel or behind a camera: no 3D point this tick
      }
    }
    if (predictive && estimator.ready()) {
      const Crossing c = estimator.predict_crossing(sc.planner.x_c);
      obs.prediction_valid = c.valid;
      obs.t_cross = c.t;
      obs.yz_cross = c.yz;
      obs.vx_cross = c.velocity.x();
    }
    const Eigen::VectorXd& q_cmd = controller.update(obs);
    pending.push_back({q_cmd, controller.arm_targets()});
    world.set_joint_targets(pending.front().q);  // the command of `latency_ticks` frames ago
    if (n_arm > 0) world.set_arm_targets(pending.front().arm_q);
    pending.pop_front();
    if (opt.time_stages) r.times.control.push_back(us_since(t0));

    if (opt.log) {
      r.log.t(tick) = t;
      r.log.ball_true.row(tick) = ball.transpose();
      r.log.ball_measured.row(tick) = obs.found ? Eigen::RowVector3d(obs.position.transpose())
                                                : Eigen::RowVector3d::Constant(NAN);
      r.log.confidence(tick) = m.confidence;
      r.log.q.row(tick) = q_now.transpose();
      r.log.q_target.row(tick) = world.reference().target().transpose();
      if (n_arm > 0) {
        r.log.arm_q.row(tick) = arm_now.transpose();
        r.log.arm_q_target.row(tick) = world.arm_reference().target().transpose();
      }
      r.log.phase(tick) = static_cast<int>(controller.phase());
    }

    // Referee.
    if (n_arm > 0) {
      const Eigen::VectorXd qd_arm = world.arm_qd();
      for (int k = 0; k < n_arm; ++k) {
        r.arm_limit_excess = std::max({r.arm_limit_excess, arm_limits(k, 0) - arm_now(k), arm_now(k) - arm_limits(k, 1)});
        r.arm_speed_ratio = std::max(r.arm_speed_ratio, std::abs(qd_arm(k)) / arm_speed(k));
      }
    }
    if (controller.events().out_of_reach) {
      r.outcome = "out_of_reach";
      decided = true;
    }
    if (ball.x() <= sc.control.x2) crossed_line2 = true;
    if (std::isnan(r.lateral_deviation) && ball.x() <= sc.control.x2) {
      // Where the free flight would cross line 3 sideways, from line 2 (the
      // hand cannot have touched the ball yet there).
      const Eigen::Vector3d v = world.ball_velocity();
      r.lateral_deviation = v.x() < 0 ? ball.y() + v.y() * (ball.x() - sc.planner.x_c) / -v.x() : ball.y();
    }
    const auto contacts = world.contacts();
    std::set<int> fingers;
    bool hand_touch = false, table_touch = false;
    for (const auto& c : contacts) {
      if (c.link >= 0) hand_touch = true;
      if (c.finger >= 0) fingers.insert(c.finger);
      if (c.body == "table") table_touch = true;
    }
    if (!contact && hand_touch) {
      contact = true;
      r.t_contact = t;
      p_contact = ball;
      t_judge = t + sc.control.hold_time;
    }
    // Was the hand ready when the ball arrived (first contact or line 3,
    // whichever came first)? Ready: past line 2, every joint within 0.1 rad
    // of the range between the pre-shape and theta_goal.
    if (!readiness_checked && (contact || ball.x() <= sc.planner.x_c)) {
      readiness_checked = true;
      late_on_arrival = controller.phase() < Phase::Catching;
      if (!late_on_arrival) {
        const Eigen::VectorXd& a = controller.preshape();
        const Eigen::VectorXd& b = plan.candidates[controller.events().candidate].q_goal;
        const Eigen::VectorXd& q = q_now;
        for (Eigen::Index j = 0; j < q.size(); ++j)
          late_on_arrival |= q(j) < std::min(a(j), b(j)) - 0.1 || q(j) > std::max(a(j), b(j)) + 0.1;
      }
    }
    if (fingers.size() >= 2) between_fingers = true;
    if (contact) {
      if (table_touch || ball.z() < p_contact.z() - 0.1) {
        r.outcome = "dropped";
        decided = true;
      } else if ((ball - p_contact).norm() > 0.1) {
        r.outcome = between_fingers ? "bounced_off" : "missed";  // a glancing touch of one finger is a miss
        decided = true;
      } else if (t >= t_judge) {
        const bool thumb = fingers.count(0) > 0;
        r.fingers_holding.assign(fingers.begin(), fingers.end());
        r.catch_point = ball;
        if (thumb && fingers.size() >= 2) {
          r.outcome = "caught";
          r.sigma_achieved = achieved_sigma(world.hand(), q_now, ball, contacts);
        } else {
          r.outcome = fingers.empty() ? "bounced_off" : "dropped";
          r.detail = "not held by two fingers with the thumb at t_contact + hold_time";
        }
        decided = true;
      }
    }
  }
  const ControllerEvents& e = controller.events();
  r.reach_error = e.reach_error;
  if (e.out_of_reach) {
    r.detail = "the predicted crossing is " + std::to_string(e.reach_error * 1000) +
               " mm from the nearest grasp within the arm's limits";
  } else if (r.outcome != "caught") {
    if (std::isnan(e.t_line2) && crossed_line2) {
      r.outcome = "lost_track";
      r.detail = std::isnan(e.z1) ? "no measurement at line 1" : "no measurement at line 2";
    } else if (contact && late_on_arrival) {
      r.outcome = "late";
      r.detail = "first contact before the pre-shape was formed";
    } else if (!contact || !between_fingers) {
      if (r.outcome != "dropped") r.outcome = "missed";
    }
  }
  r.t_line1 = e.t_line1;
  r.t_line2 = e.t_line2;
  r.t_close = e.t_close;
  r.t_arrival = e.t_arrival;
  r.z1 = e.z1;
  r.z2 = e.z2;
  r.candidate = e.candidate;
  r.candidate_line1 = e.candidate_line1;
  if (r.candidate >= 0) r.sigma_planned = plan.candidates[r.candidate].sigma;
  r.duration = tick * dt;
  if (opt.log) r.log.resize(tick, hand.n_joints(), n_arm);  // trim to the ticks run
  return r;
}

}  // namespace ndacatch
