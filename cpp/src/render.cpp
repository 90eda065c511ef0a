#include "ndacatch/render.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace ndacatch {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// ---------------------------------------------------------------- validation

std::string field(const char* kind, std::size_t i, const char* name) {
  return std::string("scene.") + kind + "[" + std::to_string(i) + "]." + name;
}

void finite3(const Eigen::Vector3d& v, const std::string& name) {
  if (!v.allFinite()) throw std::invalid_argument(name + " contains NaN or infinite values");
}

void color_range(const Eigen::Vector3d& c, const std::string& name) {
  finite3(c, name);
  if (c.minCoeff() < 0 || c.maxCoeff() > 255) throw std::invalid_argument(name + " must be in [0, 255]");
}

void positive(double x, const std::string& name) {
  if (!std::isfinite(x) || x <= 0) throw std::invalid_argument(name + " must be finite and > 0");
}

void validate(const Scene& s) {
  color_range(s.background, "scene.background");
  finite3(s.light_direction, "scene.light_direction");
  if (s.light_direction.norm() < 1e-12) throw std::invalid_argument("scene.light_direction must be non-zero");
  if (!std::isfinite(s.ambient) || s.ambient < 0 || s.ambient > 1)
    throw std::invalid_argument("scene.ambient must be in [0, 1]");
  for (std::size_t i = 0; i < s.spheres.size(); ++i) {
    const Sphere& p = s.spheres[i];
    finite3(p.center, field("spheres", i, "center"));
    positive(p.radius, field("spheres", i, "radius"));
    color_range(p.color, field("spheres", i, "color"));
    finite3(p.velocity, field("spheres", i, "velocity"));
  }
  for (std::size_t i = 0; i < s.capsules.size(); ++i) {
    const Capsule& p = s.capsules[i];
    finite3(p.a, field("capsules", i, "a"));
    finite3(p.b, field("capsules", i, "b"));
    positive(p.radius, field("capsules", i, "radius"));
    color_range(p.color, field("capsules", i, "color"));
  }
  for (std::size_t i = 0; i < s.boxes.size(); ++i) {
    const Box& p = s.boxes[i];
    if (!p.pose.matrix().allFinite())
      throw std::invalid_argument(field("boxes", i, "pose") + " contains NaN or infinite values");
    const Eigen::Matrix3d R = p.pose.linear();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6)
      throw std::invalid_argument(field("boxes", i, "pose") + " rotation must be orthonormal");
    finite3(p.size, field("boxes", i, "size"));
    if (p.size.minCoeff() <= 0) throw std::invalid_argument(field("boxes", i, "size") + " must be > 0");
    color_range(p.color, field("boxes", i, "color"));
  }
}

// -------------------------------------------------------- static-part cache key

bool same(const Sphere& a, const Sphere& b) {
  return a.center == b.center && a.radius == b.radius && a.color == b.color && a.id == b.id;
}
bool same(const Capsule& a, const Capsule& b) {
  return a.a == b.a && a.b == b.b && a.radius == b.radius && a.color == b.color && a.id == b.id;
}
bool same(const Box& a, const Box& b) {
  return a.pose.matrix() == b.pose.matrix() && a.size == b.size && a.color == b.color && a.id == b.id;
}

// The static primitives of `all`, in order, equal `cached` (which holds only static ones).
template <class P>
bool same_static(const std::vector<P>& all, const std::vector<P>& cached) {
  std::size_t k = 0;
  for (const P& p : all) {
    if (p.dynamic) continue;
    if (k >= cached.size() || !same(p, cached[k])) return false;
    ++k;
  }
  return k == cached.size();
}

// ------------------------------------------------------------- rasterisation

// Pixel rectangle [x0, x1) x [y0, y1).
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int w() const { return x1 - x0; }
  int h() const { return y1 - y0; }
};

