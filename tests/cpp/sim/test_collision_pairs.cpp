// The broadphase's pairs: the hand's links pair with the ball only. Hand-hand
// pairs (self-collision is off, so Bullet's narrowphase would reject them)
// and hand-backdrop pairs are filtered out; no ball pair is.
#include <gtest/gtest.h>

#include <string>

#include "ndacatch/sim/world.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::paper;

namespace {
bool is_ball_pair(const std::pair<std::string, std::string>& p) { return p.first == "ball" || p.second == "ball"; }
bool has_pair(const World& w, const std::string& body) {
  for (const auto& p : w.overlapping_pairs())
    if (is_ball_pair(p) && (p.first == body || p.second == body)) return true;
  return false;
}
}  // namespace

TEST(CollisionPairs, EveryPairIsTheBallsAndTheBallMeetsEveryFingertip) {
  const HandModel& hand = nda();
  World w(hand, paper().world);
  for (const auto& f : hand.fingers()) {
    // The ball on the fingertip sphere's centre: its box overlaps the tip's.
    const Eigen::Vector3d tip = hand.link_poses(w.q())[f.tip_link] * f.tip_center;
    w.set_ball(tip + Eigen::Vector3d(0.0, 0.0, 0.03), Eigen::Vector3d::Zero());
    w.step();
    for (const auto& p : w.overlapping_pairs()) EXPECT_TRUE(is_ball_pair(p)) << p.first << " - " << p.second;
    EXPECT_TRUE(has_pair(w, hand.links()[f.tip_link].name)) << hand.links()[f.tip_link].name;
  }
}

TEST(CollisionPairs, ABallHeldInTheHandTouchesItsLinks) {
  const HandModel& hand = nda();
  World w(hand, paper().world);
  const auto& f = hand.fingers()[0];
  const Eigen::Vector3d tip = hand.link_poses(w.q())[f.tip_link] * f.tip_center;
  // Resting on the fingertip from above: Bullet reports a contact with it.
  w.set_ball(tip + Eigen::Vector3d(0.0, 0.0, f.tip_radius + paper().world.ball.radius - 1e-4), Eigen::Vector3d::Zero());
  w.step();
  bool touched = false;
  for (const auto& c : w.contacts()) touched = touched || c.link == f.tip_link;
  EXPECT_TRUE(touched);
}
