// The catching strategy of a trial. Strings ("paper", "predictive", "arm")
// exist only where a scenario file, a command line or a record is read or
// written.
#pragma once

#include <string>

namespace ndacatch {

// Paper: the seed's strategy (one camera, the plane y = 0). Predictive:
// stereo, a ballistic estimator and lateral candidates. Arm: predictive with
// the hand on an arm that carries it to the predicted crossing.
enum class Mode { Paper, Predictive, Arm };

const char* to_string(Mode mode);
// Throws std::invalid_argument naming the bad value and the allowed ones.
Mode mode_from_string(const std::string& name);

// Predictive and arm modes see the ball in 3D and predict its crossing.
inline bool predicts(Mode mode) { return mode != Mode::Paper; }

}  // namespace ndacatch
