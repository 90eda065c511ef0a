// BallEstimator against analytic flights: free arcs, arcs through the table
// impact of table_bounce.hpp (generated here independently of the
// estimator's own propagation), noise, lost frames, an off-plane ball, drag,
// bad input, and a printed timing of add() + predict_crossing().
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "ndacatch/estimation/ball_estimator.hpp"
#include "ndacatch/sim/table_bounce.hpp"

namespace {

using ndacatch::BallEstimator;
using ndacatch::BallEstimatorOptions;
using ndacatch::Crossing;
using ndacatch::IncomingSpin;
using Eigen::Vector3d;

constexpr double kG = 9.81, kR = 0.031, kXc = 0.07, kDt = 1e-3;

ndacatch::TableSurface default_table() { return BallEstimatorOptions{}.table; }

// A flight as drag-free pieces, each starting after a table impact.
struct Path {
  struct Piece {
    double t0;
    Vector3d p, v;
  };
  std::vector<Piece> pieces;
  std::vector<double> bounce_times;

  const Piece& piece(double t) const {
    std::size_t i = 0;
    while (i + 1 < pieces.size() && pieces[i + 1].t0 <= t) ++i;
    return pieces[i];
  }
  Vector3d pos(double t) const {
    const Piece& c = piece(t);
    const double tau = t - c.t0;
    Vector3d p = c.p + c.v * tau;
    p.z() -= 0.5 * kG * tau * tau;
    return p;
  }
  Vector3d vel(double t) const {
    const Piece& c = piece(t);
    Vector3d v = c.v;
    v.z() -= kG * (t - c.t0);
    return v;
  }
  // The crossing of x = x on the piece that reaches it: {t, y, z}.
  Vector3d crossing(double x) const {
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const Piece& c = pieces[i];
      const double tau = (x - c.p.x()) / c.v.x();
      const double end = i + 1 < pieces.size() ? pieces[i + 1].t0 : INFINITY;
      if (tau >= 0 && c.t0 + tau <= end) {
        const Vector3d p = pos(c.t0 + tau);
        return {c.t0 + tau, p.y(), p.z()};
      }
    }
    return Vector3d::Constant(NAN);
  }
};

// Exact impacts: the arc meets the contact height, resolve_table_contact
// turns the velocity (and spin) there, the next arc starts.
Path make_path(Vector3d p, Vector3d v, Vector3d spin, const ndacatch::TableSurface& table, double t_end) {
  Path path;
  path.pieces.push_back({0.0, p, v});
  const double zc = table.top_z + kR;
  double t = 0.0;
  for (int b = 0; b < 3; ++b) {
    const double disc = v.z() * v.z() + 2 * kG * (p.z() - zc);
    if (disc < 0) break;
    const double tau = (v.z() + std::sqrt(disc)) / kG;
    if (tau <= 0 || t + tau > t_end) break;
    Vector3d pc = p + v * tau;
    pc.z() = zc;
    Vector3d vc = v;
    vc.z() -= kG * tau;
    if (pc.x() < table.x_min || pc.x() > table.x_max || std::abs(pc.y()) > table.y_half) break;
    ndacatch::BallState s{pc, vc, spin};
    ndacatch::resolve_table_contact(s, table, 0.05, kR, 1e-3, kG);
    t += tau;
    p = s.position, v = s.velocity, spin = s.spin;
    path.pieces.push_back({t, p, v});
    path.bounce_times.push_back(t);
  }
  return path;
}

