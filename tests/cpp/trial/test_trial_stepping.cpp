// Trial stepped in halves with the caller's targets, the observation vector,
// and the batch: each against run_trial, the one-piece loop.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/observation_vector.hpp"
#include "ndacatch/trial/trial.hpp"
#include "ndacatch/trial/trial_batch.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::ideal;
using ndacatch::test::ideal_plan;
using ndacatch::test::expect_same_trial;
using ndacatch::test::nda;
using ndacatch::test::paper;
using ndacatch::test::paper_plan;

namespace {

Scenario in_mode(Scenario s, Mode mode) {
  s.mode = mode;
  return s;
}

// A trial driven from outside by a second controller that sees only the
// observation vectors: what ndacatch.envs.ScriptedCatcher does.
TrialResult run_from_observations(const Scenario& sc, const CatchPlan& plan, std::uint64_t seed) {
  Trial trial(sc, nda(), plan, seed);
  PhaseController policy(plan, nda(), sc.control, sc.mode);
  Eigen::VectorXd obs(observation_size(nda().n_joints(), 0));
  do {
    trial.begin_tick();
    write_observation(trial.observation(), trial.world(), obs);
    const Eigen::VectorXd q = policy.update(read_ball_observation(obs));
    if (!trial.end_tick(q, Eigen::VectorXd(0))) break;
  } while (true);
  return trial.result();
}

}  // namespace

TEST(TrialStepping, HalvesAreATick) {
  const std::uint64_t seed = 3;
  Trial trial(paper(), nda(), paper_plan(), seed);
  do trial.begin_tick();
  while (trial.end_tick());
  expect_same_trial(trial.result(), run_trial(paper(), nda(), paper_plan(), seed));
}

TEST(TrialStepping, ACallerWithTheControllersDecisionsRunsTheSameTrial) {
  for (const Mode mode : {Mode::Paper, Mode::Predictive}) {
    const Scenario sc = in_mode(paper(), mode);
    const CatchPlan plan = plan_catch_grasps(nda(), planner_options(sc));
    for (std::uint64_t seed : {0, 1}) {
      SCOPED_TRACE(to_string(mode) + std::string(" seed ") + std::to_string(seed));
      expect_same_trial(run_from_observations(sc, plan, seed), run_trial(sc, nda(), plan, seed));
    }
  }
}

TEST(TrialStepping, TheCallersTargetsReachTheServosAfterTheLatency) {
  const Scenario& sc = ideal();
  Trial trial(sc, nda(), ideal_plan(), 0);
  const Eigen::VectorXd standby = ideal_plan().q_standby;
  const Eigen::VectorXd mine = standby.array() + 0.05;
  const int latency = sc.control.latency_ticks;
  for (int k = 0; k <= latency + 1; ++k) {
    trial.begin_tick();
    trial.end_tick(mine, Eigen::VectorXd(0));
    // After tick k the servos hold the command of tick k - latency.
    const Eigen::VectorXd expected = k < latency ? standby : mine;
    EXPECT_TRUE(trial.world().reference().target().isApprox(expected)) << "tick " << k;
  }
}

TEST(TrialStepping, ObservationVectorCarriesWhatTheControllerSaw) {
  const Scenario sc = in_mode(paper(), Mode::Predictive);
  const CatchPlan plan = plan_catch_grasps(nda(), planner_options(sc));  // both outlive the trial
  Trial trial(sc, nda(), plan, 1);
  Eigen::VectorXd obs(observation_size(nda().n_joints(), 0));
  bool predicted = false;
  for (int k = 0; k < 400; ++k) {
    trial.begin_tick();
    write_observation(trial.observation(), trial.world(), obs);
    const BallObservation& b = trial.observation();
    const BallObservation r = read_ball_observation(obs);
    ASSERT_EQ(r.t, b.t);
    ASSERT_EQ(r.found, b.found);
    if (b.found) {
      ASSERT_EQ(r.position, b.position);
    }
    ASSERT_EQ(r.prediction_valid, b.prediction_valid);
    if (b.prediction_valid) {
      predicted = true;
      ASSERT_EQ(r.t_cross, b.t_cross);
      ASSERT_EQ(r.yz_cross, b.yz_cross);
      ASSERT_EQ(r.vx_cross, b.vx_cross);
    }
    const int n = nda().n_joints();
    ASSERT_EQ(obs.segment(kBallObservationSize, n), trial.world().q());
    ASSERT_EQ(obs.segment(kBallObservationSize + n, n), trial.world().qd());
    trial.end_tick();
  }
  EXPECT_TRUE(predicted);
}

TEST(TrialStepping, CamerasAndImages) {
  Trial paper_trial(paper(), nda(), paper_plan(), 0);
  EXPECT_EQ(paper_trial.cameras(), 1);
  paper_trial.begin_tick();
  const Camera& c = paper_trial.camera(0);
  EXPECT_EQ(paper_trial.image(0).size(), static_cast<std::size_t>(c.width() * c.height() * c.channels()));
  EXPECT_EQ(c.width(), paper().camera.width);
  EXPECT_THROW(paper_trial.image(1), std::invalid_argument);
  EXPECT_THROW(paper_trial.measurement(-1), std::invalid_argument);
  const Scenario predictive = in_mode(paper(), Mode::Predictive);
  const CatchPlan plan = plan_catch_grasps(nda(), planner_options(predictive));
  Trial stereo(predictive, nda(), plan, 0);
  EXPECT_EQ(stereo.cameras(), 2);
}

