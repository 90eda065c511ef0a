#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ndacatch/control/mode.hpp"
#include "ndacatch/trial/outcome.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::message_of;

TEST(Mode, StringsRoundTrip) {
  for (Mode m : {Mode::Paper, Mode::Predictive, Mode::Arm}) EXPECT_EQ(mode_from_string(to_string(m)), m);
  EXPECT_STREQ(to_string(Mode::Paper), "paper");
  EXPECT_STREQ(to_string(Mode::Predictive), "predictive");
  EXPECT_STREQ(to_string(Mode::Arm), "arm");
  EXPECT_FALSE(predicts(Mode::Paper));
  EXPECT_TRUE(predicts(Mode::Predictive));
  EXPECT_TRUE(predicts(Mode::Arm));
}

TEST(Mode, BadStringsNameTheValueAndTheAllowedOnes) {
  EXPECT_EQ(message_of([] { mode_from_string("magic"); }),
            "mode: must be \"paper\", \"predictive\" or \"arm\", got \"magic\"");
  EXPECT_THROW(mode_from_string("Paper"), std::invalid_argument);  // case matters, as in TOML
  EXPECT_THROW(mode_from_string(""), std::invalid_argument);
  EXPECT_THROW(to_string(static_cast<Mode>(7)), std::invalid_argument);
}

TEST(Outcome, StringsRoundTrip) {
  const Outcome all[] = {Outcome::Caught, Outcome::Missed,    Outcome::BouncedOff, Outcome::Dropped,
                         Outcome::Late,   Outcome::LostTrack, Outcome::OutOfReach};
  const char* names[] = {"caught", "missed", "bounced_off", "dropped", "late", "lost_track", "out_of_reach"};
  for (int i = 0; i < 7; ++i) {
    EXPECT_STREQ(to_string(all[i]), names[i]);
    EXPECT_EQ(outcome_from_string(names[i]), all[i]);
  }
}

TEST(Outcome, BadStringsNameTheValueAndTheAllowedOnes) {
  EXPECT_EQ(message_of([] { outcome_from_string("won"); }),
            "outcome: must be \"caught\", \"missed\", \"bounced_off\", \"dropped\", \"late\", \"lost_track\" or "
            "\"out_of_reach\", got \"won\"");
  EXPECT_THROW(outcome_from_string("bounced off"), std::invalid_argument);
  EXPECT_THROW(to_string(static_cast<Outcome>(-1)), std::invalid_argument);
}
