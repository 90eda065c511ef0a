#include "ndacatch/estimation/ball_estimator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ndacatch/util/check.hpp"

namespace ndacatch {
namespace {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDragStep = 10e-3;    // s: RK4 step of drag flights (error << 1 um at these speeds)
constexpr double kFallbackRms = 1.5;   // normalised residual RMS that makes the fallback look for a bounce
constexpr double kSplitChi2 = 25.0;    // chi-square the split into two arcs must gain
constexpr double kOutgrown = 10.0;     // data this much more informative than the prior: drop it
constexpr double kSeparation = 3.0;    // bounced and unbounced predictions this many sigma apart: decide
constexpr double kFdStep = 1e-6;       // central-difference step (m, m/s, restitution)
constexpr int kMaxPieces = 64;         // flight pieces (bounces) in one prediction

void require(bool ok, const char* name, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("options.") + name + " " + what);
}

Vec3 accel(const Vec3& v, double g, double k) {
  Vec3 a = -k * v.norm() * v;
  a.z() -= g;
  return a;
}

void rk4(Vec3& p, Vec3& v, double h, double g, double k) {
  const Vec3 a1 = accel(v, g, k);
  const Vec3 v2 = v + 0.5 * h * a1;
  const Vec3 a2 = accel(v2, g, k);
  const Vec3 v3 = v + 0.5 * h * a2;
  const Vec3 a3 = accel(v3, g, k);
  const Vec3 v4 = v + h * a3;
  const Vec3 a4 = accel(v4, g, k);
  p += h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
  v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
}

// The cubic Hermite through (0, f0, slope d0) and (h, f1, slope d1), at s.
double hermite(double f0, double d0, double f1, double d1, double h, double s) {
  const double u = s / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * f0 + (u3 - 2 * u2 + u) * h * d0 + (3 * u2 - 2 * u3) * f1 + (u3 - u2) * h * d1;
}

// A root in [0, h] of that cubic, given f0 and f1 of opposite signs (f1 may be 0).
double hermite_root(double f0, double d0, double f1, double d1, double h) {
  double lo = 0.0, hi = h;
  const bool positive = f0 > 0;
  for (int i = 0; i < 50; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = hermite(f0, d0, f1, d1, h, mid);
    if (fm != 0 && (fm > 0) == positive) lo = mid; else hi = mid;
  }
  return hi;
}

// Time until the centre, at dz above the contact height and rising at vz,
// comes down to it (infinite if it never does). Like resolve_table_contact,
// a centre already below it but above the table top, and sinking, is in
// contact now.
double table_time(double dz, double vz, double g, double band) {
  if (dz < 0 && vz < 0) return dz >= -band ? 0.0 : kInf;
  const double disc = vz * vz + 2.0 * g * dz;
  if (disc < 0) return kInf;
  const double tau = (vz + std::sqrt(disc)) / g;
  return tau >= 0 ? tau : kInf;
}

void fly_back(Vec3& p, Vec3& v, double tau_end, double g, double k) {
  if (k > 0) {
    for (double done = 0; done > tau_end;) {
      const double h = std::max(-kDragStep, tau_end - done);
      rk4(p, v, h, g, k);
      done += h;
    }
  } else {
    p += v * tau_end;
    p.z() -= 0.5 * g * tau_end * tau_end;
    v.z() -= g * tau_end;
  }
}

// One piece of a forward flight, and what ends it.
enum class Event { End, Plane, Table };
struct Coast {
  double g, k;         // gravity, drag
  double zc, band;     // the centre's height at contact; a centre this far below it still touches
  bool plane;          // stop at x = x_plane
  double x_plane;
  bool armed;          // the table can be hit
};

// Closed form (no drag, or rolling: a rolling ball keeps its velocity), for
// up to `left` s; dt: how long the piece lasted.
Event coast_exact(Vec3& p, Vec3& v, double left, bool rolling, const Coast& c, double& dt) {
  Event ev = Event::End;
  dt = left;
  if (c.plane && v.x() != 0) {
    const double tp = (c.x_plane - p.x()) / v.x();
    if (tp >= 0 && tp <= dt) dt = tp, ev = Event::Plane;
  }
  if (c.armed && !rolling) {
    const double tt = table_time(p.z() - c.zc, v.z(), c.g, c.band);
    if (tt < dt) dt = tt, ev = Event::Table;
  }
  p += v * dt;
  if (!rolling) {
    p.z() -= 0.5 * c.g * dt * dt;
    v.z() -= c.g * dt;
  }
  return ev;
}

// RK4 steps with drag; an event inside a step is found on the step's Hermite cubic.
Event coast_rk4(Vec3& p, Vec3& v, double left, const Coast& c, double& dt) {
  double done = 0.0;
  Event ev = Event::End;
  for (;;) {
    const double h = std::min(kDragStep, left - done);
    if (h <= 0) break;
    Vec3 p1 = p, v1 = v;
    rk4(p1, v1, h, c.g, c.k);
    double hp = kInf, ht = kInf;
    if (c.plane) {
      const double f0 = p.x() - c.x_plane, f1 = p1.x() - c.x_plane;
      if (f0 == 0) hp = 0;
      else if (f1 == 0 || (f0 > 0) != (f1 > 0)) hp = hermite_root(f0, v.x(), f1, v1.x(), h);
    }
    if (c.armed) {
      const double f0 = p.z() - c.zc, f1 = p1.z() - c.zc;
      if (f0 < 0 && v.z() < 0 && f0 >= -c.band) ht = 0;
      else if (f0 >= 0 && f1 < 0) ht = hermite_root(f0, v.z(), f1, v1.z(), h);
    }
    if (hp == kInf && ht == kInf) {
      p = p1, v = v1, done += h;
      continue;
    }
    const double s = std::min(hp, ht);
    ev = hp <= ht ? Event::Plane : Event::Table;
    rk4(p, v, s, c.g, c.k);
    done += s;
    break;
  }
  dt = done;
  return ev;
}

// The data alone: per axis [p; v] = M^-1 [Sy; Sty], covariance var M^-1 Q M^-1.
template <class FitSums>  // BallEstimator::Sums
void data_fit(const FitSums& S, const Vec3& var, Vec6& theta, Mat6& C) {
  Eigen::Matrix2d Mi, Q;
  const double det = S.S0 * S.S2 - S.S1 * S.S1;
  Mi << S.S2, -S.S1, -S.S1, S.S0;
  Mi /= det;
  Q << S.Q0, S.Q1, S.Q1, S.Q2;
  const Eigen::Matrix2d MQM = Mi * Q * Mi;
  for (int a = 0; a < 3; ++a) {
    theta[a] = (S.S2 * S.Sy[a] - S.S1 * S.Sty[a]) / det;
    theta[3 + a] = (S.S0 * S.Sty[a] - S.S1 * S.Sy[a]) / det;
    C(a, a) = var[a] * MQM(0, 0);
    C(a, 3 + a) = C(3 + a, a) = var[a] * MQM(0, 1);
    C(3 + a, 3 + a) = var[a] * MQM(1, 1);
  }
}

// The prior (mean mu, information Pinv) plus the data, in information form.
template <class FitSums>  // BallEstimator::Sums
void with_prior(const FitSums& S, const Vec3& var, const Vec6& mu, const Mat6& Pinv, bool forgetting, Vec6& theta,
                Mat6& C) {
  Mat6 L = Pinv, Qe = Pinv;
  Vec6 eta = Pinv * mu;
  for (int a = 0; a < 3; ++a) {
    const int i = a, j = 3 + a;
    L(i, i) += S.S0 / var[a], L(i, j) += S.S1 / var[a], L(j, i) += S.S1 / var[a], L(j, j) += S.S2 / var[a];
    Qe(i, i) += S.Q0 / var[a], Qe(i, j) += S.Q1 / var[a], Qe(j, i) += S.Q1 / var[a], Qe(j, j) += S.Q2 / var[a];
    eta[i] += S.Sy[a] / var[a], eta[j] += S.Sty[a] / var[a];
  }
  const Eigen::LDLT<Mat6> ldlt(L);
  theta = ldlt.solve(eta);
  const Mat6 Li = ldlt.solve(Mat6::Identity());
  C = forgetting ? Mat6(Li * Qe * Li) : Li;
}

// Weighted residual RMS over sigma, from the sums.
template <class FitSums>  // BallEstimator::Sums
double fit_rms(const FitSums& S, const Vec3& var, const Vec6& theta) {
  double chi = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double pa = theta[a], va = theta[3 + a];
    const double res =
        S.Syy[a] - 2 * (pa * S.Sy[a] + va * S.Sty[a]) + pa * pa * S.S0 + 2 * pa * va * S.S1 + va * va * S.S2;
    chi += std::max(res, 0.0) / var[a];
  }
  return std::sqrt(chi / (3.0 * S.S0));
}

}  // namespace

