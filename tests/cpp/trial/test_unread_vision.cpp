// The sensing levers of TrialOptions: cameras that stop once the controller
// no longer reads them (skip_unread_vision) and frames rendered only in the
// tracker's window (window_render) change no outcome, event or true state:
// the same seeds run with both off are the reference.
#include <gtest/gtest.h>

#include <cmath>

#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/trial/trial.hpp"
#include "ndacatch/vision/blob_tracker.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::paper;
using ndacatch::test::paper_plan;

namespace {

bool same_number(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Everything a trial decides, and its true 1 kHz state, equal bit for bit.
void expect_same_trial(const TrialResult& a, const TrialResult& b) {
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.detail, b.detail);
  EXPECT_EQ(a.candidate, b.candidate);
  EXPECT_EQ(a.candidate_line1, b.candidate_line1);
  for (auto [x, y] : {std::pair{a.t_line1, b.t_line1}, {a.t_line2, b.t_line2}, {a.t_contact, b.t_contact},
                      {a.t_close, b.t_close}, {a.t_arrival, b.t_arrival}, {a.z1, b.z1}, {a.z2, b.z2},
                      {a.sigma_achieved, b.sigma_achieved}, {a.epsilon_achieved, b.epsilon_achieved},
                      {a.catch_point.x(), b.catch_point.x()}, {a.catch_point.z(), b.catch_point.z()},
                      {a.duration, b.duration}})
    EXPECT_TRUE(same_number(x, y)) << x << " != " << y;
  EXPECT_EQ(a.fingers_holding, b.fingers_holding);
  EXPECT_EQ(a.dropped_frames, b.dropped_frames);
  EXPECT_EQ(a.log.ball_true, b.log.ball_true);
  EXPECT_EQ(a.log.q, b.log.q);
  EXPECT_EQ(a.log.q_target, b.log.q_target);
  EXPECT_EQ(a.log.phase, b.log.phase);
}

TrialOptions all_vision() {
  TrialOptions o;
  o.skip_unread_vision = false;
  o.window_render = false;
  return o;
}

// The ticks whose frames the controller no longer reads: paper mode from
// line 2 on, the predictive modes from the start of the closing.
bool unread(const TrialResult& r, Eigen::Index i, bool predictive) {
  const double t = r.log.t(i), t_stop = predictive ? r.t_close : r.t_line2;
  return std::isfinite(t_stop) && t > t_stop + 0.5e-3;
}

void check_mode(const Scenario& sc, const CatchPlan& plan, std::uint64_t seed) {
  SCOPED_TRACE("mode " + std::string(to_string(sc.mode)) + ", seed " + std::to_string(seed));
  const TrialResult ref = run_trial(sc, nda(), plan, seed, all_vision());
  const TrialResult r = run_trial(sc, nda(), plan, seed);
  expect_same_trial(ref, r);
  // Where the controller reads the cameras, what it saw is the same; after
  // that nothing is seen.
  int unseen = 0;
  for (Eigen::Index i = 0; i < r.log.t.size(); ++i) {
    if (unread(r, i, predicts(sc.mode))) {
      ++unseen;
      EXPECT_TRUE(std::isnan(r.log.ball_measured(i, 0)));
      EXPECT_EQ(r.log.confidence(i), 0.0);
    } else if (r.log.phase(i) != static_cast<int>(Phase::Holding)) {
      const bool both_nan = std::isnan(ref.log.ball_measured(i, 0)) && std::isnan(r.log.ball_measured(i, 0));
      EXPECT_TRUE(both_nan || ref.log.ball_measured.row(i) == r.log.ball_measured.row(i)) << "tick " << i;
    }
  }
  if (std::isfinite(r.t_contact)) EXPECT_GT(unseen, 100);  // the hold at least
}

}  // namespace

TEST(UnreadVision, PaperModeOutcomesAndStatesAreUnchanged) {
  for (std::uint64_t seed : {0, 1, 2, 3}) check_mode(paper(), paper_plan(), seed);
}

TEST(UnreadVision, PredictiveModeOutcomesAndStatesAreUnchanged) {
  Scenario sc = paper();
  sc.mode = Mode::Predictive;
  static const CatchPlan plan = plan_catch_grasps(nda(), planner_options(sc));
  for (std::uint64_t seed : {1, 5}) check_mode(sc, plan, seed);
}

// A tick that rendered only the tracker's window, or whole rows without their
// noise, still shows the whole frame through Trial::image.
TEST(UnreadVision, ImagesAreTheWholeFramesThroughout) {
  TrialOptions windowed;
  windowed.skip_unread_vision = false;
  windowed.log = false;
  TrialOptions whole = windowed;
  whole.window_render = false;
  Trial a(paper(), nda(), paper_plan(), 11, whole), b(paper(), nda(), paper_plan(), 11, windowed);
  int ticks = 0, tracked = 0;
  while (a.tick() && b.tick() && ticks < 450) {
    ++ticks;
    tracked += b.measurement(0).found;
    if (ticks % 3 == 0) ASSERT_EQ(a.image(0), b.image(0)) << "tick " << ticks;
  }
  EXPECT_EQ(ticks, 450);
  EXPECT_GT(tracked, 100);  // windows were in use
}
