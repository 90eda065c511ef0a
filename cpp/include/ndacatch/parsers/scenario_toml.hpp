// Scenario TOML files. One parser serves the C++ app and Python, so both
// reject the same bad files the same way.
#pragma once

#include <string>

#include "ndacatch/trial/scenario.hpp"

namespace ndacatch {

// Throws std::invalid_argument naming the key for unknown keys, wrong types
// and impossible values; the file's path and line for TOML syntax errors.
Scenario load_scenario_file(const std::string& path);
Scenario load_scenario_string(const std::string& toml, const std::string& source = "<string>");

}  // namespace ndacatch
