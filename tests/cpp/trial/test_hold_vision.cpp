// TrialOptions::skip_hold_vision (the environments' default): the cameras
// stop for the controller's hold and for nothing else, and no outcome, event
// or true state changes, with the controller's targets or a policy's. The
// reference is the same seed with the cameras on every tick.
#include <gtest/gtest.h>

#include <cmath>

#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/trial/trial.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::paper;
using ndacatch::test::paper_plan;
using ndacatch::test::predictive;
using ndacatch::test::predictive_plan;

namespace {

TrialOptions every_tick(bool skip_hold) {
  TrialOptions o;
  o.skip_unread_vision = false;
  o.skip_hold_vision = skip_hold;
  return o;
}

// Runs a trial to its end with the controller's targets, or with `targets` held fixed.
TrialResult run(const Scenario& sc, const CatchPlan& plan, std::uint64_t seed, bool skip_hold,
                const Eigen::VectorXd* targets) {
  Trial trial(sc, nda(), plan, seed, every_tick(skip_hold));
  for (bool running = true; running;) {
    trial.begin_tick();
    running = targets ? trial.end_tick(*targets, Eigen::VectorXd()) : trial.end_tick();
  }
  return trial.result();
}

void check(const Scenario& sc, const CatchPlan& plan, std::uint64_t seed, const Eigen::VectorXd* targets) {
  SCOPED_TRACE(std::string(to_string(sc.mode)) + " seed " + std::to_string(seed) +
               (targets ? ", fixed targets" : ", the controller's targets"));
  const TrialResult ref = run(sc, plan, seed, false, targets);
  const TrialResult r = run(sc, plan, seed, true, targets);
  test::expect_same_trial(ref, r);
  // A tick senses with the phase the previous one ended in: unseen from the hold on, the same before.
  int unseen = 0;
  for (Eigen::Index i = 1; i < r.log.t.size(); ++i) {
    if (r.log.phase(i - 1) == static_cast<int>(Phase::Holding)) {
      ++unseen;
      EXPECT_TRUE(std::isnan(r.log.ball_measured(i, 0))) << "tick " << i;
      EXPECT_EQ(r.log.confidence(i), 0.0) << "tick " << i;
    } else {
      EXPECT_EQ(r.log.confidence(i), ref.log.confidence(i)) << "tick " << i;
      for (int k = 0; k < 3; ++k)
        EXPECT_TRUE(test::same_number(r.log.ball_measured(i, k), ref.log.ball_measured(i, k))) << "tick " << i;
    }
  }
  EXPECT_GT(unseen, 50);  // every trial here reaches the hold
}

}  // namespace

TEST(HoldVision, PaperModeOnlyTheHoldIsUnseenAndNothingElseChanges) {
  for (std::uint64_t seed : {0, 1, 2}) check(paper(), paper_plan(), seed, nullptr);
}

TEST(HoldVision, PredictiveModeOnlyTheHoldIsUnseenAndNothingElseChanges) {
  for (std::uint64_t seed : {1, 5}) check(predictive(), predictive_plan(), seed, nullptr);
}

TEST(HoldVision, APolicysOwnTargetsRunTheSameTrial) {
  const Eigen::MatrixX2d L = nda().joint_limits();
  const Eigen::VectorXd mid = (L.col(0) + L.col(1)) / 2;  // not the plan's: a joint chatters, the hand never rests
  for (std::uint64_t seed : {3, 4}) check(paper(), paper_plan(), seed, &mid);
}
