// A sequence of frames through one Renderer (its static-layer caches carried
// from frame to frame, as in a trial), for tests that compare two ways of
// rendering the same frames pixel for pixel.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"

namespace ndacatch::test {

struct Frame {
  std::vector<std::uint8_t> image;
  std::vector<std::int32_t> ids;
};

// Frames k = 0 .. n - 1 of scene_of(k), rendered with options_of(k, frame)
// (which may point the options' ids at frame.ids); the noise drawn from one
// generator seeded `seed`. The buffers start filled with 3 and -7, so that
// pixels a window leaves alone compare too.
template <class SceneOf, class OptionsOf>
std::vector<Frame> rendered_frames(const Camera& cam, int n, std::uint64_t seed, SceneOf&& scene_of,
                                   OptionsOf&& options_of) {
  std::mt19937_64 rng(seed);
  Renderer r(cam);
  std::vector<Frame> out;
  const std::size_t pixels = static_cast<std::size_t>(cam.width()) * cam.height();
  for (int k = 0; k < n; ++k) {
    Frame f{std::vector<std::uint8_t>(pixels * cam.channels(), 3), std::vector<std::int32_t>(pixels, -7)};
    RenderOptions o = options_of(k, f);
    o.rng = &rng;
    r.render(scene_of(k), f.image.data(), f.image.size(), o);
    out.push_back(std::move(f));
  }
  return out;
}

// A small colour camera close by the ball (a sphere large in the image).
inline Camera close_colour_camera() {
  return Camera::look_at(Eigen::Vector3d(0.3, -0.08, 0.0), Eigen::Vector3d(0.2, 0.0, -0.03), Eigen::Vector3d::UnitZ(),
                         96, 80, 1.2, true);
}

// The realistic camera's options: independent noise of `noise_std`, a 1 ms
// exposure (or none) in 8 sub-frames, pixel area or not.
inline RenderOptions realistic_options(double noise_std, double exposure, bool pixel_area) {
  RenderOptions o;
  o.noise_std = noise_std;
  o.noise_model = NoiseModel::Independent;
  o.exposure = exposure;
  o.subframes = 8;
  o.pixel_area = pixel_area;
  return o;
}

// Two renderings of the same frames: the same pixels and ids, frame by frame.
inline void expect_same_frames(const std::vector<Frame>& a, const std::vector<Frame>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].image, b[k].image) << what << ", frame " << k;
    EXPECT_EQ(a[k].ids, b[k].ids) << what << ", frame " << k;
  }
}

}  // namespace ndacatch::test