BallEstimator::BallEstimator(const BallEstimatorOptions& o) : o_(o) {
  check::positive(o.gravity, "options.gravity");
  check::positive(o.radius, "options.radius");
  const TableSurface& t = o.table;
  require(std::isfinite(t.top_z), "table.top_z", "must be finite");
  require(!std::isnan(t.x_min) && !std::isnan(t.x_max) && t.x_min <= t.x_max, "table.x_min/x_max",
          "must satisfy x_min <= x_max");
  require(!std::isnan(t.y_half) && t.y_half >= 0, "table.y_half", "must be >= 0");
  require(t.restitution >= 0 && t.restitution <= 1, "table.restitution", "must be in [0, 1]");
  check::nonnegative(t.friction, "options.table.friction");
  check::nonnegative(t.rest_speed, "options.table.rest_speed");
  require(std::isfinite(t.rolling_friction) && std::isfinite(t.spinning_friction), "table.rolling_friction",
          "and spinning_friction must be finite");
  check::nonnegative(o.impact_step, "options.impact_step");
  check::nonnegative(o.drag, "options.drag");
  for (int a = 0; a < 3; ++a) check::positive(o.measurement_std[a], "options.measurement_std");
  require(o.min_points >= 2, "min_points", "must be >= 2");
  require(o.window >= o.min_points, "window", "must be >= min_points");
  check::nonnegative(o.min_span, "options.min_span");
  check::nonnegative(o.forgetting_time, "options.forgetting_time");
  check::nonnegative(o.bounce_guard, "options.bounce_guard");
  check::nonnegative(o.bounce_z_tolerance, "options.bounce_z_tolerance");
  check::nonnegative(o.restitution_std, "options.restitution_std");
  require(o.prior_gate > 0, "prior_gate", "must be > 0");
  require(o.max_gap > 0, "max_gap", "must be > 0");
  check::positive(o.max_horizon, "options.max_horizon");
  buf_.resize(o.window);
  offset_.assign(o.window, Vec3::Zero());
  nodes_.reserve(64);
}

