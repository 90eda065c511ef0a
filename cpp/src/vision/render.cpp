#include "ndacatch/vision/render.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "ndacatch/util/check.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

namespace ndacatch {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// ---------------------------------------------------------------- validation

// Names are built only on failure: validation runs on every frame.
struct Name {
  const char* kind;  // "spheres", ... or nullptr for a scene-level field
  std::size_t i;
  const char* field;
  std::string str() const {
    if (!kind) return std::string("scene.") + field;
    return std::string("scene.") + kind + "[" + std::to_string(i) + "]." + field;
  }
};

void color_range(const Eigen::Vector3d& c, const Name& name) {
  check::finite3(c, name);
  if (c.minCoeff() < 0 || c.maxCoeff() > 255) check::fail(name.str(), "must be in [0, 255]");
}

void validate(const Scene& s) {
  color_range(s.background, Name{nullptr, 0, "background"});
  check::finite3(s.light_direction, Name{nullptr, 0, "light_direction"});
  if (s.light_direction.norm() < 1e-12) throw std::invalid_argument("scene.light_direction must be non-zero");
  check::in_closed(s.ambient, 0.0, 1.0, "scene.ambient");
  for (std::size_t i = 0; i < s.spheres.size(); ++i) {
    const Sphere& p = s.spheres[i];
    check::finite3(p.center, Name{"spheres", i, "center"});
    check::positive(p.radius, Name{"spheres", i, "radius"});
    color_range(p.color, Name{"spheres", i, "color"});
    check::finite3(p.velocity, Name{"spheres", i, "velocity"});
  }
  for (std::size_t i = 0; i < s.capsules.size(); ++i) {
    const Capsule& p = s.capsules[i];
    check::finite3(p.a, Name{"capsules", i, "a"});
    check::finite3(p.b, Name{"capsules", i, "b"});
    check::positive(p.radius, Name{"capsules", i, "radius"});
    color_range(p.color, Name{"capsules", i, "color"});
  }
  for (std::size_t i = 0; i < s.boxes.size(); ++i) {
    const Box& p = s.boxes[i];
    if (!p.pose.matrix().allFinite()) check::fail(Name{"boxes", i, "pose"}.str(), "contains NaN or infinite values");
    const Eigen::Matrix3d R = p.pose.linear();
    if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6)
      check::fail(Name{"boxes", i, "pose"}.str(), "rotation must be orthonormal");
    check::finite3(p.size, Name{"boxes", i, "size"});
    if (p.size.minCoeff() <= 0) check::fail(Name{"boxes", i, "size"}.str(), "must be > 0");
    color_range(p.color, Name{"boxes", i, "color"});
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

using Rect = PixelRect;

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
// Same as Camera::sphere_image's bounding box, without the conic algebra:
// in the camera frame the silhouette's extreme x / z is where the plane
// through the y axis tangent to the sphere touches it.
Rect sphere_rect(const Camera& cam, const Eigen::Vector3d& center, double r) {
  const Eigen::Vector3d c = cam.world_to_camera() * center;
  if (!(c.z() > r)) return c.z() < -r ? Rect{} : full(cam);
  // Tangent lines from the origin to the circle of radius r about (p, z) in
  // a 2-D section: slopes (p z -+ r sqrt(p^2 + z^2 - r^2)) / (z^2 - r^2).
  const double z2 = c.z() * c.z() - r * r;
  const auto extent = [&](double p, double f, double o, double& lo, double& hi) {
    const double q = r * std::sqrt(std::max(0.0, p * p + z2));
    lo = f * (p * c.z() - q) / z2 + o;
    hi = f * (p * c.z() + q) / z2 + o;
  };
  double umin, umax, vmin, vmax;
  extent(c.x(), cam.fx(), cam.cx(), umin, umax);
  extent(c.y(), cam.fy(), cam.cy(), vmin, vmax);
  return rect_of(umin, umax, vmin, vmax, cam);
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

// The image being drawn into: depth (camera z), uint8 image (channels per
// pixel), optional ids, all width-strided over the whole frame.
struct Target {
  int width = 0;
  int channels = 1;
  float* depth = nullptr;
  std::uint8_t* image = nullptr;
  std::int32_t* ids = nullptr;
  // Per-byte sensor noise added to what is drawn (nullptr: none).
  const std::int8_t* noise = nullptr;
};

inline std::uint8_t add_sat(std::uint8_t v, std::int8_t noise) {
  const int x = v + noise;
  return static_cast<std::uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x));
}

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

// Clamps to [0, 255] and rounds to the nearest integer, ties to even (the
// default rounding mode), in one instruction where SSE has it.
inline std::uint8_t to_u8(float v) {
  v = std::min(std::max(v, 0.0f), 255.0f);
#if defined(__SSE2__)
  return static_cast<std::uint8_t>(_mm_cvtss_si32(_mm_set_ss(v)));
#else
  return static_cast<std::uint8_t>(std::lrint(v));
#endif
}

// Narrows [i0, i1) to the pixels whose centres' normalised x can lie in
// [xl, xr], with a one-pixel margin against rounding; false when empty.
inline bool narrow(double xl, double xr, double fx, double cx, int& i0, int& i1) {
  const double ul = xl * fx + cx, ur = xr * fx + cx;
  if (!(ur >= -2.0 && ul <= i1 + 2.0)) return false;  // also rejects NaN
  const int a = static_cast<int>(std::ceil(std::max(ul, -4.0) - 0.5)) - 1;
  const int b = static_cast<int>(std::floor(std::min(ur, i1 + 4.0) - 0.5)) + 2;
  i0 = std::max(i0, a);
  i1 = std::min(i1, b);
  return i1 > i0;
}

// The x-interval of the row where the quadratic a2 x^2 + a1 x + a0 is >= 0,
// given a2 < 0; false when it is empty.
inline bool quadratic_interval(double a2, double a1, double a0, double& xl, double& xr) {
  const double disc = a1 * a1 - 4 * a2 * a0;
  if (!(disc >= 0)) return false;
  const double sq = std::sqrt(disc);
  xl = (-a1 + sq) / (2 * a2);  // a2 < 0: this is the smaller root
  xr = (-a1 - sq) / (2 * a2);
  return true;
}

// The shade of a surface whose normal makes n.l = n_dot_l with the light.
inline float shade(const Shade& sh, double n_dot_l) {
  return static_cast<float>(sh.ambient + (1.0 - sh.ambient) * std::max(0.0, n_dot_l));
}

// Pixel k (of C channels) of the target: the surface at depth t with shade s.
inline void write_pixel(Target& tg, std::size_t k, double t, float s, const std::array<float, 3>& col, int id, int C) {
  tg.depth[k] = static_cast<float>(t);
  if (tg.noise)
    for (int c = 0; c < C; ++c) tg.image[k * C + c] = add_sat(to_u8(col[c] * s), tg.noise[k * C + c]);
  else
    for (int c = 0; c < C; ++c) tg.image[k * C + c] = to_u8(col[c] * s);
  if (tg.ids) tg.ids[k] = id;
}

// Casts the ray of every pixel of `r` (clipped to the target) through `hit`,
// which returns whether the ray d = (x, y, 1) (camera frame, unnormalised so
// that t is the camera z) meets the primitive nearer than tmax, and then sets
// t and the unit normal n. `span(y, i0, i1)` narrows a row's pixel range
// [i0, i1) to a superset of the primitive's pixels on the row at normalised
// y (false: none). Nearest surface wins.
template <class Span, class Hit>
void cast(const Rect& r, Target& tg, const std::vector<double>& xs, const std::vector<double>& ys,
          const std::array<float, 3>& col, int id, const Shade& sh, Span&& span, Hit&& hit) {
  if (r.empty()) return;
  const int C = sh.channels;
  for (int j = r.y0; j < r.y1; ++j) {
    int i0 = r.x0, i1 = r.x1;
    if (!span(ys[j], i0, i1)) continue;
    const std::size_t row = static_cast<std::size_t>(j) * tg.width;
    for (int i = i0; i < i1; ++i) {
      const std::size_t k = row + i;
      const Eigen::Vector3d d(xs[i], ys[j], 1.0);
      double t;
      Eigen::Vector3d n;
      if (!hit(d, static_cast<double>(tg.depth[k]), t, n)) continue;
      write_pixel(tg, k, t, shade(sh, n.dot(sh.light)), col, id, C);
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

// Row spans of a sphere (camera-frame centre c, k = |c|^2 - r^2): the ray
// d = (x, y, 1) meets it where (d.c)^2 - |d|^2 k >= 0, a quadratic in x.
struct SphereSpan {
  Eigen::Vector3d c;
  double k, a2, fx, cx;
  SphereSpan(const Eigen::Vector3d& c_, double r, const Camera& cam)
      : c(c_), k(c_.squaredNorm() - r * r), a2(r * r - c_.y() * c_.y() - c_.z() * c_.z()), fx(cam.fx()), cx(cam.cx()) {}
  bool operator()(double y, int& i0, int& i1) const {
    if (!(a2 < 0)) return true;  // not an ellipse (camera beside the sphere): no narrowing
    const double Y = y * c.y() + c.z();
    double xl, xr;
    if (!quadratic_interval(a2, 2 * c.x() * Y, Y * Y - (y * y + 1) * k, xl, xr)) return false;
    return narrow(xl, xr, fx, cx, i0, i1);
  }
};

// A sphere against the rays d = (x, y, 1) of the camera frame: the nearest
// root t > 0 of |t d - c|^2 = r^2 below the depth there, and the shade of
// the normal (t d - c) / r. Written out term by term so that the four-lane
// path below does each operation in the same order (Eigen's reductions of a
// 3-vector: (x0 y0 + x1 y1) + x2 y2).
struct SphereRay {
  Eigen::Vector3d c;
  double k, inv_r;
  bool hit(double x, double y, double tmax, const Shade& sh, double& t, float& s) const {
    const double a = (x * x + y * y) + 1.0, b = (x * c.x() + y * c.y()) + c.z();
    const double disc = b * b - a * k;
    if (disc < 0) return false;
    t = (b - std::sqrt(disc)) / a;
    if (!(t > 0 && t < tmax)) return false;
    const double nx = (t * x - c.x()) * inv_r, ny = (t * y - c.y()) * inv_r, nz = (t - c.z()) * inv_r;
    s = shade(sh, (nx * sh.light.x() + ny * sh.light.y()) + nz * sh.light.z());
    return true;
  }
};

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define NDACATCH_RENDER_AVX2 1
// SphereRay::hit for the four pixels at xs[0..3] of row y: the mask of hits,
// with t and s of each. AVX2 alone, no FMA (the scalar build has none), and
// correctly rounded sqrt and division: the same bits as the scalar path.
__attribute__((target("avx2"))) int sphere_quad(const SphereRay& r, const Shade& sh, const double* xs, double y,
                                                const float* depth, double* t_out, float* s_out) {
  const __m256d x = _mm256_loadu_pd(xs);
  const __m256d cx = _mm256_set1_pd(r.c.x()), cy = _mm256_set1_pd(r.c.y()), cz = _mm256_set1_pd(r.c.z());
  const __m256d a = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(x, x), _mm256_set1_pd(y * y)), _mm256_set1_pd(1.0));
  const __m256d b = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(x, cx), _mm256_set1_pd(y * r.c.y())), cz);
  const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(b, b), _mm256_mul_pd(a, _mm256_set1_pd(r.k)));
  // disc < 0 gives a NaN t, which fails both comparisons.
  const __m256d t = _mm256_div_pd(_mm256_sub_pd(b, _mm256_sqrt_pd(disc)), a);
  const __m256d tmax = _mm256_cvtps_pd(_mm_loadu_ps(depth));
  const int mask = _mm256_movemask_pd(
      _mm256_and_pd(_mm256_cmp_pd(t, _mm256_setzero_pd(), _CMP_GT_OQ), _mm256_cmp_pd(t, tmax, _CMP_LT_OQ)));
  if (mask == 0) return 0;
  const __m256d inv_r = _mm256_set1_pd(r.inv_r);
  const __m256d nx = _mm256_mul_pd(_mm256_sub_pd(_mm256_mul_pd(t, x), cx), inv_r);
  const __m256d ny = _mm256_mul_pd(_mm256_sub_pd(_mm256_mul_pd(t, _mm256_set1_pd(y)), cy), inv_r);
  const __m256d nz = _mm256_mul_pd(_mm256_sub_pd(t, cz), inv_r);
  const __m256d ndl = _mm256_add_pd(
      _mm256_add_pd(_mm256_mul_pd(nx, _mm256_set1_pd(sh.light.x())), _mm256_mul_pd(ny, _mm256_set1_pd(sh.light.y()))),
      _mm256_mul_pd(nz, _mm256_set1_pd(sh.light.z())));
  // std::max(0.0, v) is (0 < v ? v : 0), as max_pd(v, 0) (NaN: 0).
  const __m256d lit = _mm256_max_pd(ndl, _mm256_setzero_pd());
  const __m256d v = _mm256_add_pd(_mm256_set1_pd(sh.ambient), _mm256_mul_pd(_mm256_set1_pd(1.0 - sh.ambient), lit));
  _mm256_storeu_pd(t_out, t);
  _mm_storeu_ps(s_out, _mm256_cvtpd_ps(v));
  return mask;
}

