// Per-frame timings of the vision layer at the default 256 x 256 camera,
// printed as one JSON object (microseconds, median and p99 over the frames):
// the ball in flight over a static table, backdrop and a ~30-primitive hand
// (cached), rendered sharp, with noise, with exposure blur; the hand moving,
// either left static (every frame re-renders the static layer) or marked
// dynamic; the hand moving one frame in eight (dynamic, then static: cast on
// top of the cached layer); and the tracker in its window and in whole-frame
// acquisition.
// Usage: ndacatch_bench_vision [frames]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "ndacatch/vision/blob_tracker.hpp"
#include "ndacatch/vision/render.hpp"

using namespace ndacatch;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
  double median, p99;
};

Stats stats(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t[std::min(t.size() - 1, t.size() * 99 / 100)]};
}

// Table, backdrop and a hand of 31 primitives: palm box, three fingers of
// three capsules plus a fingertip sphere each, padding capsules.
Scene workcell() {
  Scene s;
  Box table, backdrop, palm;
  table.pose.translation() = Eigen::Vector3d(0.48, 0, -0.26);
  table.size = Eigen::Vector3d(0.5, 0.5, 0.05);
  table.color = Eigen::Vector3d::Constant(60);
  backdrop.pose.translation() = Eigen::Vector3d(0.3, 0.6, 0);
  backdrop.size = Eigen::Vector3d(3, 0.02, 2);
  backdrop.color = Eigen::Vector3d::Constant(30);
  palm.pose.translation() = Eigen::Vector3d(-0.01, 0, 0);
  palm.size = Eigen::Vector3d(0.02, 0.09, 0.13);
  palm.color = Eigen::Vector3d::Constant(50);
  s.boxes = {table, backdrop, palm};
  for (int f = 0; f < 3; ++f) {
    const double y = -0.03 + 0.03 * f;
    Eigen::Vector3d p(0.0, y, 0.04 - 0.04 * f);
    for (int k = 0; k < 9; ++k) {  // nine short links per finger: 27 capsules
      Capsule c;
      c.a = p;
      p += Eigen::Vector3d(0.012, 0, -0.002 * f);
      c.b = p;
      c.radius = 0.008;
      c.color = Eigen::Vector3d::Constant(55);
      s.capsules.push_back(c);
    }
    Sphere tip;
    tip.center = p;
    tip.radius = 0.009;
    tip.color = Eigen::Vector3d::Constant(55);
    s.spheres.push_back(tip);
  }
  Sphere ball;
  ball.dynamic = true;
  ball.id = 1;
  ball.velocity = Eigen::Vector3d(-3, 0, 1);
  s.spheres.push_back(ball);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(100, std::atoi(argv[1])) : 5000;
  const Camera cam = Camera::high_speed_default();
  Renderer renderer(cam);
  BlobTracker tracker(cam);
  Scene scene = workcell();
  std::vector<std::uint8_t> img(renderer.image_size());
  std::mt19937_64 rng(1);
  const auto ball_at = [&](int f) {
    const double t = (f % 200) * 1e-3;  // 0.2 s of flight from the bounce, repeated
    return Eigen::Vector3d(0.50 - 2.0 * t, 0, -0.20 + 1.6 * t - 4.905 * t * t);
  };

  std::vector<double> sharp, noisy, blurred, moving, track, acquire;
  RenderOptions o_noise;
  o_noise.noise_std = 2.0;
  o_noise.rng = &rng;
  RenderOptions o_blur;
  o_blur.exposure = 1e-3;
  o_blur.subframes = 4;
  for (int f = 0; f < frames; ++f) {
    scene.spheres.back().center = ball_at(f);
    auto a = Clock::now();
    renderer.render(scene, img.data(), img.size());
    auto b = Clock::now();
    sharp.push_back(std::chrono::duration<double, std::micro>(b - a).count());

    a = Clock::now();
    renderer.render(scene, img.data(), img.size(), o_blur);
    b = Clock::now();
    blurred.push_back(std::chrono::duration<double, std::micro>(b - a).count());

    a = Clock::now();
    renderer.render(scene, img.data(), img.size(), o_noise);
    b = Clock::now();
    noisy.push_back(std::chrono::duration<double, std::micro>(b - a).count());

    a = Clock::now();
    const BallMeasurement m = tracker.update(img.data(), cam.width(), cam.height());
    b = Clock::now();
    (m.state == TrackState::Tracking ? track : acquire).push_back(std::chrono::duration<double, std::micro>(b - a).count());
    if (f % 10 == 0) {  // whole-frame acquisition on the same image
      tracker.reset();
      a = Clock::now();
      tracker.update(img.data(), cam.width(), cam.height());
      b = Clock::now();
      acquire.push_back(std::chrono::duration<double, std::micro>(b - a).count());
    }
  }
  // The hand moving: a static primitive changes every frame.
  const int static_before = renderer.static_renders();
  for (int f = 0; f < std::min(frames, 1000); ++f) {
    scene.spheres.back().center = ball_at(f);
    scene.capsules[5].b.z() += (f % 2 ? 1e-4 : -1e-4);
    const auto a = Clock::now();
    renderer.render(scene, img.data(), img.size());
    const auto b = Clock::now();
    moving.push_back(std::chrono::duration<double, std::micro>(b - a).count());
  }
  const int rebuilds = renderer.static_renders() - static_before;
  // The hand moving, its primitives marked dynamic: cast every frame in their rectangles.
  std::vector<double> hand_dynamic;
  for (auto& c : scene.capsules) c.dynamic = true;
  for (auto& p : scene.spheres) p.dynamic = true;
  scene.boxes[2].dynamic = true;  // the palm
  for (int f = 0; f < std::min(frames, 1000); ++f) {
    scene.spheres.back().center = ball_at(f);
    scene.capsules[5].b.z() += (f % 2 ? 1e-4 : -1e-4);
    const auto a = Clock::now();
    renderer.render(scene, img.data(), img.size());
    const auto b = Clock::now();
    hand_dynamic.push_back(std::chrono::duration<double, std::micro>(b - a).count());
  }
  // The hand moving one frame in eight (dynamic), still (static) in between:
  // the frame it stops is cast on top of the cached layer.
  std::vector<double> hand_toggling;
  const int static_before_toggle = renderer.static_renders();
  for (int f = 0; f < std::min(frames, 1000); ++f) {
    const bool moving_now = f % 8 == 0;
    scene.spheres.back().center = ball_at(f);
    if (moving_now) scene.capsules[5].b.z() += (f % 16 ? 1e-4 : -1e-4);
    for (auto& c : scene.capsules) c.dynamic = moving_now;
    for (std::size_t k = 0; k + 1 < scene.spheres.size(); ++k) scene.spheres[k].dynamic = moving_now;
    scene.boxes[2].dynamic = moving_now;
    const auto a = Clock::now();
    renderer.render(scene, img.data(), img.size(), o_noise);
    const auto b = Clock::now();
    hand_toggling.push_back(std::chrono::duration<double, std::micro>(b - a).count());
  }
  const int toggle_rebuilds = renderer.static_renders() - static_before_toggle;

  const auto row = [](const char* name, const std::vector<double>& t, bool last = false) {
    const Stats s = stats(t);
    std::printf("  \"%s\": {\"median_us\": %.2f, \"p99_us\": %.2f, \"n\": %zu}%s\n", name, s.median, s.p99, t.size(),
                last ? "" : ",");
  };
  std::printf("{\n  \"camera\": \"%dx%d gray\", \"primitives\": %zu, \"hand_moving_static_rebuilds\": %d, "
              "\"hand_toggling_static_rebuilds\": %d, \"layer_updates\": %d,\n",
              cam.width(), cam.height(), scene.spheres.size() + scene.capsules.size() + scene.boxes.size(), rebuilds,
              toggle_rebuilds, renderer.layer_updates());
  row("render_sharp", sharp);
  row("render_blur_4_subframes", blurred);
  row("render_noise_std2", noisy);
  row("render_hand_moving_static_rebuilt", moving);
  row("render_hand_moving_marked_dynamic", hand_dynamic);
  row("render_hand_moving_1_in_8_frames_noise", hand_toggling);
  row("track_window", track);
  row("track_acquire_full_frame", acquire, true);
  std::printf("}\n");
  return 0;
}