// As World does it: free steps of dt, then resolve_table_contact on the
// state at the end of each step (the overshoot below the table reflected).
// The free steps are exact, or Bullet's semi-implicit Euler (v += g dt, then
// p += v dt), whose points lie on an arc with velocity v - g dt / 2 at each
// step: the pieces are those arcs.
Path make_stepped_path(Vector3d p, Vector3d v, Vector3d spin, const ndacatch::TableSurface& table, double t_end,
                       bool euler) {
  Path path;
  const Vector3d half(0, 0, euler ? 0.5 * kG * kDt : 0.0);
  path.pieces.push_back({0.0, p, v - half});
  for (int k = 1; k * kDt <= t_end; ++k) {
    if (euler) {
      v.z() -= kG * kDt;
      p += v * kDt;
    } else {
      p += v * kDt;
      p.z() -= 0.5 * kG * kDt * kDt;
      v.z() -= kG * kDt;
    }
    ndacatch::BallState s{p, v, spin};
    if (ndacatch::resolve_table_contact(s, table, 0.05, kR, kDt, kG).touching) {
      p = s.position, v = s.velocity, spin = s.spin;
      path.pieces.push_back({k * kDt, p, v - half});
      path.bounce_times.push_back(k * kDt);
    }
  }
  return path;
}

// The project's stand: a chute the ball leaves rolling, one bounce at
// t ~ 0.240 s (x ~ 0.478), then up toward the hand at ~(-2, 0, 2) m/s.
const Vector3d kRelease(0.958, 0.0, 0.078), kReleaseV(-2.0, 0.0, 0.0), kReleaseSpin(0.0, -2.0 / kR, 0.0);

struct Feed {
  double noise = 0.0;
  double drop = 0.0;  // probability of a lost frame
  unsigned seed = 1;
};

// Measurements of path at ticks k dt in [t0, t1].
void feed(BallEstimator& est, const Path& path, double t0, double t1, std::mt19937& rng, const Feed& f = {}) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = static_cast<int>(std::lround(t0 / kDt)); k * kDt <= t1 + 1e-12; ++k) {
    const double t = k * kDt;
    if (f.drop > 0 && u(rng) < f.drop) continue;
    Vector3d p = path.pos(t);
    if (f.noise > 0) p += f.noise * Vector3d(n(rng), n(rng), n(rng));
    est.add(t, p);
  }
}

void expect_crossing(const Crossing& c, const Path& path, double x, double tol_yz, double tol_t) {
  ASSERT_TRUE(c.valid);
  const Vector3d truth = path.crossing(x);
  EXPECT_NEAR(c.t, truth[0], tol_t);
  EXPECT_NEAR(c.yz[0], truth[1], tol_yz);
  EXPECT_NEAR(c.yz[1], truth[2], tol_yz);
  EXPECT_TRUE(std::isfinite(c.sigma_t) && std::isfinite(c.sigma_yz[0]) && std::isfinite(c.sigma_yz[1]));
}

// --- free flight -------------------------------------------------------------------------

TEST(BallEstimator, NoiseFreeArcIsExact) {
  const Path path = make_path({0.40, 0.0, 0.05}, {-2.5, 0.0, 1.0}, Vector3d::Zero(), default_table(), 1.0);
  BallEstimator est;
  std::mt19937 rng(1);
  double worst_yz = 0, worst_t = 0;
  for (int k = 0; k <= 100; ++k) {
    const double t = k * kDt;
    est.add(t, path.pos(t));
    if (!est.ready()) continue;
    const Crossing c = est.predict_crossing(kXc);
    ASSERT_TRUE(c.valid) << "t = " << t;
    const Vector3d truth = path.crossing(kXc);
    worst_t = std::max(worst_t, std::abs(c.t - truth[0]));
    worst_yz = std::max({worst_yz, std::abs(c.yz[0] - truth[1]), std::abs(c.yz[1] - truth[2])});
    EXPECT_EQ(c.bounces, 0);
  }
  std::printf("[ noise-free arc ] worst crossing error from the 6th point on: yz %.2e m, t %.2e s\n", worst_yz,
              worst_t);
  EXPECT_LT(worst_yz, 1e-6);
  EXPECT_LT(worst_t, 1e-6);
  const auto s = est.state(0.12);
  ASSERT_TRUE(s.valid);
  EXPECT_LT((s.position - path.pos(0.12)).norm(), 1e-9);
  EXPECT_LT((s.velocity - path.vel(0.12)).norm(), 1e-8);
  const auto back = est.state(0.02);  // back along the arc
  ASSERT_TRUE(back.valid);
  EXPECT_LT((back.position - path.pos(0.02)).norm(), 1e-9);
}

