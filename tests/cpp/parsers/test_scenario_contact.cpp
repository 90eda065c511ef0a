// The [contact] section's rolling_friction switch: on by default (paper.toml
// keeps Bullet's rolling and spinning friction rows), read for both surfaces,
// and a wrong type an error naming the key.
#include <gtest/gtest.h>

#include "ndacatch/parsers/scenario_toml.hpp"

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
