// The catching stage as built (docs/nda_arm.md, docs/realism.md (Actuators)):
// stages that carry their mass budget on real linear motors, and the
// acceleration they really have, measured on the simulated arm joints.
#include <gtest/gtest.h>

#include <cmath>

#include "ndacatch/parsers/urdf.hpp"
#include "ndacatch/sim/world.hpp"

#include "fixtures.hpp"
#include "realistic_actuators.hpp"

using namespace ndacatch;

namespace {
const HandModel& arm_hand() {
  static const HandModel h = load_arm_hand_urdf_files(NDA_ARM_URDF, NDA_HAND_URDF);
  return h;
}

WorldOptions stage(bool realistic) {
  WorldOptions o = test::far_ball_world();
  if (realistic) {
    o.motor = test::realistic_motors();
    o.arm = test::realistic_arm();
  }
  return o;
}

// The largest acceleration of any linear stage over the move, each the
// change of the simulated velocity over 10 ms (as the referee records it);
// the settling: the first time within 1 mm of the target, and the largest
// distance from it after `settled_after` seconds.
struct Move {
  double peak_acceleration = 0, final_error = 0, settle_time = -1, late_error = 0;
  double late_ripple = 0;  // the largest peak-to-peak swing of a joint after settled_after: the ringing
};
Move move_to(const Eigen::Vector3d& target, const WorldOptions& o, double settled_after = 0.2) {
  World w(arm_hand(), o);
  w.set_arm_targets(target);
  std::vector<Eigen::VectorXd> v(11, w.arm_qd());  // at rest before the move
  Move m;
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(target.size(), INFINITY), hi = -lo;
  for (int i = 0; i < 400; ++i) {
    w.step();
    v.push_back(w.arm_qd());
    for (int k : {0, 1}) m.peak_acceleration = std::max(m.peak_acceleration, std::abs(v.back()(k) - v[v.size() - 11](k)) / 0.01);
    if (m.settle_time < 0 && (w.arm_q() - target).norm() < 1e-3) m.settle_time = w.time();
    if (w.time() >= settled_after) {
      m.late_error = std::max(m.late_error, (w.arm_q() - target).norm());
      lo = lo.cwiseMin(w.arm_q());
      hi = hi.cwiseMax(w.arm_q());
    }
  }
  m.late_ripple = (hi - lo).maxCoeff();
  m.final_error = (w.arm_q() - target).norm();
  return m;
}
Move move_to(const Eigen::Vector3d& target, bool realistic) { return move_to(target, stage(realistic)); }

// The realistic stage with the z stage's first structural mode.
WorldOptions with_mode(double hz, double damping, bool shaped) {
  WorldOptions o = stage(true);
  o.arm.mode_hz = hz;
  o.arm.mode_damping = damping;
  o.arm.input_shaping = shaped;
  return o;
}

// A decaying oscillation's frequency (Hz) and damping ratio from its
// successive maxima and minima: the period from the maxima's times (each
// refined by a parabola through its three samples), the log decrement from
// peak-to-peak swings, which do not depend on where the oscillation is centred.
struct Ring {
  double hz = 0, damping = 0;
};
Ring ring_of(const std::vector<double>& z, double dt) {
  std::vector<double> t_max, swing;
  double last_min = NAN;
  for (std::size_t i = 1; i + 1 < z.size(); ++i) {
    if (z[i] < z[i - 1] && z[i] <= z[i + 1]) last_min = z[i];
    if (!(z[i] > z[i - 1] && z[i] >= z[i + 1]) || std::isnan(last_min)) continue;
    const double curve = z[i - 1] - 2 * z[i] + z[i + 1];
    t_max.push_back((i + 0.5 * (z[i - 1] - z[i + 1]) / curve) * dt);
    swing.push_back(z[i] - last_min);
  }
  Ring r;
  const std::size_t n = t_max.size() - 1;
  r.hz = n / (t_max.back() - t_max.front());
  const double delta = std::log(swing.front() / swing.back()) / n;
  r.damping = delta / std::sqrt(4 * M_PI * M_PI + delta * delta);
  r.hz /= std::sqrt(1 - r.damping * r.damping);  // the undamped frequency from the damped one
  return r;
}
}  // namespace

// A move across the catch plane of the kind a catch asks for (100 mm sideways,
// 30 mm up): without the drives, the stage's profile lands on moving targets
// with a velocity jump and the servo overshoots, above the 50 m/s^2 limit; with
// them the measured acceleration stays within it, and the heavier stages
// (the mass budget) still come within 1 mm of it in about the bang-bang time
// of the profile (2 sqrt(0.099 / 42.5) = 97 ms at 85 % of the limit) and hold
// the hand against gravity.
TEST(ArmDrives, MeasuredAccelerationStaysWithinTheLimit) {
  const Eigen::Vector3d target(0.1, 0.03, 0.0);
  const Move ideal = move_to(target, false), real = move_to(target, true);
  std::printf("arm move: peak 10 ms acceleration %.1f m/s^2 ideal, %.1f realistic; settled in %.3f / %.3f s\n",
              ideal.peak_acceleration, real.peak_acceleration, ideal.settle_time, real.settle_time);
  const double limit = WorldOptions{}.servo.arm_linear_acceleration;
  EXPECT_LE(real.peak_acceleration, limit);
  EXPECT_GT(real.settle_time, 0.07);
  EXPECT_LT(real.settle_time, 0.097 + 0.05);
  EXPECT_LT(real.final_error, 5e-4);
}

