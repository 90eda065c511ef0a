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
#include "rendered_frames.hpp"

using namespace ndacatch;
using Eigen::Vector3d;

namespace {

// A table, a finger-like capsule and a static ball, all in the static layer,
// and the ball of frame k flying across them: behind the capsule (nearer the
// camera, at y = -1 looking along +y) around frame 6, in front of the table.
Scene scene(int k) {
  Scene s;
  Box table;
  table.pose = Eigen::Isometry3d(Eigen::Translation3d(0.6, 0.0, -0.255));
  table.size = Vector3d(1.0, 0.6, 0.04);
  table.color = Vector3d(90, 60, 30);
  s.boxes.push_back(table);
  Capsule finger;
  finger.a = Vector3d(0.17, -0.06, -0.08);
  finger.b = Vector3d(0.17, -0.06, 0.01);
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

std::vector<test::Frame> frames(const Camera& cam, bool sums, double noise, bool area, bool window,
                                double exposure = 1e-3) {
  detail::set_lone_sphere_blur(sums);
  auto out = test::rendered_frames(cam, 14, 11, scene, [&](int k, test::Frame& f) {
    RenderOptions o = test::realistic_options(noise, exposure, area);
    o.ids = f.ids.data();
    if (window) o.window = PixelRect{20 + 5 * k, 30, 110 + 5 * k, 100};
    return o;
  });
  detail::set_lone_sphere_blur(true);
  return out;
}

}  // namespace

TEST(RenderBlurSums, ALoneBallSummedOverTheLayerGivesTheSubframesPixels) {
  const Camera gray = Camera::high_speed_default(256, 256);
  const Camera colour = test::close_colour_camera();
  for (const Camera* cam : {&gray, &colour})
    for (double noise : {0.0, 2.0})
      for (bool area : {false, true})
        for (bool window : {false, true}) {
          test::expect_same_frames(frames(*cam, true, noise, area, window), frames(*cam, false, noise, area, window),
                                   "noise " + std::to_string(noise) + " area " + std::to_string(area) + " window " +
                                       std::to_string(window));
        }
}

TEST(RenderBlurSums, TheBallIsDrawnBlurredAndHiddenWhereTheFingerIsInFront) {
  // The comparison above is between images of a blurred ball, partly hidden.
  const Camera cam = Camera::high_speed_default(256, 256);
  const auto blurred = frames(cam, true, 0.0, true, false), sharp = frames(cam, true, 0.0, false, false, 0.0);
  const test::Frame& f = blurred[6];
  const int W = cam.width();
  int rows_split = 0;  // rows where the ball shows on both sides of the finger
  for (int j = 0; j < cam.height(); ++j) {
    int first_ball = -1, last_ball = -1, finger = -1;
    for (int i = 0; i < W; ++i) {
      const std::int32_t id = f.ids[static_cast<std::size_t>(j) * W + i];
      if (id == 1) last_ball = i, first_ball = first_ball < 0 ? i : first_ball;
      if (id == 7 && first_ball >= 0) finger = i;
    }
    rows_split += finger > first_ball && finger < last_ball;
  }
  EXPECT_GT(rows_split, 10);
  std::size_t blur = 0;  // pixels the exposure changes
  for (std::size_t k = 0; k < f.image.size(); ++k) blur += f.image[k] != sharp[6].image[k];
  EXPECT_GT(blur, 100u);
}
