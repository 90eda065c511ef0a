#include <gtest/gtest.h>

#include <stdexcept>

#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/grasp/force_closure.hpp"
#include "ndacatch/grasp/grasp_quality.hpp"
#include "ndacatch/parsers/scenario_toml.hpp"
#include "ndacatch/trial/scenario.hpp"
#include "ndacatch/trial/trial.hpp"
#include "ndacatch/parsers/urdf.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::paper;
using ndacatch::test::paper_plan;
using ndacatch::test::ideal;
using ndacatch::test::ideal_plan;

namespace {
std::string message(const std::string& toml) { return test::scenario_message(toml); }
}  // namespace

TEST(Scenario, PaperFileIsTheSeedSetup) {
  const Scenario& s = paper();
  EXPECT_EQ(s.name, "paper");
  EXPECT_DOUBLE_EQ(s.control.x1, 0.33);
  EXPECT_DOUBLE_EQ(s.control.x2, 0.15);
  EXPECT_DOUBLE_EQ(s.planner.x_c, 0.07);
  EXPECT_EQ(s.planner.z_c.size(), 21u);
  EXPECT_DOUBLE_EQ(s.world.ball.radius, 0.031);
  EXPECT_DOUBLE_EQ(s.camera.rate_hz, 1000.0);
}

TEST(Scenario, BadFilesAreClearErrors) {
  EXPECT_NE(message("colour = 3").find("colour: unknown key"), std::string::npos);
  EXPECT_NE(message("[ball]\nmas = 1").find("ball.mas: unknown key"), std::string::npos);
  EXPECT_NE(message("[ball]\nmass = -1").find("ball.mass"), std::string::npos);
  EXPECT_NE(message("[ball]\nmass = 'heavy'").find("ball.mass: must be a number"), std::string::npos);
  EXPECT_NE(message("[lines]\nx1 = 0.1\nx2 = 0.2").find("x1 > x2 > x3"), std::string::npos);
  EXPECT_NE(message("[camera]\nrate_hz = 500").find("one rate"), std::string::npos);
  EXPECT_NE(message("[release]\nposition = [1, 2]").find("array of 3"), std::string::npos);
  EXPECT_EQ(message("mode = 'magic'"), "scenario: mode: must be \"paper\", \"predictive\" or \"arm\", got \"magic\"");
  EXPECT_EQ(message("mode = 3"), "scenario: mode: must be a string");
  EXPECT_NE(message("mode = 'magic'\ncolour = 3").find("colour: unknown key"), std::string::npos);  // keys first
  EXPECT_EQ(load_scenario_string("mode = 'arm'").mode, Mode::Arm);
  EXPECT_NE(message("[ball\nmass = 1").find("<string>:1"), std::string::npos);
  // 2^32 + 256 would wrap to a valid 256 if narrowed to int unchecked.
  EXPECT_NE(message("[camera]\nwidth = 4294967552").find("camera.width: integer out of range"), std::string::npos)
      << message("[camera]\nwidth = 4294967552");
  // A tiny z step would overflow the int cast of the candidate count (UB: zero candidates); a
  // tiny y step would loop for ever.
  EXPECT_NE(message("[planner]\nz_step = 1e-300").find("more than 1000 candidates"), std::string::npos);
  EXPECT_NE(message("[planner]\ny_min = 0.0\ny_max = 1.0\ny_step = 1e-300").find("more than 50 lateral rows"),
            std::string::npos);
  // Rejected at load, naming the key (the world would reject it at the first trial, without it).
  EXPECT_NE(message("[ball]\nrolling_friction = -1.0").find("ball.rolling_friction"), std::string::npos);
  EXPECT_THROW(load_scenario_file("/nonexistent.toml"), std::invalid_argument);
  // The catching levers.
  EXPECT_NE(message("[control]\nclose_sigma = -1").find("control.close_sigma"), std::string::npos);
  EXPECT_NE(message("[control]\ngrasp_margin = 9").find("control.grasp_margin"), std::string::npos);
  EXPECT_NE(message("[control]\ncatch_bandwidth_hz = 1e4").find("control.catch_bandwidth_hz"), std::string::npos);
  EXPECT_NE(message("[control]\ncatch_damping_ratio = 0").find("control.catch_damping_ratio"), std::string::npos);
  EXPECT_NE(message("[control]\ncatch_squeeze_deg = -1").find("control.catch_squeeze_deg"), std::string::npos);
  EXPECT_NE(message("[control]\nreplan_while_closing = 1").find("control.replan_while_closing: must be true or false"),
            std::string::npos);
  const Scenario levers = load_scenario_string(
      "[control]\nclose_sigma = 1.5\nreplan_while_closing = true\ngrasp_margin = 2\ncatch_bandwidth_hz = 20\n"
      "catch_damping_ratio = 2\ncatch_squeeze_deg = 6");
  EXPECT_EQ(levers.control.close_sigma, 1.5);
  EXPECT_TRUE(levers.control.replan_while_closing);
  EXPECT_EQ(levers.control.grasp_margin, 2.0);
  EXPECT_EQ(levers.control.catch_bandwidth_hz, 20.0);
  EXPECT_EQ(levers.control.catch_damping_ratio, 2.0);
  EXPECT_EQ(levers.control.catch_squeeze_deg, 6.0);
}

