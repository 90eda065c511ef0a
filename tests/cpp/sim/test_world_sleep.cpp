// WorldOptions::sleep_settled_hand against the same world without it: the
// settled hand sleeps only once it has come to rest under gravity, its pose
// stays where the awake hand converges, a new target or an approaching ball
// wakes it, and the ball flies the same bit for bit.
#include <gtest/gtest.h>

#include "ndacatch/sim/world.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;

namespace {
WorldOptions far_ball(bool sleep) {
  WorldOptions o = test::far_ball_world();
  o.sleep_settled_hand = sleep;
  return o;
}
}  // namespace

TEST(WorldSleep, ASettledHandSleepsWhereTheAwakeHandConverges) {
  World a(nda(), far_ball(false)), s(nda(), far_ball(true));
  int first_asleep = -1;
  for (int k = 0; k < 400; ++k) {
    a.step();
    s.step();
    if (s.hand_asleep() && first_asleep < 0) first_asleep = k;
    ASSERT_FALSE(a.hand_asleep());
    EXPECT_EQ(a.ball_position(), s.ball_position()) << "step " << k;  // bit for bit
    EXPECT_EQ(a.ball_velocity(), s.ball_velocity()) << "step " << k;
  }
  EXPECT_GT(first_asleep, 20) << "placed at rest, the hand sags before it settles";
  EXPECT_LT(first_asleep, 300);
  const double sag = (a.q() - World(nda(), far_ball(false)).q()).cwiseAbs().maxCoeff();
  EXPECT_GT(sag, 1e-6);  // gravity moved the awake hand measurably
  EXPECT_LT((a.q() - s.q()).cwiseAbs().maxCoeff(), 1e-9 * sag + 1e-12);
  EXPECT_EQ(s.qd().cwiseAbs().maxCoeff() < 1e-9, true);
}

TEST(WorldSleep, ANewTargetWakesItAndTheMoveIsTheAwakeHandsMove) {
  World a(nda(), far_ball(false)), s(nda(), far_ball(true));
  a.step(300);
  s.step(300);
  ASSERT_TRUE(s.hand_asleep());
  Eigen::VectorXd target = a.q();
  target(1) += 0.3;
  a.set_joint_targets(target);
  s.set_joint_targets(target);
  s.step();
  EXPECT_FALSE(s.hand_asleep());
  s.step(299);
  a.step(300);
  EXPECT_GT(s.q()(1) - (target(1) - 0.3), 0.25);  // it moved (within its static sag under gravity)
  EXPECT_LT((a.q() - s.q()).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(WorldSleep, AnApproachingBallWakesItBeforeAnyContact) {
  WorldOptions o = far_ball(true);
  World probe(nda(), o);
  probe.step(200);
  ASSERT_TRUE(probe.hand_asleep());
  // Thrown from 0.4 m straight at the palm's side of the hand.
  const Eigen::Vector3d at = probe.hand().link_poses(probe.q())[0].translation();
  o.release.position = at + Eigen::Vector3d(0.4, 0.0, 0.0);
  o.release.velocity = Eigen::Vector3d(-3.0, 0.0, 0.0);
  o.gravity = Eigen::Vector3d::Zero();
  World s(nda(), o), a(nda(), [&] {
    WorldOptions b = o;
    b.sleep_settled_hand = false;
    return b;
  }());
  bool slept = false, touched = false;
  for (int k = 0; k < 200 && !touched; ++k) {
    slept = slept || s.hand_asleep();
    s.step();
    a.step();
    touched = !s.contacts().empty();
    if (touched) EXPECT_FALSE(s.hand_asleep()) << "step " << k;
  }
  EXPECT_TRUE(slept);
  EXPECT_TRUE(touched);
  EXPECT_EQ(a.contacts().empty(), s.contacts().empty());
  EXPECT_LT((a.q() - s.q()).cwiseAbs().maxCoeff(), 1e-8);
}
