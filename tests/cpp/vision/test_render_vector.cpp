// The renderer's four-lane sphere casts (AVX2) against its scalar casts: the
// same pixels and ids bit for bit, for balls partly hidden by each other and
// by static geometry, blurred and sharp, with and without noise, gray and
// colour, and seen from close by.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"
#include "rendered_frames.hpp"

using namespace ndacatch;
using Eigen::Vector3d;

namespace {

Scene balls(int k) {
  Scene s;
  Box table;
  table.pose = Eigen::Isometry3d(Eigen::Translation3d(0.6, 0.0, -0.255));
  table.size = Vector3d(1.0, 0.6, 0.04);
  table.color = Vector3d(90, 60, 30);
  s.boxes.push_back(table);
  for (int b = 0; b < 3; ++b) {
    Sphere ball;
    ball.center = Vector3d(0.25 - 0.01 * k + 0.02 * b, 0.01 * b, -0.05 + 0.004 * k - 0.015 * b);
    ball.velocity = Vector3d(-2.0 + b, 0.5 * b, 1.0);
    ball.radius = 0.031 - 0.008 * b;
    ball.color = Vector3d(235, 200 - 40 * b, 120);
    ball.dynamic = b != 2;  // one of them in the static layer
    ball.id = 1 + b;
    s.spheres.push_back(ball);
  }
  return s;
}

std::vector<test::Frame> frames(const Camera& cam, bool vector, double noise, double exposure, bool window_ids) {
  detail::set_vector_raycast(vector);
  auto out = test::rendered_frames(cam, 12, 7, balls, [&](int, test::Frame& f) {
    RenderOptions o = test::realistic_options(noise, exposure, exposure > 0);
    o.ids = window_ids ? f.ids.data() : nullptr;
    return o;
  });
  detail::set_vector_raycast(true);
  return out;
}

}  // namespace

TEST(RenderVector, FourLaneSphereCastsGiveTheScalarPixels) {
  const Camera far = Camera::high_speed_default(256, 256);
  const Camera near = test::close_colour_camera();
  for (const Camera* cam : {&far, &near})
    for (double noise : {0.0, 2.0})
      for (double exposure : {0.0, 1e-3})
        for (bool ids : {false, true}) {
          test::expect_same_frames(frames(*cam, true, noise, exposure, ids), frames(*cam, false, noise, exposure, ids),
                                   "noise " + std::to_string(noise) + " exposure " + std::to_string(exposure));
        }
}

TEST(RenderVector, TheBallIsDrawn) {  // the comparison above is not between two empty images
  const Camera cam = Camera::high_speed_default(256, 256);
  const auto f = frames(cam, true, 0.0, 0.0, true);
  std::size_t ball = 0;
  for (auto id : f[0].ids) ball += id == 1;
  EXPECT_GT(ball, 100u);
}
