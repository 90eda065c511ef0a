// Ball-state estimation from camera measurements of the ball's centre, and
// the prediction the controller needs every tick: where (y, z) and when the
// centre crosses a plane x = x_plane, with an uncertainty.
//
// Model: free flight under gravity (-z) with an optional quadratic drag
// a = -drag |v| v, and the table impact of table_bounce.hpp (restitution on
// the normal velocity, Coulomb friction toward rolling). The impact is
// computed by ndacatch::resolve_table_contact itself, so the estimator and
// the simulator cannot drift apart.
//
// Fit: the state (p, v) at the newest measurement's time is the weighted
// least-squares fit of one flight arc to the measurements since the last
// bounce (the `window` newest of them). Without drag the three axes are
// independent 2-parameter linear fits, exact for noise-free ballistic data;
// with drag the drag's displacement from the ballistic arc, evaluated at the
// previous estimate, is subtracted first (one fixed-point step per add).
//
// Bounces, from the data: when the current arc predicts a table impact
// before a new measurement and that measurement lies nearer the bounced
// prediction than the unbounced one, the bounce is confirmed at the predicted
// instant (a point too near it to tell is left out); the pre-bounce points
// are dropped, and the pre-bounce arc (refitted without the points near the
// bounce) carried through the impact model becomes a Gaussian prior on the
// new arc, with `restitution_std` as the model's uncertainty. The prior keeps
// predictions valid and sharp right after the bounce; it is dropped when the
// post-bounce data alone disagree with it (chi-square gate) or know the
// velocity far better than it does, so in the end the fit is the data's
// alone; a wrong impact model (beyond its stated uncertainty) costs ~15 ms.
// A fallback catches bounces the model did not predict (no fit yet, or a
// table where the options have none): when the arc fits badly, the window's
// lowest point is near the table height with the path turning up there, and
// two arcs split there fit much better than one, the window is split there.
//
// Uncertainty: the fit's covariance (from `measurement_std`; a sandwich form
// when forgetting is on), propagated linearly through the flight and the
// bounces by central differences of the drag-free flight map (with drag the
// mean is integrated numerically and the drag-free Jacobian is used: the drag
// of a ball at these speeds changes it by ~1 %). The sigmas scale with
// measurement_std: set it to the real noise (too small a value also makes the
// prior gate and the fallback fire on noise).
//
// Frames and units: world frame (z up, the ball flies toward -x), SI units,
// times in s on the caller's clock. Measurements may be missing (just do not
// call add()); a monocular measurement on the plane y = 0 is a point with
// y = 0.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

#include "ndacatch/sim/table_bounce.hpp"