void BallEstimator::reset() {
  head_ = count_ = 0;
  weight_base_ = 0.0;
  last_t_ = NAN;
  segment_start_ = -kInf;
  fit_ = Arc{};
  prior_ = Arc{};
  segment_spin_known_ = false;
  segment_spin_.setZero();
  bounces_detected_ = 0;
  last_bounce_t_ = NAN;
}

// --- the flight model ---------------------------------------------------------

BallEstimator::Flight BallEstimator::fly(const Vec6& x, const Arc& arc, const FlightQuery& q) const {
  Flight f;
  Motion s{x.head<3>(), x.tail<3>(), arc.spin, arc.spin_known, false};
  const double R = o_.radius;
  const bool plane = q.stop == FlightQuery::Stop::Plane;
  Coast c{o_.gravity, q.drag ? o_.drag : 0.0, o_.table.top_z + R, 2 * R, plane, q.x_plane, q.table};

  if (q.duration < 0) {  // back in time, along the arc
    if (plane) return f;
    fly_back(s.p, s.v, q.duration, c.g, c.k);
    f.valid = true;
    f.tau = q.duration;
    f.x << s.p, s.v;
    f.spin = s.w;
    return f;
  }
  // Moving away from the plane, or past it (drag only slows v_x, never turns it).
  if (plane && (q.x_plane - s.p.x()) * s.v.x() < 0) return f;

  TableSurface surface = o_.table;
  if (!std::isnan(q.restitution)) surface.restitution = q.restitution;
  bool arrived = false;
  double tau = 0.0;
  for (int piece = 0; piece < kMaxPieces && !arrived; ++piece) {
    const double left = q.duration - tau;
    double dt = 0.0;
    const Event ev =
        c.k == 0 || s.rolling ? coast_exact(s.p, s.v, left, s.rolling, c, dt) : coast_rk4(s.p, s.v, left, c, dt);
    tau += dt;
    if (ev == Event::End) {
      if (plane) return f;  // not within the horizon
      arrived = true;
    } else if (ev == Event::Plane) {
      arrived = true;
    } else {  // at the table's height: over it?
      if (std::abs(s.p.y()) > surface.y_half || s.p.x() < surface.x_min || s.p.x() > surface.x_max) {
        c.armed = false;  // past the edge: it falls by
        continue;
      }
      if (!impact(s, surface, arc.t + tau, q.duration - tau, tau)) break;
      if (f.bounces++ == 0) f.tau_bounce = tau;
    }
  }
  if (plane && !arrived) return f;
  f.valid = true;
  f.tau = tau;
  f.x << s.p, s.v;
  f.spin = s.w;
  return f;
}