bool vector_paths_available() {
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2 && detail::vector_raycast();
}

// A sub-frame's four gray pixels at `sum` (the lanes of mask): to_u8(col s)
// less the layer's value added, as the scalar path does lane by lane
// (cvtps2dq rounds as cvtss2si does, under the same MXCSR mode).
__attribute__((target("avx2"))) void add_gray_quad(std::uint16_t* sum, const std::uint8_t* layer, const float* s,
                                                   float col, int mask) {
  const __m128 v = _mm_min_ps(_mm_max_ps(_mm_mul_ps(_mm_set1_ps(col), _mm_loadu_ps(s)), _mm_setzero_ps()),
                              _mm_set1_ps(255.0f));
  std::int32_t layer4;
  std::memcpy(&layer4, layer, 4);
  const __m128i delta = _mm_sub_epi32(_mm_cvtps_epi32(v), _mm_cvtepu8_epi32(_mm_cvtsi32_si128(layer4)));
  const __m128i lanes = _mm_set_epi32(mask & 8 ? -1 : 0, mask & 4 ? -1 : 0, mask & 2 ? -1 : 0, mask & 1 ? -1 : 0);
  std::uint64_t sum4;
  std::memcpy(&sum4, sum, 8);
  const __m128i added = _mm_add_epi32(_mm_cvtepu16_epi32(_mm_cvtsi64_si128(static_cast<long long>(sum4))),
                                      _mm_and_si128(delta, lanes));
  const __m128i packed = _mm_shuffle_epi8(added, _mm_setr_epi8(0, 1, 4, 5, 8, 9, 12, 13, -1, -1, -1, -1, -1, -1, -1, -1));
  sum4 = static_cast<std::uint64_t>(_mm_cvtsi128_si64(packed));
  std::memcpy(sum, &sum4, 8);
}
#else
bool vector_paths_available() { return false; }
#endif