Rect unite(const Rect& a, const Rect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

Rect intersect(const Rect& a, const Rect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// The pixels whose centres can fall in [umin, umax] x [vmin, vmax], with a
// one-pixel margin against rounding.
Rect rect_of(double umin, double umax, double vmin, double vmax, const Camera& cam) {
  const double lim = 4.0 * std::max(cam.width(), cam.height());  // keeps far-off values castable to int
  umin = std::clamp(umin, -lim, lim), umax = std::clamp(umax, -lim, lim);
  vmin = std::clamp(vmin, -lim, lim), vmax = std::clamp(vmax, -lim, lim);
  Rect r{static_cast<int>(std::floor(umin - 0.5)) - 1, static_cast<int>(std::floor(vmin - 0.5)) - 1,
         static_cast<int>(std::ceil(umax - 0.5)) + 2, static_cast<int>(std::ceil(vmax - 0.5)) + 2};
  return intersect(r, Rect{0, 0, cam.width(), cam.height()});
}

Rect full(const Camera& cam) { return {0, 0, cam.width(), cam.height()}; }

// Bounding rectangle of a sphere's image; the whole image when the sphere
// straddles the camera's plane z = 0, empty when it is entirely behind it.
Rect sphere_rect(const Camera& cam, const Eigen::Vector3d& center, double r) {
  const SphereImage s = cam.sphere_image(center, r);
  if (!s.valid) return (cam.world_to_camera() * center).z() < -r ? Rect{} : full(cam);
  const Eigen::Vector2d h = s.half_extent();
  return rect_of(s.center.x() - h.x(), s.center.x() + h.x(), s.center.y() - h.y(), s.center.y() + h.y(), cam);
}

// A capsule is the convex hull of its end spheres and projection keeps
// convex hulls, so the union of their rectangles bounds its image.
Rect capsule_rect(const Camera& cam, const Capsule& c) {
  const double za = (cam.world_to_camera() * c.a).z(), zb = (cam.world_to_camera() * c.b).z();
  if (za < -c.radius && zb < -c.radius) return {};
  if (za <= c.radius || zb <= c.radius) return full(cam);
  return unite(sphere_rect(cam, c.a, c.radius), sphere_rect(cam, c.b, c.radius));
}

Rect box_rect(const Camera& cam, const Box& b) {
  double umin = INFINITY, umax = -INFINITY, vmin = INFINITY, vmax = -INFINITY;
  int behind = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner(((k & 1) ? 0.5 : -0.5) * b.size.x(), ((k & 2) ? 0.5 : -0.5) * b.size.y(),
                                 ((k & 4) ? 0.5 : -0.5) * b.size.z());
    const Eigen::Vector3d p = cam.world_to_camera() * (b.pose * corner);
    if (p.z() <= 1e-9) {
      ++behind;
      continue;
    }
    const double u = cam.fx() * p.x() / p.z() + cam.cx(), v = cam.fy() * p.y() / p.z() + cam.cy();
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  }
  if (behind == 8) return {};
  if (behind > 0) return full(cam);
  return rect_of(umin, umax, vmin, vmax, cam);
}

// A rectangle of the image being drawn into: float colour (channels per
// pixel), depth (camera z), optional ids. Pixel (i, j) of the image is entry
// (j - rect.y0) * rect.w() + (i - rect.x0).
struct Target {
  Rect rect;
  int channels = 1;
  float* depth = nullptr;
  float* color = nullptr;
  std::int32_t* ids = nullptr;
};

struct Shade {
  Eigen::Vector3d light;  // unit, camera frame
  double ambient;
  int channels;
};

// The colour a camera of `channels` channels records for an RGB colour.
std::array<float, 3> surface_color(const Eigen::Vector3d& rgb, int channels) {
  if (channels == 1) return {static_cast<float>(luminance(rgb)), 0.f, 0.f};
  return {static_cast<float>(rgb.x()), static_cast<float>(rgb.y()), static_cast<float>(rgb.z())};
}

// Casts the ray of every pixel of `r` (clipped to the target) through `hit`,
// which returns whether the ray d = (x, y, 1) (camera frame, unnormalised so
// that t is the camera z) meets the primitive nearer than tmax, and then sets
// t and the unit normal n. Nearest surface wins.
template <class Hit>
void cast(const Rect& r_in, Target& tg, const std::vector<double>& xs, const std::vector<double>& ys,
          const std::array<float, 3>& col, int id, const Shade& sh, Hit&& hit) {
  const Rect r = intersect(r_in, tg.rect);
  if (r.empty()) return;
  const int w = tg.rect.w();
  for (int j = r.y0; j < r.y1; ++j) {
    const std::size_t row = static_cast<std::size_t>(j - tg.rect.y0) * w;
    for (int i = r.x0; i < r.x1; ++i) {
      const std::size_t k = row + (i - tg.rect.x0);
      const Eigen::Vector3d d(xs[i], ys[j], 1.0);
      double t;
      Eigen::Vector3d n;
      if (!hit(d, static_cast<double>(tg.depth[k]), t, n)) continue;
      tg.depth[k] = static_cast<float>(t);
      const float s = static_cast<float>(sh.ambient + (1.0 - sh.ambient) * std::max(0.0, n.dot(sh.light)));
      for (int c = 0; c < sh.channels; ++c) tg.color[k * sh.channels + c] = col[c] * s;
      if (tg.ids) tg.ids[k] = id;
    }
  }
}

// Nearest root t > 0 of |t d - c|^2 = r^2 below tmax; k = |c|^2 - r^2.
inline bool ray_sphere(const Eigen::Vector3d& d, const Eigen::Vector3d& c, double k, double tmax, double& t) {
  const double a = d.squaredNorm(), b = d.dot(c);
  const double disc = b * b - a * k;
  if (disc < 0) return false;
  t = (b - std::sqrt(disc)) / a;
  return t > 0 && t < tmax;
}

void draw_sphere(const Camera& cam, const Eigen::Vector3d& center_w, double radius, const Eigen::Vector3d& rgb,
                 int id, const Rect& rect, Target& tg, const std::vector<double>& xs, const std::vector<double>& ys,
                 const Shade& sh) {
  const Eigen::Vector3d c = cam.world_to_camera() * center_w;
  if (c.squaredNorm() <= radius * radius) return;  // camera inside the sphere: nothing sensible to draw
  const double k = c.squaredNorm() - radius * radius, inv_r = 1.0 / radius;
  cast(rect, tg, xs, ys, surface_color(rgb, sh.channels), id, sh,
       [&](const Eigen::Vector3d& d, double tmax, double& t, Eigen::Vector3d& n) {
         if (!ray_sphere(d, c, k, tmax, t)) return false;
         n = (t * d - c) * inv_r;
         return true;
       });
}

void draw_capsule(const Camera& cam, const Capsule& cap, const Rect& rect, Target& tg,
                  const std::vector<double>& xs, const std::vector<double>& ys, const Shade& sh) {
  const Eigen::Vector3d a = cam.world_to_camera() * cap.a, b = cam.world_to_camera() * cap.b;
  const Eigen::Vector3d ba = b - a, oa = -a;  // ray origin (the camera) relative to a
  const double r = cap.radius, r2 = r * r, baba = ba.squaredNorm(), baoa = ba.dot(oa), oaoa = oa.squaredNorm();
  // Camera inside the capsule: skip it.
  const double h0 = std::clamp(baba > 0 ? baoa / baba : 0.0, 0.0, 1.0);
  if ((oa - h0 * ba).squaredNorm() <= r2) return;
  const double ka = a.squaredNorm() - r2, kb = b.squaredNorm() - r2;
  cast(rect, tg, xs, ys, surface_color(cap.color, sh.channels), cap.id, sh,
       [&](const Eigen::Vector3d& d, double tmax, double& t, Eigen::Vector3d& n) {
         // Side: distance of o + t d from the axis equals r (quadratic A t^2 + 2 B t + C = 0).
         const double bard = ba.dot(d), dd = d.squaredNorm(), rdoa = d.dot(oa);
         const double A = baba * dd - bard * bard, B = baba * rdoa - baoa * bard, C = baba * oaoa - baoa * baoa - r2 * baba;
         if (A > 1e-12 * baba * dd) {
           const double h = B * B - A * C;
           if (h < 0) return false;  // misses the infinite cylinder, hence the capsule
           const double ts = (-B - std::sqrt(h)) / A;
           const double y = baoa + ts * bard;
           // An entry through the side within the segment comes first: the end
           // spheres lie inside the infinite cylinder.
           if (y > 0 && y < baba) {
             if (!(ts > 0 && ts < tmax)) return false;
             t = ts;
             const Eigen::Vector3d p = t * d - a;
             n = (p - ba * (p.dot(ba) / baba)) / r;
             return true;
           }
         }
         // Otherwise through an end sphere: the nearer of the two.
         double ta = 0, tb = 0;
         const bool ha = ray_sphere(d, a, ka, tmax, ta), hb = ray_sphere(d, b, kb, tmax, tb);
         if (!ha && !hb) return false;
         const bool use_a = ha && (!hb || ta < tb);
         t = use_a ? ta : tb;
         n = (t * d - (use_a ? a : b)) / r;
         return true;
       });
}

void draw_box(const Camera& cam, const Box& box, const Rect& rect, Target& tg, const std::vector<double>& xs,
              const std::vector<double>& ys, const Shade& sh) {
  const Eigen::Isometry3d T = cam.world_to_camera() * box.pose;  // box -> camera
  const Eigen::Matrix3d R = T.linear(), Rt = R.transpose();
  const Eigen::Vector3d o = -(Rt * T.translation());  // camera centre in the box frame
  const Eigen::Vector3d half = 0.5 * box.size;
  if ((o.cwiseAbs() - half).maxCoeff() < 0) return;  // camera inside the box
  cast(rect, tg, xs, ys, surface_color(box.color, sh.channels), box.id, sh,
       [&](const Eigen::Vector3d& d, double tmax, double& t, Eigen::Vector3d& n) {
         // Slabs in the box frame.
         const Eigen::Vector3d db = Rt * d;
         double tn = -INFINITY, tf = INFINITY;
         int axis = 0;
         for (int k = 0; k < 3; ++k) {
           if (std::abs(db[k]) < 1e-15) {
             if (std::abs(o[k]) > half[k]) return false;
             continue;
           }
           const double inv = 1.0 / db[k];
           double t1 = (-half[k] - o[k]) * inv, t2 = (half[k] - o[k]) * inv;
           if (t1 > t2) std::swap(t1, t2);
           if (t1 > tn) tn = t1, axis = k;
           tf = std::min(tf, t2);
         }
         if (!(tn <= tf && tn > 0 && tn < tmax)) return false;
         t = tn;
         Eigen::Vector3d nb = Eigen::Vector3d::Zero();
         nb[axis] = db[axis] > 0 ? -1.0 : 1.0;  // the face the ray enters faces against it
         n = R * nb;
         return true;
       });
}

// ---------------------------------------------------------------- noise

// Standard-normal quantiles at (k + 0.5) / 4096, rescaled to unit variance.
const std::array<float, 4096>& normal_table() {
  static const std::array<float, 4096> table = [] {
    std::array<double, 4096> q{};
    for (int k = 0; k < 4096; ++k) {
      const double p = (k + 0.5) / 4096.0;
      double lo = -10, hi = 10;  // bisection on Phi(x) = erfc(-x / sqrt 2) / 2
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
      }
      q[k] = 0.5 * (lo + hi);
    }
    double var = 0;
    for (double x : q) var += x * x;
    const double scale = 1.0 / std::sqrt(var / 4096.0);
    std::array<float, 4096> t{};
    for (int k = 0; k < 4096; ++k) t[k] = static_cast<float>(q[k] * scale);
    return t;
  }();
  return table;
}