namespace ndacatch {

// The spin the ball has when it first meets the table, which the camera
// cannot see. Rolling: its contact point does not slip (the project's stand is
// a chute the ball leaves rolling, and spin is kept in flight), so friction
// does nothing and the horizontal velocity survives the bounce. None: no spin
// (dropped or tossed): friction slows the horizontal velocity toward 5/7.
enum class IncomingSpin { Rolling, None };

struct BallEstimatorOptions {
  double gravity = 9.81;    // m/s^2, along -z
  double radius = 0.031;    // m, the ball's (a 62 mm ball)
  // The table and its impact model, as World hands it to resolve_table_contact:
  // the scenario's top and extents, restitution 0.85 * 1.0, friction 0.9 * 0.9.
  // For a simple "table below z everywhere" set the extents to +-infinity.
  TableSurface table{-0.235, 0.15, 1.2, 0.3, 0.85, 0.81, 1e-4, 1e-4, 0.05};
  IncomingSpin incoming_spin = IncomingSpin::Rolling;
  // Emulate a simulator that resolves the impact at the end of the step (of
  // this length, steps at t = k * impact_step on the caller's clock) in which
  // the ball reached the table, reflecting the overshoot, as World does at
  // 1 kHz (1e-3). 0: the impact happens at the instant of contact (a real
  // ball). World's free steps are Bullet's semi-implicit Euler (euler_steps):
  // its velocity at a step is the fitted arc's plus g * impact_step / 2 (up).
  // Measured on such data, the crossing predicted from pre-bounce data is off
  // by ~1 mm without the emulation and exact with it.
  double impact_step = 0.0;
  bool euler_steps = true;
  double drag = 0.0;        // 1/m: a = -drag |v| v (0.5 rho Cd A / m ~ 0.02 for this ball)
  Eigen::Vector3d measurement_std{5e-4, 5e-4, 5e-4};  // m, per axis (stereo depth may differ)
  std::size_t window = 200;      // newest measurements in the fit (200 ms at 1 kHz)
  double forgetting_time = 0.0;  // s: weights exp(-(t_new - t_i) / T); 0 = equal weights
  std::size_t min_points = 6;    // a fit needs this many points ...
  double min_span = 4e-3;        // ... spanning this long (s)
  double bounce_guard = 1e-3;    // s: points this close after a bounce are dropped
  double bounce_z_tolerance = 0.02;  // m: the fallback's "near the table height"
  double restitution_std = 0.02;     // uncertainty of the restitution, in the prior and predictions
  // Chi-square of the post-bounce data's own fit against the prior above
  // which the prior is dropped (6 dof, 99.9 %). It is tested every tick until
  // the data outgrow the prior; a false rejection only costs precision.
  double prior_gate = 22.5;
  double max_gap = 0.25;         // s: a longer gap between measurements starts over (as reset())
  double max_horizon = 2.0;      // s: predictions further ahead are not valid
};

struct BallState3 {
  bool valid = false;  // false: not ready (position, velocity NaN)
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Constant(NAN);  // m
  Eigen::Vector3d velocity = Eigen::Vector3d::Constant(NAN);  // m/s
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Constant(NAN);  // of [position; velocity]
  int bounces = 0;     // predicted table impacts between the fit and t
};

struct Crossing {
  // True when the estimator is ready and the predicted path meets the plane,
  // moving toward it, within max_horizon; otherwise false and the rest NaN.
  bool valid = false;
  double t = NAN;                                             // s, the caller's clock
  Eigen::Vector2d yz = Eigen::Vector2d::Constant(NAN);        // m, the centre at the crossing
  Eigen::Vector3d velocity = Eigen::Vector3d::Constant(NAN);  // m/s at the crossing
  double sigma_t = NAN;                                       // s, 1 sigma
  Eigen::Vector2d sigma_yz = Eigen::Vector2d::Constant(NAN);  // m, 1 sigma each
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Constant(NAN);  // of (t, y, z)
  int bounces = 0;     // predicted table impacts before the crossing
};

class BallEstimator {
 public:
  // Throws std::invalid_argument naming the bad option.
  explicit BallEstimator(const BallEstimatorOptions& options = {});

  // Forget every measurement (a new throw).
  void reset();
  // One measurement of the ball's centre at time t. Throws std::invalid_argument
  // for a non-finite t or p, or t earlier than the previous measurement.
  void add(double t, const Eigen::Vector3d& p);

  // A state to predict from: a fit of the current arc, or the arc before a
  // bounce carried through it.
  bool ready() const { return active() != nullptr; }
  // The predicted state at t (through any predicted bounce after the fit;
  // before the fit's time, the arc extrapolated back). Not ready: valid = false.
  BallState3 state(double t) const;
  // Where and when the centre crosses x = x_plane. Throws for a non-finite x_plane.
  Crossing predict_crossing(double x_plane) const;

  // Diagnostics.
  int bounces_detected() const { return bounces_detected_; }
  double last_bounce_time() const { return last_bounce_t_; }  // NaN before any
  std::size_t points_in_fit() const { return count_; }
  bool using_prior() const { return prior_.valid; }
  // RMS of the fit's residuals over measurement_std (about 1 for a good fit).
  double normalized_rms() const { return fit_.valid ? fit_.rms : NAN; }
  const BallEstimatorOptions& options() const { return o_; }

 private:
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  struct Arc {
    bool valid = false;
    double t = 0.0;   // the state's time
    Vec6 x = Vec6::Zero();   // [p; v]
    Mat6 P = Mat6::Zero();   // its covariance
    bool spin_known = false;  // after a bounce: the model's spin; else incoming_spin
    Eigen::Vector3d spin = Eigen::Vector3d::Zero();
    double rms = 0.0;
  };
  struct Sample {
    double t;
    Eigen::Vector3d p;
    double w;  // forgetting weight, exp((t - weight_base_) / T)
  };
  struct Flight {  // see fly()
    bool valid = false;
    double tau = 0.0;  // from the arc's time
    Vec6 x = Vec6::Zero();
    Eigen::Vector3d spin = Eigen::Vector3d::Zero();
    int bounces = 0;
    double tau_bounce = NAN;  // the first impact
  };

