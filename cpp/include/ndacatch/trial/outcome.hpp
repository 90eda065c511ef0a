// How a catching trial ended, as the referee judged it on the true state
// (see referee.hpp for each outcome's rule). Strings exist only where a
// record or a report is written or read.
#pragma once

#include <string>

namespace ndacatch {

enum class Outcome { Caught, Missed, BouncedOff, Dropped, Late, LostTrack, OutOfReach, Slipped };

// "caught", "missed", "bounced_off", "dropped", "late", "lost_track", "out_of_reach", "slipped".
const char* to_string(Outcome outcome);
// Throws std::invalid_argument naming the bad value and the allowed ones.
Outcome outcome_from_string(const std::string& name);

}  // namespace ndacatch