// A quad writer that hands each hit lane to write(j, i, t, s).
template <class Write>
auto each_lane(Write& write) {
  return [&write](int j, int i, int mask, const double* t, const float* s) {
    for (int l = 0; l < 4; ++l)
      if (mask & (1 << l)) write(j, i + l, t[l], s[l]);
  };
}

// cast() for a sphere, four pixels at a time where the CPU allows: the rays
// of `rect` against the depths `depth` (a width-wide image), write(j, i, t,
// s) for every pixel (row j, column i) whose ray meets the sphere in front,
// or write_quad(j, i, mask, t, s) for the hits (bits of mask) among the
// four from column i.
template <class Write, class WriteQuad>
void cast_sphere(const Rect& rect, int width, const float* depth, const std::vector<double>& xs,
                 const std::vector<double>& ys, const Shade& sh, const SphereSpan& span, const SphereRay& ray,
                 Write&& write, WriteQuad&& write_quad) {
  if (rect.empty()) return;
  const bool quads = vector_paths_available();
  for (int j = rect.y0; j < rect.y1; ++j) {
    int i0 = rect.x0, i1 = rect.x1;
    if (!span(ys[j], i0, i1)) continue;
    const std::size_t row = static_cast<std::size_t>(j) * width;
    int i = i0;
#if defined(NDACATCH_RENDER_AVX2)
    for (; quads && i + 4 <= i1; i += 4) {
      double t[4];
      float s[4];
      const int mask = sphere_quad(ray, sh, xs.data() + i, ys[j], depth + row + i, t, s);
      if (mask) write_quad(j, i, mask, t, s);
    }
#endif
    for (; i < i1; ++i) {
      double t;
      float s;
      if (ray.hit(xs[i], ys[j], static_cast<double>(depth[row + i]), sh, t, s)) write(j, i, t, s);
    }
  }
}

// The camera-frame ray of a sphere; false: the camera is inside it (nothing sensible to draw).
bool sphere_ray(const Camera& cam, const Eigen::Vector3d& center_w, double radius, SphereRay& ray, Eigen::Vector3d& c) {
  c = cam.world_to_camera() * center_w;
  if (c.squaredNorm() <= radius * radius) return false;
  ray = SphereRay{c, c.squaredNorm() - radius * radius, 1.0 / radius};
  return true;
}

void draw_sphere(const Camera& cam, const Eigen::Vector3d& center_w, double radius, const Eigen::Vector3d& rgb,
                 int id, const Rect& rect, Target& tg, const std::vector<double>& xs, const std::vector<double>& ys,
                 const Shade& sh) {
  SphereRay ray;
  Eigen::Vector3d c;
  if (!sphere_ray(cam, center_w, radius, ray, c)) return;
  const std::array<float, 3> col = surface_color(rgb, sh.channels);
  const int C = sh.channels;
  const auto write = [&](int j, int i, double t, float s) {
    write_pixel(tg, static_cast<std::size_t>(j) * tg.width + i, t, s, col, id, C);
  };
  cast_sphere(rect, tg.width, tg.depth, xs, ys, sh, SphereSpan(c, radius, cam), ray, write, each_lane(write));
}

