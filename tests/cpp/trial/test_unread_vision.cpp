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
using ndacatch::test::expect_same_trial;
using ndacatch::test::nda;
using ndacatch::test::paper;
using ndacatch::test::paper_plan;
using ndacatch::test::predictive;
using ndacatch::test::predictive_plan;

namespace {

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
  // Every throw here reaches the tick the cameras stop at, and runs on long after it.
  ASSERT_TRUE(std::isfinite(predicts(sc.mode) ? r.t_close : r.t_line2));
  EXPECT_GT(unseen, 100);
}

}  // namespace

TEST(UnreadVision, PaperModeOutcomesAndStatesAreUnchanged) {
  for (std::uint64_t seed : {0, 1, 2, 3}) check_mode(paper(), paper_plan(), seed);
}

TEST(UnreadVision, PredictiveModeOutcomesAndStatesAreUnchanged) {
  for (std::uint64_t seed : {1, 5}) check_mode(predictive(), predictive_plan(), seed);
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
