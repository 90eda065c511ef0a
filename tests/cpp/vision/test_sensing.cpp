// Realistic sensing: independent sensor noise and calibration error. The
// expectations are statistics of a normal distribution (std, mean, kurtosis,
// zero correlation) and closed-form geometry (a rotated camera's plane
// estimate, a rigidly moved rig's triangulation, radial distortion).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "ndacatch/vision/calibration_error.hpp"
#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"
#include "ndacatch/vision/sensor_noise.hpp"
#include "ndacatch/vision/triangulation.hpp"

using namespace ndacatch;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

struct Moments {
  double mean = 0, var = 0, kurtosis = 0;  // excess kurtosis
};

template <class T>
Moments moments(const std::vector<T>& x) {
  Moments m;
  for (T v : x) m.mean += v;
  m.mean /= x.size();
  double m4 = 0;
  for (T v : x) {
    const double d = v - m.mean;
    m.var += d * d;
    m4 += d * d * d * d;
  }
  m.var /= x.size();
  m4 /= x.size();
  m.kurtosis = m4 / (m.var * m.var) - 3;
  return m;
}

std::vector<std::int8_t> noise(std::uint64_t key, double std_dev, std::size_t n) {
  std::vector<std::int8_t> v(n);
  sensor_noise(key, std_dev, v.data(), n);
  return v;
}

// A flat gray frame (no primitive), mid-range so that no value clips.
Scene flat(double gray) {
  Scene s;
  s.background = Vector3d::Constant(gray);
  return s;
}

}  // namespace

TEST(SensorNoise, IsZeroMeanWithTheRequestedStdAndNearNormal) {
  for (double sd : {0.5, 2.0, 7.0}) {
    const Moments m = moments(noise(42, sd, 1 << 20));
    // Rounding to whole levels adds 1/12 level^2 (Sheppard), as a real 8-bit camera's.
    const double expected = std::sqrt(sd * sd + 1.0 / 12);
    // Sheppard's 1/12 is exact for a density smooth on the scale of a level: not at std 0.5.
    EXPECT_NEAR(std::sqrt(m.var), expected, (sd < 1 ? 0.03 : 0.01) * expected) << sd;
    EXPECT_NEAR(m.mean, 0.0, 0.01) << sd;
    if (sd >= 2) {
      EXPECT_NEAR(m.kurtosis, 0.0, 0.2) << sd;  // Irwin-Hall 7 plus the dither: -0.17
    }
  }
  for (double sd : {0.0, 0.25}) EXPECT_EQ(moments(noise(7, sd, 4096)).var, 0.0) << sd;  // below 1/sqrt(12): none
}

TEST(SensorNoise, HistogramFollowsTheNormalDensity) {
  // Each level k of rounded N(0, 3^2) has probability Phi((k + .5) / 3) - Phi((k - .5) / 3).
  const double sd = 3.0;
  const std::size_t n = 1 << 20;
  const auto v = noise(3, sd, n);
  std::vector<double> count(256, 0);
  for (auto x : v) count[x + 128] += 1;
  const auto Phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  // The Irwin-Hall sum is slightly flatter than normal (excess kurtosis
  // -0.17): its levels are within 10 % of the normal's out to 2 std.
  for (int k = -6; k <= 6; ++k) {
    const double p = Phi((k + 0.5) / sd) - Phi((k - 0.5) / sd);
    EXPECT_NEAR(count[k + 128] / n, p, 0.1 * p + 3e-4) << k;
  }
}

TEST(SensorNoise, VectorisedEqualsScalarAndKeyDecides) {
  using detail::NoisePath;
  for (NoisePath path : {NoisePath::Sse2, NoisePath::Avx2}) {
    if (!detail::available(path)) continue;
    for (std::size_t n : {0u, 1u, 15u, 16u, 17u, 1000u, 65536u})
      for (double sd : {0.4, 2.5, 36.0}) {
        std::vector<std::int8_t> a(n), b(n);
        detail::sensor_noise_by(path, 99, sd, a.data(), n);
        detail::sensor_noise_by(NoisePath::Scalar, 99, sd, b.data(), n);
        EXPECT_EQ(a, b) << n << " " << sd << " path " << static_cast<int>(path);
      }
  }
  EXPECT_EQ(noise(5, 2.0, 4096), noise(5, 2.0, 4096));
  EXPECT_NE(noise(5, 2.0, 4096), noise(6, 2.0, 4096));
}

