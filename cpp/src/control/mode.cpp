#include "ndacatch/control/mode.hpp"

#include <stdexcept>

namespace ndacatch {

const char* to_string(Mode mode) {
  switch (mode) {
    case Mode::Paper: return "paper";
    case Mode::Predictive: return "predictive";
    case Mode::Arm: return "arm";
  }
  throw std::invalid_argument("mode: not a Mode value (" + std::to_string(static_cast<int>(mode)) + ")");
}

Mode mode_from_string(const std::string& name) {
  for (Mode m : {Mode::Paper, Mode::Predictive, Mode::Arm})
    if (name == to_string(m)) return m;
  throw std::invalid_argument("mode: must be \"paper\", \"predictive\" or \"arm\", got \"" + name + "\"");
}

}  // namespace ndacatch
