#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ndacatch/trial/outcome.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::message_of;

TEST(Outcome, StringsRoundTrip) {
  const Outcome all[] = {Outcome::Caught, Outcome::Missed,    Outcome::BouncedOff, Outcome::Dropped,
                         Outcome::Late,   Outcome::LostTrack, Outcome::OutOfReach, Outcome::Slipped};
  const char* names[] = {"caught", "missed", "bounced_off", "dropped", "late", "lost_track", "out_of_reach", "slipped"};
  for (int i = 0; i < 8; ++i) {
    EXPECT_STREQ(to_string(all[i]), names[i]);
    EXPECT_EQ(outcome_from_string(names[i]), all[i]);
  }
}

TEST(Outcome, BadStringsNameTheValueAndTheAllowedOnes) {
  EXPECT_EQ(message_of([] { outcome_from_string("won"); }),
            "outcome: must be \"caught\", \"missed\", \"bounced_off\", \"dropped\", \"late\", \"lost_track\", "
            "\"out_of_reach\" or \"slipped\", got \"won\"");
  EXPECT_THROW(outcome_from_string("bounced off"), std::invalid_argument);
  EXPECT_THROW(to_string(static_cast<Outcome>(-1)), std::invalid_argument);
}