// One sub-frame of a moving sphere in front of the static layer alone (no
// other dynamic primitive): where its rays meet it before the layer's depth,
// the sphere's value less the layer's is added to `sum` (the rectangle u's
// pixels, C to a pixel), which holds the sub-frames' sum; elsewhere the
// sub-frame shows the layer, which the sum starts with. The same values as
// drawing the sub-frame over the layer and adding it up.
void add_sphere_subframe(const Camera& cam, const Sphere& p, const Eigen::Vector3d& center_w, const Rect& rect,
                         const Rect& u, const std::uint8_t* layer_image, const float* layer_depth, std::uint16_t* sum,
                         std::int32_t* ids, const std::vector<double>& xs, const std::vector<double>& ys,
                         const Shade& sh) {
  SphereRay ray;
  Eigen::Vector3d c;
  if (!sphere_ray(cam, center_w, p.radius, ray, c)) return;
  const std::array<float, 3> col = surface_color(p.color, sh.channels);
  const int C = sh.channels, W = cam.width();
  const std::size_t rw = static_cast<std::size_t>(u.w()) * C;
  const auto at = [&](int j, int i) { return sum + static_cast<std::size_t>(j - u.y0) * rw + static_cast<std::size_t>(i - u.x0) * C; };
  const auto write = [&](int j, int i, double, float s) {
    const std::size_t k = static_cast<std::size_t>(j) * W + i;
    std::uint16_t* o = at(j, i);
    for (int ch = 0; ch < C; ++ch) o[ch] = static_cast<std::uint16_t>(o[ch] + to_u8(col[ch] * s) - layer_image[k * C + ch]);
    if (ids) ids[k] = p.id;
  };
#if defined(NDACATCH_RENDER_AVX2)
  if (C == 1 && !ids) {
    const auto quad = [&](int j, int i, int mask, const double*, const float* s) {
      add_gray_quad(at(j, i), layer_image + static_cast<std::size_t>(j) * W + i, s, col[0], mask);
    };
    cast_sphere(rect, W, layer_depth, xs, ys, sh, SphereSpan(c, p.radius, cam), ray, write, quad);
    return;
  }
#endif
  cast_sphere(rect, W, layer_depth, xs, ys, sh, SphereSpan(c, p.radius, cam), ray, write, each_lane(write));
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
  const double C = baba * oaoa - baoa * baoa - r2 * baba;
  // Row spans: the ray meets the infinite cylinder (which holds the capsule)
  // where h = B^2 - A C >= 0 (the side quadratic below), a quadratic in x on
  // a row: between the two silhouette lines of the cylinder.
  const double fx = cam.fx(), cx = cam.cx();
  const double a2_base = baba - ba.x() * ba.x(), b1 = baba * oa.x() - baoa * ba.x();
  const double a2 = b1 * b1 - C * a2_base;
  const double a2_eps = 1e-9 * (b1 * b1 + std::abs(C) * baba);
  const auto span = [&](double y, int& i0, int& i1) {
    if (!(a2 < -a2_eps)) return true;  // no bounded interval: no narrowing
    const double by = ba.y() * y + ba.z(), oy = oa.y() * y + oa.z();
    const double b0 = baba * oy - baoa * by;
    const double a1 = 2 * b1 * b0 + 2 * C * ba.x() * by;
    const double a0 = b0 * b0 - C * (baba * (y * y + 1) - by * by);
    double xl, xr;
    if (!quadratic_interval(a2, a1, a0, xl, xr)) return false;
    return narrow(xl, xr, fx, cx, i0, i1);
  };
  cast(rect, tg, xs, ys, surface_color(cap.color, sh.channels), cap.id, sh, span,
       [&](const Eigen::Vector3d& d, double tmax, double& t, Eigen::Vector3d& n) {
         // Side: distance of o + t d from the axis equals r (quadratic A t^2 + 2 B t + C = 0).
         const double bard = ba.dot(d), dd = d.squaredNorm(), rdoa = d.dot(oa);
         const double A = baba * dd - bard * bard, B = baba * rdoa - baoa * bard;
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
         // Otherwise through an end sphere. When the ray enters the infinite
         // cylinder beyond one end (y <= 0: beyond a, y >= baba: beyond b),
         // it can only enter the capsule through that end's sphere.
           const bool at_a = y <= 0;
           const double ka_or_kb = at_a ? ka : kb;
           if (!ray_sphere(d, at_a ? a : b, ka_or_kb, tmax, t)) return false;
           n = (t * d - (at_a ? a : b)) / r;
           return true;
         }
         // Ray (nearly) parallel to the axis: the nearer of the two.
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
  cast(rect, tg, xs, ys, surface_color(box.color, sh.channels), box.id, sh, [](double, int&, int&) { return true; },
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
// 36 fit), kept per thread for the last std used, and extended past its end
// by a copy of its first `tail` entries, so that a frame of up to `tail`
// bytes reads it contiguously from any offset. A frame is then one
// saturating add of two byte arrays.
const std::int8_t* scaled_field(double std_dev, std::size_t tail) {
  thread_local double cached_std = -1;
  thread_local std::vector<std::int8_t> scaled;
  if (std_dev != cached_std || scaled.size() < kNoiseField + tail) {
    const auto& field = noise_field();
    scaled.resize(kNoiseField + std::max(tail, scaled.size() >= kNoiseField ? scaled.size() - kNoiseField : 0));
    for (std::size_t i = 0; i < scaled.size(); ++i)
      scaled[i] = static_cast<std::int8_t>(
          std::clamp<long>(std::lrint(field[i & (kNoiseField - 1)] * std_dev / 256.0), -127, 127));
    cached_std = std_dev;
  }
  return scaled.data();
}

// dst[i] = clamp(src[i] + noise[i], 0, 255) (src may equal dst).
void add_noise_span(const std::uint8_t* src, const std::int8_t* noise, std::uint8_t* dst, std::size_t n) {
  std::size_t i = 0;
#if defined(__SSE2__)
  // Shifted to signed, a signed saturating add clamps to [0, 255] exactly.
  const __m128i bias = _mm_set1_epi8(static_cast<char>(0x80));
  for (; i + 16 <= n; i += 16) {
    const __m128i v = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + i)), bias);
    const __m128i z = _mm_loadu_si128(reinterpret_cast<const __m128i*>(noise + i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + i), _mm_xor_si128(_mm_adds_epi8(v, z), bias));
  }
#endif
  for (; i < n; ++i) dst[i] = add_sat(src[i], noise[i]);
}

