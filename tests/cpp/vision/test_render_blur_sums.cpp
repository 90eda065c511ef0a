// A lone moving sphere's blur summed over the static layer (the ball in
// front of a resting hand, detail::lone_sphere_blur) against drawing every
// sub-frame whole: the same pixels and ids bit for bit, for a ball passing
// in front of and behind static geometry, with and without pixel area and
// noise, gray and colour, whole frames and windows.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"

using namespace ndacatch;
using Eigen::Vector3d;

namespace {

// A table, a finger-like capsule and a static ball, all in the static layer,
// and the ball of frame k flying across them (behind the capsule, in front of
// the table).
Scene scene(int k) {
  Scene s;
  Box table;
  table.pose = Eigen::Isometry3d(Eigen::Translation3d(0.6, 0.0, -0.255));
  table.size = Vector3d(1.0, 0.6, 0.04);
  table.color = Vector3d(90, 60, 30);
  s.boxes.push_back(table);
  Capsule finger;
  finger.a = Vector3d(0.12, -0.02, -0.06);
  finger.b = Vector3d(0.12, 0.02, 0.02);
  finger.radius = 0.009;
  finger.color = Vector3d(180, 180, 190);
  finger.id = 7;
  s.capsules.push_back(finger);
  Sphere still;
  still.center = Vector3d(0.2, 0.03, -0.02);
  still.radius = 0.012;
  still.color = Vector3d(40, 200, 60);
  still.id = 5;
  s.spheres.push_back(still);
  Sphere ball;
  ball.center = Vector3d(0.24 - 0.012 * k, -0.01 + 0.002 * k, -0.05 + 0.004 * k);
  ball.velocity = Vector3d(-2.0, 0.3, 1.0);
  ball.radius = 0.031;
  ball.color = Vector3d(235, 200, 120);
  ball.dynamic = true;
  ball.id = 1;
  s.spheres.push_back(ball);
  return s;
}

struct Frame {
  std::vector<std::uint8_t> image;
  std::vector<std::int32_t> ids;
};

std::vector<Frame> frames(const Camera& cam, bool sums, double noise, bool area, bool window) {
  detail::set_lone_sphere_blur(sums);
  std::mt19937_64 rng(11);
  Renderer r(cam);
  std::vector<Frame> out;
  for (int k = 0; k < 14; ++k) {
    Frame f{std::vector<std::uint8_t>(static_cast<std::size_t>(cam.width()) * cam.height() * cam.channels(), 3),
            std::vector<std::int32_t>(static_cast<std::size_t>(cam.width()) * cam.height(), -7)};
    RenderOptions o;
    o.noise_std = noise;
    o.noise_model = NoiseModel::Independent;
    o.rng = &rng;
    o.exposure = 1e-3;
    o.subframes = 8;
    o.pixel_area = area;
    o.ids = f.ids.data();
    if (window) o.window = PixelRect{20 + 5 * k, 30, 110 + 5 * k, 100};
    r.render(scene(k), f.image.data(), f.image.size(), o);
    out.push_back(std::move(f));
  }
  detail::set_lone_sphere_blur(true);
  return out;
}

}  // namespace

TEST(RenderBlurSums, ALoneBallSummedOverTheLayerGivesTheSubframesPixels) {
  const Camera gray = Camera::high_speed_default(256, 256);
  const Camera colour = Camera::look_at(Vector3d(0.3, -0.08, 0.0), Vector3d(0.2, 0.0, -0.03), Vector3d::UnitZ(), 96,
                                        80, 1.2, true);
  for (const Camera* cam : {&gray, &colour})
    for (double noise : {0.0, 2.0})
      for (bool area : {false, true})
        for (bool window : {false, true}) {
          const auto a = frames(*cam, true, noise, area, window), b = frames(*cam, false, noise, area, window);
          for (std::size_t k = 0; k < a.size(); ++k) {
            EXPECT_EQ(a[k].image, b[k].image) << "frame " << k << " noise " << noise << " area " << area;
            EXPECT_EQ(a[k].ids, b[k].ids) << "frame " << k;
          }
        }
}

TEST(RenderBlurSums, TheBallIsDrawnBlurredAndHiddenWhereTheFingerIsInFront) {
  // The comparison above is between images of a blurred ball, partly hidden.
  const Camera cam = Camera::high_speed_default(256, 256);
  const auto f = frames(cam, true, 0.0, true, false);
  std::size_t ball = 0, finger = 0;
  for (auto id : f[6].ids) {
    ball += id == 1;
    finger += id == 7;
  }
  EXPECT_GT(ball, 100u);
  EXPECT_GT(finger, 20u);
  std::size_t levels = 0;  // blurred edges: gray levels strictly between the ball's and the background's
  std::vector<bool> seen(256, false);
  for (std::size_t k = 0; k < f[6].image.size(); ++k)
    if (f[6].ids[k] == 1 && !seen[f[6].image[k]]) {
      seen[f[6].image[k]] = true;
      ++levels;
    }
  EXPECT_GT(levels, 10u);
}
