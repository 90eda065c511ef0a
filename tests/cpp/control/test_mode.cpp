#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ndacatch/control/mode.hpp"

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