// The jump-ahead (xorshift_jump.cpp) against the plain stream: a window of
// values starting anywhere is the slice of the whole frame's values there.
TEST(SensorNoise, AnyRangeIsTheSliceOfTheWholeStream) {
  using detail::NoisePath;
  const std::size_t total = 256 * 256 + 37;
  std::vector<std::int8_t> whole(total);
  detail::sensor_noise_by(NoisePath::Scalar, 1234, 2.0, whole.data(), total);
  for (NoisePath path : {NoisePath::Scalar, NoisePath::Sse2, NoisePath::Avx2}) {
    if (!detail::available(path)) continue;
    for (std::size_t first : {0u, 1u, 15u, 16u, 17u, 255u, 4096u, 40000u, 65530u})
      for (std::size_t n : {0u, 1u, 3u, 16u, 33u, 2000u}) {
        if (first + n > total) continue;
        std::vector<std::int8_t> part(n);
        detail::sensor_noise_by(path, 1234, 2.0, part.data(), n, first);
        EXPECT_TRUE(std::equal(part.begin(), part.end(), whole.begin() + static_cast<std::ptrdiff_t>(first)))
            << "first " << first << " n " << n << " path " << static_cast<int>(path);
      }
  }
}

TEST(SensorNoise, NeighboursAreUncorrelated) {
  const auto v = noise(11, 4.0, 1 << 18);
  for (std::size_t lag : {1u, 8u, 16u, 256u}) {
    double s = 0, ss = 0;
    for (std::size_t i = 0; i + lag < v.size(); ++i) s += double(v[i]) * v[i + lag];
    for (auto x : v) ss += double(x) * x;
    EXPECT_NEAR(s / ss, 0.0, 0.01) << lag;  // 1/sqrt(2^18) = 0.002
  }
}

TEST(SensorNoise, BadInputIsAClearError) {
  std::int8_t out[4];
  EXPECT_THROW(sensor_noise(1, -1.0, out, 4), std::invalid_argument);
  EXPECT_THROW(sensor_noise(1, 37.0, out, 4), std::invalid_argument);
  EXPECT_THROW(sensor_noise(1, NAN, out, 4), std::invalid_argument);
  EXPECT_THROW(sensor_noise(1, 2.0, nullptr, 4), std::invalid_argument);
}

TEST(SensorNoise, IndependentFramesAreUncorrelatedAndSeedDecides) {
  // The fixed field repeats one pattern, shifted; independent noise does not.
  const Camera cam = Camera::high_speed_default(64, 64);
  const auto frames = [&](NoiseModel model, std::uint64_t seed) {
    Renderer r(cam);
    std::mt19937_64 rng(seed);
    RenderOptions o;
    o.noise_std = 2.0;
    o.noise_model = model;
    o.rng = &rng;
    std::vector<std::vector<int>> out;
    std::vector<std::uint8_t> img(r.image_size());
    for (int f = 0; f < 40; ++f) {
      r.render(flat(100), img.data(), img.size(), o);
      out.emplace_back(img.begin(), img.end());
    }
    return out;
  };
  const auto f = frames(NoiseModel::Independent, 1);
  EXPECT_EQ(f, frames(NoiseModel::Independent, 1));
  EXPECT_NE(f, frames(NoiseModel::Independent, 2));
  // Per pixel, over the frames: std 2 (+ rounding), mean 100, and no
  // correlation between consecutive frames.
  double corr = 0, var = 0, mean = 0;
  const std::size_t n = f[0].size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < f.size(); ++k) {
      const double d = f[k][i] - 100.0;
      mean += d;
      var += d * d;
      if (k + 1 < f.size()) corr += d * (f[k + 1][i] - 100.0);
    }
  mean /= n * f.size();
  var /= n * f.size();
  corr /= n * (f.size() - 1) * var;
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(var), std::sqrt(4 + 1.0 / 12), 0.03);
  EXPECT_NEAR(corr, 0.0, 0.02);
}

TEST(CalibrationError, ZeroErrorIsTheNominalCameraBitForBit) {
  const Camera nominal = Camera::high_speed_default();
  const Camera c = with_error(nominal, draw_calibration_error(CalibrationSpread{}, 123, 0));
  EXPECT_EQ(c.K(), nominal.K());
  EXPECT_EQ(c.pose().matrix(), nominal.pose().matrix());
}