bool BallEstimator::impact(Motion& s, const TableSurface& surface, double t, double tau_left, double& tau) const {
  const double g = o_.gravity, R = o_.radius, zc = o_.table.top_z + R;
  s.p.z() = zc;
  if (o_.impact_step > 0) {  // the simulator's step ends below the table
    const double extra = std::ceil(t / o_.impact_step - 1e-9) * o_.impact_step - t;
    const double e = std::min(std::max(extra, 0.0), tau_left);
    s.p += s.v * e;
    s.p.z() -= 0.5 * g * e * e;
    s.v.z() -= g * e;
    tau += e;
    if (e < extra) return false;  // the stop comes before the impact is resolved
  }
  // Semi-implicit Euler steps lie on an arc whose velocity at the steps
  // is the integrator's minus g dt / 2: the impact sees the integrator's.
  const double euler = o_.impact_step > 0 && o_.euler_steps ? 0.5 * g * o_.impact_step : 0.0;
  BallState b{s.p, s.v, s.w};
  b.velocity.z() += euler;
  if (!s.spin_known)
    b.spin = o_.incoming_spin == IncomingSpin::Rolling ? Vec3(Vec3(-s.v.y(), s.v.x(), 0.0) / R) : Vec3(Vec3::Zero());
  resolve_table_contact(b, surface, 1.0, R, 1e-3, g);  // mass cancels out
  b.velocity.z() -= euler;
  s.p = b.position, s.v = b.velocity, s.w = b.spin;
  s.spin_known = true;
  if (s.v.z() <= 0) {  // came to rest: it rolls on
    s.rolling = true;
    s.v.z() = 0.0;
    s.p.z() = zc;
  }
  return true;
}

template <int R, class F>
Eigen::Matrix<double, R, 7> BallEstimator::jacobian(const Vec6& x, F&& f) const {
  using Out = Eigen::Matrix<double, R, 1>;
  const double e0 = o_.table.restitution;
  Eigen::Matrix<double, R, 7> J;
  Out y0;
  bool have_y0 = false;
  for (int j = 0; j < 7; ++j) {
    Vec6 xp = x, xm = x;
    double ep = e0, em = e0;
    if (j < 6) xp[j] += kFdStep, xm[j] -= kFdStep;
    else ep += kFdStep, em -= kFdStep;
    Out yp, ym;
    const bool okp = f(xp, ep, yp), okm = f(xm, em, ym);
    if (okp && okm) {
      J.col(j) = (yp - ym) / (2 * kFdStep);
      continue;
    }
    if (!have_y0) have_y0 = f(x, e0, y0);
    if (have_y0 && okp) J.col(j) = (yp - y0) / kFdStep;
    else if (have_y0 && okm) J.col(j) = (y0 - ym) / kFdStep;
    else J.col(j).setZero();  // at the horizon's or the plane's edge: no information
  }
  return J;
}