TEST(TrialStepping, MisuseIsAClearError) {
  Trial trial(ideal(), nda(), ideal_plan(), 0);
  EXPECT_THROW(trial.end_tick(), std::logic_error);  // no tick begun
  trial.begin_tick();
  EXPECT_THROW(trial.begin_tick(), std::logic_error);
  const Eigen::VectorXd q = ideal_plan().q_standby;
  EXPECT_NE(test::message_of([&] { trial.end_tick(Eigen::VectorXd(2), Eigen::VectorXd(0)); }).find("q_target must have"),
            std::string::npos);
  EXPECT_NE(test::message_of([&] { trial.end_tick(q, Eigen::VectorXd(1)); }).find("arm_target must have 0"),
            std::string::npos);
  Eigen::VectorXd bad = q;
  bad(0) = NAN;
  EXPECT_THROW(trial.end_tick(bad, Eigen::VectorXd(0)), std::invalid_argument);
  EXPECT_TRUE(trial.end_tick(q, Eigen::VectorXd(0)));  // the errors left the tick to finish
}

TEST(TrialBatch, StepsAsSingleTrialsDo) {
  const Scenario& sc = paper();
  const CatchPlan& plan = paper_plan();
  const int n = 3, d = observation_size(nda().n_joints(), 0);
  TrialBatch batch(sc, nda(), plan, n, 2);
  EXPECT_EQ(batch.observation_size(), d);
  EXPECT_EQ(batch.action_size(), nda().n_joints());
  VectorXu64 seeds = (VectorXu64(n) << 5, 6, 7).finished();
  std::vector<std::unique_ptr<Trial>> singles;
  TrialOptions seeing;  // as the batch runs them: a policy sees the ball on every tick
  seeing.skip_unread_vision = false;
  for (int i = 0; i < n; ++i) singles.push_back(std::make_unique<Trial>(sc, nda(), plan, seeds(i), seeing));
  RowMatrixXd actions = RowMatrixXd::Zero(n, nda().n_joints()), obs(n, d);
  Eigen::VectorXi outcomes(n);
  VectorXb restart = VectorXb::Constant(n, true);
  Eigen::VectorXd single(d);
  bool ended = false;
  for (int k = 0; !ended; ++k) {
    batch.step(actions, restart, seeds, obs, outcomes);
    restart.setConstant(false);
    for (int i = 0; i < n; ++i) {
      Trial& t = *singles[i];
      const bool running = k == 0 || t.end_tick(actions.row(i).transpose(), Eigen::VectorXd(0));
      if (running) t.begin_tick();
      write_observation(t.observation(), t.world(), single);
      ASSERT_EQ(obs.row(i).transpose(), single) << "trial " << i << " tick " << k;
      ASSERT_EQ(outcomes(i), running ? -1 : static_cast<int>(t.result().outcome));
      ended |= !running;
      restart(i) = !running;
      // Not the controller's: a slow sweep of the targets, different per trial.
      actions.row(i) = (plan.q_standby.array() + 0.3 * std::sin(0.01 * k * (i + 1))).transpose();
    }
  }
  // The ended trials start again on new seeds, the others run on.
  seeds.array() += 10;
  batch.step(actions, restart, seeds, obs, outcomes);
  for (int i = 0; i < n; ++i) {
    if (restart(i)) {
      singles[i] = std::make_unique<Trial>(sc, nda(), plan, seeds(i));
      singles[i]->begin_tick();
    } else {
      ASSERT_TRUE(singles[i]->end_tick(actions.row(i).transpose(), Eigen::VectorXd(0)));
      singles[i]->begin_tick();
    }
    write_observation(singles[i]->observation(), singles[i]->world(), single);
    EXPECT_EQ(obs.row(i).transpose(), single) << "trial " << i << " after the restart";
    EXPECT_EQ(outcomes(i), -1);
  }
}

TEST(TrialBatch, BadCallsAreClearErrors) {
  EXPECT_THROW(TrialBatch(ideal(), nda(), ideal_plan(), 0, 1), std::invalid_argument);
  TrialBatch batch(ideal(), nda(), ideal_plan(), 2, 1);
  RowMatrixXd actions = RowMatrixXd::Zero(2, nda().n_joints()), obs(2, batch.observation_size());
  Eigen::VectorXi outcomes(2);
  const VectorXu64 seeds = VectorXu64::Zero(2);
  const VectorXb none = VectorXb::Constant(2, false), all = VectorXb::Constant(2, true);
  EXPECT_NE(test::message_of([&] { batch.step(actions, none, seeds, obs, outcomes); }).find("trial 0 is not running"),
            std::string::npos);
  RowMatrixXd wrong(2, 3);
  EXPECT_NE(test::message_of([&] { batch.step(wrong, all, seeds, obs, outcomes); }).find("actions must be 2 x"),
            std::string::npos);
  batch.step(actions, all, seeds, obs, outcomes);
  actions(1, 0) = NAN;
  EXPECT_NE(test::message_of([&] { batch.step(actions, none, seeds, obs, outcomes); }).find("row 1 is not finite"),
            std::string::npos);
}
