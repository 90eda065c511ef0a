// A sequence of frames through one Renderer (its static-layer caches carried
// from frame to frame, as in a trial), for tests that compare two ways of
// rendering the same frames pixel for pixel.
#pragma once

#include <cstdint>
#include <random>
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

}  // namespace ndacatch::test
