// Prediction accuracy of the predictive mode's perception: the stereo pair
// renders and tracks the ball, triangulates it, and the estimator predicts
// where and when it crosses line 3; compared with the true crossing of the
// free flight (the hand held out of the way, fingers at their lower limits).
// Prints JSON: per noise level, the error of the prediction made when the
// ball crosses line 2 (median and p95, position in mm, time in ms).
//
//   ndacatch_bench_prediction SCENARIO.toml NDA_HAND.urdf [flights]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "ndacatch/estimation/ball_estimator.hpp"
#include "ndacatch/parsers/scenario_toml.hpp"
#include "ndacatch/vision/blob_tracker.hpp"
#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"
#include "ndacatch/trial/scenario.hpp"
#include "ndacatch/trial/trial.hpp"
#include "ndacatch/vision/triangulation.hpp"
#include "ndacatch/sim/world.hpp"
#include "ndacatch/trial/world_scene.hpp"
#include "ndacatch/parsers/urdf.hpp"

using namespace ndacatch;

namespace {
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: ndacatch_bench_prediction SCENARIO.toml NDA_HAND.urdf [flights]\n");
    return 2;
  }
  const Scenario sc = load_scenario_file(argv[1]);
  const HandModel hand = load_hand_urdf_file(argv[2]);
  const int flights = argc > 3 ? std::atoi(argv[3]) : 40;
  const Camera a = Camera::high_speed_default(sc.camera.width, sc.camera.height);
  const Camera b = Camera::look_at(sc.camera.stereo_eye, sc.camera.stereo_target, Eigen::Vector3d::UnitZ(),
                                   sc.camera.width, sc.camera.height, sc.camera.stereo_fov_deg * M_PI / 180.0);
  std::printf("{");
  bool first = true;
  for (double noise : {0.0, sc.camera.noise_std}) {
    std::vector<double> e_pos, e_t;
    for (int f = 0; f < flights; ++f) {
      WorldOptions wo = sc.world;
      wo.q_initial = hand.joint_limits().col(0);  // fingers out of the flight
      std::mt19937_64 gen(1000 + f);
      std::normal_distribution<double> N(0.0, 1.0);
      wo.bounce_lateral_velocity = 0.1 * N(gen);
      wo.release.position.z() += 0.01 * N(gen);
      World world(hand, wo);
      Renderer ra(a), rb(b);
      BlobTrackerOptions bo;
      bo.ball_radius = wo.ball.radius;
      BlobTracker ta(a, bo), tb(b, bo);
      BallEstimator est(estimator_options(sc));
      std::vector<std::uint8_t> ia(ra.image_size()), ib(rb.image_size());
      std::mt19937_64 rng(f);
      RenderOptions ro;
      ro.noise_std = noise;
      ro.rng = &rng;
      Crossing at_line2;
      bool have = false;
      Eigen::Vector3d prev = world.ball_position();
      double t_prev = 0;
      for (int k = 0; k < 1000; ++k) {
        world.step();
        const double t = world.time();
        const Eigen::Vector3d p = world.ball_position();
        const Scene scene = make_scene(hand, world.q(), p, world.ball_velocity(), wo);
        ra.render(scene, ia.data(), ia.size(), ro);
        rb.render(scene, ib.data(), ib.size(), ro);
        const BallMeasurement ma = ta.update(ia.data(), a.width(), a.height());
        const BallMeasurement mb = tb.update(ib.data(), b.width(), b.height());
        if (ma.found && mb.found) {
          try {
            est.add(t, triangulate(a, Eigen::Vector2d(ma.u, ma.v), b, Eigen::Vector2d(mb.u, mb.v)));
          } catch (const std::invalid_argument&) {
          }
        }
        if (!have && p.x() <= sc.control.x2 && est.ready()) {
          at_line2 = est.predict_crossing(sc.planner.x_c);
          have = at_line2.valid;
        }
        if (prev.x() > sc.planner.x_c && p.x() <= sc.planner.x_c) {
          const double s = (prev.x() - sc.planner.x_c) / (prev.x() - p.x());
          const Eigen::Vector3d truth = prev + s * (p - prev);
          const double t_true = t_prev + s * (t - t_prev);
          if (have) {
            e_pos.push_back((at_line2.yz - truth.tail<2>()).norm() * 1e3);
            e_t.push_back(std::abs(at_line2.t - t_true) * 1e3);
          }
          break;
        }
        prev = p;
        t_prev = t;
      }
    }
    std::printf("%s\"noise_std_%g\": {\"flights\": %zu, \"position_mm_median\": %.3f, \"position_mm_p95\": %.3f, "
                "\"time_ms_median\": %.3f, \"time_ms_p95\": %.3f}",
                first ? "" : ", ", noise, e_pos.size(), quantile(e_pos, 0.5), quantile(e_pos, 0.95),
                quantile(e_t, 0.5), quantile(e_t, 0.95));
    first = false;
  }
  std::printf("}\n");
  return 0;
}
