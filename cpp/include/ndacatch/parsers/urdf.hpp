// URDF files -> HandModel (urdfdom). One reader serves the C++ programs and
// Python, so both reject the same bad files with the same messages.
#pragma once

#include <string>

#include "ndacatch/kinematics/hand_model.hpp"

namespace ndacatch {

// Throws std::invalid_argument naming the problem: unparsable XML, a missing
// link, a loop, a joint that is neither revolute, prismatic nor fixed, a
// finger without a fingertip sphere, no fingers, missing limits.
HandModel load_hand_urdf_string(const std::string& xml);
HandModel load_hand_urdf_file(const std::string& path);

// A hand on an arm: the arm's URDF ends in a fixed joint whose child is the
// hand's root link, which only the hand's URDF defines (the hand is
// described once). See compose_urdf().
HandModel load_arm_hand_urdf_files(const std::string& arm_path, const std::string& hand_path);

// The URDF of a hand on an arm: the hand's links and joints appended to the
// arm's robot. Throws std::invalid_argument when either is not a <robot>.
std::string compose_urdf(const std::string& arm_xml, const std::string& hand_xml);

}  // namespace ndacatch
