#include "ndacatch/trial/perturbations.hpp"

#include <algorithm>
#include <random>

namespace ndacatch {

TrialDraw draw_perturbations(const Scenario& sc, std::uint64_t seed) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), 0x70657274u};
  std::mt19937_64 rng(seq);
  std::normal_distribution<double> N(0.0, 1.0);
  const Perturbations& P = sc.perturbations;
  TrialDraw d;
  d.lateral_velocity = P.lateral_velocity_std * N(rng);
  for (int k = 0; k < 3; ++k) d.release_offset(k) = P.release_position_std * N(rng);
  d.speed_scale = 1.0 + P.release_speed_std * N(rng);
  for (int k = 0; k < 3; ++k) d.spin_offset(k) = P.release_spin_std * N(rng);
  d.restitution = std::clamp(sc.world.ball.restitution + P.restitution_std * N(rng), 0.0, 1.0);
  d.friction = std::max(0.0, sc.world.ball.friction + P.friction_std * N(rng));
  d.camera_noise_std = std::clamp(sc.camera.noise_std + P.camera_noise_std * N(rng), 0.0, 36.0);
  d.extra_latency = static_cast<int>(rng() % static_cast<std::uint64_t>(P.extra_latency_max + 1));
  // Drawn after the others, so that it does not shift their values.
  d.lateral_velocity += P.lateral_velocity_max * std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  // Spreads added later come last, for the same reason.
  const auto drawn = [&](double nominal, double std_dev, double hi) {
    return std::clamp(nominal + std_dev * N(rng), 0.0, hi);
  };
  const ContactParams& c = sc.world.contact;
  d.contact = c;  // what is not drawn (the rolling-friction switch) is the scenario's
  d.contact.fingertip.restitution = drawn(c.fingertip.restitution, P.hand_restitution_std, 1.0);
  d.contact.link.restitution = drawn(c.link.restitution, P.hand_restitution_std, 1.0);
  d.contact.fingertip.friction = drawn(c.fingertip.friction, P.hand_friction_std, 2.0);
  d.contact.link.friction = drawn(c.link.friction, P.hand_friction_std, 2.0);
  d.drag_coefficient = drawn(sc.world.air.drag_coefficient, P.drag_coefficient_std, 2.0);
  d.lift_max = drawn(sc.world.air.lift_max, P.lift_std, 1.0);
  return d;
}

WorldOptions perturbed_world(const Scenario& sc, const TrialDraw& draw, const Eigen::VectorXd& q_initial) {
  WorldOptions wo = sc.world;
  wo.q_initial = q_initial;
  wo.release.position += draw.release_offset;
  wo.release.velocity *= draw.speed_scale;
  wo.release.spin = wo.release.spin * draw.speed_scale + draw.spin_offset;  // a chute's rolling spin scales too
  wo.ball.restitution = draw.restitution;
  wo.ball.friction = draw.friction;
  wo.contact = draw.contact;
  wo.air.drag_coefficient = draw.drag_coefficient;
  wo.air.lift_max = draw.lift_max;
  wo.bounce_lateral_velocity = draw.lateral_velocity;
  if (wo.release.position.z() < wo.table.top_z + wo.ball.radius)
    wo.release.position.z() = wo.table.top_z + wo.ball.radius;
  return wo;
}

}  // namespace ndacatch
