// The [contact] section's rolling_friction switch: on by default (paper.toml
// keeps Bullet's rolling and spinning friction rows), read for both surfaces,
// carried into every trial's world, and a wrong type an error naming the key.
#include <gtest/gtest.h>

#include "ndacatch/parsers/scenario_toml.hpp"
#include "ndacatch/trial/perturbations.hpp"

#include "fixtures.hpp"

using namespace ndacatch;

TEST(ScenarioContact, RollingFrictionIsOnUnlessSwitchedOff) {
  EXPECT_TRUE(test::paper().world.contact.fingertip.rolling_friction);
  EXPECT_TRUE(test::paper().world.contact.link.rolling_friction);
  const Scenario off = load_scenario_string("[contact]\nrolling_friction = false\n");
  EXPECT_FALSE(off.world.contact.fingertip.rolling_friction);
  EXPECT_FALSE(off.world.contact.link.rolling_friction);
  EXPECT_EQ(test::scenario_message("[contact]\nrolling_friction = 0"),
            "scenario: contact.rolling_friction: must be true or false");
}

// The switch reaches every trial's world through the per-trial draw, which
// rebuilds the contact parameters, and there changes the held ball.
TEST(ScenarioContact, TheRollingFrictionSwitchReachesATrialsWorld) {
  Scenario off = test::paper();
  off.world.contact.fingertip.rolling_friction = off.world.contact.link.rolling_friction = false;
  const TrialDraw draw = draw_perturbations(off, 7);
  const WorldOptions wo = perturbed_world(off, draw, test::paper_plan().q_standby);
  EXPECT_FALSE(wo.contact.fingertip.rolling_friction);
  EXPECT_FALSE(wo.contact.link.rolling_friction);
  EXPECT_EQ(wo.contact.fingertip.friction, draw_perturbations(test::paper(), 7).contact.fingertip.friction);
  const TrialResult with = run_trial(test::paper(), test::nda(), test::paper_plan(), 7);
  const TrialResult without = run_trial(off, test::nda(), test::paper_plan(), 7);
  ASSERT_EQ(with.outcome, Outcome::Caught);
  EXPECT_EQ(with.log.ball_true.topRows(400), without.log.ball_true.topRows(400));  // the same flight
  EXPECT_NE(with.log.ball_true.bottomRows(1), without.log.ball_true.bottomRows(1));  // a different hold
}
