// An analytic off-screen renderer (no GPU): world-frame spheres, capsules and
// boxes cast per pixel with exact ray-primitive depth, nearest surface wins,
// Lambert shading from one fixed directional light plus an ambient term.
//
// Speed comes from two things: only the pixels inside a primitive's projected
// bounding rectangle are cast, and the static part of the scene (every
// primitive not marked `dynamic`: table, backdrop, a hand that did not move)
// is rendered once by a Renderer into a cached image + depth buffer. Per frame
// the cached image is copied into the output and only the dynamic primitives
// are cast, inside their rectangles, against the cached depth.
//
// One sample per pixel, at the pixel centre (camera.hpp's convention), so
// edges are not anti-aliased. Images are row-major, H x W (grayscale) or
// H x W x 3 (RGB, interleaved) uint8, written into a caller-provided buffer.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/sensor_noise.hpp"

namespace ndacatch {

// Colours are RGB in [0, 255]; a grayscale camera sees their luminance
// 0.299 R + 0.587 G + 0.114 B. The shaded value of a surface with unit normal
// n is colour * (ambient + (1 - ambient) * max(0, n . light_direction)).
struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.031;
  Eigen::Vector3d color = Eigen::Vector3d::Constant(255);
  int id = 0;
  bool dynamic = false;
  // World velocity (m/s), used only for exposure blur (RenderOptions::exposure).
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

// All points within `radius` of the segment a-b.
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::UnitX();
  double radius = 0.01;
  Eigen::Vector3d color = Eigen::Vector3d::Constant(128);
  int id = 0;
  bool dynamic = false;
};

// A box of full extents `size` centred on pose's origin, axes pose's axes.
struct Box {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.1);
  Eigen::Vector3d color = Eigen::Vector3d::Constant(128);
  int id = 0;
  bool dynamic = false;
};

struct Scene {
  Eigen::Vector3d background = Eigen::Vector3d::Constant(20);  // where no primitive is hit
  // Unit direction towards the light (world), default from the -y (camera)
  // side and above.
  Eigen::Vector3d light_direction = Eigen::Vector3d(0, -1, 1).normalized();
  double ambient = 0.5;  // in [0, 1]
  std::vector<Sphere> spheres;
  std::vector<Capsule> capsules;
  std::vector<Box> boxes;
};

struct RenderOptions {
  // Gaussian sensor noise, std in gray levels (0: none), added to every pixel
  // after shading, then rounded and clamped to [0, 255]. Needs `rng`: one
  // draw per frame, so the same seed gives the same images and frames differ.
  // FixedField: the draw picks where the frame starts reading a fixed field
  // of 2^18 unit normals (standard-normal quantiles, tails cut at 3.5 sigma).
  // Independent: the draw keys sensor_noise (sensor_noise.hpp), independent
  // per pixel and per frame.
  double noise_std = 0.0;
  NoiseModel noise_model = NoiseModel::FixedField;
  std::mt19937_64* rng = nullptr;
  // Exposure (motion) blur: moving spheres (non-zero velocity, dynamic) are
  // cast at `subframes` positions centre + velocity * t, t evenly spread over
  // [-exposure/2, exposure/2] (sub-frame midpoints), and the sub-frame images
  // averaged. Capsules and boxes do not move during the exposure. 0: sharp.
  double exposure = 0.0;  // s
  int subframes = 4;      // used only when exposure > 0 or pixel_area
  // Integrate each pixel over its area, as a sensor's pixel does (fill
  // factor ~1 behind microlenses) instead of sampling its centre: each
  // sub-frame casts the dynamic primitives through its own point of the
  // pixel (Halton points of bases 2 and 3, independent of the sub-frame's
  // time), so edge pixels take the covered fraction. Static primitives stay
  // sampled at pixel centres. Needs subframes > 1 to mean anything.
  bool pixel_area = false;
  // Optional H x W buffer receiving the id of the primitive seen at each
  // pixel (-1: background); with blur, the id at the sub-frame nearest the
  // middle of the exposure.
  std::int32_t* ids = nullptr;
  // Not empty: only these pixels (clipped to the image) are rendered, each
  // exactly as in the whole frame; the rest of the output (and of ids) is
  // left as it was. The frame's noise is drawn as for a whole frame.
  PixelRect window;
  // For a reader that sees only which side of a gray level each pixel is on
  // (the tracker: pixel > level). >= 0, with Independent noise on a gray
  // camera: rows where neither the static layer nor a dynamic primitive has
  // a pixel within the noise's reach of the level (sensor_noise_bound) get
  // no noise, and theirs is not drawn: every pixel is on the side of the
  // level it is on in the noisy frame, and the other rows are exact. -1:
  // every row gets its noise.
  int noise_only_near_level = -1;
};

// Renders with a cache of the static part. One Renderer per camera and trial
// (it is not thread-safe; distinct Renderers are independent).
//
// The cache holds two layers: a base layer, and a top layer = the base plus
// primitives added on top of it. When the static primitives of a scene are
// those of the base plus some more (a hand that stopped moving and went from
// dynamic to static), only the added ones are cast, over their rectangles,
// into the top layer; when they go dynamic again the base layer serves as it
// is. Any other change re-renders the base layer over the whole frame.
// Per frame the cached image is copied into the output and the dynamic
// primitives are cast, row span by row span of their silhouettes, straight
// into it against the cached depth.
class Renderer {
 public:
  explicit Renderer(Camera camera);
  const Camera& camera() const { return camera_; }
  // Bytes of one image: width * height * channels.
  std::size_t image_size() const;

