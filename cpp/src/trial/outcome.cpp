#include "ndacatch/trial/outcome.hpp"

#include <stdexcept>
#include <string>

namespace ndacatch {
namespace {
constexpr Outcome kAll[] = {Outcome::Caught, Outcome::Missed,    Outcome::BouncedOff, Outcome::Dropped,
                            Outcome::Late,   Outcome::LostTrack, Outcome::OutOfReach, Outcome::Slipped};
}  // namespace

const char* to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::Caught: return "caught";
    case Outcome::Missed: return "missed";
    case Outcome::BouncedOff: return "bounced_off";
    case Outcome::Dropped: return "dropped";
    case Outcome::Late: return "late";
    case Outcome::LostTrack: return "lost_track";
    case Outcome::OutOfReach: return "out_of_reach";
    case Outcome::Slipped: return "slipped";
  }
  throw std::invalid_argument("outcome: not an Outcome value (" + std::to_string(static_cast<int>(outcome)) + ")");
}

Outcome outcome_from_string(const std::string& name) {
  std::string allowed;
  for (Outcome o : kAll) {
    if (name == to_string(o)) return o;
    allowed += allowed.empty() ? "" : o == Outcome::Slipped ? " or " : ", ";
    allowed += std::string("\"") + to_string(o) + "\"";
  }
  throw std::invalid_argument("outcome: must be " + allowed + ", got \"" + name + "\"");
}

}  // namespace ndacatch
