#include <gtest/gtest.h>

#include <Eigen/Core>

#include "ndacatch/control/phase_controller.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::paper;
using ndacatch::test::paper_plan;

TEST(PhaseController, LinesTriggerThePhasesAndPickTheNearestCandidate) {
  PhaseController c(paper_plan(), nda(), paper().control);
  auto obs = [](double t, double x, double z) {
    BallObservation o;
    o.found = true;
    o.t = t;
    o.position = Eigen::Vector3d(x, 0, z);
    return o;
  };
  double t = 0, x = 0.5;
  for (; x > 0.331; x -= 0.002, t += 1e-3) c.update(obs(t, x, -0.05));
  EXPECT_EQ(c.phase(), Phase::Standby);
  EXPECT_EQ(c.targets(), paper_plan().q_standby);
  c.update(obs(t, 0.3295, 0.0071));
  EXPECT_EQ(c.phase(), Phase::Preshape);
  EXPECT_NEAR(c.events().z1, 0.0071, 1e-12);
  EXPECT_EQ(c.events().candidate, 14);  // z_c = 8 mm is nearest to 7.1 mm
  // Beyond the range: clamped to the end candidate.
  x = 0.3295;
  for (; x > 0.151; x -= 0.002, t += 1e-3) c.update(obs(t, x, 0.0));
  c.update(obs(t, 0.1495, -0.05));
  EXPECT_EQ(c.phase(), Phase::Catching);
  EXPECT_EQ(c.events().candidate, 0);
  EXPECT_NE(c.events().candidate, c.events().candidate_line1);  // re-targeted at line 2
  EXPECT_NEAR(c.events().vx_line2, -2.0, 1e-6);
  EXPECT_NEAR(c.events().t_arrival, t + (0.1495 - 0.07) / 2.0, 1e-6);
  // Without measurements the closing still happens at the predicted time.
  BallObservation none;
  for (int i = 0; i < 60; ++i) {
    none.t = t + i * 1e-3;
    c.update(none);
  }
  EXPECT_EQ(c.phase(), Phase::Holding);
  EXPECT_NEAR(c.events().t_close, c.events().t_arrival - paper().control.close_lead, 1.1e-3);
}