// A fixed field of 2^18 unit normals (fixed point, x 256) drawn once from the
// quantile table; each frame reads it from a random offset. Independent draws
// per pixel cost ~1.5 ns (100 us a frame); this is a contiguous multiply-add
// the compiler vectorises (a few us), and frames still differ: the offset
// comes from the frame's rng draw, so the same seed gives the same images.
constexpr std::size_t kNoiseField = std::size_t{1} << 18;

const std::vector<std::int16_t>& noise_field() {
  static const std::vector<std::int16_t> field = [] {
    const auto& table = normal_table();
    std::vector<std::int16_t> f(kNoiseField);
    std::mt19937_64 gen(0x6e6f697365ull);  // fixed: the field is part of the renderer
    for (auto& v : f) v = static_cast<std::int16_t>(std::lrint(table[gen() & 4095u] * 256.0f));
    return f;
  }();
  return field;
}

// The field scaled to one std in whole gray levels (int8; the tails of std
// 36 fit), kept per thread for the last std used: a frame is then one
// saturating add of two byte arrays, which the compiler vectorises.
const std::vector<std::int8_t>& scaled_field(double std_dev) {
  thread_local double cached_std = -1;
  thread_local std::vector<std::int8_t> scaled;
  if (std_dev != cached_std) {
    const auto& field = noise_field();
    scaled.resize(field.size());
    for (std::size_t i = 0; i < field.size(); ++i)
      scaled[i] = static_cast<std::int8_t>(std::clamp<long>(std::lrint(field[i] * std_dev / 256.0), -127, 127));
    cached_std = std_dev;
  }
  return scaled;
}

