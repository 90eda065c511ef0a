// Windowed rendering (RenderOptions::window, Renderer::render_whole_again) and
// the tracker's window (BlobTracker::window, update_window): a frame rendered
// in its tracker's window gives the measurement the whole frame gives. The
// reference is the whole frame from a second Renderer fed the same scenes and
// rng draws.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "ndacatch/vision/blob_tracker.hpp"
#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"

using namespace ndacatch;
using Eigen::Vector3d;

namespace {

// A ball flying past a finger (a capsule) that moves while the ball passes,
// in front of a static table and wall: what a trial's camera sees.
Scene frame_scene(int k) {
  Scene s;
  Box table;
  table.pose = Eigen::Isometry3d(Eigen::Translation3d(0.6, 0.0, -0.255));
  table.size = Vector3d(1.0, 0.6, 0.04);
  table.color = Vector3d::Constant(90);
  s.boxes.push_back(table);
  Capsule finger;
  finger.a = Vector3d(0.02, 0.0, 0.05 + 0.001 * k);
  finger.b = Vector3d(0.06, 0.0, 0.01 + 0.001 * k);
  finger.radius = 0.009;
  finger.color = Vector3d::Constant(150);
  finger.dynamic = (k / 5) % 2 == 0;  // moves, then stands still, then moves
  s.capsules.push_back(finger);
  Sphere ball;
  ball.center = Vector3d(0.25 - 0.004 * k, 0.0, -0.05 + 0.002 * k);
  ball.velocity = Vector3d(-2.0, 0.0, 1.0);
  ball.radius = 0.031;
  ball.color = Vector3d::Constant(235);
  ball.dynamic = true;
  ball.id = 1;
  s.spheres.push_back(ball);
  return s;
}

RenderOptions realistic(NoiseModel model, std::mt19937_64& rng) {
  RenderOptions o;  // paper.toml's camera: noise, 1 ms blur in 8 sub-frames, pixel area
  o.noise_std = 2.0;
  o.noise_model = model;
  o.rng = &rng;
  o.exposure = 1e-3;
  o.subframes = 8;
  o.pixel_area = true;
  return o;
}

bool same(const BallMeasurement& a, const BallMeasurement& b) {
  const auto eq = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  return a.found == b.found && a.state == b.state && a.reason == b.reason && eq(a.u, b.u) && eq(a.v, b.v) &&
         eq(a.blob_u, b.blob_u) && eq(a.blob_v, b.blob_v) && a.confidence == b.confidence && a.area == b.area &&
         a.world.has_value() == b.world.has_value() && (!a.world || *a.world == *b.world);
}

}  // namespace

TEST(RenderWindow, WindowPixelsAreTheWholeFramesAndTheRestIsUntouched) {
  const Camera cam = Camera::high_speed_default(256, 256);
  for (NoiseModel model : {NoiseModel::Independent, NoiseModel::FixedField}) {
    Renderer whole(cam), windowed(cam);
    std::mt19937_64 rng_a(7), rng_b(7);
    std::vector<std::uint8_t> a(whole.image_size()), b(windowed.image_size());
    for (int k = 0; k < 20; ++k) {
      const Scene s = frame_scene(k);
      RenderOptions oa = realistic(model, rng_a), ob = realistic(model, rng_b);
      ob.window = PixelRect{60 + 3 * k, 90, 140 + 3 * k, 170};
      whole.render(s, a.data(), a.size(), oa);
      std::fill(b.begin(), b.end(), std::uint8_t{7});
      windowed.render(s, b.data(), b.size(), ob);
      int inside = 0, differ = 0;
      for (int j = 0; j < 256; ++j)
        for (int i = 0; i < 256; ++i) {
          const std::size_t p = static_cast<std::size_t>(j) * 256 + i;
          const bool in = i >= ob.window.x0 && i < ob.window.x1 && j >= ob.window.y0 && j < ob.window.y1;
          if (in) {
            ++inside;
            differ += a[p] != b[p];
          } else {
            ASSERT_EQ(b[p], 7) << "pixel " << i << ", " << j << " outside the window was written (frame " << k << ")";
          }
        }
      EXPECT_EQ(inside, 80 * 80);
      EXPECT_EQ(differ, 0) << "frame " << k;
      windowed.render_whole_again(s, b.data(), b.size(), ob);  // the same noise, no new draw
      EXPECT_EQ(a, b) << "frame " << k;
    }
    EXPECT_EQ(rng_a(), rng_b());  // one draw per frame either way
  }
}