// 0.5 mm noise, 60 ms of the rising arc after the bounce, the crossing
// ~0.14 s ahead: the errors against the reported sigmas over many seeds.
TEST(BallEstimator, NoisyArcErrorsMatchTheirSigmas) {
  const Path path = make_path({0.478, 0.0, -0.204}, {-2.0, 0.0, 2.0}, Vector3d::Zero(), default_table(), 1.0);
  const Vector3d truth = path.crossing(kXc);
  const int trials = 200;
  double sum_sq[3] = {0, 0, 0}, worst_yz = 0, worst_t = 0, worst_norm = 0;
  int over3 = 0;
  double mean_sigma[3] = {0, 0, 0};
  for (int s = 0; s < trials; ++s) {
    BallEstimator est;
    std::mt19937 rng(1000 + s);
    feed(est, path, 0.001, 0.060, rng, {5e-4});
    const Crossing c = est.predict_crossing(kXc);
    ASSERT_TRUE(c.valid);
    const double err[3] = {c.t - truth[0], c.yz[0] - truth[1], c.yz[1] - truth[2]};
    const double sig[3] = {c.sigma_t, c.sigma_yz[0], c.sigma_yz[1]};
    for (int i = 0; i < 3; ++i) {
      const double z = err[i] / sig[i];
      sum_sq[i] += z * z;
      mean_sigma[i] += sig[i] / trials;
      worst_norm = std::max(worst_norm, std::abs(z));
      over3 += std::abs(z) > 3;
    }
    worst_t = std::max(worst_t, std::abs(err[0]));
    worst_yz = std::max({worst_yz, std::abs(err[1]), std::abs(err[2])});
  }
  const double rms[3] = {std::sqrt(sum_sq[0] / trials), std::sqrt(sum_sq[1] / trials), std::sqrt(sum_sq[2] / trials)};
  std::printf("[ noisy arc, 0.5 mm, 60 ms, %d seeds ] mean sigma t %.3f ms, y %.3f mm, z %.3f mm\n", trials,
              1e3 * mean_sigma[0], 1e3 * mean_sigma[1], 1e3 * mean_sigma[2]);
  std::printf("[ noisy arc ] rms(err/sigma) t %.2f y %.2f z %.2f; worst |err/sigma| %.2f (%d of %d > 3); "
              "worst |err| yz %.3f mm, t %.3f ms\n",
              rms[0], rms[1], rms[2], worst_norm, over3, 3 * trials, 1e3 * worst_yz, 1e3 * worst_t);
  for (double r : rms) {  // the sigmas are calibrated
    EXPECT_GT(r, 0.8);
    EXPECT_LT(r, 1.2);
  }
  EXPECT_LE(over3, 6);  // 0.27 % of 600 expected: ~2
  EXPECT_LT(worst_yz, 2e-3);
  EXPECT_LT(worst_t, 1e-3);
}

TEST(BallEstimator, OffPlaneBallStereo) {
  const Path path = make_path({0.45, -0.05, -0.10}, {-2.2, 0.35, 1.2}, Vector3d::Zero(), default_table(), 1.0);
  BallEstimator est;
  std::mt19937 rng(3);
  feed(est, path, 0.0, 0.050, rng);
  expect_crossing(est.predict_crossing(kXc), path, kXc, 1e-6, 1e-6);
  const Crossing c = est.predict_crossing(kXc);
  EXPECT_GT(std::abs(c.yz[0] - (-0.05)), 0.05);  // it did move in y
  EXPECT_NEAR(c.velocity.y(), 0.35, 1e-6);

  BallEstimator noisy;
  feed(noisy, path, 0.0, 0.060, rng, {5e-4});
  const Crossing n = noisy.predict_crossing(kXc);
  const Vector3d truth = path.crossing(kXc);
  ASSERT_TRUE(n.valid);
  EXPECT_LT(std::abs(n.yz[0] - truth[1]), std::max(3.5 * n.sigma_yz[0], 1e-4));
  EXPECT_LT(std::abs(n.yz[1] - truth[2]), std::max(3.5 * n.sigma_yz[1], 1e-4));
  EXPECT_LT(std::abs(n.t - truth[0]), std::max(3.5 * n.sigma_t, 1e-5));
}