void add_noise_span(std::uint8_t* __restrict img, const std::int8_t* __restrict noise, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const int v = img[i] + noise[i];
    img[i] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
  }
}

void add_noise(std::uint8_t* img, std::size_t n, double std_dev, std::mt19937_64& rng) {
  if (std_dev > 36) throw std::invalid_argument("noise_std above 36 gray levels is not supported");
  const auto& field = scaled_field(std_dev);
  std::size_t done = 0, offset = static_cast<std::size_t>(rng() % kNoiseField);
  while (done < n) {
    const std::size_t len = std::min(n - done, kNoiseField - offset);
    add_noise_span(img + done, field.data() + offset, len);
    done += len;
    offset = 0;
  }
}

inline std::uint8_t to_u8(float v) { return static_cast<std::uint8_t>(std::clamp(std::lrint(v), 0L, 255L)); }

}  // namespace

// ---------------------------------------------------------------- Renderer

Renderer::Renderer(Camera camera) : camera_(std::move(camera)) {
  xs_.resize(camera_.width());
  ys_.resize(camera_.height());
  for (int i = 0; i < camera_.width(); ++i) xs_[i] = (i + 0.5 - camera_.cx()) / camera_.fx();
  for (int j = 0; j < camera_.height(); ++j) ys_[j] = (j + 0.5 - camera_.cy()) / camera_.fy();
}

