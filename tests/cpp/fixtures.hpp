// What several C++ test files share: the shipped NDA Hand, paper.toml (the
// realistic default) and ideal.toml (the ideal world, whose nominal throw is
// one deterministic trajectory: what tests of the pipeline's logic construct
// their cases from) with their catching plans, each loaded once, and the
// message of a rejected call.
#pragma once

#include <gtest/gtest.h>

#include <cmath>

#include <stdexcept>
#include <string>

#include "ndacatch/parsers/scenario_toml.hpp"
#include "ndacatch/parsers/urdf.hpp"
#include "ndacatch/planning/catch_planner.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/trial.hpp"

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

inline bool same_number(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

// Everything two runs of a trial decide, and their true 1 kHz states, equal
// bit for bit (NaN equal to NaN).
inline void expect_same_trial(const TrialResult& a, const TrialResult& b) {
  EXPECT_EQ(a.outcome, b.outcome);
  EXPECT_EQ(a.detail, b.detail);
  EXPECT_EQ(a.candidate, b.candidate);
  EXPECT_EQ(a.candidate_line1, b.candidate_line1);
  for (auto [x, y] : {std::pair{a.t_line1, b.t_line1}, {a.t_line2, b.t_line2}, {a.t_contact, b.t_contact},
                      {a.t_close, b.t_close}, {a.t_arrival, b.t_arrival}, {a.z1, b.z1}, {a.z2, b.z2},
                      {a.sigma_achieved, b.sigma_achieved}, {a.epsilon_achieved, b.epsilon_achieved},
                      {a.catch_point.x(), b.catch_point.x()}, {a.catch_point.z(), b.catch_point.z()},
                      {a.duration, b.duration}})
    EXPECT_TRUE(same_number(x, y)) << x << " != " << y;
  EXPECT_EQ(a.fingers_holding, b.fingers_holding);
  EXPECT_EQ(a.dropped_frames, b.dropped_frames);
  ASSERT_EQ(a.log.t.size(), b.log.t.size());
  EXPECT_EQ(a.log.ball_true, b.log.ball_true);
  EXPECT_EQ(a.log.q, b.log.q);
  EXPECT_EQ(a.log.q_target, b.log.q_target);
  EXPECT_EQ(a.log.phase, b.log.phase);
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