void check_noise_std(double std_dev) {
  if (std_dev > 36) throw std::invalid_argument("noise_std above 36 gray levels is not supported");
}

}  // namespace

// ---------------------------------------------------------------- Renderer

namespace {

bool same_globals(const Scene& a, const Scene& b) {
  return a.background == b.background && a.light_direction == b.light_direction && a.ambient == b.ambient;
}

// The cached primitives (all static) appear, in order, among the static
// primitives of `all`; the others are appended to `extra` (when given).
template <class P>
bool contains_in_order(const std::vector<P>& all, const std::vector<P>& cached, std::vector<const P*>* extra) {
  std::size_t k = 0;
  for (const P& p : all) {
    if (p.dynamic) continue;
    if (k < cached.size() && same(p, cached[k]))
      ++k;
    else if (extra)
      extra->push_back(&p);
    else
      return false;
  }
  return k == cached.size();
}

bool layer_matches(const Scene& s, bool valid, const Scene& key) {
  return valid && same_globals(s, key) && same_static(s.spheres, key.spheres) &&
         same_static(s.capsules, key.capsules) && same_static(s.boxes, key.boxes);
}

Scene static_part(const Scene& scene) {
  Scene k{scene.background, scene.light_direction, scene.ambient, {}, {}, {}};
  for (const auto& p : scene.spheres) if (!p.dynamic) k.spheres.push_back(p);
  for (const auto& p : scene.capsules) if (!p.dynamic) k.capsules.push_back(p);
  for (const auto& p : scene.boxes) if (!p.dynamic) k.boxes.push_back(p);
  return k;
}

// Copies the rows of `r` of a width-strided buffer.
template <class T>
void copy_rect(const Rect& r, int width, int channels, const T* src, T* dst) {
  if (r.empty()) return;
  for (int j = r.y0; j < r.y1; ++j) {
    const std::size_t o = (static_cast<std::size_t>(j) * width + r.x0) * channels;
    std::memcpy(dst + o, src + o, static_cast<std::size_t>(r.w()) * channels * sizeof(T));
  }
}

}  // namespace

Renderer::Renderer(Camera camera) : camera_(std::move(camera)) {
  xs_.resize(camera_.width());
  ys_.resize(camera_.height());
  for (int i = 0; i < camera_.width(); ++i) xs_[i] = (i + 0.5 - camera_.cx()) / camera_.fx();
  for (int j = 0; j < camera_.height(); ++j) ys_[j] = (j + 0.5 - camera_.cy()) / camera_.fy();
  work_depth_.assign(static_cast<std::size_t>(camera_.width()) * camera_.height(), kInf);
}

std::size_t Renderer::image_size() const {
  return static_cast<std::size_t>(camera_.width()) * camera_.height() * camera_.channels();
}

void Renderer::render_base(const Scene& scene) {
  base_.key = static_part(scene);
  const Scene& k = base_.key;
  const int C = camera_.channels();
  const std::size_t n = static_cast<std::size_t>(camera_.width()) * camera_.height();
  base_.depth.assign(n, kInf);
  base_.ids.assign(n, -1);
  base_.image.resize(n * C);
  const auto bg = surface_color(scene.background, C);
  for (int c = 0; c < C; ++c) {
    const std::uint8_t v = to_u8(bg[c]);
    for (std::size_t i = 0; i < n; ++i) base_.image[i * C + c] = v;
  }
  Target tg{camera_.width(), C, base_.depth.data(), base_.image.data(), base_.ids.data()};
  const Shade sh{(camera_.world_to_camera().linear() * scene.light_direction).normalized(), scene.ambient, C};
  for (const auto& p : k.boxes) draw_box(camera_, p, box_rect(camera_, p), tg, xs_, ys_, sh);
  for (const auto& p : k.capsules) draw_capsule(camera_, p, capsule_rect(camera_, p), tg, xs_, ys_, sh);
  for (const auto& p : k.spheres)
    draw_sphere(camera_, p.center, p.radius, p.color, p.id, sphere_rect(camera_, p.center, p.radius), tg, xs_, ys_, sh);
  base_.valid = true;
  top_.valid = false;  // it was built on the old base
  top_from_base_ = false;
  top_active_ = false;
  work_full_dirty_ = true;
  ++static_renders_;
}