std::size_t Renderer::image_size() const {
  return static_cast<std::size_t>(camera_.width()) * camera_.height() * camera_.channels();
}

bool Renderer::static_matches(const Scene& s) const {
  return cached_ && s.background == static_scene_.background && s.light_direction == static_scene_.light_direction &&
         s.ambient == static_scene_.ambient && same_static(s.spheres, static_scene_.spheres) &&
         same_static(s.capsules, static_scene_.capsules) && same_static(s.boxes, static_scene_.boxes);
}

void Renderer::render_static(const Scene& scene) {
  static_scene_ = Scene{scene.background, scene.light_direction, scene.ambient, {}, {}, {}};
  for (const auto& p : scene.spheres) if (!p.dynamic) static_scene_.spheres.push_back(p);
  for (const auto& p : scene.capsules) if (!p.dynamic) static_scene_.capsules.push_back(p);
  for (const auto& p : scene.boxes) if (!p.dynamic) static_scene_.boxes.push_back(p);

  const int C = camera_.channels();
  const std::size_t n = static_cast<std::size_t>(camera_.width()) * camera_.height();
  depth_.assign(n, kInf);
  ids_.assign(n, -1);
  color_.resize(n * C);
  const auto bg = surface_color(scene.background, C);
  for (std::size_t k = 0; k < n; ++k)
    for (int c = 0; c < C; ++c) color_[k * C + c] = bg[c];

  Target tg{full(camera_), C, depth_.data(), color_.data(), ids_.data()};
  const Shade sh{(camera_.world_to_camera().linear() * scene.light_direction).normalized(), scene.ambient, C};
  for (const auto& p : static_scene_.boxes) draw_box(camera_, p, box_rect(camera_, p), tg, xs_, ys_, sh);
  for (const auto& p : static_scene_.capsules) draw_capsule(camera_, p, capsule_rect(camera_, p), tg, xs_, ys_, sh);
  for (const auto& p : static_scene_.spheres)
    draw_sphere(camera_, p.center, p.radius, p.color, p.id, sphere_rect(camera_, p.center, p.radius), tg, xs_, ys_, sh);

  image_.resize(n * C);
  for (std::size_t k = 0; k < n * C; ++k) image_[k] = to_u8(color_[k]);
  cached_ = true;
  ++static_renders_;
}