BallEstimator::Mat6 BallEstimator::flight_covariance(const Arc& arc, double tau, bool table) const {
  FlightQuery q;
  q.duration = tau;
  q.table = table;
  q.drag = false;
  const auto J = jacobian<6>(arc.x, [&](const Vec6& x, double e, Vec6& out) {
    q.restitution = e;
    const Flight fl = fly(x, arc, q);
    out = fl.x;
    return fl.valid;
  });
  const double se = o_.restitution_std;
  Mat6 P = J.leftCols<6>() * arc.P * J.leftCols<6>().transpose() + se * se * J.col(6) * J.col(6).transpose();
  return 0.5 * (P + P.transpose());
}

// --- the fit --------------------------------------------------------------------

void BallEstimator::push(double t, const Vec3& p) {
  double w = 1.0;
  if (o_.forgetting_time > 0) {
    if (count_ == 0) weight_base_ = t;
    double ex = (t - weight_base_) / o_.forgetting_time;
    if (ex > 300) {  // rebase before the weights overflow
      const double s = std::exp(-ex);
      for (std::size_t i = 0; i < count_; ++i) buf_[(head_ + i) % buf_.size()].w *= s;
      weight_base_ = t;
      ex = 0.0;
    }
    w = std::exp(ex);
  }
  if (count_ == buf_.size()) head_ = (head_ + 1) % buf_.size(), --count_;
  buf_[(head_ + count_) % buf_.size()] = Sample{t, p, w};
  ++count_;
}

void BallEstimator::drop_until(double t) {
  while (count_ > 0 && sample(0).t <= t) head_ = (head_ + 1) % buf_.size(), --count_;
}

void BallEstimator::drag_offsets(const Vec6& x, double t_ref, std::size_t i0, std::size_t m) {
  // Fly back from the state at t_ref in RK4 steps; between the nodes the
  // displacement is the Hermite cubic through their positions and velocities.
  const double g = o_.gravity, h = kDragStep;
  const double span = t_ref - sample(i0).t;
  const std::size_t n = static_cast<std::size_t>(std::ceil(span / h)) + 1;
  nodes_.resize(n + 1);
  Vec3 p = x.head<3>(), v = x.tail<3>();
  nodes_[0] = x;
  for (std::size_t j = 1; j <= n; ++j) {
    rk4(p, v, -h, g, o_.drag);
    nodes_[j] << p, v;
  }
  const Vec3 p0 = x.head<3>(), v0 = x.tail<3>();
  for (std::size_t i = i0; i < m; ++i) {
    const double tau = sample(i).t - t_ref;  // <= 0
    const std::size_t j = std::min(static_cast<std::size_t>(-tau / h), n - 1);
    const double s = -tau - static_cast<double>(j) * h;  // back from node j
    const Vec6& a = nodes_[j];
    const Vec6& b = nodes_[j + 1];
    Vec3 q;
    for (int c = 0; c < 3; ++c) q[c] = hermite(a[c], -a[3 + c], b[c], -b[3 + c], h, s);
    Vec3 ballistic = p0 + v0 * tau;
    ballistic.z() -= 0.5 * g * tau * tau;
    offset_[i] = q - ballistic;
  }
}

