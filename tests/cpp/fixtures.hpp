// What several C++ test files share: the shipped NDA Hand, paper.toml (the
// realistic default) and ideal.toml (the ideal world, whose nominal throw is
// one deterministic trajectory: what tests of the pipeline's logic construct
// their cases from) with their catching plans, each loaded once, and the
// message of a rejected call.
#pragma once

#include <stdexcept>
#include <string>

#include "ndacatch/parsers/scenario_toml.hpp"
#include "ndacatch/parsers/urdf.hpp"
#include "ndacatch/planning/catch_planner.hpp"
#include "ndacatch/sim/world.hpp"

namespace ndacatch::test {

inline const HandModel& nda() {
  static const HandModel hand = load_hand_urdf_file(NDA_HAND_URDF);
  return hand;
}

inline const Scenario& paper() {
  static const Scenario scenario = load_scenario_file(PAPER_TOML);
  return scenario;
}

// The plan paper.toml's trials use.
inline const CatchPlan& paper_plan() {
  static const CatchPlan plan = plan_catch_grasps(nda(), planner_options(paper()));
  return plan;
}

// paper.toml in predictive mode, and its plan (every lateral row).
inline const Scenario& predictive() {
  static const Scenario scenario = [] {
    Scenario s = paper();
    s.mode = Mode::Predictive;
    return s;
  }();
  return scenario;
}
inline const CatchPlan& predictive_plan() {
  static const CatchPlan plan = plan_catch_grasps(nda(), planner_options(predictive()));
  return plan;
}

inline const Scenario& ideal() {
  static const Scenario scenario = load_scenario_file(IDEAL_TOML);
  return scenario;
}

// The plan ideal.toml's trials use (the same candidates as paper.toml's in paper mode).
inline const CatchPlan& ideal_plan() {
  static const CatchPlan plan = plan_catch_grasps(nda(), planner_options(ideal()));
  return plan;
}

// A world whose ball flies far from the hand and the table: the hand alone, in effect.
inline WorldOptions far_ball_world() {
  WorldOptions o;
  o.release.position = Eigen::Vector3d(1.0, -0.2, 0.5);
  o.release.velocity = Eigen::Vector3d(-0.5, 0.0, 1.0);
  return o;
}

// The what() of the std::invalid_argument that f throws, or "no error".
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

// The error a scenario's TOML text is rejected with, or "no error".
inline std::string scenario_message(const std::string& toml) {
  return message_of([&] { load_scenario_string(toml); });
}

}  // namespace ndacatch::test