void Renderer::render(const Scene& scene, std::uint8_t* out, std::size_t out_size, const RenderOptions& opt) {
  if (!out) throw std::invalid_argument("out must not be null");
  if (out_size != image_size())
    throw std::invalid_argument("out_size must be width * height * channels = " + std::to_string(image_size()) +
                                ", got " + std::to_string(out_size));
  if (!std::isfinite(opt.noise_std) || opt.noise_std < 0)
    throw std::invalid_argument("noise_std must be finite and >= 0");
  if (opt.noise_std > 0 && !opt.rng) throw std::invalid_argument("noise_std > 0 needs an rng");
  if (!std::isfinite(opt.exposure) || opt.exposure < 0) throw std::invalid_argument("exposure must be finite and >= 0");
  if (opt.exposure > 0 && (opt.subframes < 1 || opt.subframes > 64))
    throw std::invalid_argument("subframes must be in [1, 64]");
  validate(scene);

  if (!static_matches(scene)) render_static(scene);
  std::memcpy(out, image_.data(), image_.size());
  if (opt.ids) std::memcpy(opt.ids, ids_.data(), ids_.size() * sizeof(std::int32_t));

  // The rectangle holding every dynamic primitive over the whole exposure.
  const double half_exposure = 0.5 * opt.exposure;
  Rect rect;
  for (const auto& p : scene.spheres)
    if (p.dynamic) {
      rect = unite(rect, sphere_rect(camera_, p.center - half_exposure * p.velocity, p.radius));
      rect = unite(rect, sphere_rect(camera_, p.center + half_exposure * p.velocity, p.radius));
    }
  for (const auto& p : scene.capsules) if (p.dynamic) rect = unite(rect, capsule_rect(camera_, p));
  for (const auto& p : scene.boxes) if (p.dynamic) rect = unite(rect, box_rect(camera_, p));

  if (!rect.empty()) {
    const int C = camera_.channels(), W = camera_.width();
    const std::size_t n = static_cast<std::size_t>(rect.w()) * rect.h();
    rect_depth_.resize(n);
    rect_color_.resize(n * C);
    if (opt.ids) rect_ids_.resize(n);
    const int S = opt.exposure > 0 ? opt.subframes : 1;
    if (S > 1) rect_sum_.assign(n * C, 0.f);
    const Shade sh{(camera_.world_to_camera().linear() * scene.light_direction).normalized(), scene.ambient, C};
    for (int s = 0; s < S; ++s) {
      // Start from the static layer inside the rectangle.
      for (int j = rect.y0; j < rect.y1; ++j) {
        const std::size_t src = static_cast<std::size_t>(j) * W + rect.x0, dst = static_cast<std::size_t>(j - rect.y0) * rect.w();
        std::memcpy(&rect_depth_[dst], &depth_[src], rect.w() * sizeof(float));
        std::memcpy(&rect_color_[dst * C], &color_[src * C], rect.w() * C * sizeof(float));
      }
      const bool want_ids = opt.ids && s == S / 2;
      if (want_ids)
        for (int j = rect.y0; j < rect.y1; ++j)
          std::memcpy(&rect_ids_[static_cast<std::size_t>(j - rect.y0) * rect.w()],
                      &ids_[static_cast<std::size_t>(j) * W + rect.x0], rect.w() * sizeof(std::int32_t));
      Target tg{rect, C, rect_depth_.data(), rect_color_.data(), want_ids ? rect_ids_.data() : nullptr};
      const double dt = S > 1 ? opt.exposure * ((s + 0.5) / S - 0.5) : 0.0;
      for (const auto& p : scene.boxes) if (p.dynamic) draw_box(camera_, p, box_rect(camera_, p), tg, xs_, ys_, sh);
      for (const auto& p : scene.capsules)
        if (p.dynamic) draw_capsule(camera_, p, capsule_rect(camera_, p), tg, xs_, ys_, sh);
      for (const auto& p : scene.spheres)
        if (p.dynamic) {
          const Eigen::Vector3d c = p.center + dt * p.velocity;
          draw_sphere(camera_, c, p.radius, p.color, p.id, sphere_rect(camera_, c, p.radius), tg, xs_, ys_, sh);
        }
      if (S > 1)
        for (std::size_t k = 0; k < n * C; ++k) rect_sum_[k] += rect_color_[k];
      if (want_ids)
        for (int j = rect.y0; j < rect.y1; ++j)
          std::memcpy(&opt.ids[static_cast<std::size_t>(j) * W + rect.x0],
                      &rect_ids_[static_cast<std::size_t>(j - rect.y0) * rect.w()], rect.w() * sizeof(std::int32_t));
    }
    const float* src = S > 1 ? rect_sum_.data() : rect_color_.data();
    const float scale = 1.0f / S;
    for (int j = rect.y0; j < rect.y1; ++j) {
      std::uint8_t* o = out + (static_cast<std::size_t>(j) * W + rect.x0) * C;
      const float* r = src + static_cast<std::size_t>(j - rect.y0) * rect.w() * C;
      for (int k = 0; k < rect.w() * C; ++k) o[k] = to_u8(r[k] * scale);
    }
  }
  if (opt.noise_std > 0) add_noise(out, out_size, opt.noise_std, *opt.rng);
}

void render(const Camera& camera, const Scene& scene, std::uint8_t* out, std::size_t out_size,
            const RenderOptions& options) {
  Renderer r(camera);
  r.render(scene, out, out_size, options);
}

}  // namespace ndacatch