TEST(Trial, IdealNominalThrowIsCaughtWithThePlannedGrasp) {
  const TrialResult r = run_trial(ideal(), nda(), ideal_plan(), 1);
  EXPECT_EQ(r.outcome, Outcome::Caught) << r.detail;
  EXPECT_GE(r.candidate, 0);
  EXPECT_NEAR(r.sigma_achieved / r.sigma_planned, 1.0, 0.2);
  const TrialResult again = run_trial(ideal(), nda(), ideal_plan(), 1);
  EXPECT_EQ(again.outcome, r.outcome);
  EXPECT_EQ(again.log.q, r.log.q);
}

TEST(Trial, IdealNominalCatchRecordsTheEpsilonOfTheHeldGrasp) {
  const TrialResult r = run_trial(ideal(), nda(), ideal_plan(), 1);
  ASSERT_EQ(r.outcome, Outcome::Caught) << r.detail;
  ASSERT_EQ(r.held_points.rows(), static_cast<Eigen::Index>(r.fingers_holding.size()));
  const double mu = ideal().world.contact.fingertip.friction;
  const auto quality = [&](QualitySpaces spaces) {
    return grasp_quality(r.held_points, r.held_normals, r.catch_point, ContactModel::HardFinger, mu, 8, std::nullopt,
                         std::nullopt, spaces)
        .epsilon_l1;
  };
  EXPECT_GT(r.epsilon_achieved, 0.0);
  EXPECT_DOUBLE_EQ(r.epsilon_achieved, quality(QualitySpaces::L1Epsilon));
  EXPECT_NEAR(r.epsilon_achieved, quality(QualitySpaces::L1), 1e-9);  // qhull's hull
  // The hull's force closure agrees with the exact LP on the same primitive wrenches.
  const GraspWrenches w = primitive_wrenches(r.held_points, r.held_normals, r.catch_point, ContactModel::HardFinger, mu);
  EXPECT_TRUE(force_closure_lp(w.wrenches).force_closure);
}

TEST(Trial, SteppedTickByTickTheWorldClockAndTheControllerAdvanceTogether) {
  Trial trial(ideal(), nda(), ideal_plan(), 1);
  EXPECT_EQ(trial.ticks(), 0);
  bool preshaped = false;
  while (trial.tick()) {
    ASSERT_NEAR(trial.world().time(), trial.ticks() * ideal().world.dt, 1e-12);
    preshaped = preshaped || trial.controller().phase() != Phase::Standby;
  }
  EXPECT_TRUE(trial.done());
  EXPECT_FALSE(trial.tick());  // a finished trial stays finished
  EXPECT_TRUE(preshaped);
  const TrialResult r = trial.result();
  EXPECT_EQ(r.outcome, Outcome::Caught) << r.detail;
  EXPECT_EQ(r.log.t.size(), trial.ticks());
  EXPECT_NEAR(r.duration, trial.ticks() * ideal().world.dt, 1e-12);
  // The judging tick is hold_time after first contact (referee.hpp).
  EXPECT_NEAR(r.duration, r.t_contact + ideal().control.hold_time, 2 * ideal().world.dt);
}

TEST(Trial, PhaseChangesFollowTheMeasuredCrossings) {
  const TrialResult r = run_trial(ideal(), nda(), ideal_plan(), 2);
  ASSERT_GT(r.log.t.size(), 10);
  // The first tick in pre-shape is the tick the measured x crossed line 1;
  // it happens exactly once.
  int changes = 0;
  for (Eigen::Index i = 1; i < r.log.t.size(); ++i) {
    if (r.log.phase(i) == 1 && r.log.phase(i - 1) == 0) {
      ++changes;
      EXPECT_LE(r.log.ball_measured(i, 0), 0.33);
      EXPECT_GT(r.log.ball_measured(i - 1, 0), 0.33);
      EXPECT_DOUBLE_EQ(r.log.t(i), r.t_line1);
    }
  }
  EXPECT_EQ(changes, 1);
}

TEST(Trial, ConstructedFailuresAreClassified) {
  Scenario s = ideal();
  s.world.release.velocity.y() = 0.06 / 0.45;  // about 60 mm out of the plane at the hand
  EXPECT_EQ(run_trial(s, nda(), ideal_plan(), 3).outcome, Outcome::Missed);
  s = ideal();
  s.control.latency_ticks = 100;  // every command reaches the joints 0.1 s late: still at standby on arrival
  EXPECT_EQ(run_trial(s, nda(), ideal_plan(), 4).outcome, Outcome::Late);
  s = ideal();
  Occluder wall;  // an obstacle between the camera and the flight from x = 0.12 to 0.4 m
  wall.center = Eigen::Vector3d(0.26, -0.3, -0.1);
  wall.size = Eigen::Vector3d(0.28, 0.01, 0.5);
  s.camera.occluders.push_back(wall);
  const TrialResult lost = run_trial(s, nda(), ideal_plan(), 5);
  EXPECT_EQ(lost.outcome, Outcome::LostTrack) << lost.detail;
}