void Renderer::render_top(const Scene& scene) {
  // extra_*_: the scene's static primitives not in the base (render() found them).
  const int C = camera_.channels(), W = camera_.width();
  const std::size_t n = static_cast<std::size_t>(W) * camera_.height();
  if (!top_from_base_ || top_.depth.size() != n) {
    top_.depth = base_.depth;
    top_.image = base_.image;
    top_.ids = base_.ids;
  } else {  // back to the base where the old additions were
    copy_rect(top_delta_, W, 1, base_.depth.data(), top_.depth.data());
    copy_rect(top_delta_, W, C, base_.image.data(), top_.image.data());
    copy_rect(top_delta_, W, 1, base_.ids.data(), top_.ids.data());
  }
  work_dirty_.push_back(top_delta_);  // where the old top differed from the base
  Rect delta;
  Target tg{W, C, top_.depth.data(), top_.image.data(), top_.ids.data()};
  const Shade sh{(camera_.world_to_camera().linear() * scene.light_direction).normalized(), scene.ambient, C};
  for (const Box* p : extra_boxes_) {
    const Rect r = box_rect(camera_, *p);
    delta = unite(delta, r);
    draw_box(camera_, *p, r, tg, xs_, ys_, sh);
  }
  for (const Capsule* p : extra_capsules_) {
    const Rect r = capsule_rect(camera_, *p);
    delta = unite(delta, r);
    draw_capsule(camera_, *p, r, tg, xs_, ys_, sh);
  }
  for (const Sphere* p : extra_spheres_) {
    const Rect r = sphere_rect(camera_, p->center, p->radius);
    delta = unite(delta, r);
    draw_sphere(camera_, p->center, p->radius, p->color, p->id, r, tg, xs_, ys_, sh);
  }
  top_delta_ = delta;
  work_dirty_.push_back(top_delta_);
  top_.key = static_part(scene);
  top_.valid = true;
  top_from_base_ = true;
  top_active_ = true;
  ++layer_updates_;
}

void Renderer::sync_work_depth(const Layer& active) {
  if (work_full_dirty_) {
    std::memcpy(work_depth_.data(), active.depth.data(), work_depth_.size() * sizeof(float));
  } else {
    for (const Rect& r : work_dirty_) copy_rect(r, camera_.width(), 1, active.depth.data(), work_depth_.data());
  }
  work_full_dirty_ = false;
  work_dirty_.clear();
}

namespace {

void check_options(std::size_t out_size, std::size_t image_size, const std::uint8_t* out, const RenderOptions& opt) {
  if (!out) throw std::invalid_argument("out must not be null");
  if (out_size != image_size)
    throw std::invalid_argument("out_size must be width * height * channels = " + std::to_string(image_size) +
                                ", got " + std::to_string(out_size));
  check::nonnegative(opt.noise_std, "noise_std");
  if (opt.noise_std > 0 && !opt.rng) throw std::invalid_argument("noise_std > 0 needs an rng");
  check::nonnegative(opt.exposure, "exposure");
  if ((opt.exposure > 0 || opt.pixel_area) && (opt.subframes < 1 || opt.subframes > 64))
    throw std::invalid_argument("subframes must be in [1, 64]");
}

// The scene's only dynamic primitive when that is one sphere, else nullptr.
const Sphere* lone_dynamic_sphere(const Scene& scene) {
  const auto dynamic = [](const auto& p) { return p.dynamic; };  // a scan of ~35 primitives a frame
  if (std::any_of(scene.capsules.begin(), scene.capsules.end(), dynamic) ||
      std::any_of(scene.boxes.begin(), scene.boxes.end(), dynamic))
    return nullptr;
  const Sphere* lone = nullptr;
  for (const auto& p : scene.spheres)
    if (p.dynamic) {
      if (lone) return nullptr;
      lone = &p;
    }
  return lone;
}

bool any_dynamic(const Scene& scene) {
  const auto dynamic = [](const auto& p) { return p.dynamic; };
  return std::any_of(scene.spheres.begin(), scene.spheres.end(), dynamic) ||
         std::any_of(scene.capsules.begin(), scene.capsules.end(), dynamic) ||
         std::any_of(scene.boxes.begin(), scene.boxes.end(), dynamic);
}

// The radical inverse of k in `base`: k's digits mirrored about the point.
double radical_inverse(int k, int base) {
  double x = 0, f = 1.0 / base;
  for (; k > 0; k /= base, f /= base) x += f * (k % base);
  return x;
}

}  // namespace

void Renderer::render(const Scene& scene, std::uint8_t* out, std::size_t out_size, const RenderOptions& opt) {
  check_options(out_size, image_size(), out, opt);
  validate(scene);
  // One draw per frame, whatever the window: a frame's noise is the same
  // whether it is rendered whole or in parts.
  if (opt.noise_std > 0) {
    if (opt.noise_model == NoiseModel::FixedField) check_noise_std(opt.noise_std);
    noise_draw_ = (*opt.rng)();
  }
  const Rect whole = full(camera_);
  draw_frame(scene, out, opt, opt.window.empty() ? whole : intersect(opt.window, whole));
}

void Renderer::render_whole_again(const Scene& scene, std::uint8_t* out, std::size_t out_size,
                                  const RenderOptions& opt) {
  check_options(out_size, image_size(), out, opt);
  validate(scene);
  draw_frame(scene, out, opt, full(camera_));
}

// The frame's noise from its draw, indexed like the frame's bytes and valid
// in the runs of rows `rows`: the field read from the draw's offset
// (FixedField) or the independent noise keyed by it (whose values there do
// not depend on which other bytes are drawn).
const std::int8_t* Renderer::noise_of_frame(const RenderOptions& opt, const std::vector<std::pair<int, int>>& rows) {
  if (!(opt.noise_std > 0)) return nullptr;
  if (opt.noise_model == NoiseModel::Independent) {
    noise_.resize(image_size());
    const std::size_t row_bytes = static_cast<std::size_t>(camera_.width()) * camera_.channels();
    for (const auto& [first, end] : rows)
      sensor_noise(noise_draw_, opt.noise_std, noise_.data() + first * row_bytes, (end - first) * row_bytes,
                   first * row_bytes);
    return noise_.data();
  }
  // Frames longer than the field wrap around it; the extension covers that.
  return scaled_field(opt.noise_std, image_size()) + static_cast<std::size_t>(noise_draw_ % kNoiseField);
}