  // Renders `scene` into out (image_size() bytes). The static layer is
  // re-rendered only when a static primitive, the background, the light or
  // the ambient term differ from the cached ones (primitives only added to
  // the cached ones are cast on top of it). Throws std::invalid_argument
  // naming the field for bad scenes (non-finite values, radius or size <= 0,
  // colours outside [0, 255]), a wrong out_size, a null buffer, noise without
  // rng, or bad exposure/subframes.
  void render(const Scene& scene, std::uint8_t* out, std::size_t out_size, const RenderOptions& options = {});

  // The last frame again, whole, with its noise (no new draw from the rng):
  // for a caller that rendered a window of it and needs the rest after all.
  // Give the scene and options of that render() (the window is ignored).
  void render_whole_again(const Scene& scene, std::uint8_t* out, std::size_t out_size, const RenderOptions& options);

  // How many times the static layer was rendered over the whole frame (for
  // tests and benchmarks).
  int static_renders() const { return static_renders_; }
  // How many times primitives were cast on top of the base layer.
  int layer_updates() const { return layer_updates_; }

 private:
  using Rect = PixelRect;
  struct Layer {
    bool valid = false;
    Scene key;                   // its static primitives (background, light, ambient, primitives)
    std::vector<float> depth;    // camera z of the nearest surface (+inf: none)
    std::vector<std::uint8_t> image;
    std::vector<std::int32_t> ids;
  };
  void render_base(const Scene& scene);
  void render_top(const Scene& scene);
  void sync_work_depth(const Layer& active);
  const Layer& static_layer(const Scene& scene);
  void draw_frame(const Scene& scene, std::uint8_t* out, const RenderOptions& opt, const Rect& clip);
  const std::int8_t* noise_of_frame(const RenderOptions& opt, const std::vector<std::pair<int, int>>& rows);
  void find_noise_rows(const Scene& scene, const Layer& layer, const RenderOptions& opt, const Rect& clip);
  void draw_dynamic(const Scene& scene, std::uint8_t* out, std::int32_t* ids, const std::int8_t* noise,
                    const Rect& clip);
  Rect exposure_rect(const Scene& scene, double exposure) const;
  void draw_dynamic_blurred(const Scene& scene, const Layer& layer, std::uint8_t* out, const RenderOptions& opt,
                            const Rect& clip);

  Camera camera_;
  std::vector<double> xs_, ys_;  // normalised image coordinates of pixel centres
  Layer base_, top_;
  bool top_active_ = false;  // the frame's static layer is top_ (else base_)
  bool top_from_base_ = false;  // top_ equals base_ outside top_delta_
  Rect top_delta_;
  // Depth the dynamic primitives are cast against: equal to the active
  // layer's depth except inside work_dirty_ (or anywhere, work_full_dirty_).
  std::vector<float> work_depth_;
  std::vector<Rect> work_dirty_;
  bool work_full_dirty_ = true;
  int static_renders_ = 0, layer_updates_ = 0;
  // The static primitives a scene adds to the base layer (render_top).
  std::vector<const Sphere*> extra_spheres_;
  std::vector<const Capsule*> extra_capsules_;
  std::vector<const Box*> extra_boxes_;
  // Per-frame scratch for exposure blur; the sub-frame's sample points (pixel_area).
  std::vector<std::uint16_t> blur_sum_;
  std::vector<double> xs_sample_, ys_sample_;
  // The frame's independent noise (NoiseModel::Independent).
  std::vector<std::int8_t> noise_;
  std::uint64_t noise_draw_ = 0;  // the last frame's draw: its noise key or field offset
  // The frame's rows that get noise, as runs [first, end) within the clip.
  std::vector<std::pair<int, int>> noise_rows_;
  // Per row of the static layer: a pixel within the noise's reach of the
  // level (noise_only_near_level), for the layer and (level, reach) of the key.
  std::vector<char> near_rows_;
  std::array<long, 5> near_rows_key_{-1, -1, -1, -1, -1};
};

// One-shot rendering without a persistent cache (everything rasterised).
void render(const Camera& camera, const Scene& scene, std::uint8_t* out, std::size_t out_size,
            const RenderOptions& options = {});

// Gray level a grayscale camera sees for an RGB colour.
inline double luminance(const Eigen::Vector3d& rgb) { return 0.299 * rgb.x() + 0.587 * rgb.y() + 0.114 * rgb.z(); }

namespace detail {
// Whether the renderer casts a sphere's rays four at a time (AVX2, when the
// CPU has it; on by default). Both ways give the same pixels bit for bit;
// tests compare them by switching it off.
bool vector_raycast();
void set_vector_raycast(bool on);
// Whether the blur of a lone moving sphere (no other dynamic primitive) adds
// each sub-frame's sphere pixels, less the static layer's, to the layer's sum
// (on by default) instead of drawing every sub-frame whole. Both give the
// same pixels bit for bit; tests compare them by switching it off.
bool lone_sphere_blur();
void set_lone_sphere_blur(bool on);
}  // namespace detail

}  // namespace ndacatch