BallEstimator::Sums BallEstimator::sums(std::size_t i0, std::size_t m, double t_ref, bool offsets) const {
  const bool forgetting = o_.forgetting_time > 0;
  const double scale = forgetting ? 1.0 / sample(m - 1).w : 1.0;  // the newest weighs 1
  const double g = o_.gravity;
  Sums S;
  const std::size_t size = buf_.size();
  std::size_t slot = (head_ + i0) % size;  // walk the ring without a division per point
  for (std::size_t i = i0; i < m; ++i, slot = slot + 1 == size ? 0 : slot + 1) {
    const Sample& s = buf_[slot];
    const double tau = s.t - t_ref, w = s.w * scale, wt = w * tau;
    Vec3 r = s.p;
    r.z() += 0.5 * g * tau * tau;
    if (offsets) r -= offset_[i];
    S.S0 += w, S.S1 += wt, S.S2 += wt * tau;
    S.Sy += w * r, S.Sty += wt * r, S.Syy += w * r.cwiseProduct(r);
    if (forgetting) {
      const double w2 = w * w;
      S.Q0 += w2, S.Q1 += w2 * tau, S.Q2 += w2 * tau * tau;
    }
  }
  if (!forgetting) S.Q0 = S.S0, S.Q1 = S.S1, S.Q2 = S.S2;
  return S;
}

bool BallEstimator::prior_at(double t_ref, Vec6& mu, Mat6& P, Mat6& Pinv) const {
  const double tau = t_ref - prior_.t;
  FlightQuery q;
  q.duration = tau;
  q.table = false;
  mu = fly(prior_, q).x;
  Mat6 Phi = Mat6::Identity();
  Phi.topRightCorner<3, 3>().diagonal().setConstant(tau);
  P = Phi * prior_.P * Phi.transpose();
  Eigen::LDLT<Mat6> ldlt(P);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0).all()) return false;
  Pinv = ldlt.solve(Mat6::Identity());
  return true;
}

bool BallEstimator::fit(Arc& out, double t_min, double t_max, bool use_prior) {
  std::size_t i0 = 0, m = count_;
  while (m > 0 && sample(m - 1).t > t_max) --m;
  while (i0 < m && sample(i0).t <= t_min) ++i0;
  if (m == i0) return false;
  const double t_ref = sample(m - 1).t;
  const bool data_ok = m - i0 >= o_.min_points && t_ref - sample(i0).t >= o_.min_span;
  bool prior = use_prior && prior_.valid;
  if (!data_ok && !prior) return false;
  const bool drag = o_.drag > 0, forgetting = o_.forgetting_time > 0;
  const Vec3 var = o_.measurement_std.cwiseProduct(o_.measurement_std);

  Vec6 mu = Vec6::Zero();
  Mat6 P = Mat6::Zero(), Pinv = Mat6::Zero();
  if (prior && !prior_at(t_ref, mu, P, Pinv)) {
    prior = prior_.valid = false;
    if (!data_ok) return false;
  }
  // With drag: one fixed-point step from the previous estimate (three from scratch).
  Vec6 theta = prior ? mu : Vec6::Zero();
  bool have_guess = prior;
  if (drag && out.valid) {
    FlightQuery q;
    q.duration = t_ref - out.t;
    q.table = false;
    theta = fly(out, q).x;
    have_guess = true;
  }
  const int passes = drag && !have_guess ? 3 : 1;

  Mat6 C = Mat6::Zero();
  double rms = 0.0;
  for (int pass = 0; pass < passes; ++pass) {
    const bool offsets = drag && (have_guess || pass > 0);
    if (offsets) drag_offsets(theta, t_ref, i0, m);
    const Sums S = sums(i0, m, t_ref, offsets);
    Vec6 theta_d = Vec6::Zero();
    Mat6 Cd = Mat6::Zero();
    if (data_ok) {
      data_fit(S, var, theta_d, Cd);
      // The post-bounce data reject a prior they disagree with, and drop it
      // once they know every velocity component 10 times better (in
      // variance) by themselves: the prior then adds little, and from then on
      // the fit is the data's alone, exact whatever the model got wrong.
      if (prior) {
        const Vec6 d = theta_d - mu;
        const double chi2 = d.dot((Cd + P).ldlt().solve(d));
        const bool outgrown = (kOutgrown * Cd.diagonal().tail<3>().array() < P.diagonal().tail<3>().array()).all();
        if (!(chi2 <= o_.prior_gate) || outgrown) prior = prior_.valid = false;
      }
    }
    if (prior) {
      with_prior(S, var, mu, Pinv, forgetting, theta, C);
    } else {
      theta = theta_d;
      C = Cd;
    }
    rms = fit_rms(S, var, theta);
  }
  if (!theta.allFinite() || !C.allFinite()) return false;
  out.valid = true;
  out.t = t_ref;
  out.x = theta;
  out.P = 0.5 * (C + C.transpose());
  out.spin_known = segment_spin_known_;
  out.spin = segment_spin_;
  out.rms = rms;
  return true;
}