// --- through the bounce --------------------------------------------------------------------

// From pre-bounce data only the post-bounce crossing is predicted; then the
// bounce is detected in the data and the estimate stays exact through it.
TEST(BallEstimator, PredictsThroughTheBounceAndFollowsIt) {
  const Path path = make_path(kRelease, kReleaseV, kReleaseSpin, default_table(), 1.0);
  ASSERT_EQ(path.bounce_times.size(), 1u);
  const double tb = path.bounce_times[0];
  BallEstimator est;
  std::mt19937 rng(4);
  feed(est, path, 0.0, 0.200, rng);
  Crossing c = est.predict_crossing(kXc);
  EXPECT_EQ(c.bounces, 1);
  expect_crossing(c, path, kXc, 1e-6, 1e-6);
  std::printf("[ bounce, noise-free ] bounce at %.4f s; crossing at %.4f s, z %.4f m; from pre-bounce data: "
              "errors yz %.1e m, t %.1e s\n",
              tb, c.t, c.yz[1], std::abs(c.yz[1] - path.crossing(kXc)[2]), std::abs(c.t - path.crossing(kXc)[0]));
  double worst = 0;
  for (int k = 201; k * kDt < path.crossing(kXc)[0] - 0.002; ++k) {
    const double t = k * kDt;
    est.add(t, path.pos(t));
    ASSERT_TRUE(est.ready()) << t;
    c = est.predict_crossing(kXc);
    ASSERT_TRUE(c.valid) << t;
    const Vector3d truth = path.crossing(kXc);
    worst = std::max({worst, std::abs(c.t - truth[0]), std::abs(c.yz[0] - truth[1]), std::abs(c.yz[1] - truth[2])});
    if (t > tb + 0.002) {
      EXPECT_EQ(c.bounces, 0) << t;
    }
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(est.bounces_detected(), 1);
  EXPECT_NEAR(est.last_bounce_time(), tb, 1e-9);
}

// A ball without spin: friction at the bounce slows v_x toward 5/7.
TEST(BallEstimator, BounceWithoutSpin) {
  const Path path = make_path(kRelease, kReleaseV, Vector3d::Zero(), default_table(), 1.0);
  BallEstimatorOptions o;
  o.incoming_spin = IncomingSpin::None;
  BallEstimator est(o);
  std::mt19937 rng(5);
  feed(est, path, 0.0, 0.200, rng);
  const Crossing c = est.predict_crossing(kXc);
  expect_crossing(c, path, kXc, 1e-6, 1e-6);
  EXPECT_NEAR(c.velocity.x(), path.pieces.back().v.x(), 1e-6);
  EXPECT_LT(c.velocity.x(), -1.4);  // 5/7 of 2 m/s
  EXPECT_GT(c.velocity.x(), -1.5);
}

// World resolves the impact at the end of its 1 ms step: with impact_step the
// estimator predicts that exactly, for exact or semi-implicit Euler free
// steps; the exact-impact model is off by about a millimetre.
TEST(BallEstimator, SteppedImpactLikeTheWorld) {
  for (bool euler : {false, true}) {
    const Path path = make_stepped_path(kRelease, kReleaseV, kReleaseSpin, default_table(), 0.6, euler);
    ASSERT_EQ(path.bounce_times.size(), 1u);
    BallEstimatorOptions o;
    o.impact_step = kDt;
    o.euler_steps = euler;
    BallEstimator est(o), exact_impact;
    std::mt19937 rng(6);
    feed(est, path, 0.0, 0.200, rng);
    feed(exact_impact, path, 0.0, 0.200, rng);
    expect_crossing(est.predict_crossing(kXc), path, kXc, 1e-6, 1e-6);
    const Crossing c = exact_impact.predict_crossing(kXc);
    std::printf("[ stepped impact, %s free steps ] from pre-bounce data: the exact-impact model is off by "
                "%.2f mm in z (sigma %.2f mm with restitution_std 0.02); impact_step = 1e-3: %.1e mm\n",
                euler ? "Euler" : "exact", 1e3 * std::abs(c.yz[1] - path.crossing(kXc)[2]), 1e3 * c.sigma_yz[1],
                1e3 * std::abs(est.predict_crossing(kXc).yz[1] - path.crossing(kXc)[2]));
    feed(est, path, 0.201, 0.400, rng);
    expect_crossing(est.predict_crossing(kXc), path, kXc, 1e-6, 1e-6);
    feed(exact_impact, path, 0.201, 0.400, rng);  // the data take over
    expect_crossing(exact_impact.predict_crossing(kXc), path, kXc, 1e-6, 1e-6);
  }
}

// The impact model is wrong (the ball's restitution is 0.75, not 0.85): the
// post-bounce data reject the carried prior and the fit recovers exactly.
TEST(BallEstimator, RecoversFromAWrongBounceModel) {
  ndacatch::TableSurface truth_table = default_table();
  truth_table.restitution = 0.75;
  const Path path = make_path(kRelease, kReleaseV, kReleaseSpin, truth_table, 1.0);
  const double tb = path.bounce_times.at(0);
  BallEstimator est;
  std::mt19937 rng(7);
  feed(est, path, 0.0, 0.200, rng);
  const Crossing before = est.predict_crossing(kXc);
  ASSERT_TRUE(before.valid);
  const double err_before = std::abs(before.yz[1] - path.crossing(kXc)[2]);
  EXPECT_GT(err_before, 0.01);
  double recovered_at = NAN;
  for (int k = 201; k * kDt < tb + 0.060; ++k) {
    const double t = k * kDt;
    est.add(t, path.pos(t));
    ASSERT_TRUE(est.ready());
    const Crossing c = est.predict_crossing(kXc);
    const Vector3d truth = path.crossing(kXc);
    const bool exact = c.valid && std::abs(c.yz[1] - truth[2]) < 1e-6 && std::abs(c.t - truth[0]) < 1e-6;
    if (exact && std::isnan(recovered_at)) recovered_at = t;
    if (!exact) recovered_at = NAN;
  }
  ASSERT_FALSE(std::isnan(recovered_at));
  std::printf("[ wrong bounce model ] z error %.1f mm from pre-bounce data; exact (< 1 um) from %.0f ms after "
              "the bounce on\n",
              1e3 * err_before, 1e3 * (recovered_at - tb));
  EXPECT_LT(recovered_at - tb, 0.025);
  EXPECT_FALSE(est.using_prior());
  EXPECT_EQ(est.bounces_detected(), 1);
}

// 0.5 mm noise before and after the bounce: predictions at a few moments.
TEST(BallEstimator, NoisyThroughTheBounce) {
  const Path path = make_path(kRelease, kReleaseV, kReleaseSpin, default_table(), 1.0);
  const Vector3d truth = path.crossing(kXc);
  const double tb = path.bounce_times.at(0);
  const double times[] = {0.200, tb + 0.005, tb + 0.020, tb + 0.060, tb + 0.090};
  const int trials = 100;
  for (double restitution_std : {0.0, 0.02}) {
    BallEstimatorOptions o;
    o.restitution_std = restitution_std;
    double worst_norm[5] = {0}, worst_err[5] = {0}, worst_t[5] = {0}, sig[5] = {0};
    int detected = 0;
    for (int s = 0; s < trials; ++s) {
      BallEstimator est(o);
      std::mt19937 rng(2000 + s);
      double from = 0.0;
      for (int i = 0; i < 5; ++i) {
        feed(est, path, from, times[i], rng, {5e-4});
        from = std::round(times[i] / kDt) * kDt + kDt;
        const Crossing c = est.predict_crossing(kXc);
        ASSERT_TRUE(c.valid);
        const double ez = std::abs(c.yz[1] - truth[2]);
        worst_err[i] = std::max({worst_err[i], ez, std::abs(c.yz[0] - truth[1])});
        worst_t[i] = std::max(worst_t[i], std::abs(c.t - truth[0]));
        worst_norm[i] = std::max({worst_norm[i], ez / c.sigma_yz[1], std::abs(c.t - truth[0]) / c.sigma_t});
        sig[i] += c.sigma_yz[1] / trials;
      }
      detected += est.bounces_detected() == 1 && std::abs(est.last_bounce_time() - tb) < 1e-3;
    }
    EXPECT_EQ(detected, trials);
    for (int i = 0; i < 5; ++i) {
      std::printf("[ noisy bounce, restitution_std %.2f ] at t = %.3f s (%+.0f ms from the bounce): mean sigma_z "
                  "%.2f mm, worst |err| yz %.2f mm, t %.3f ms, worst |err/sigma| %.2f\n",
                  restitution_std, times[i], 1e3 * (times[i] - tb), 1e3 * sig[i], 1e3 * worst_err[i],
                  1e3 * worst_t[i], worst_norm[i]);
      EXPECT_LT(worst_norm[i], 4.0);
    }
    EXPECT_LT(worst_err[3], 2e-3);  // 60 ms after the bounce
    EXPECT_LT(worst_t[3], 1e-3);
  }
}

// --- lost frames -------------------------------------------------------------------------

TEST(BallEstimator, MissingMeasurements) {
  const Path path = make_path(kRelease, kReleaseV, kReleaseSpin, default_table(), 1.0);
  const double tb = path.bounce_times.at(0);
  BallEstimator est;
  std::mt19937 rng(8);
  feed(est, path, 0.0, 0.150, rng, {0.0, 0.3});  // 30 % lost
  expect_crossing(est.predict_crossing(kXc), path, kXc, 1e-6, 1e-6);
  // The frames around the bounce are lost: the first one after it decides.
  feed(est, path, 0.151, tb - 0.010, rng, {0.0, 0.3});
  feed(est, path, tb + 0.015, tb + 0.050, rng, {0.0, 0.3});
  EXPECT_EQ(est.bounces_detected(), 1);
  EXPECT_NEAR(est.last_bounce_time(), tb, 1e-9);
  expect_crossing(est.predict_crossing(kXc), path, kXc, 1e-6, 1e-6);
  // A long gap (> max_gap) starts over.
  est.add(2.0, Vector3d(0.5, 0, 0.1));
  EXPECT_FALSE(est.ready());
}

// The estimator meets the bounce before it has a fit (first point 3 ms
// before it): the fallback splits the window at the lowest point.
TEST(BallEstimator, FallbackFindsAnUnpredictedBounce) {
  const Path path = make_path(kRelease, kReleaseV, kReleaseSpin, default_table(), 1.0);
  const double tb = path.bounce_times.at(0);
  BallEstimator est;
  std::mt19937 rng(9);
  feed(est, path, std::ceil((tb - 0.003) / kDt) * kDt, tb + 0.030, rng);
  EXPECT_EQ(est.bounces_detected(), 1);
  expect_crossing(est.predict_crossing(kXc), path, kXc, 1e-6, 1e-6);

  // A table the estimator believes ends before the bounce point.
  BallEstimatorOptions o;
  o.table.x_min = 0.6;
  BallEstimator wrong(o);
  feed(wrong, path, 0.0, tb + 0.030, rng);
  EXPECT_EQ(wrong.bounces_detected(), 1);
  expect_crossing(wrong.predict_crossing(kXc), path, kXc, 1e-6, 1e-6);
}

// --- drag ---------------------------------------------------------------------------

TEST(BallEstimator, QuadraticDrag) {
  const double k = 0.05;  // 1/m: more than a rubber ball's, to see it
  auto rk = [&](Vector3d& p, Vector3d& v, double h) {
    auto a = [&](const Vector3d& u) { Vector3d r = -k * u.norm() * u; r.z() -= kG; return r; };
    const Vector3d a1 = a(v), v2 = v + 0.5 * h * a1, a2 = a(v2), v3 = v + 0.5 * h * a2, a3 = a(v3),
                   v4 = v + h * a3, a4 = a(v4);
    p += h / 6 * (v + 2 * v2 + 2 * v3 + v4);
    v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  };
  // Truth at 0.1 ms steps; the crossing of x_c by interpolation on a fine step.
  std::vector<Vector3d> pos;
  Vector3d p(0.45, 0.0, -0.15), v(-2.2, 0.1, 1.8);
  const double h = 1e-4;
  double tc = NAN;
  Vector3d pc;
  for (int i = 0; i < 4000; ++i) {
    if (i % 10 == 0) pos.push_back(p);
    const Vector3d p0 = p, v0 = v;
    rk(p, v, h);
    if (std::isnan(tc) && p.x() <= kXc) {  // refine inside the step
      double lo = 0, hi = h;
      for (int it = 0; it < 60; ++it) {
        Vector3d q = p0, u = v0;
        rk(q, u, 0.5 * (lo + hi));
        (q.x() > kXc ? lo : hi) = 0.5 * (lo + hi);
      }
      Vector3d q = p0, u = v0;
      rk(q, u, hi);
      tc = i * h + hi, pc = q;
    }
  }
  BallEstimatorOptions o;
  o.drag = k;
  BallEstimator est(o), no_drag;
  for (int j = 0; j <= 60; ++j) est.add(j * kDt, pos[j]), no_drag.add(j * kDt, pos[j]);
  const Crossing c = est.predict_crossing(kXc), n = no_drag.predict_crossing(kXc);
  ASSERT_TRUE(c.valid);
  std::printf("[ drag 0.05/m ] crossing error with the drag model: yz %.1e m, t %.1e s; ignoring drag: z %.2f mm\n",
              std::max(std::abs(c.yz[0] - pc.y()), std::abs(c.yz[1] - pc.z())), std::abs(c.t - tc),
              1e3 * std::abs(n.yz[1] - pc.z()));
  EXPECT_NEAR(c.t, tc, 1e-6);
  EXPECT_NEAR(c.yz[0], pc.y(), 1e-6);
  EXPECT_NEAR(c.yz[1], pc.z(), 1e-6);
}

// --- bad input ------------------------------------------------------------------------

TEST(BallEstimator, BadInputAndNotReady) {
  BallEstimator est;
  EXPECT_FALSE(est.ready());
  EXPECT_FALSE(est.predict_crossing(kXc).valid);
  EXPECT_TRUE(std::isnan(est.predict_crossing(kXc).t));
  EXPECT_FALSE(est.state(0.0).valid);
  EXPECT_THROW(est.add(NAN, Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(est.add(INFINITY, Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(est.add(0.0, Vector3d(0, NAN, 0)), std::invalid_argument);
  EXPECT_THROW(est.add(0.0, Vector3d(INFINITY, 0, 0)), std::invalid_argument);
  EXPECT_THROW(est.predict_crossing(NAN), std::invalid_argument);
  est.add(0.010, Vector3d(0.5, 0, 0));
  est.add(0.010, Vector3d(0.5, 0, 0));  // the same time again is fine
  try {
    est.add(0.009, Vector3d(0.5, 0, 0));
    ADD_FAILURE() << "time going backwards was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t = "), std::string::npos) << e.what();
  }
  EXPECT_FALSE(est.ready());  // two points
  EXPECT_FALSE(est.predict_crossing(kXc).valid);

  // A ball flying away from the plane, or already past it: no crossing.
  const Path away = make_path({0.3, 0, 0.05}, {1.5, 0, 0.5}, Vector3d::Zero(), default_table(), 1.0);
  BallEstimator a;
  std::mt19937 rng(10);
  feed(a, away, 0.0, 0.02, rng);
  ASSERT_TRUE(a.ready());
  EXPECT_FALSE(a.predict_crossing(kXc).valid);
  EXPECT_TRUE(a.predict_crossing(0.5).valid);
  a.reset();
  EXPECT_FALSE(a.ready());

  BallEstimatorOptions o;
  o.measurement_std = Vector3d(1e-3, 0, 1e-3);
  EXPECT_THROW(BallEstimator{o}, std::invalid_argument);
  o = {};
  o.gravity = -9.81;
  EXPECT_THROW(BallEstimator{o}, std::invalid_argument);
  o = {};
  o.window = 3;
  EXPECT_THROW(BallEstimator{o}, std::invalid_argument);
  o = {};
  o.table.restitution = 1.5;
  EXPECT_THROW(BallEstimator{o}, std::invalid_argument);
  // The messages name the option and the value.
  auto message = [](const BallEstimatorOptions& bad) {
    try {
      BallEstimator{bad};
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  o = {};
  o.gravity = -9.81;
  EXPECT_EQ(message(o), "options.gravity must be finite and > 0, got -9.810000");
  o = {};
  o.drag = NAN;
  EXPECT_EQ(message(o).rfind("options.drag must be finite and >= 0", 0), 0u) << message(o);
  o = {};
  o.measurement_std = Vector3d(1e-3, 0, 1e-3);
  EXPECT_EQ(message(o).rfind("options.measurement_std must be finite and > 0", 0), 0u) << message(o);
}

TEST(BallEstimator, ExponentialForgetting) {
  const Path path = make_path({0.478, 0.0, -0.204}, {-2.0, 0.0, 2.0}, Vector3d::Zero(), default_table(), 1.0);
  BallEstimatorOptions o;
  o.forgetting_time = 0.02;
  BallEstimator est(o);
  std::mt19937 rng(11);
  feed(est, path, 0.001, 0.080, rng);
  expect_crossing(est.predict_crossing(kXc), path, kXc, 1e-6, 1e-6);
  BallEstimator noisy(o), plain;
  feed(noisy, path, 0.001, 0.080, rng, {5e-4});
  feed(plain, path, 0.001, 0.080, rng, {5e-4});
  // Forgetting old points can only widen the uncertainty.
  EXPECT_GT(noisy.predict_crossing(kXc).sigma_yz[1], plain.predict_crossing(kXc).sigma_yz[1]);
}

// --- cost per tick ----------------------------------------------------------------------------

TEST(BallEstimator, TimingPrinted) {
  const Path path = make_path(kRelease, kReleaseV, kReleaseSpin, default_table(), 1.0);
  const double t_end = path.crossing(kXc)[0];
  std::mt19937 rng(12);
  std::normal_distribution<double> n(0.0, 5e-4);
  std::vector<Vector3d> meas;
  for (int k = 0; k * kDt < t_end; ++k) meas.push_back(path.pos(k * kDt) + Vector3d(n(rng), n(rng), n(rng)));
  for (double drag : {0.0, 0.02}) {
    BallEstimatorOptions o;
    o.drag = drag;
    std::vector<double> us;
    double sink = 0;
    for (int rep = 0; rep < 20; ++rep) {
      BallEstimator est(o);
      for (std::size_t k = 0; k < meas.size(); ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        est.add(k * kDt, meas[k]);
        const Crossing c = est.predict_crossing(kXc);
        const auto t1 = std::chrono::steady_clock::now();
        sink += c.valid ? c.t : 0.0;
        us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      }
    }
    std::sort(us.begin(), us.end());
    double mean = 0;
    for (double u : us) mean += u / us.size();
    std::printf("[ timing, drag %.2f ] add() + predict_crossing() per tick over %zu ticks: mean %.2f us, "
                "median %.2f, p99 %.2f, max %.2f (checksum %.3f)\n",
                drag, us.size(), mean, us[us.size() / 2], us[us.size() * 99 / 100], us.back(), sink);
  }
}

}  // namespace