// The mass budget reaches the simulated stages: the same move of a stage
// whose force limit cannot accelerate its budget at the limit is slower.
TEST(ArmDrives, TheStagesCarryTheirMassBudget) {
  WorldOptions o = stage(true);
  o.motor.arm_y.peak_torque = 100.0;  // N: 16 m/s^2 for the 6.2 kg the y stage moves
  World w(arm_hand(), o);
  w.set_arm_targets(Eigen::Vector3d(0.1, 0.0, 0.0));
  double v_max = 0, prev = 0, a_max = 0;
  for (int i = 0; i < 100; ++i) {
    w.step();
    a_max = std::max(a_max, (w.arm_qd()(0) - prev) / w.options().dt);
    prev = w.arm_qd()(0);
    v_max = std::max(v_max, w.arm_qd()(0));
  }
  const double moving = 1.0 + o.arm.y_added_mass + 0.8 + o.arm.z_added_mass + 0.3 + 0.6;  // URDF links + budget
  std::printf("y stage with a 100 N drive: peak acceleration %.1f m/s^2 (100 N / %.1f kg = %.1f)\n", a_max, moving,
              100.0 / moving);
  EXPECT_NEAR(a_max, (100.0 - o.motor.arm_y.coulomb_friction) / moving, 0.15 * 100.0 / moving);
}

TEST(ArmDrives, BadArmParametersNameTheKey) {
  WorldOptions o = stage(true);
  o.arm.mode_hz = 40;
  o.arm.z_added_mass = 0;
  EXPECT_EQ(test::message_of([&] { validate(o); }),
            "arm.z_added_mass must be > 0 with a structural mode (it is the mode's drive side)");
  o = stage(true);
  o.arm.mode_damping = -0.1;
  EXPECT_EQ(test::message_of([&] { validate(o); }), "arm.mode_damping must be in [0, 0.9]");
}

// The mode as a tap test measures it: an unshaped 5 mm step of the z stage
// leaves the hand ringing on the carriage its drive holds; the hand's
// simulated position rings at the set frequency and decays at the set
// damping ratio (log decrement), within 5 %.
TEST(ArmDrives, TheHandRingsAtTheStructuralModeOnAHeldCarriage) {
  for (const auto& [hz, damping] : {std::pair{40.0, 0.02}, std::pair{60.0, 0.05}}) {
    World w(arm_hand(), with_mode(hz, damping, false));
    w.set_arm_targets(Eigen::Vector3d(0.0, 0.005, 0.0));
    w.step(60);  // the 22 ms move, and the drive's position loop settled
    std::vector<double> z;
    for (int i = 0; i < 300; ++i) {
      w.step();
      z.push_back(w.arm_q()(1));
    }
    const Ring r = ring_of(z, w.options().dt);
    std::printf("mode %.0f Hz / %.3f: the hand rings at %.2f Hz, damping %.4f\n", hz, damping, r.hz, r.damping);
    EXPECT_NEAR(r.hz, hz, 0.05 * hz);
    EXPECT_NEAR(r.damping, damping, 0.05 * damping);
  }
}

// The catch's kind of move (100 mm sideways, 30 mm up) with the mode: the
// ZV shaper leaves the hand without residual vibration, its measured 10 ms
// acceleration within the 50 m/s^2 limit, and it settles within 1 mm of the
// target; unshaped, the same move leaves it ringing.
TEST(ArmDrives, AShapedMoveLeavesTheModeAtRest) {
  const Eigen::Vector3d target(0.1, 0.03, 0.0);
  const double settled = 0.097 + 0.0125 + 0.04;  // the profile, the shaper's delay, the drive's position loop
  const Move shaped = move_to(target, with_mode(40, 0.02, true), settled);
  const Move unshaped = move_to(target, with_mode(40, 0.02, false), settled);
  std::printf("arm move with a 40 Hz mode: peak 10 ms acceleration %.1f m/s^2 shaped, %.1f unshaped; "
              "after %.3f s within %.3f mm / %.3f mm, ringing %.3f mm / %.3f mm peak to peak; settled (1 mm) at "
              "%.3f s / %.3f s\n",
              shaped.peak_acceleration, unshaped.peak_acceleration, settled, 1e3 * shaped.late_error,
              1e3 * unshaped.late_error, 1e3 * shaped.late_ripple, 1e3 * unshaped.late_ripple, shaped.settle_time,
              unshaped.settle_time);
  EXPECT_LE(shaped.peak_acceleration, WorldOptions{}.servo.arm_linear_acceleration);
  EXPECT_GT(shaped.settle_time, 0);
  EXPECT_LT(shaped.settle_time, settled);
  EXPECT_LT(shaped.late_error, 1e-3);
  // What is left of the shaped move is the position loop's static offset, not the mode.
  EXPECT_LT(shaped.late_ripple, 1e-5);
  EXPECT_GT(unshaped.late_ripple, 10 * shaped.late_ripple);
  EXPECT_GT(unshaped.late_ripple, 5e-5);
}

// The mode is the arm's: a hand alone (paper and predictive modes) with the
// same [arm] section builds and steps as before.
TEST(ArmDrives, AHandAloneIgnoresTheMode) {
  WorldOptions o = with_mode(40, 0.02, true);
  World w(test::nda(), o);
  w.step(10);
  EXPECT_EQ(w.arm_q().size(), 0);
}