// --- bounces --------------------------------------------------------------------

void BallEstimator::carry_through_bounce(const Arc& arc, double t_bounce, double t_now, bool refit) {
  FlightQuery q;
  Arc src = arc;
  if (refit) {  // the arc from the points before the bounce only
    Arc pre = fit_;
    if (fit(pre, -kInf, t_bounce - o_.bounce_guard, true)) {
      q.duration = t_now - pre.t;
      const Flight f = fly(pre, q);
      if (f.valid && f.bounces > 0) src = pre, t_bounce = pre.t + f.tau_bounce;
    }
  }
  q.duration = t_now - src.t;
  const Flight f = fly(src, q);
  if (f.valid && f.bounces > 0) {
    prior_ = Arc{};
    prior_.valid = true;
    prior_.t = t_now;
    prior_.x = f.x;
    prior_.P = flight_covariance(src, t_now - src.t, true);
    prior_.spin_known = true;
    prior_.spin = f.spin;
    segment_spin_known_ = true;
    segment_spin_ = f.spin;
  } else {
    prior_.valid = false;
    segment_spin_known_ = false;
  }
  segment_start_ = t_bounce + o_.bounce_guard;
  drop_until(segment_start_);
  fit_.valid = false;
  ++bounces_detected_;
  last_bounce_t_ = t_bounce;
}

bool BallEstimator::fallback_split() {
  // The window's lowest point, near the table, with the path going down
  // before it and up after it ...
  std::size_t k = 0;
  for (std::size_t i = 1; i < count_; ++i)
    if (sample(i).p.z() < sample(k).p.z()) k = i;
  if (k < 1 || count_ - 1 - k < o_.min_points) return false;
  const double zk = sample(k).p.z(), zc = o_.table.top_z + o_.radius, sz = 3.0 * o_.measurement_std.z();
  if (std::abs(zk - zc) > o_.bounce_z_tolerance) return false;
  if (!(sample(0).p.z() > zk + sz && sample(count_ - 1).p.z() > zk + sz)) return false;
  // ... and two arcs, split there, that fit much better than one.
  const double t_split = sample(k).t, t_now = sample(count_ - 1).t;
  Arc pre = fit_, post;
  const bool have_pre = fit(pre, -kInf, sample(k - 1).t, true);
  if (!fit(post, t_split, kInf, false)) return false;
  auto chi2 = [](const Arc& a, std::size_t n) { return a.rms * a.rms * 3.0 * static_cast<double>(n); };
  const double split = (have_pre ? chi2(pre, k) : 0.0) + chi2(post, count_ - 1 - k);
  if (chi2(fit_, count_) - split < kSplitChi2) return false;

  bool carried = false;
  if (have_pre) {
    FlightQuery q;
    q.duration = t_now - pre.t;
    const Flight f = fly(pre, q);
    if (f.valid && f.bounces > 0 && std::abs(pre.t + f.tau_bounce - t_split) < 5e-3) {
      carry_through_bounce(pre, pre.t + f.tau_bounce, t_now, false);
      carried = true;
    }
  }
  if (!carried) {  // the model saw no bounce there: start the new arc without a prior
    prior_.valid = false;
    segment_spin_known_ = false;
    segment_start_ = t_split;
    drop_until(t_split);
    ++bounces_detected_;
    last_bounce_t_ = t_split;
  }
  fit_.valid = false;
  fit_.valid = fit(fit_, -kInf, kInf, true);
  return true;
}

// --- the public interface ----------------------------------------------------------