  // What one flight of the model asks for.
  struct FlightQuery {
    enum class Stop { Time, Plane };
    Stop stop = Stop::Time;    // Time: after `duration`; Plane: at x = x_plane, within `duration`
    double duration = 0.0;     // s; < 0 flies back along the arc, without the table (Stop::Time only)
    double x_plane = NAN;      // m, for Stop::Plane
    bool table = true;         // bounce off the table
    bool drag = true;          // the options' drag; false: the drag-free model (as the Jacobians use)
    double restitution = NAN;  // the table's; NaN: the options'
  };
  // The running state of a flight.
  struct Motion {
    Eigen::Vector3d p, v, w;  // position, velocity, spin
    bool spin_known = false;
    bool rolling = false;     // came to rest on the table: it rolls on at constant velocity
  };

  const Arc* active() const { return fit_.valid ? &fit_ : prior_.valid ? &prior_ : nullptr; }
  // Fly from the arc's state (its time and spin), or from state x with the arc's time and spin.
  Flight fly(const Arc& arc, const FlightQuery& q) const { return fly(arc.x, arc, q); }
  Flight fly(const Vec6& x, const Arc& arc, const FlightQuery& q) const;
  // The impact at the table's height, at time t (tau_left before the flight's end): false
  // when the flight ends before the simulator would resolve it.
  bool impact(Motion& s, const TableSurface& surface, double t, double tau_left, double& tau) const;
  // d out / d [x; restitution] of a drag-free flight, by central differences.
  template <int R, class F>
  Eigen::Matrix<double, R, 7> jacobian(const Vec6& x, F&& f) const;
  // The covariance of the state tau after arc.t (arc.P and restitution_std, linearised).
  Mat6 flight_covariance(const Arc& arc, double tau, bool table) const;

  // Weighted sums of the window's points i0..m-1 about t_ref, gravity (and
  // drag offsets) removed: per axis the normal equations of a line fit.
  struct Sums {
    double S0 = 0, S1 = 0, S2 = 0, Q0 = 0, Q1 = 0, Q2 = 0;  // Q: of squared weights (forgetting)
    Eigen::Vector3d Sy = Eigen::Vector3d::Zero(), Sty = Eigen::Vector3d::Zero(), Syy = Eigen::Vector3d::Zero();
  };
  Sums sums(std::size_t i0, std::size_t m, double t_ref, bool offsets) const;
  // The prior carried to t_ref: its mean, covariance and information; false if it is singular.
  bool prior_at(double t_ref, Vec6& mu, Mat6& P, Mat6& Pinv) const;
  // The window's points with t_min < t <= t_max, and the prior if use_prior.
  bool fit(Arc& out, double t_min, double t_max, bool use_prior);
  void drag_offsets(const Vec6& x, double t_ref, std::size_t i0, std::size_t m);
  // The bounce at t_bounce, confirmed at t_now: the new segment and its prior.
  void carry_through_bounce(const Arc& arc, double t_bounce, double t_now, bool refit);
  bool fallback_split();
  void push(double t, const Eigen::Vector3d& p);
  void drop_until(double t);  // drops the points at or before t
  const Sample& sample(std::size_t i) const { return buf_[(head_ + i) % buf_.size()]; }  // 0 = oldest

  BallEstimatorOptions o_;
  std::vector<Sample> buf_;   // ring buffer of the window
  std::size_t head_ = 0, count_ = 0;
  double weight_base_ = 0.0;
  double last_t_ = NAN;
  double segment_start_ = -INFINITY;  // points at or before this belong to an earlier arc
  Arc fit_;     // fit of the current segment (with the prior while it holds)
  Arc prior_;   // the previous arc carried through the bounce
  std::vector<Eigen::Vector3d> offset_;         // scratch: per point, the drag's displacement
  std::vector<Vec6> nodes_;                     // scratch: drag flight nodes for offset_
  bool segment_spin_known_ = false;             // after a bounce, the model's spin
  Eigen::Vector3d segment_spin_ = Eigen::Vector3d::Zero();
  int bounces_detected_ = 0;
  double last_bounce_t_ = NAN;
};

}  // namespace ndacatch
