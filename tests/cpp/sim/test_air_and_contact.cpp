// The realistic world's ball: air drag and Magnus lift in flight, and pair
// restitution and friction on the hand, each measured in the Bullet world
// against an independent expectation.
#include <gtest/gtest.h>

#include <cmath>

#include "ndacatch/sim/aerodynamics.hpp"
#include "ndacatch/sim/table_bounce.hpp"
#include "ndacatch/sim/world.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;

namespace {

AirParams still_air() {
  AirParams a;
  a.density = 1.204;
  return a;
}

// The hand with every finger bent back out of the palm's way (joint 1 at 0).
Eigen::VectorXd fingers_back() {
  const Eigen::MatrixX2d L = nda().joint_limits();
  Eigen::VectorXd q = L.col(0);
  for (const auto& f : nda().fingers()) q(f.joints[0]) = 0.0;
  return q;
}

// A ball thrown at the palm's face (x = 0, facing +x) without gravity.
WorldOptions toward_palm(const Eigen::Vector3d& velocity, const ContactMaterial& link) {
  WorldOptions o;
  o.gravity.setZero();
  o.q_initial = fingers_back();
  o.contact.link = link;
  o.release.position = Eigen::Vector3d(0.10, 0.0, 0.0);
  o.release.velocity = velocity;
  o.release.spin.setZero();
  return o;
}

}  // namespace

TEST(Aerodynamics, DragOpposesTheVelocityWithTheQuadraticLaw) {
  const AirParams a = still_air();
  const Eigen::Vector3d v(-2.0, 0.5, 1.0);
  const Eigen::Vector3d f = aerodynamic_force(a, 0.031, v, Eigen::Vector3d::Zero());
  const double expected = 0.5 * 1.204 * 0.47 * M_PI * 0.031 * 0.031 * v.squaredNorm();
  EXPECT_NEAR(f.norm(), expected, 1e-12);
  EXPECT_NEAR(f.normalized().dot(v.normalized()), -1.0, 1e-12);
  EXPECT_NEAR(drag_per_speed(a, 0.031, 0.05) * 0.05 * v.squaredNorm(), expected, 1e-12);
}

TEST(Aerodynamics, MagnusLiftIsPerpendicularAndLevelsOff) {
  const AirParams a = still_air();
  const Eigen::Vector3d v(-2.0, 0.0, 0.0);
  const double q_area = 0.5 * 1.204 * M_PI * 0.031 * 0.031 * 4.0;
  for (double w_y : {2.0, 5.0, 64.5}) {  // spin parameters 0.031, 0.078, 1.0
    const Eigen::Vector3d w(0.0, -w_y, 0.0);
    const Eigen::Vector3d lift = aerodynamic_force(a, 0.031, v, w) - aerodynamic_force(a, 0.031, v, Eigen::Vector3d::Zero());
    const double S = 0.031 * w_y / 2.0;
    EXPECT_NEAR(lift.norm(), q_area * std::min(1.5 * S, 0.25), 1e-12) << "S = " << S;
    EXPECT_NEAR(lift.dot(v), 0.0, 1e-12);
    EXPECT_NEAR(lift.dot(w), 0.0, 1e-12);
    EXPECT_LT(lift.z(), 0.0);  // a ball rolling toward -x (topspin) is pushed down: w x v along -z
  }
  // Spin about the velocity gives no lift; no air, no force.
  EXPECT_NEAR((aerodynamic_force(a, 0.031, v, Eigen::Vector3d(30, 0, 0)) -
               aerodynamic_force(a, 0.031, v, Eigen::Vector3d::Zero())).norm(), 0.0, 1e-12);
  EXPECT_EQ(aerodynamic_force(AirParams{}, 0.031, v, Eigen::Vector3d(0, 30, 0)), Eigen::Vector3d::Zero());
}

