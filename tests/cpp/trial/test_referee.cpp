#include <gtest/gtest.h>

#include "ndacatch/control/phase_controller.hpp"
#include "ndacatch/parsers/scenario_toml.hpp"
#include "ndacatch/parsers/urdf.hpp"
#include "ndacatch/trial/referee.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::paper;
using ndacatch::test::paper_plan;

namespace {

WorldContact finger(int f) {
  WorldContact c;
  c.body = "finger";
  c.link = 10 + f;
  c.finger = f;
  return c;
}
WorldContact table() {
  WorldContact c;
  c.body = "table";
  return c;
}

// Constructed true states at the catch point, touching what `contacts` says.
struct Scene {
  Referee referee{paper(), nda(), paper_plan()};
  PhaseController controller{paper_plan(), nda(), paper().control};
  bool at(double t, const Eigen::Vector3d& ball, std::vector<WorldContact> contacts) {
    TrueState s;
    s.t = t;
    s.ball = ball;
    s.ball_velocity = Eigen::Vector3d(-2, 0, 0);
    s.q = paper_plan().q_standby;
    s.contacts = std::move(contacts);
    s.hand = &nda();
    return referee.observe(s, controller);
  }
};
const Eigen::Vector3d kCatch(0.07, 0, 0);
}  // namespace

TEST(Referee, BallTouchingTheTableAfterTheHandIsDropped) {
  Scene s;
  EXPECT_FALSE(s.at(0.10, Eigen::Vector3d(0.3, 0, 0), {}));
  EXPECT_FALSE(s.at(0.20, kCatch, {finger(0), finger(1)}));
  EXPECT_TRUE(s.at(0.21, kCatch, {finger(0), table()}));
  EXPECT_EQ(s.referee.verdict().outcome, Outcome::Dropped);
  EXPECT_DOUBLE_EQ(s.referee.verdict().t_contact, 0.20);
}

TEST(Referee, BallLeavingFromBetweenTwoFingersBouncedOff) {
  Scene s;
  EXPECT_FALSE(s.at(0.20, kCatch, {finger(1), finger(2)}));
  EXPECT_TRUE(s.at(0.25, kCatch + Eigen::Vector3d(-0.11, 0, 0.02), {}));
  EXPECT_EQ(s.referee.verdict().outcome, Outcome::BouncedOff);
}

TEST(Referee, GlancingOffOneFingerIsAMiss) {
  Scene s;
  EXPECT_FALSE(s.at(0.20, kCatch, {finger(1)}));
  EXPECT_TRUE(s.at(0.25, kCatch + Eigen::Vector3d(-0.11, 0, 0), {}));
  EXPECT_EQ(s.referee.verdict().outcome, Outcome::Missed);
}

TEST(Referee, HeldByTheThumbAndAFingerAtTheJudgingTimeIsCaught) {
  Scene s;
  const double hold = paper().control.hold_time;
  EXPECT_FALSE(s.at(0.20, kCatch, {finger(0), finger(1)}));
  EXPECT_FALSE(s.at(0.20 + hold / 2, kCatch, {finger(0), finger(1)}));
  EXPECT_TRUE(s.at(0.20 + hold, kCatch, {finger(0), finger(1)}));
  EXPECT_EQ(s.referee.verdict().outcome, Outcome::Caught);
  EXPECT_EQ(s.referee.verdict().fingers_holding, (std::vector<int>{0, 1}));
  EXPECT_EQ(s.referee.judge(s.controller.events()), Outcome::Caught);  // whatever the controller did
}

TEST(Referee, NoLineTwoDecisionWhileTheBallCrossedItIsLostTrack) {
  Scene s;
  EXPECT_FALSE(s.at(0.20, Eigen::Vector3d(0.1, 0, 0), {}));  // past line 2, the controller still in standby
  EXPECT_TRUE(std::isfinite(s.referee.verdict().lateral_deviation));
  EXPECT_EQ(s.referee.judge(s.controller.events()), Outcome::LostTrack);
  EXPECT_EQ(s.referee.verdict().detail, "no measurement at line 1");
}

TEST(Referee, ABallThatNeverArrivesIsMissedWhateverTheControllerDid) {
  // Before line 2 nothing is decided; the same state past line 2 without a line-2 decision is
  // lost track (above), so only the ball's never arriving makes this a miss.
  Scene s;
  EXPECT_FALSE(s.at(0.20, Eigen::Vector3d(0.4, 0, 0), {}));
  EXPECT_FALSE(std::isfinite(s.referee.verdict().lateral_deviation));  // line 2 never crossed
  EXPECT_TRUE(std::isnan(s.referee.verdict().t_contact));
  EXPECT_EQ(s.referee.judge(s.controller.events()), Outcome::Missed);
  EXPECT_EQ(s.referee.verdict().detail, "");
}