TEST(CalibrationError, DrawsArePerSeedAndPerCameraWithTheSpreads) {
  CalibrationSpread s;
  s.focal = 0.003;
  s.principal_point = 1.0;
  s.rotation = 1e-3;
  s.translation = 1e-3;
  s.k1 = 0.005;
  const CalibrationError a = draw_calibration_error(s, 1, 0);
  EXPECT_EQ(a.rotation, draw_calibration_error(s, 1, 0).rotation);
  EXPECT_NE(a.rotation, draw_calibration_error(s, 1, 1).rotation);
  EXPECT_NE(a.rotation, draw_calibration_error(s, 2, 0).rotation);
  // Sample spreads over many seeds match the requested ones.
  std::vector<double> f, pp, rot, tr, k1;
  for (std::uint64_t seed = 0; seed < 4000; ++seed) {
    const CalibrationError e = draw_calibration_error(s, seed, 1);
    f.push_back(e.focal), pp.push_back(e.principal_point.x()), rot.push_back(e.rotation.z());
    tr.push_back(e.translation.y()), k1.push_back(e.k1);
  }
  EXPECT_NEAR(std::sqrt(moments(f).var), s.focal, 0.05 * s.focal);
  EXPECT_NEAR(std::sqrt(moments(pp).var), s.principal_point, 0.05 * s.principal_point);
  EXPECT_NEAR(std::sqrt(moments(rot).var), s.rotation, 0.05 * s.rotation);
  EXPECT_NEAR(std::sqrt(moments(tr).var), s.translation, 0.05 * s.translation);
  EXPECT_NEAR(std::sqrt(moments(k1).var), s.k1, 0.05 * s.k1);
  s.rotation = -1;
  EXPECT_THROW(draw_calibration_error(s, 1, 0), std::invalid_argument);
}

TEST(CalibrationError, RotatedCameraMovesThePlaneEstimateByDistanceTimesTanAngle) {
  // The seed's camera is 1 m in front of the plane y = 0 and looks along +y;
  // a yaw error delta about its y axis (image down) turns its optical axis to
  // camera +x. The true camera sees the point on the nominal axis at camera
  // x = -tan(delta) * z, so the nominal camera puts it 1 m * tan(delta)
  // towards world -x (camera x is world x).
  const Camera nominal = Camera::high_speed_default();
  const double delta = 2e-3;
  CalibrationError e;
  e.rotation = Vector3d(0, delta, 0);
  const Camera truth = with_error(nominal, e);
  const Vector3d P(0.275, 0.0, -0.07);  // on the nominal optical axis
  Vector2d uv;
  ASSERT_TRUE(truth.project_point(P, uv));
  const auto Q = intersect_plane(nominal.ray(uv.x(), uv.y()), Vector3d::Zero(), Vector3d::UnitY());
  ASSERT_TRUE(Q);
  EXPECT_NEAR((*Q - P).x(), -std::tan(delta), 1e-12);
  EXPECT_NEAR((*Q - P).z(), 0.0, 1e-12);
  // Focal and principal-point errors move the image as K says.
  CalibrationError k;
  k.focal = 0.01;
  k.principal_point = Vector2d(0.5, -0.25);
  const Camera tk = with_error(nominal, k);
  EXPECT_DOUBLE_EQ(tk.fx(), nominal.fx() * 1.01);
  EXPECT_DOUBLE_EQ(tk.cx(), nominal.cx() + 0.5);
  EXPECT_DOUBLE_EQ(tk.cy(), nominal.cy() - 0.25);
}