TEST(Aerodynamics, WorldFlightMatchesAnRk4OfTheSameForces) {
  WorldOptions o;
  o.air = still_air();
  o.release.position = Eigen::Vector3d(1.0, -0.2, 0.5);
  o.release.velocity = Eigen::Vector3d(-2.5, 0.3, 1.5);
  o.release.spin = Eigen::Vector3d(0.0, -80.0, 0.0);
  World w(nda(), o);
  WorldOptions calm = o;
  calm.air.density = 0.0;
  World still(nda(), calm);
  const double m = o.ball.mass, r = o.ball.radius, dt = 1e-4;
  const Eigen::Vector3d g = o.gravity, spin = o.release.spin;  // torque-free: the spin stays
  Eigen::Vector3d p = o.release.position, v = o.release.velocity;
  const auto acc = [&](const Eigen::Vector3d& vel) -> Eigen::Vector3d { return g + aerodynamic_force(o.air, r, vel, spin) / m; };
  for (int i = 0; i < 3000; ++i) {  // 0.3 s
    const Eigen::Vector3d k1v = acc(v), k1p = v;
    const Eigen::Vector3d k2v = acc(v + 0.5 * dt * k1v), k2p = v + 0.5 * dt * k1v;
    const Eigen::Vector3d k3v = acc(v + 0.5 * dt * k2v), k3p = v + 0.5 * dt * k2v;
    const Eigen::Vector3d k4v = acc(v + dt * k3v), k4p = v + dt * k3v;
    p += dt / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  w.step(300);
  still.step(300);
  // The air moves the ball by centimetres over 0.3 s; Bullet's semi-implicit
  // Euler at 1 ms differs from the exact path by g t dt / 2 = 1.5 mm.
  const Eigen::Vector3d air_shift = w.ball_position() - still.ball_position();
  EXPECT_GT(air_shift.norm(), 5e-3);
  EXPECT_LT((w.ball_position() - p).norm(), 1.6e-3);
  EXPECT_LT((w.ball_velocity() - v).norm(), 2e-3);
}

TEST(ContactMaterials, ReboundOffThePalmFollowsThePairRestitution) {
  for (double e : {0.0, 0.5, 0.8}) {
    World w(nda(), toward_palm(Eigen::Vector3d(-2.0, 0, 0), ContactMaterial{e, 0.6}));
    w.step(100);
    // Bullet's position correction adds erp * depth / dt (0.02 * ~1 mm / 1 ms).
    EXPECT_NEAR(w.ball_velocity().x() / 2.0, e, 0.015) << "e = " << e;
    EXPECT_NEAR(w.ball_velocity().y(), 0.0, 1e-6);
  }
}

TEST(ContactMaterials, FrictionOnTheHandIsThePairValue) {
  // An oblique hit without spin (sliding along y): frictionless keeps the
  // tangential velocity; enough friction stops the contact point's slip,
  // which leaves a solid sphere at 5/7 of it (impulse 2/7 m v_t), as on the table.
  const Eigen::Vector3d v(-2.0, 1.0, 0.0);
  auto after_hit = [&](double friction) {
    WorldOptions o = toward_palm(v, ContactMaterial{0.5, friction});
    o.release.position.y() = -0.03;
    World w(nda(), o);
    w.step(60);  // the palm is met at 35 ms
    return w.ball_velocity();
  };
  const Eigen::Vector3d slippery = after_hit(0.0), grippy = after_hit(1.5);
  EXPECT_NEAR(slippery.y(), 1.0, 1e-6);
  EXPECT_NEAR(grippy.y(), 5.0 / 7.0, 0.05);
  EXPECT_NEAR(slippery.x(), 1.0, 0.025);  // both bounced at e = 0.5 (plus erp * depth / dt)
  EXPECT_NEAR(grippy.x(), 1.0, 0.025);
}

TEST(ContactMaterials, FingertipsAndLinksHaveTheirOwn) {
  // A ball thrown straight at the thumb's fingertip (fingers bent back): the
  // finger recoils, so the rebound is below e v, but it follows the
  // fingertip's restitution, not the links'.
  const Eigen::VectorXd q = fingers_back();
  const Eigen::Vector3d tip = nda().fingertip_center(q, 0);
  auto rebound = [&](double tip_e, double link_e) {
    WorldOptions o = toward_palm(Eigen::Vector3d(-2.0, 0, 0), ContactMaterial{link_e, 0.6});
    o.release.position = tip + Eigen::Vector3d(0.1, 0.0, 0.0);
    o.contact.fingertip.restitution = tip_e;
    World w(nda(), o);
    std::string first;
    for (int i = 0; i < 80; ++i) {
      w.step();
      for (const auto& c : w.contacts())
        if (first.empty()) first = c.body;
    }
    EXPECT_EQ(first, nda().links()[nda().fingers()[0].tip_link].name);
    return w.ball_velocity().x();
  };
  EXPECT_GT(rebound(0.9, 0.0), rebound(0.0, 0.9) + 0.2);
}

TEST(ContactMaterials, WithoutRollingFrictionTheSpinAboutTheNormalIsKept) {
  // A ball spinning about the palm's normal (x) thrown onto it: Coulomb
  // friction at one point has no moment about the normal, so only the
  // spinning-friction row slows the spin, by at most its combined
  // coefficient (the ball's times the collider's friction) times the normal
  // impulse m v, over the inertia.
  const double w0 = 50.0;
  auto spin_after = [&](bool rolling) {
    WorldOptions o = toward_palm(Eigen::Vector3d(-2.0, 0, 0), ContactMaterial{0.0, 0.6, rolling});
    o.release.spin = Eigen::Vector3d(w0, 0.0, 0.0);
    World w(nda(), o);
    w.step(80);
    return w.ball_spin().x();
  };
  const BallParams b;
  const double most = b.spinning_friction * b.friction * b.mass * 2.0 / (b.inertia_factor * b.mass * b.radius * b.radius);
  EXPECT_NEAR(spin_after(false), w0, 1e-9);
  const double slowed = w0 - spin_after(true);
  EXPECT_GT(slowed, 0.2 * most);
  EXPECT_LT(slowed, 1.5 * most);
}

TEST(TableBounce, HollowBallLeavesAtOneOverOnePlusK) {
  // A non-spinning ball sliding onto a grippy table stops slipping: v_t' = v_t / (1 + k).
  for (double k : {0.4, 0.58, 2.0 / 3.0}) {
    TableSurface t;
    t.friction = 5.0;
    t.inertia_factor = k;
    BallState b;
    b.position = Eigen::Vector3d(0.0, 0.0, t.top_z + 0.031 - 1e-4);
    b.velocity = Eigen::Vector3d(-2.0, 0.0, -1.0);
    resolve_table_contact(b, t, 0.05, 0.031, 1e-3, 9.81);
    EXPECT_NEAR(b.velocity.x(), -2.0 / (1.0 + k), 1e-12) << "k = " << k;
    EXPECT_NEAR(b.velocity.x() - b.spin.y() * 0.031, 0.0, 1e-9);  // the contact point no longer slips
  }
}