// The rows of `clip` that get the frame's noise, as runs (noise_rows_): all
// of them, or with noise_only_near_level those where a static pixel lies
// within the noise's reach of the level or a dynamic primitive may be drawn.
void Renderer::find_noise_rows(const Scene& scene, const Layer& layer, const RenderOptions& opt, const Rect& clip) {
  noise_rows_.clear();
  if (opt.noise_only_near_level < 0 || opt.noise_model != NoiseModel::Independent || camera_.channels() != 1) {
    noise_rows_.emplace_back(clip.y0, clip.y1);
    return;
  }
  const int level = opt.noise_only_near_level, reach = sensor_noise_bound(opt.noise_std);
  const int W = camera_.width(), H = camera_.height();
  const std::array<long, 5> key{static_renders_, layer_updates_, top_active_, level, reach};
  if (key != near_rows_key_) {
    near_rows_.assign(H, 0);
    for (int j = 0; j < H; ++j) {
      const std::uint8_t* row = layer.image.data() + static_cast<std::size_t>(j) * W;
      bool near = false;
      for (int i = 0; i < W; ++i) near |= row[i] > level - reach && row[i] <= level + reach;
      near_rows_[j] = near;
    }
    near_rows_key_ = key;
  }
  const Rect dynamic = any_dynamic(scene) ? exposure_rect(scene, opt.exposure) : Rect{};
  for (int j = clip.y0; j < clip.y1; ++j) {
    if (!near_rows_[j] && !(j >= dynamic.y0 && j < dynamic.y1)) continue;
    if (!noise_rows_.empty() && noise_rows_.back().second == j)
      ++noise_rows_.back().second;
    else
      noise_rows_.emplace_back(j, j + 1);
  }
}

// The pixels of `clip` of the frame: the static layer, the dynamic
// primitives over it and the noise.
void Renderer::draw_frame(const Scene& scene, std::uint8_t* out, const RenderOptions& opt, const Rect& clip) {
  const Layer& layer = static_layer(scene);
  if (clip.empty()) return;
  const int S = opt.exposure > 0 || opt.pixel_area ? opt.subframes : 1;
  const int C = camera_.channels(), W = camera_.width();
  const bool whole = clip.w() == W && clip.h() == camera_.height();
  const std::size_t n = layer.image.size();
  // Noise is added while copying the static layer and while drawing the
  // dynamic primitives (after the blur's averaging, with blur), on the rows
  // of noise_rows_ (the other rows are copied).
  if (opt.noise_std > 0) find_noise_rows(scene, layer, opt, clip);
  const std::int8_t* noise = noise_of_frame(opt, noise_rows_);
  const auto with_noise = [&](const std::uint8_t* src) {
    if (whole && noise_rows_.size() == 1 && noise_rows_[0] == std::pair{0, camera_.height()})
      return add_noise_span(src, noise, out, n);
    const std::size_t len = static_cast<std::size_t>(clip.w()) * C;
    std::size_t r = 0;
    for (int j = clip.y0; j < clip.y1; ++j) {
      while (r < noise_rows_.size() && noise_rows_[r].second <= j) ++r;
      const std::size_t o = (static_cast<std::size_t>(j) * W + clip.x0) * C;
      if (r < noise_rows_.size() && noise_rows_[r].first <= j)
        add_noise_span(src + o, noise + o, out + o, len);
      else if (src != out)
        std::memcpy(out + o, src + o, len);
    }
  };
  if (noise && S == 1)
    with_noise(layer.image.data());
  else if (whole)
    std::memcpy(out, layer.image.data(), n);
  else
    copy_rect(clip, W, C, layer.image.data(), out);
  if (opt.ids) copy_rect(clip, W, 1, layer.ids.data(), opt.ids);
  if (any_dynamic(scene)) {
    sync_work_depth(layer);
    if (S == 1)
      draw_dynamic(scene, out, opt.ids, noise, clip);
    else
      draw_dynamic_blurred(scene, layer, out, opt, clip);
  }
  if (noise && S > 1) with_noise(out);
}

// The static layer of the frame: the active one, the other cached one, the
// base plus additions, or a new base.
const Renderer::Layer& Renderer::static_layer(const Scene& scene) {
  const Layer& current = top_active_ ? top_ : base_;
  if (!layer_matches(scene, current.valid, current.key)) {
    extra_spheres_.clear();
    extra_capsules_.clear();
    extra_boxes_.clear();
    if (!top_active_ && top_from_base_ && layer_matches(scene, top_.valid, top_.key)) {
      top_active_ = true;
      work_dirty_.push_back(top_delta_);
    } else if (top_active_ && layer_matches(scene, base_.valid, base_.key)) {
      top_active_ = false;
      work_dirty_.push_back(top_delta_);
    } else if (base_.valid && same_globals(scene, base_.key) &&
               contains_in_order(scene.spheres, base_.key.spheres, &extra_spheres_) &&
               contains_in_order(scene.capsules, base_.key.capsules, &extra_capsules_) &&
               contains_in_order(scene.boxes, base_.key.boxes, &extra_boxes_)) {
      render_top(scene);
    } else {
      render_base(scene);
    }
  }
  return top_active_ ? top_ : base_;
}

// The dynamic primitives, sharp, over the static layer already in `out` (within clip).
void Renderer::draw_dynamic(const Scene& scene, std::uint8_t* out, std::int32_t* ids, const std::int8_t* noise,
                            const Rect& clip) {
  const int C = camera_.channels();
  const Shade sh{(camera_.world_to_camera().linear() * scene.light_direction).normalized(), scene.ambient, C};
  Target tg{camera_.width(), C, work_depth_.data(), out, ids, noise};
  for (const auto& p : scene.boxes)
    if (p.dynamic) {
      const Rect r = intersect(box_rect(camera_, p), clip);
      work_dirty_.push_back(r);
      draw_box(camera_, p, r, tg, xs_, ys_, sh);
    }
  for (const auto& p : scene.capsules)
    if (p.dynamic) {
      const Rect r = intersect(capsule_rect(camera_, p), clip);
      work_dirty_.push_back(r);
      draw_capsule(camera_, p, r, tg, xs_, ys_, sh);
    }
  for (const auto& p : scene.spheres)
    if (p.dynamic) {
      const Rect r = intersect(sphere_rect(camera_, p.center, p.radius), clip);
      work_dirty_.push_back(r);
      draw_sphere(camera_, p.center, p.radius, p.color, p.id, r, tg, xs_, ys_, sh);
    }
}

