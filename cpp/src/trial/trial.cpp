#include "ndacatch/trial/trial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <random>
#include <stdexcept>
#include <string>

#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/estimation/ball_estimator.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/hand_eye.hpp"
#include "ndacatch/trial/referee.hpp"
#include "ndacatch/trial/world_scene.hpp"
#include "ndacatch/vision/blob_tracker.hpp"
#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"
#include "ndacatch/vision/triangulation.hpp"

#include "eyes.hpp"

namespace ndacatch {
namespace {

using Clock = std::chrono::steady_clock;

// Runs f, and appends its duration (us) to `out` when timing.
template <class F>
void timed(bool timing, std::vector<double>& out, F&& f) {
  const auto t0 = Clock::now();
  f();
  if (timing) out.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
}

// Runs f, and adds its duration (us) to `sum` when timing.
template <class F>
void timed_add(bool timing, double& sum, F&& f) {
  if (!timing) return f();
  const auto t0 = Clock::now();
  f();
  sum += std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

// The scenario's occluders as boxes only the cameras see.
std::vector<Box> occluder_boxes(const Scenario& sc) {
  std::vector<Box> boxes;
  for (const auto& o : sc.camera.occluders) {
    Box b;
    b.pose = Eigen::Isometry3d(Eigen::Translation3d(o.center));
    b.size = o.size;
    b.color = Eigen::Vector3d::Constant(o.gray);
    b.id = 4;
    boxes.push_back(b);
  }
  return boxes;
}

// Checks what the world and the controller cannot, then draws the trial's perturbations.
TrialDraw checked_draw(const Scenario& sc, const HandModel& hand, std::uint64_t seed) {
  validate(sc);
  const TrialDraw draw = draw_perturbations(sc, seed);
  if (sc.mode == Mode::Arm && hand.n_arm_joints() == 0)
    throw std::invalid_argument("mode \"arm\" needs a hand on an arm (an ArmHand), this hand has no arm joints");
  return draw;
}

}  // namespace

// Everything one trial owns; the constructor is the setup stage.
struct TrialState {
  struct Command {
    Eigen::VectorXd q, arm_q;
    std::pair<double, double> impedance{0.0, 0.0};  // the fingers' servo (PhaseController::finger_impedance)
  };

  TrialState(const Scenario& sc, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed)
      : sc(sc), plan(plan), draw(checked_draw(sc, hand, seed)), wo(perturbed_world(sc, draw, plan.q_standby)),
        world(hand, wo), shown_hand(hand), eyes(make_eyes(sc)), estimator(estimator_options(sc)),
        controller(plan, hand, sc.control, sc.mode), rng(seed), drop_rng(seed ^ 0x64726f7066726d73ull),
        occluders(occluder_boxes(sc)),
        hand_eye(sc.camera.hand_eye && predicts(sc.mode) ? &hand_eye_correction(sc) : nullptr),
        referee(sc, hand, plan), n_arm(hand.n_arm_joints()),
        pose(hand.n_joints() + n_arm) {
    render_options.noise_std = draw.camera_noise_std;
    render_options.noise_model = sc.camera.noise_model;
    render_options.rng = &rng;
    render_options.exposure = sc.camera.exposure;
    render_options.subframes = sc.camera.subframes;
    render_options.pixel_area = sc.camera.pixel_area;
    for (int i = 0; i < sc.control.latency_ticks + draw.extra_latency; ++i)
      pending.push_back({plan.q_standby, controller.arm_targets(), {0.0, 0.0}});
  }
  TrialState(const TrialState&) = delete;  // render_options points at rng
  TrialState& operator=(const TrialState&) = delete;