void BallEstimator::add(double t, const Eigen::Vector3d& p) {
  if (!std::isfinite(t)) throw std::invalid_argument("t must be finite, got " + std::to_string(t));
  check::finite(p, "p");
  if (!std::isnan(last_t_) && t < last_t_)
    throw std::invalid_argument("t = " + std::to_string(t) + " s is earlier than the previous measurement's " +
                                std::to_string(last_t_) + " s");
  if (!std::isnan(last_t_) && t - last_t_ > o_.max_gap) reset();
  last_t_ = t;

  // A bounce the current arc predicts before t, if this point sides with it.
  // A point too close to the predicted bounce to tell the arcs apart is
  // left out (at most ~1 frame): on the wrong arc it would be an outlier.
  bool ambiguous = false;
  if (const Arc* a = active(); a && t > a->t) {
    FlightQuery q;
    q.duration = t - a->t;
    const Flight fb = fly(*a, q);
    if (fb.valid && fb.bounces > 0) {
      q.table = false;
      const Flight ff = fly(*a, q);
      const Vec3& s = o_.measurement_std;
      const Vec3 pb = fb.x.head<3>(), pf = ff.x.head<3>();
      const double sep = (pb - pf).cwiseQuotient(s).norm();
      if (!(sep > kSeparation)) {
        ambiguous = true;
      } else if ((p - pb).cwiseQuotient(s).squaredNorm() < (p - pf).cwiseQuotient(s).squaredNorm()) {
        const Arc arc = *a;
        carry_through_bounce(arc, a->t + fb.tau_bounce, t, true);
      }
    }
  }
  if (!ambiguous && t > segment_start_) push(t, p);
  if (!fit(fit_, -kInf, kInf, true)) fit_.valid = false;
  if (fit_.valid && fit_.rms > kFallbackRms) fallback_split();
}

BallState3 BallEstimator::state(double t) const {
  if (!std::isfinite(t)) throw std::invalid_argument("t must be finite, got " + std::to_string(t));
  BallState3 s;
  s.t = t;
  const Arc* a = active();
  if (!a) return s;
  const double tau = t - a->t;
  FlightQuery q;
  q.duration = tau;
  q.table = tau > 0;
  const Flight f = fly(*a, q);
  if (!f.valid) return s;
  s.valid = true;
  s.position = f.x.head<3>();
  s.velocity = f.x.tail<3>();
  s.covariance = flight_covariance(*a, tau, tau > 0);
  s.bounces = f.bounces;
  return s;
}

Crossing BallEstimator::predict_crossing(double x_plane) const {
  if (!std::isfinite(x_plane)) throw std::invalid_argument("x_plane must be finite, got " + std::to_string(x_plane));
  Crossing c;
  const Arc* a = active();
  if (!a) return c;
  FlightQuery q;
  q.stop = FlightQuery::Stop::Plane;
  q.duration = o_.max_horizon;
  q.x_plane = x_plane;
  const Flight f = fly(*a, q);
  if (!f.valid) return c;
  q.drag = false;
  const auto J = jacobian<3>(a->x, [&](const Vec6& x, double e, Eigen::Vector3d& out) {
    q.restitution = e;
    const Flight fl = fly(x, *a, q);
    out << fl.tau, fl.x[1], fl.x[2];
    return fl.valid;
  });
  const double se = o_.restitution_std;
  Eigen::Matrix3d C = J.leftCols<6>() * a->P * J.leftCols<6>().transpose() + se * se * J.col(6) * J.col(6).transpose();
  C = 0.5 * (C + C.transpose());
  c.valid = true;
  c.t = a->t + f.tau;
  c.yz << f.x[1], f.x[2];
  c.velocity = f.x.tail<3>();
  c.covariance = C;
  c.sigma_t = std::sqrt(std::max(C(0, 0), 0.0));
  c.sigma_yz << std::sqrt(std::max(C(1, 1), 0.0)), std::sqrt(std::max(C(2, 2), 0.0));
  c.bounces = f.bounces;
  return c;
}

}  // namespace ndacatch