// The rectangle holding every dynamic primitive during the exposure.
Renderer::Rect Renderer::exposure_rect(const Scene& scene, double exposure) const {
  const double half_exposure = 0.5 * exposure;
  Rect u;
  for (const auto& p : scene.spheres)
    if (p.dynamic) {
      u = unite(u, sphere_rect(camera_, p.center - half_exposure * p.velocity, p.radius));
      u = unite(u, sphere_rect(camera_, p.center + half_exposure * p.velocity, p.radius));
    }
  for (const auto& p : scene.capsules) if (p.dynamic) u = unite(u, capsule_rect(camera_, p));
  for (const auto& p : scene.boxes) if (p.dynamic) u = unite(u, box_rect(camera_, p));
  return u;
}

namespace {
// The pixel-centre coordinates `centres` moved by `offset` px (the bounding
// rectangles' one-pixel margins cover |offset| <= 0.5), into `out`.
const std::vector<double>& sample_points(const std::vector<double>& centres, double offset, double f,
                                         std::vector<double>& out) {
  out.resize(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i) out[i] = centres[i] + offset / f;
  return out;
}
}  // namespace

// Exposure blur and pixel area: S sharp sub-frames over exposure_rect (within clip), averaged.
void Renderer::draw_dynamic_blurred(const Scene& scene, const Layer& layer, std::uint8_t* out,
                                    const RenderOptions& opt, const Rect& clip) {
  const Rect u = intersect(exposure_rect(scene, opt.exposure), clip);
  if (u.empty()) return;
  const int C = camera_.channels(), W = camera_.width(), S = opt.subframes;
  const Shade sh{(camera_.world_to_camera().linear() * scene.light_direction).normalized(), scene.ambient, C};
  const std::size_t rw = static_cast<std::size_t>(u.w()) * C;
  // The ball alone in front of a resting hand: its sub-frames summed over the layer.
  const Sphere* lone = detail::lone_sphere_blur() ? lone_dynamic_sphere(scene) : nullptr;
  if (lone) {
    blur_sum_.resize(rw * u.h());
    for (int j = u.y0; j < u.y1; ++j) {
      const std::uint8_t* l = layer.image.data() + (static_cast<std::size_t>(j) * W + u.x0) * C;
      std::uint16_t* sum = blur_sum_.data() + static_cast<std::size_t>(j - u.y0) * rw;
      for (std::size_t k = 0; k < rw; ++k) sum[k] = static_cast<std::uint16_t>(S * l[k]);
    }
  } else {
    blur_sum_.assign(rw * u.h(), 0);
    work_dirty_.push_back(u);
  }
  for (int s = 0; s < S; ++s) {
    std::int32_t* ids = opt.ids && s == S / 2 ? opt.ids : nullptr;
    const double dt = opt.exposure * ((s + 0.5) / S - 0.5);
    const bool area = opt.pixel_area;
    const auto& xs = area ? sample_points(xs_, radical_inverse(s + 1, 2) - 0.5, camera_.fx(), xs_sample_) : xs_;
    const auto& ys = area ? sample_points(ys_, radical_inverse(s + 1, 3) - 0.5, camera_.fy(), ys_sample_) : ys_;
    if (lone) {
      const Eigen::Vector3d c = lone->center + dt * lone->velocity;
      add_sphere_subframe(camera_, *lone, c, intersect(sphere_rect(camera_, c, lone->radius), u), u,
                          layer.image.data(), layer.depth.data(), blur_sum_.data(), ids, xs, ys, sh);
      continue;
    }
    if (s > 0) {
      copy_rect(u, W, C, layer.image.data(), out);
      copy_rect(u, W, 1, layer.depth.data(), work_depth_.data());
    }
    Target tg{W, C, work_depth_.data(), out, ids};
    for (const auto& p : scene.boxes)
      if (p.dynamic) draw_box(camera_, p, intersect(box_rect(camera_, p), u), tg, xs, ys, sh);
    for (const auto& p : scene.capsules)
      if (p.dynamic) draw_capsule(camera_, p, intersect(capsule_rect(camera_, p), u), tg, xs, ys, sh);
    for (const auto& p : scene.spheres)
      if (p.dynamic) {
        const Eigen::Vector3d c = p.center + dt * p.velocity;
        draw_sphere(camera_, c, p.radius, p.color, p.id, intersect(sphere_rect(camera_, c, p.radius), u), tg, xs, ys,
                    sh);
      }
    for (int j = u.y0; j < u.y1; ++j) {
      const std::uint8_t* o = out + (static_cast<std::size_t>(j) * W + u.x0) * C;
      std::uint16_t* sum = blur_sum_.data() + static_cast<std::size_t>(j - u.y0) * rw;
      for (std::size_t k = 0; k < rw; ++k) sum[k] += o[k];
    }
  }
  const float scale = 1.0f / S;
  for (int j = u.y0; j < u.y1; ++j) {
    std::uint8_t* o = out + (static_cast<std::size_t>(j) * W + u.x0) * C;
    const std::uint16_t* sum = blur_sum_.data() + static_cast<std::size_t>(j - u.y0) * rw;
    for (std::size_t k = 0; k < rw; ++k) o[k] = to_u8(sum[k] * scale);
  }
}

namespace detail {
namespace {
std::atomic<bool> vector_raycast_on{true}, lone_sphere_blur_on{true};
}
bool vector_raycast() { return vector_raycast_on.load(std::memory_order_relaxed); }
void set_vector_raycast(bool on) { vector_raycast_on.store(on, std::memory_order_relaxed); }
bool lone_sphere_blur() { return lone_sphere_blur_on.load(std::memory_order_relaxed); }
void set_lone_sphere_blur(bool on) { lone_sphere_blur_on.store(on, std::memory_order_relaxed); }
}  // namespace detail

void render(const Camera& camera, const Scene& scene, std::uint8_t* out, std::size_t out_size,
            const RenderOptions& options) {
  Renderer r(camera);
  r.render(scene, out, out_size, options);
}

}  // namespace ndacatch