TEST(CalibrationError, RigidlyMovedRigTriangulatesTheInverselyMovedPoint) {
  // Both true cameras = the nominal ones moved by one rigid motion M of the
  // world; triangulating their images with the nominal cameras gives M^-1 P.
  const Camera c0 = Camera::high_speed_default();
  const Camera c1 = Camera::look_at(Vector3d(0.30, -0.70, 0.55), Vector3d(0.275, 0, -0.07), Vector3d::UnitZ(), 256,
                                    256, 40.0 * M_PI / 180.0);
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.linear() = Eigen::AngleAxisd(3e-3, Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  M.translation() = Vector3d(1e-3, -2e-3, 0.5e-3);
  // The same motion as each camera's own error: pose' = M pose = pose (pose^-1 M pose).
  const auto error_of = [&](const Camera& c) {
    const Eigen::Isometry3d d = c.pose().inverse() * M * c.pose();
    CalibrationError e;
    const Eigen::AngleAxisd aa(d.linear());
    e.rotation = aa.angle() * aa.axis();
    e.translation = d.translation();
    return e;
  };
  const Camera t0 = with_error(c0, error_of(c0)), t1 = with_error(c1, error_of(c1));
  const Vector3d P(0.2, 0.03, -0.05);
  Vector2d uv0, uv1;
  ASSERT_TRUE(t0.project_point(P, uv0));
  ASSERT_TRUE(t1.project_point(P, uv1));
  const Vector3d X = triangulate(c0, uv0, c1, uv1);
  EXPECT_LT((X - M.inverse() * P).norm(), 1e-9);
  EXPECT_GT((X - P).norm(), 1e-3);  // and it did move
}

TEST(CalibrationError, RadialDistortionScalesTheNormalisedRadius) {
  const Camera c = Camera::high_speed_default();
  const Vector2d uv(c.cx() + 100, c.cy() - 50);
  const double x = 100 / c.fx(), y = -50 / c.fy(), k1 = 0.02;
  const Vector2d d = distort(c, uv, k1);
  EXPECT_NEAR(d.x() - c.cx(), 100 * (1 + k1 * (x * x + y * y)), 1e-12);
  EXPECT_NEAR(d.y() - c.cy(), -50 * (1 + k1 * (x * x + y * y)), 1e-12);
  EXPECT_EQ(distort(c, uv, 0.0), uv);
  EXPECT_EQ(distort(c, Vector2d(c.cx(), c.cy()), k1), Vector2d(c.cx(), c.cy()));
}

TEST(PixelArea, EdgePixelsTakeTheCoveredFractionAndTheSumIsTheArea) {
  // A uniformly bright ball (ambient 1) on a black background: with area
  // integration each pixel is 255 x its covered fraction, so the image sums
  // to 255 x the analytic ellipse area, and the edge is a ramp, not a step.
  const Camera cam = Camera::high_speed_default();
  Scene s;
  s.background = Vector3d::Zero();
  s.ambient = 1.0;
  Sphere b;
  b.center = Vector3d(0.3012, 0.0, -0.0537);
  b.radius = 0.031;
  b.dynamic = true;
  s.spheres.push_back(b);
  const SphereImage image = cam.sphere_image(b.center, b.radius);
  const auto rendered = [&](bool area) {
    Renderer r(cam);
    RenderOptions o;
    o.pixel_area = area;
    o.subframes = 64;
    std::vector<std::uint8_t> img(r.image_size());
    r.render(s, img.data(), img.size(), o);
    double sum = 0, u = 0, v = 0;
    int partial = 0;
    for (int j = 0; j < cam.height(); ++j)
      for (int i = 0; i < cam.width(); ++i) {
        const int x = img[static_cast<std::size_t>(j) * cam.width() + i];
        sum += x, u += x * (i + 0.5), v += x * (j + 0.5);
        partial += x > 0 && x < 255;
      }
    return std::tuple{sum / 255, Vector2d(u / sum, v / sum), partial};
  };
  const auto [area, centroid, partial] = rendered(true);
  EXPECT_NEAR(area, image.area, 0.01 * image.area);
  EXPECT_LT((centroid - image.center).norm(), 0.02);
  const double perimeter = 2 * M_PI * std::sqrt(image.area / M_PI);  // ~70 px
  EXPECT_GT(partial, 0.8 * perimeter);
  EXPECT_EQ(std::get<2>(rendered(false)), 0);  // centre sampling: every pixel all or nothing
}

TEST(SensorNoiseBound, NoValueIsBeyondItAndItIsTheTail) {
  for (double sd : {0.5, 2.0, 7.0}) {
    std::vector<std::int8_t> v(1 << 20);
    sensor_noise(3, sd, v.data(), v.size());
    int worst = 0;
    for (auto x : v) worst = std::max(worst, std::abs(static_cast<int>(x)));
    const int bound = sensor_noise_bound(sd);
    EXPECT_LE(worst, bound) << sd;
    EXPECT_LE(bound, std::ceil(4.4 * sd) + 1) << sd;  // the sum of seven nibbles stops at 4.3 std
    EXPECT_GE(bound, std::floor(4.2 * sd)) << sd;
  }
}