TEST(RenderWindow, TrackerInItsWindowMeasuresAsOnTheWholeFrame) {
  const Camera cam = Camera::high_speed_default(256, 256);
  Renderer whole(cam), windowed(cam);
  BlobTracker ta(cam), tb(cam);
  std::mt19937_64 rng_a(11), rng_b(11);
  std::vector<std::uint8_t> a(whole.image_size()), b(windowed.image_size());
  int in_window = 0;
  for (int k = 0; k < 40; ++k) {
    const Scene s = frame_scene(k);
    RenderOptions oa = realistic(NoiseModel::Independent, rng_a), ob = realistic(NoiseModel::Independent, rng_b);
    whole.render(s, a.data(), a.size(), oa);
    const BallMeasurement ma = ta.update(a.data(), 256, 256);
    ob.window = tb.window();
    EXPECT_EQ(ob.window.empty(), k == 0) << "a window once the ball is tracked (frame " << k << ")";
    windowed.render(s, b.data(), b.size(), ob);
    const bool tracking = !ob.window.empty();
    const std::optional<BallMeasurement> in = tracking ? tb.update_window(b.data(), 256, 256) : std::nullopt;
    in_window += in.has_value();
    if (tracking && !in) windowed.render_whole_again(s, b.data(), b.size(), ob);
    const BallMeasurement mb = in ? BallMeasurement(*in) : tb.update(b.data(), 256, 256);
    EXPECT_TRUE(same(ma, mb)) << "frame " << k;
    EXPECT_EQ(ta.state(), tb.state());
  }
  EXPECT_GT(in_window, 30);  // the ball was tracked in its window on most frames
}

TEST(RenderWindow, UpdateWindowNeedsATrack) {
  const Camera cam = Camera::high_speed_default(64, 64);
  BlobTracker t(cam);
  std::vector<std::uint8_t> img(64 * 64, 20);
  EXPECT_TRUE(t.window().empty());
  EXPECT_THROW(t.update_window(img.data(), 64, 64), std::invalid_argument);
  EXPECT_THROW(t.update_window(img.data(), 32, 64), std::invalid_argument);
}

// noise_only_near_level: a frame whose far rows get no noise has every pixel
// on the side of the level the whole noisy frame has it on, so the tracker
// measures the same; and some rows were indeed left without noise.
TEST(RenderWindow, NoiseOnlyNearTheLevelKeepsEveryPixelOnItsSide) {
  const Camera cam = Camera::high_speed_default(256, 256);
  Renderer whole(cam), banded(cam);
  BlobTracker ta(cam), tb(cam);
  std::mt19937_64 rng_a(5), rng_b(5);
  std::vector<std::uint8_t> a(whole.image_size()), b(banded.image_size());
  const int level = static_cast<int>(std::floor(BlobTrackerOptions{}.threshold));
  long skipped = 0;
  for (int k = 0; k < 30; ++k) {
    const Scene s = frame_scene(k);
    RenderOptions oa = realistic(NoiseModel::Independent, rng_a), ob = realistic(NoiseModel::Independent, rng_b);
    ob.noise_only_near_level = level;
    whole.render(s, a.data(), a.size(), oa);
    banded.render(s, b.data(), b.size(), ob);
    for (std::size_t p = 0; p < a.size(); ++p) {
      ASSERT_EQ(a[p] > level, b[p] > level) << "pixel " << p << " of frame " << k;
      skipped += a[p] != b[p];
    }
    EXPECT_TRUE(same(ta.update(a.data(), 256, 256), tb.update(b.data(), 256, 256))) << "frame " << k;
  }
  EXPECT_GT(skipped, 30 * 256 * 100);  // most rows went without noise
}
