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
  Eigen::VectorXd q = paper_plan().q_standby;
  Eigen::Vector3d ball_velocity{-2, 0, 0};
  bool at(double t, const Eigen::Vector3d& ball, std::vector<WorldContact> contacts) {
    TrueState s;
    s.t = t;
    s.ball = ball;
    s.ball_velocity = ball_velocity;
    s.q = q;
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

TEST(Referee, HeldThenLostIsSlippedAndABriefTouchIsNot) {
  for (const int ticks : {kHeldTicks, kHeldTicks - 1}) {
    Scene s;
    double t = 0.20;
    for (int i = 0; i < ticks; ++i, t += 1e-3) ASSERT_FALSE(s.at(t, kCatch, {finger(0), finger(1)}));
    EXPECT_TRUE(s.at(t, kCatch + Eigen::Vector3d(0.11, 0, 0), {}));
    EXPECT_EQ(s.referee.verdict().outcome, ticks >= kHeldTicks ? Outcome::Slipped : Outcome::BouncedOff) << ticks;
    EXPECT_NEAR(s.referee.verdict().held_time, t - 0.20, 1e-12);
  }
}

TEST(Referee, ContactSpeedOfABallOnAHandAtRestIsTheBallsSpeed) {
  Scene s;
  s.ball_velocity = Eigen::Vector3d(-2.0, 0.3, 0.0);
  EXPECT_FALSE(s.at(0.199, Eigen::Vector3d(0.2, 0, 0), {}));  // the tick before: the ball's velocity
  WorldContact c = finger(1);
  c.point = Eigen::Vector3d(0.05, 0, 0);
  c.normal = Eigen::Vector3d(1, 0, 0);  // into the ball, which flies toward -x
  c.normal_force = 3.0;
  s.ball_velocity.setZero();  // the contact's impulse has stopped it
  EXPECT_FALSE(s.at(0.200, kCatch, {c}));
  const Verdict& v = s.referee.verdict();
  EXPECT_NEAR(v.contact_speed, std::hypot(2.0, 0.3), 1e-12);
  EXPECT_NEAR(v.contact_normal_speed, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(v.peak_impact_force, 3.0);
  EXPECT_EQ(v.first_link, nda().links()[c.link].name);
}

TEST(Referee, ContactSpeedOfAMovingFingerIsThePointJacobiansVelocity) {
  // The finite difference of the link's poses over the tick against J_point * qd.
  const HandModel& hand = nda();
  const int f = 1, link = hand.fingers()[f].tip_link;
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(hand.n_joints());
  for (const int j : hand.fingers()[f].joints) qd(j) = 2.0;  // rad/s: closing
  Scene s;
  s.ball_velocity.setZero();
  EXPECT_FALSE(s.at(0.199, Eigen::Vector3d(0.2, 0, 0), {}));
  s.q += qd * 1e-3;
  WorldContact c = finger(f);
  c.link = link;
  c.point = hand.fingertip_center(s.q, f);
  c.normal = Eigen::Vector3d(0, 0, 1);
  EXPECT_FALSE(s.at(0.200, kCatch, {c}));
  const Eigen::Vector3d expected = hand.point_jacobian(s.q, link, hand.fingers()[f].tip_center) * qd;
  EXPECT_NEAR(s.referee.verdict().contact_speed, expected.norm(), 2e-3 * expected.norm());
  EXPECT_NEAR(s.referee.verdict().contact_normal_speed, expected.z(), 2e-3 * expected.norm());
}
