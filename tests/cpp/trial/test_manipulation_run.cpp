#include <gtest/gtest.h>

#include "ndacatch/trial/manipulation_run.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::ideal;
using ndacatch::test::ideal_plan;
using ndacatch::test::nda;

namespace {

// The ideal world with its perfect sensing of the held ball (the controller's
// law alone; the hand's own estimate is tested in estimation/).
ManipulationTrial held_and_moved(const std::vector<std::string>& tasks) {
  Scenario s = ideal();
  s.manipulation.tasks = tasks;
  s.manipulation.sensing = "true";
  return run_manipulation_trial(s, nda(), ideal_plan(), 0);
}

}  // namespace

// The ideal world's nominal throw is caught; a 5 mm commanded translation of
// the held ball then reaches its goal within 1 mm, the ball still held.
TEST(Manipulation, HeldBallInTheIdealWorldFollowsASmallTranslation) {
  for (const std::string task : {"+x", "-z", "+y"}) {
    const ManipulationTrial r = held_and_moved({task});
    ASSERT_EQ(r.trial.outcome, Outcome::Caught);
    ASSERT_TRUE(r.manipulated);
    ASSERT_EQ(r.manipulation.tasks.size(), 1u);
    const TaskResult& t = r.manipulation.tasks[0];
    EXPECT_TRUE(t.held) << task;
    EXPECT_LT(t.final_error, 1e-3) << task;
    EXPECT_TRUE(t.success) << task;
    EXPECT_GT(t.task_time, 0.0) << task;
    EXPECT_LE(t.task_time, ideal().manipulation.budget) << task;
    // The log's achieved pose went the commanded 5 mm.
    const Eigen::RowVectorXd end = r.manipulation.log.achieved.bottomRows(1);
    const int axis = task[1] - 'x';
    EXPECT_NEAR(end(axis), task[0] == '+' ? 0.005 : -0.005, 1e-3) << task;
    EXPECT_GT(t.friction_margin, 0.0) << task;
  }
}

TEST(Manipulation, NotCaughtMeansNoManipulation) {
  Scenario s = ideal();
  s.duration = 0.2;  // ends before the ball arrives
  const ManipulationTrial r = run_manipulation_trial(s, nda(), ideal_plan(), 0);
  EXPECT_NE(r.trial.outcome, Outcome::Caught);
  EXPECT_FALSE(r.manipulated);
  EXPECT_TRUE(r.manipulation.tasks.empty());
}

TEST(Manipulation, ScenarioSectionIsReadWithClearErrors) {
  const Scenario s = load_scenario_string("[manipulation]\ntasks = [\"+x\", \"-rz +y\"]\nbudget = 0.4\n"
                                          "grasps = [\"planned\", \"poorest\"]\n");
  EXPECT_EQ(s.manipulation.tasks.size(), 2u);
  EXPECT_DOUBLE_EQ(s.manipulation.budget, 0.4);
  EXPECT_EQ(s.manipulation.grasps.back(), "poorest");
  using test::scenario_message;
  EXPECT_NE(scenario_message("[manipulation]\nbudjet = 1").find("manipulation.budjet: unknown key"), std::string::npos);
  EXPECT_NE(scenario_message("[manipulation]\ntasks = [\"x\"]").find("step \"x\" has no sign"), std::string::npos);
  EXPECT_NE(scenario_message("[manipulation]\ntasks = [1]").find("manipulation.tasks: must be an array of strings"),
            std::string::npos);
  EXPECT_NE(scenario_message("[manipulation]\nbudget = -1").find("manipulation.budget"), std::string::npos);
}