  const Scenario& sc;
  const CatchPlan& plan;
  const TrialDraw draw;
  const WorldOptions wo;
  World world;
  HandModel shown_hand;  // the hand as the cameras see it (the pose cache may lag the arm)
  std::vector<Eye> eyes;
  BallEstimator estimator;
  PhaseController controller;
  std::mt19937_64 rng;       // sensor noise
  std::mt19937_64 drop_rng;  // dropped frames
  std::uniform_real_distribution<double> U{0.0, 1.0};
  RenderOptions render_options;
  HandPoseCache pose_cache;
  const std::vector<Box> occluders;
  const HandEyeCorrection* hand_eye;  // null: the triangulated points as they are
  Referee referee;
  const int n_arm;
  std::deque<Command> pending;  // commands waiting out the latency
  Eigen::VectorXd pose;         // scratch: hand and arm coordinates
  TrueState truth;              // this tick's
  BallObservation obs;          // this tick's
  Scene scene;                  // what the cameras see this tick
  Eigen::VectorXd scene_pose;   // the hand's shown pose in `scene`
  bool scene_moving = false;    // and whether it was moving
  bool seeing = true;           // the cameras ran this tick
  int dropped_frames = 0;
};

namespace {

void step(TrialState& s) {
  s.world.step();
  s.truth.t = s.world.time();
}

void read_truth(TrialState& s) {
  World& w = s.world;
  TrueState& truth = s.truth;
  truth.ball = w.ball_position();
  truth.q = w.q();
  truth.arm_q = w.arm_q();
}

// This tick's scene as the cameras see it: while the hand shows the pose of
// the last scene, only the ball moves (make_scene puts it last).
void update_scene(TrialState& s) {
  const World& w = s.world;
  s.pose << s.truth.q, w.hand().arm_q();  // the model's arm_q: the simulated one, within the limits
  const Eigen::VectorXd& shown = s.pose_cache.update(s.pose);
  const bool moving = s.pose_cache.moving();
  if (!s.scene.spheres.empty() && moving == s.scene_moving && shown == s.scene_pose) {
    Sphere& ball = s.scene.spheres.back();
    ball.center = s.truth.ball;
    ball.velocity = w.ball_velocity();
    return;
  }
  if (s.n_arm > 0) s.shown_hand.set_arm_q(shown.tail(s.n_arm));
  s.scene = make_scene(s.shown_hand, shown.head(s.truth.q.size()), s.truth.ball, w.ball_velocity(), s.wo, {},
                       s.occluders, moving);
  s.scene_pose = shown;
  s.scene_moving = moving;
}

// The tracker's measurement of an eye's frame, of which only `window` has
// been rendered (empty: all of it); the rest is rendered, with the same
// noise, only when the tracker must search the whole frame.
BallMeasurement track(TrialState& s, Eye& e, const PixelRect& window, bool timing, double& render_us) {
  const int W = e.camera.width(), H = e.camera.height();
  if (!window.empty()) {
    if (auto m = e.tracker.update_window(e.image.data(), W, H)) return *m;
    timed_add(timing, render_us,
              [&] { e.renderer.render_whole_again(s.scene, e.image.data(), e.image.size(), s.render_options); });
  }
  return e.tracker.update(e.image.data(), W, H);
}

// The true state, then what the cameras see of it (render, then track). The
// cameras run only while the controller reads them, or until its hold
// (TrialOptions); a dropped frame is drawn either way, so the count is the
// camera's.
void sense(TrialState& s, const TrialOptions& opt, StageTimes& times) {
  const bool timing = opt.time_stages;
  double render_us = 0, track_us = 0;
  const bool holding = s.controller.phase() == Phase::Holding;
  s.seeing = (!opt.skip_unread_vision || s.controller.reads_observations()) && !(opt.skip_hold_vision && holding);
  timed_add(timing, render_us, [&] {
    read_truth(s);
    if (s.seeing) update_scene(s);
  });
  const double p_drop = s.sc.perturbations.dropped_frames;
  for (Eye& e : s.eyes) {
    const bool dropped = p_drop > 0 && s.U(s.drop_rng) < p_drop;
    if (dropped) ++s.dropped_frames;
    e.m = BallMeasurement{};  // a dropped frame never reaches the tracker
    if (!s.seeing) continue;
    const PixelRect window = opt.window_render && !dropped ? e.tracker.window() : PixelRect{};
    s.render_options.window = window;
    timed_add(timing, render_us, [&] { e.renderer.render(s.scene, e.image.data(), e.image.size(), s.render_options); });
    e.image_whole = window.empty() && s.render_options.noise_only_near_level < 0;
    if (dropped) continue;
    const double rendered = render_us;
    timed_add(timing, track_us, [&] { e.m = distorted(e, track(s, e, window, timing, render_us)); });
    track_us -= render_us - rendered;  // a whole frame rendered after a failed window counts as render
  }
  if (timing) {
    times.render.push_back(render_us);
    times.track.push_back(track_us);
  }
}

// The observation the controller gets: the seed's plane estimate, or a
// stereo point fed to the estimator and its predicted crossing.
void estimate(TrialState& s) {
  BallObservation& obs = s.obs;
  obs = BallObservation{};
  obs.t = s.truth.t;
  if (!s.seeing) return;  // nothing seen, and the controller reads no prediction any more
  const BallMeasurement& m0 = s.eyes[0].m;
  if (!predicts(s.sc.mode)) {
    obs.found = m0.found && m0.world.has_value();  // the seed's estimate on the plane y = 0
    if (obs.found) obs.position = *m0.world;
    return;
  }
  if (m0.found && s.eyes[1].m.found) {
    const BallMeasurement& m1 = s.eyes[1].m;
    try {
      obs.position = triangulate(s.eyes[0].camera, Eigen::Vector2d(m0.u, m0.v), s.eyes[1].camera,
                                 Eigen::Vector2d(m1.u, m1.v));
      if (s.hand_eye) obs.position = s.hand_eye->apply(obs.position);
      obs.found = true;
      s.estimator.add(obs.t, obs.position);
    } catch (const std::invalid_argument&) {
      obs.found = false;  // rays too close to parallel or behind a camera: no 3D point this tick
    }
  }
  if (s.estimator.ready()) {
    const Crossing c = s.estimator.predict_crossing(s.sc.planner.x_c);
    obs.prediction_valid = c.valid;
    obs.t_cross = c.t;
    obs.yz_cross = c.yz;
    obs.vx_cross = c.velocity.x();
    obs.sigma_t = c.sigma_t;
    obs.sigma_yz = c.sigma_yz;
  }
}

// The controller's command, or the caller's in its place (q and arm_q both
// given), applied `latency_ticks` (plus the drawn extra) later. The
// controller decides either way: the referee reads its plan.
void act(TrialState& s, const Eigen::VectorXd* q, const Eigen::VectorXd* arm_q) {
  const Eigen::VectorXd& q_cmd = s.controller.update(s.obs);
  // A policy's targets run on the fingers' gains the scenario's controller
  // would choose (its impedance lever, timed by its own closing).
  s.pending.push_back({q ? *q : q_cmd, q ? *arm_q : s.controller.arm_targets(), s.controller.finger_impedance()});
  s.world.set_joint_targets(s.pending.front().q);
  s.world.set_hand_impedance(s.pending.front().impedance.first, s.pending.front().impedance.second);
  if (s.n_arm > 0) s.world.set_arm_targets(s.pending.front().arm_q);
  s.pending.pop_front();
}

void record(const TrialState& s, int tick, TrialLog& log) {
  const TrueState& truth = s.truth;
  log.t(tick) = truth.t;
  log.ball_true.row(tick) = truth.ball.transpose();
  log.ball_measured.row(tick) = s.obs.found ? Eigen::RowVector3d(s.obs.position.transpose())
                                            : Eigen::RowVector3d::Constant(NAN);
  log.confidence(tick) = s.eyes[0].m.confidence;
  log.q.row(tick) = truth.q.transpose();
  log.q_target.row(tick) = s.world.reference().target().transpose();
  if (s.n_arm > 0) {
    log.arm_q.row(tick) = truth.arm_q.transpose();
    log.arm_q_target.row(tick) = s.world.arm_reference().target().transpose();
  }
  log.phase(tick) = static_cast<int>(s.controller.phase());
}

// The referee's look at this tick's true state; true once the outcome is decided.
bool judge(TrialState& s) {
  TrueState& truth = s.truth;
  truth.ball_velocity = s.world.ball_velocity();
  if (s.n_arm > 0) truth.arm_qd = s.world.arm_qd();
  truth.contacts = s.world.contacts();
  truth.hand = &s.world.hand();
  return s.referee.observe(truth, s.controller);
}

// The result: the referee's verdict and the controller's events.
void conclude(TrialState& s, TrialResult& r) {
  const ControllerEvents& e = s.controller.events();
  r.outcome = s.referee.judge(e);
  const Verdict& v = s.referee.verdict();
  r.detail = v.detail;
  r.t_contact = v.t_contact;
  r.catch_point = v.catch_point;
  r.fingers_holding = v.fingers_holding;
  r.sigma_achieved = v.sigma_achieved;
  r.epsilon_achieved = v.epsilon_achieved;
  r.held_points = v.held_points;
  r.held_normals = v.held_normals;
  r.lateral_deviation = v.lateral_deviation;
  r.arm_limit_excess = v.arm_limit_excess;
  r.arm_speed_ratio = v.arm_speed_ratio;
  r.arm_peak_acceleration = v.arm_peak_acceleration;
  r.arm_acceleration_ratio = v.arm_acceleration_ratio;
  r.first_link = v.first_link;
  r.contact_speed = v.contact_speed;
  r.contact_normal_speed = v.contact_normal_speed;
  r.peak_impact_force = v.peak_impact_force;
  r.held_time = v.held_time;
  r.dropped_frames = s.dropped_frames;
  r.reach_error = e.reach_error;
  r.t_line1 = e.t_line1;
  r.t_line2 = e.t_line2;
  r.t_close = e.t_close;
  r.t_arrival = e.t_arrival;
  r.z1 = e.z1;
  r.z2 = e.z2;
  r.candidate = e.candidate;
  r.candidate_line1 = e.candidate_line1;
  if (r.candidate >= 0) r.sigma_planned = s.plan.candidates[r.candidate].sigma;
}

}  // namespace

BallEstimatorOptions estimator_options(const Scenario& sc) {
  BallEstimatorOptions o;
  o.gravity = -sc.world.gravity.z();
  o.radius = sc.world.ball.radius;
  o.table = table_surface(sc.world.ball, sc.world.table);
  o.impact_step = sc.world.dt;  // the world resolves an impact at the end of its step
  o.drag = drag_per_speed(sc.world.air, sc.world.ball.radius, sc.world.ball.mass);  // nominal C_d; no Magnus
  o.restitution_std = std::max(o.restitution_std, sc.perturbations.restitution_std);
  return o;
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

Trial::Trial(const Scenario& sc, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed,
             const TrialOptions& opt)
    : state_(std::make_unique<TrialState>(sc, hand, plan, seed)), options_(opt),
      n_ticks_(static_cast<int>(std::lround(sc.duration / sc.world.dt))) {
  partial_.seed = seed;
  partial_.draw = state_->draw;
  // The tracker reads only which side of its threshold a pixel is on.
  if (opt.window_render && !state_->eyes.empty())
    state_->render_options.noise_only_near_level =
        static_cast<int>(std::floor(state_->eyes.front().tracker.options().threshold));
  if (opt.log) partial_.log.resize(n_ticks_, hand.n_joints(), state_->n_arm);
}

Trial::~Trial() = default;

bool Trial::tick() {
  if (done()) return false;
  begin_tick();
  return end_tick();
}

void Trial::begin_tick() {
  if (done()) throw std::logic_error("begin_tick: the trial has ended");
  if (mid_tick_) throw std::logic_error("begin_tick: this tick has begun already (end_tick first)");
  TrialState& s = *state_;
  const bool timing = options_.time_stages;
  StageTimes& times = partial_.times;
  timed(timing, times.physics, [&] { step(s); });
  sense(s, options_, times);
  const auto t0 = Clock::now();
  estimate(s);
  estimate_us_ = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  mid_tick_ = true;
}

bool Trial::end_tick() { return finish_tick(nullptr, nullptr); }

bool Trial::end_tick(const Eigen::VectorXd& q_target, const Eigen::VectorXd& arm_target) {
  const TrialState& s = *state_;
  if (q_target.size() != s.shown_hand.n_joints() || !q_target.allFinite())
    throw std::invalid_argument("q_target must have " + std::to_string(s.shown_hand.n_joints()) +
                                " finite values, got " + std::to_string(q_target.size()));
  if (arm_target.size() != s.n_arm || !arm_target.allFinite())
    throw std::invalid_argument("arm_target must have " + std::to_string(s.n_arm) + " finite values, got " +
                                std::to_string(arm_target.size()));
  return finish_tick(&q_target, &arm_target);
}

bool Trial::finish_tick(const Eigen::VectorXd* q_target, const Eigen::VectorXd* arm_target) {
  if (!mid_tick_) throw std::logic_error("end_tick: no tick has begun (begin_tick first)");
  TrialState& s = *state_;
  const auto t0 = Clock::now();
  act(s, q_target, arm_target);
  if (options_.time_stages)
    partial_.times.control.push_back(estimate_us_ +
                                     std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  if (options_.time_stages) partial_.times.phase.push_back(static_cast<int>(s.controller.phase()));
  if (options_.log) record(s, tick_, partial_.log);
  decided_ = judge(s);
  ++tick_;
  mid_tick_ = false;
  return !done();
}

bool Trial::done() const { return decided_ || tick_ >= n_ticks_; }
int Trial::ticks() const { return tick_; }

TrialResult Trial::result() {
  TrialResult r = partial_;
  conclude(*state_, r);
  r.duration = tick_ * state_->sc.world.dt;
  if (options_.log) r.log.resize(tick_, state_->shown_hand.n_joints(), state_->n_arm);  // the ticks run
  return r;
}

const World& Trial::world() const { return state_->world; }
World& Trial::world() { return state_->world; }
const PhaseController& Trial::controller() const { return state_->controller; }
const BallObservation& Trial::observation() const { return state_->obs; }
int Trial::cameras() const { return static_cast<int>(state_->eyes.size()); }

namespace {
int checked_camera(int camera, int cameras) {
  if (camera < 0 || camera >= cameras)
    throw std::invalid_argument("camera must be in [0, " + std::to_string(cameras) + "), got " +
                                std::to_string(camera));
  return camera;
}
}  // namespace

const std::vector<std::uint8_t>& Trial::image(int camera) const {
  Eye& e = state_->eyes[checked_camera(camera, cameras())];
  if (!e.image_whole) {  // a window, or rows without their noise: the whole frame, as it was seen
    RenderOptions whole = state_->render_options;
    whole.noise_only_near_level = -1;
    e.renderer.render_whole_again(state_->scene, e.image.data(), e.image.size(), whole);
    e.image_whole = true;
  }
  return e.image;
}
const Camera& Trial::camera(int camera) const { return state_->eyes[checked_camera(camera, cameras())].camera; }
const BallMeasurement& Trial::measurement(int camera) const {
  return state_->eyes[checked_camera(camera, cameras())].m;
}

TrialResult run_trial(const Scenario& sc, const HandModel& hand, const CatchPlan& plan, std::uint64_t seed,
                      const TrialOptions& opt) {
  Trial trial(sc, hand, plan, seed, opt);
  while (trial.tick()) {
  }
  return trial.result();
}

}  // namespace ndacatch
