// Vision layer: camera model, renderer, blob tracker, triangulation. The
// expectations are independent of the code under test where it matters: the
// sphere's image is checked against the projected rim circle of the tangent
// cone (not the conic algebra), tracker positions against the projection of
// the true centre, world positions against the true centre.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <vector>

#include "ndacatch/vision/blob_tracker.hpp"
#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"
#include "ndacatch/vision/triangulation.hpp"

using namespace ndacatch;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

constexpr double kBall = 0.031;

Scene ball_scene(const Vector3d& c, double r = kBall) {
  Scene s;
  Sphere b;
  b.center = c;
  b.radius = r;
  b.id = 1;
  b.dynamic = true;
  s.spheres.push_back(b);
  return s;
}

std::vector<std::uint8_t> draw(const Camera& cam, const Scene& s, RenderOptions o = {},
                               std::vector<std::int32_t>* ids = nullptr) {
  std::vector<std::uint8_t> img(static_cast<std::size_t>(cam.width()) * cam.height() * cam.channels());
  if (ids) {
    ids->assign(static_cast<std::size_t>(cam.width()) * cam.height(), -7);
    o.ids = ids->data();
  }
  render(cam, s, img.data(), img.size(), o);
  return img;
}

// The silhouette of a sphere is the image of its rim: the circle where the
// rays from the camera centre touch it. Its centre is at (1 - r^2/L^2) of the
// way to the sphere's centre, its radius r sqrt(L^2 - r^2) / L. Projected as a
// dense polygon: area (shoelace) and centroid.
struct Polygon {
  double area;
  Vector2d centroid;
};
Polygon rim_polygon(const Camera& cam, const Vector3d& c, double r, int n = 4096) {
  const Vector3d D = c - cam.position();
  const double L = D.norm();
  const Vector3d q = cam.position() + D * (1 - r * r / (L * L));
  const double rho = r * std::sqrt(L * L - r * r) / L;
  const Vector3d e1 = D.unitOrthogonal(), e2 = D.normalized().cross(e1);
  std::vector<Vector2d> p(n);
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    EXPECT_TRUE(cam.project_point(q + rho * (std::cos(a) * e1 + std::sin(a) * e2), p[k]));
  }
  double A = 0;
  Vector2d C = Vector2d::Zero();
  for (int k = 0; k < n; ++k) {
    const Vector2d& a = p[k];
    const Vector2d& b = p[(k + 1) % n];
    const double cr = a.x() * b.y() - b.x() * a.y();
    A += cr;
    C += (a + b) * cr;
  }
  return {std::abs(A) / 2, C / (3 * A)};
}

// Pixels whose id is `id`: count and centroid of their centres.
Polygon id_pixels(const Camera& cam, const std::vector<std::int32_t>& ids, int id) {
  double n = 0;
  Vector2d c = Vector2d::Zero();
  for (int j = 0; j < cam.height(); ++j)
    for (int i = 0; i < cam.width(); ++i)
      if (ids[static_cast<std::size_t>(j) * cam.width() + i] == id) {
        n += 1;
        c += Vector2d(i + 0.5, j + 0.5);
      }
  return {n, n > 0 ? Vector2d(c / n) : Vector2d(Vector2d::Constant(NAN))};
}

Vector2d truth_uv(const Camera& cam, const Vector3d& c) {
  Vector2d uv;
  EXPECT_TRUE(cam.project_point(c, uv));
  return uv;
}

// A second camera for stereo: obliquely from the front right and above.
Camera side_camera() {
  return Camera::look_at(Vector3d(1.25, -0.45, 0.15), Vector3d(0.275, 0.0, -0.07), Vector3d::UnitZ(), 256, 256,
                         45 * M_PI / 180);
}

}  // namespace

// ------------------------------------------------------------------ camera

TEST(Camera, ProjectRayRoundTrip) {
  const Camera cam = Camera::high_speed_default();
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-20, 276), D(0.2, 3.0);
  for (int k = 0; k < 200; ++k) {
    const double u = U(rng), v = U(rng);
    const Ray r = cam.ray(u, v);
    EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
    const Vector3d p = r.origin + D(rng) * r.direction;
    Vector2d uv;
    ASSERT_TRUE(cam.project_point(p, uv));
    EXPECT_NEAR(uv.x(), u, 1e-9);
    EXPECT_NEAR(uv.y(), v, 1e-9);
  }
  // 3 x N and N x 3 give the same; a point behind is flagged and NaN.
  Eigen::MatrixXd P(3, 2);
  P << 0.1, 0.3, 0.0, -2.0, -0.1, 0.0;  // column 1 is behind the camera (y = -2)
  const Projection a = cam.project(P), b = cam.project(P.transpose());
  EXPECT_TRUE(a.in_front(0));
  EXPECT_FALSE(a.in_front(1));
  EXPECT_TRUE(std::isnan(a.uv(0, 1)));
  EXPECT_NEAR((a.uv.col(0) - b.uv.col(0)).norm(), 0, 1e-12);
  EXPECT_THROW(cam.project(Eigen::MatrixXd::Zero(2, 2)), std::invalid_argument);
}

TEST(Camera, PixelConventionAndDefaultView) {
  const Camera cam = Camera::high_speed_default();
  EXPECT_EQ(cam.width(), 256);
  EXPECT_EQ(cam.height(), 256);
  EXPECT_EQ(cam.channels(), 1);
  // The optical axis meets y = 0 at (0.275, 0, -0.07) and lands on the
  // corner (cx, cy) = (128, 128) shared by the four middle pixels.
  const Vector2d c = truth_uv(cam, Vector3d(0.275, 0, -0.07));
  EXPECT_NEAR(c.x(), 128.0, 1e-9);
  EXPECT_NEAR(c.y(), 128.0, 1e-9);
  // +x to the right, +z up.
  EXPECT_GT(truth_uv(cam, Vector3d(0.4, 0, -0.07)).x(), 128.0);
  EXPECT_LT(truth_uv(cam, Vector3d(0.275, 0, 0.05)).y(), 128.0);
  // The required flight region, for the ball's near and far sides too, is in view
  // with the ball's whole image inside the frame.
  for (double x : {-0.05, 0.60})
    for (double z : {-0.26, 0.12})
      for (double y : {-kBall, 0.0, kBall}) {
        const Vector2d uv = truth_uv(cam, Vector3d(x, y, z));
        EXPECT_TRUE(cam.in_image(uv.x(), uv.y())) << x << " " << z;
      }
  for (double x : {-0.05 + kBall, 0.60 - kBall})
    for (double z : {-0.235 + kBall, 0.12 - kBall}) {
      const SphereImage s = cam.sphere_image(Vector3d(x, 0, z), kBall);
      ASSERT_TRUE(s.valid);
      const Vector2d h = s.half_extent();
      EXPECT_GE(s.center.x() - h.x(), 0.0);
      EXPECT_LE(s.center.x() + h.x(), 256.0);
      EXPECT_GE(s.center.y() - h.y(), 0.0);
      EXPECT_LE(s.center.y() + h.y(), 256.0);
      EXPECT_NEAR(2 * h.x(), 21.8, 1.5);  // the ball is ~22 px across
    }
  const Camera cc = Camera::camcorder_default();
  EXPECT_EQ(cc.channels(), 3);
  // The camcorder frames the hand and the last 0.2 m of the flight (the seed's Fig. 13).
  for (const Vector3d& p : {Vector3d(0, 0, 0), Vector3d(0.07, 0, -0.05), Vector3d(0.25, 0, -0.1), Vector3d(0.1, 0, 0.06)}) {
    const Vector2d uv = truth_uv(cc, p);
    EXPECT_TRUE(cc.in_image(uv.x(), uv.y())) << p.transpose();
  }
}

TEST(Camera, OnlyTheDirectionOfUpMatters) {
  const Eigen::Vector3d eye(0.3, -1.0, 0.1), target(0.3, 0.0, 0.0);
  const Camera unit = Camera::look_at(eye, target, Eigen::Vector3d::UnitZ(), 64, 48, 0.7, false);
  for (const double scale : {3.0, 1e154, 1e300}) {
    const Camera c = Camera::look_at(eye, target, scale * Eigen::Vector3d::UnitZ(), 64, 48, 0.7, false);
    EXPECT_TRUE(c.pose().isApprox(unit.pose(), 1e-15)) << "up scaled by " << scale;
  }
}

TEST(Camera, BadInputThrows) {
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation().x() = NAN;
  EXPECT_THROW(Camera(100, 100, 64, 64, 128, 128, bad), std::invalid_argument);
  EXPECT_THROW(Camera(100, 100, 64, 64, 0, 128), std::invalid_argument);
  EXPECT_THROW(Camera(-1, 100, 64, 64, 128, 128), std::invalid_argument);
  Eigen::Isometry3d scaled = Eigen::Isometry3d::Identity();
  scaled.linear() *= 2;
  EXPECT_THROW(Camera(100, 100, 64, 64, 128, 128, scaled), std::invalid_argument);
  EXPECT_THROW(Camera::look_at(Vector3d::Zero(), Vector3d::UnitZ(), Vector3d::UnitZ(), 64, 64, 1.0),
               std::invalid_argument);  // up along the view
  EXPECT_THROW(Camera::look_at(Vector3d::Zero(), Vector3d::Zero(), Vector3d::UnitZ(), 64, 64, 1.0),
               std::invalid_argument);
  EXPECT_THROW(Camera::look_at(Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitZ(), 64, 64, 4.0),
               std::invalid_argument);
  const Camera cam = Camera::high_speed_default();
  EXPECT_THROW(cam.ray(NAN, 1), std::invalid_argument);
  EXPECT_THROW(cam.sphere_image(Vector3d(0, 0, NAN), 0.03), std::invalid_argument);
  EXPECT_THROW(cam.sphere_image(Vector3d::Zero(), 0.0), std::invalid_argument);
  EXPECT_FALSE(cam.sphere_image(Vector3d(0.275, -1.0, -0.07), 0.03).valid);  // around the camera
}

TEST(Camera, SphereImageIsTheProjectedRim) {
  const Camera cam = Camera::high_speed_default();
  double max_bias = 0;
  for (const Vector3d& c : {Vector3d(0.275, 0, -0.07), Vector3d(-0.05, 0, 0.12), Vector3d(0.6, 0.0, -0.26),
                            Vector3d(0.0, -0.6, 0.05), Vector3d(0.5, 0.3, 0.1)}) {
    const SphereImage s = cam.sphere_image(c, kBall);
    ASSERT_TRUE(s.valid);
    const Polygon p = rim_polygon(cam, c, kBall);
    EXPECT_NEAR(s.area, p.area, 1e-5 * p.area);
    EXPECT_NEAR((s.center - p.centroid).norm(), 0.0, 1e-5);
    // The centre's image differs from the ellipse centroid off axis.
    max_bias = std::max(max_bias, (s.center - s.center_image).norm());
  }
  std::cout << "[ info ] largest ellipse-centroid bias in these poses: " << max_bias << " px\n";
  EXPECT_GT(max_bias, 0.05);
}

// ---------------------------------------------------------------- renderer

TEST(Render, SphereCoversTheAnalyticEllipse) {
  const Camera cam = Camera::high_speed_default();
  for (const Vector3d& c : {Vector3d(0.275, 0, -0.07), Vector3d(0.013, 0, 0.09), Vector3d(0.57, 0, -0.2),
                            Vector3d(0.1, -0.4, 0.0), Vector3d(0.3123, 0.0, -0.0411)}) {
    std::vector<std::int32_t> ids;
    draw(cam, ball_scene(c), {}, &ids);
    const Polygon got = id_pixels(cam, ids, 1), want = rim_polygon(cam, c, kBall);
    // One sample per pixel: the count deviates from the area by the lattice
    // error of the boundary (a few px^2 for ~400 px^2); compare the
    // equivalent radius sqrt(A / pi) and the centroid.
    EXPECT_NEAR(std::sqrt(got.area / M_PI), std::sqrt(want.area / M_PI), 0.1) << c.transpose();
    EXPECT_NEAR((got.centroid - want.centroid).norm(), 0.0, 0.1) << c.transpose();
  }
}

TEST(Render, NearestSurfaceWins) {
  const Camera cam = Camera::high_speed_default();
  const Vector3d c(0.2, 0, -0.05);
  const Polygon whole = rim_polygon(cam, c, kBall);
  for (double y : {-0.1, 0.1}) {  // capsule in front of (nearer the camera) / behind the ball
    Scene s = ball_scene(c);
    Capsule cap;
    cap.a = Vector3d(0.1, y, -0.05);
    cap.b = Vector3d(0.3, y, -0.05);
    cap.radius = 0.012;
    cap.id = 2;
    s.capsules.push_back(cap);
    std::vector<std::int32_t> ids;
    draw(cam, s, {}, &ids);
    const double ball = id_pixels(cam, ids, 1).area, capsule = id_pixels(cam, ids, 2).area;
    EXPECT_GT(capsule, 100);
    if (y < 0) {
      // The band hides the middle of the ball: at the ball's centre we see the capsule.
      const Vector2d uv = truth_uv(cam, c);
      EXPECT_EQ(ids[static_cast<std::size_t>(uv.y()) * 256 + static_cast<std::size_t>(uv.x())], 2);
      EXPECT_LT(ball, 0.8 * whole.area);
      EXPECT_GT(ball, 0.2 * whole.area);
    } else {
      EXPECT_NEAR(ball, whole.area, 0.03 * whole.area);
    }
  }
  // A box in front hides all of it.
  Scene s = ball_scene(c);
  Box b;
  b.pose.translation() = Vector3d(0.2, -0.2, -0.05);
  b.size = Vector3d(0.1, 0.02, 0.1);
  b.id = 3;
  s.boxes.push_back(b);
  std::vector<std::int32_t> ids;
  draw(cam, s, {}, &ids);
  EXPECT_EQ(id_pixels(cam, ids, 1).area, 0);
  EXPECT_GT(id_pixels(cam, ids, 3).area, 500);
}

TEST(Render, LambertShadingLooksLikeABall) {
  const Camera cam = Camera::high_speed_default();
  const Vector3d c(0.275, 0, -0.07);
  Scene s = ball_scene(c);
  const auto img = draw(cam, s);
  // The brightest pixel (gray 255 where n = light direction) is the image of
  // the surface point c + r l; the side away from the light gets the ambient
  // term only (0.5 * 255).
  int best = 0;
  for (int k = 1; k < 256 * 256; ++k)
    if (img[k] > img[best]) best = k;
  EXPECT_GE(img[best], 250);
  const Vector2d lit = truth_uv(cam, c + kBall * s.light_direction);
  EXPECT_NEAR(best % 256 + 0.5, lit.x(), 2.0);
  EXPECT_NEAR(best / 256 + 0.5, lit.y(), 2.0);
  // A point in the shadow (n . l < 0, also half a pixel away): ambient only.
  const Vector2d dark = truth_uv(cam, c + kBall * Vector3d(0, -0.3, -1).normalized());
  EXPECT_NEAR(img[static_cast<int>(dark.y()) * 256 + static_cast<int>(dark.x())], 127.5, 1);
  EXPECT_EQ(img[0], 20);  // background
}

TEST(Render, ColourImagesAreRgb) {
  const Camera cam = Camera::camcorder_default();
  Scene s = ball_scene(Vector3d(0.2, 0, 0));
  s.spheres[0].color = Vector3d(255, 0, 0);
  s.background = Vector3d(0, 0, 200);
  const auto img = draw(cam, s);
  const Vector2d uv = truth_uv(cam, Vector3d(0.2, 0, 0));
  const std::size_t k = (static_cast<std::size_t>(uv.y()) * cam.width() + static_cast<std::size_t>(uv.x())) * 3;
  EXPECT_GT(img[k], 120);
  EXPECT_EQ(img[k + 1], 0);
  EXPECT_EQ(img[k + 2], 0);
  EXPECT_EQ(img[0], 0);
  EXPECT_EQ(img[2], 200);
}

TEST(Render, SameSeedSameNoisyImage) {
  const Camera cam = Camera::high_speed_default();
  const Scene s = ball_scene(Vector3d(0.2, 0, -0.05));
  std::mt19937_64 r1(42), r2(42), r3(43);
  RenderOptions o;
  o.noise_std = 2.0;
  o.rng = &r1;
  const auto a = draw(cam, s, o);
  o.rng = &r2;
  const auto b = draw(cam, s, o);
  o.rng = &r3;
  const auto c = draw(cam, s, o);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // The background (20) gets zero-mean noise of the requested std.
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int k = 0; k < 256 * 100; ++k) {
    const double e = a[k] - 20.0;
    sum += e, sum2 += e * e, ++n;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(4.0 + 1.0 / 12), 0.1);  // rounding adds 1/12
}

TEST(Render, CacheEqualsFullRenderAndRebuildsOnlyOnChange) {
  const Camera cam = Camera::high_speed_default();
  Scene s;
  Box table, backdrop;
  table.pose.translation() = Vector3d(0.45, 0, -0.26);
  table.size = Vector3d(0.5, 0.4, 0.05);
  table.color = Vector3d::Constant(60);
  backdrop.pose.translation() = Vector3d(0.3, 0.6, 0);
  backdrop.size = Vector3d(3, 0.02, 2);
  backdrop.color = Vector3d::Constant(35);
  s.boxes = {table, backdrop};
  Capsule finger;
  finger.a = Vector3d(0.0, 0.0, 0.03);
  finger.b = Vector3d(0.1, 0.0, 0.04);
  finger.radius = 0.008;
  finger.color = Vector3d::Constant(70);
  s.capsules.push_back(finger);
  Sphere ball;
  ball.dynamic = true;
  ball.id = 1;
  s.spheres.push_back(ball);

  Renderer r(cam);
  std::vector<std::uint8_t> img(r.image_size()), ref(r.image_size());
  for (int f = 0; f < 5; ++f) {
    s.spheres[0].center = Vector3d(0.4 - 0.05 * f, 0, -0.1 + 0.03 * f);
    r.render(s, img.data(), img.size());
    Scene all_static = s;
    all_static.spheres[0].dynamic = false;
    render(cam, all_static, ref.data(), ref.size());
    EXPECT_EQ(img, ref) << "frame " << f;
  }
  EXPECT_EQ(r.static_renders(), 1);
  s.capsules[0].b.z() += 0.01;  // the finger moved
  r.render(s, img.data(), img.size());
  EXPECT_EQ(r.static_renders(), 2);
}

TEST(Render, HandGoingStaticIsCastOnTopOfTheCache) {
  // A hand (capsules and a sphere, several orientations) switching between
  // dynamic (moving) and static (still, added on top of the cached layer):
  // every frame equals a one-shot render of the same scene, noise included,
  // and the whole-frame static render happens once.
  const Camera cam = Camera::high_speed_default();
  Scene s;
  Box table, backdrop, palm;
  table.pose.translation() = Vector3d(0.45, 0, -0.26);
  table.size = Vector3d(0.5, 0.4, 0.05);
  table.color = Vector3d::Constant(60);
  backdrop.pose.translation() = Vector3d(0.3, 0.6, 0);
  backdrop.size = Vector3d(3, 0.02, 2);
  backdrop.color = Vector3d::Constant(35);
  palm.pose.translation() = Vector3d(-0.01, 0, 0);
  palm.size = Vector3d(0.02, 0.09, 0.13);
  palm.color = Vector3d::Constant(50);
  s.boxes = {palm, table, backdrop};
  Sphere ball;
  ball.dynamic = true;
  ball.id = 1;
  s.spheres.push_back(ball);
  const auto pose_hand = [&](double angle, bool dynamic) {
    const Sphere the_ball = s.spheres.back();
    s.capsules.clear();
    s.spheres.clear();
    for (int f = 0; f < 3; ++f) {
      Vector3d p(0.0, -0.03 + 0.03 * f, 0.04 - 0.04 * f);
      for (int k = 0; k < 3; ++k) {
        const double a = angle * (k + 1) + 0.4 * f;
        Capsule c;
        c.a = p;
        p += 0.03 * Vector3d(std::cos(a), 0.3 * std::sin(2 * a), -std::sin(a));
        c.b = p;
        c.radius = 0.008 + 0.002 * k;
        c.color = Vector3d::Constant(70);
        c.id = 10 + 4 * f + k;
        c.dynamic = dynamic;
        s.capsules.push_back(c);
      }
      Sphere tip;
      tip.center = p;
      tip.radius = 0.009;
      tip.color = Vector3d::Constant(80);
      tip.id = 30 + f;
      tip.dynamic = dynamic;
      s.spheres.push_back(tip);
    }
    s.spheres.push_back(the_ball);
  };
  Renderer r(cam);
  std::vector<std::uint8_t> img(r.image_size()), ref(r.image_size());
  std::vector<std::int32_t> ids(256 * 256), ref_ids(256 * 256);
  std::mt19937_64 rng_a(3), rng_b(3);
  const bool dynamic_at[] = {true, false, false, true, true, false, true, false, false};
  for (int f = 0; f < 9; ++f) {
    if (f == 0 || dynamic_at[f]) pose_hand(0.3 + 0.25 * f, dynamic_at[f]);
    for (auto& c : s.capsules) c.dynamic = dynamic_at[f];
    for (std::size_t k = 0; k + 1 < s.spheres.size(); ++k) s.spheres[k].dynamic = dynamic_at[f];
    // The ball passes in front of and behind the fingers.
    s.spheres.back().center = Vector3d(0.12 - 0.01 * f, (f % 2 ? -0.1 : 0.1), 0.0);
    RenderOptions o;
    o.noise_std = 2.0;
    o.rng = &rng_a;
    o.ids = ids.data();
    r.render(s, img.data(), img.size(), o);
    Scene all_static = s;
    for (auto& c : all_static.capsules) c.dynamic = false;
    for (auto& p : all_static.spheres) p.dynamic = false;
    o.rng = &rng_b;
    o.ids = ref_ids.data();
    render(cam, all_static, ref.data(), ref.size(), o);
    EXPECT_EQ(img, ref) << "frame " << f;
    EXPECT_EQ(ids, ref_ids) << "frame " << f;
  }
  EXPECT_EQ(r.static_renders(), 1);
  EXPECT_EQ(r.layer_updates(), 3);  // frames 1, 5 and 7
}

TEST(Render, ExposureBlurSpreadsAlongTheVelocity) {
  const Camera cam = Camera::high_speed_default();
  const Vector3d c(0.275, 0, -0.07);
  Scene s = ball_scene(c);
  s.spheres[0].color = Vector3d::Constant(200);
  s.ambient = 1.0;  // flat shading: the blur is all there is
  s.spheres[0].velocity = Vector3d(10, 0, 0);
  const auto sharp = draw(cam, s);
  RenderOptions o;
  o.exposure = 1e-3;
  o.subframes = 8;
  const auto blur = draw(cam, s, o);
  const auto stats = [](const std::vector<std::uint8_t>& img) {
    double w = 0;
    Vector2d m = Vector2d::Zero();
    int umin = 256, umax = -1, vmin = 256, vmax = -1;
    for (int j = 0; j < 256; ++j)
      for (int i = 0; i < 256; ++i) {
        const double e = img[j * 256 + i] - 20.0;
        if (e <= 0) continue;
        w += e;
        m += e * Vector2d(i + 0.5, j + 0.5);
        umin = std::min(umin, i), umax = std::max(umax, i), vmin = std::min(vmin, j), vmax = std::max(vmax, j);
      }
    return std::make_tuple(Vector2d(m / w), umax - umin, vmax - vmin, w);
  };
  const auto [m0, w0, h0, s0] = stats(sharp);
  const auto [m1, w1, h1, s1] = stats(blur);
  EXPECT_NEAR((m0 - m1).norm(), 0.0, 0.05);  // symmetric exposure: same centroid
  EXPECT_NEAR(s0, s1, 0.01 * s0);            // averaging keeps the total brightness
  // Wider along the velocity by about the travel between the first and last
  // sub-frames (10 m/s * 1 ms * 7/8 at 1 m: 3.1 px, +-1 for the pixel grid),
  // same height.
  EXPECT_GE(w1 - w0, 2);
  EXPECT_LE(w1 - w0, 4);
  EXPECT_NEAR(h1, h0, 1.0);
  // And it is the documented average of 8 sharp sub-frames at t = (k + 0.5) / 8 - 0.5 ms.
  std::vector<double> avg(256 * 256, 0.0);
  for (int k = 0; k < 8; ++k) {
    Scene sk = s;
    sk.spheres[0].center = c + ((k + 0.5) / 8 - 0.5) * 1e-3 * s.spheres[0].velocity;
    sk.spheres[0].velocity.setZero();
    const auto img = draw(cam, sk);
    for (int p = 0; p < 256 * 256; ++p) avg[p] += img[p] / 8.0;
  }
  int worst = 0;
  for (int p = 0; p < 256 * 256; ++p) worst = std::max(worst, static_cast<int>(std::abs(blur[p] - avg[p]) + 0.5));
  EXPECT_LE(worst, 1);
}

TEST(Render, BadInputAndEmptyViews) {
  const Camera cam = Camera::high_speed_default();
  std::vector<std::uint8_t> img(256 * 256);
  Scene s = ball_scene(Vector3d(0.2, 0, 0));
  EXPECT_THROW(render(cam, s, img.data(), img.size() - 1), std::invalid_argument);
  EXPECT_THROW(render(cam, s, nullptr, img.size()), std::invalid_argument);
  RenderOptions o;
  o.noise_std = 1;
  EXPECT_THROW(render(cam, s, img.data(), img.size(), o), std::invalid_argument);  // no rng
  Scene bad = s;
  bad.spheres[0].center.x() = NAN;
  EXPECT_THROW(render(cam, bad, img.data(), img.size()), std::invalid_argument);
  bad = s;
  bad.spheres[0].radius = -1;
  EXPECT_THROW(render(cam, bad, img.data(), img.size()), std::invalid_argument);
  bad = s;
  bad.spheres[0].color.x() = 300;
  EXPECT_THROW(render(cam, bad, img.data(), img.size()), std::invalid_argument);
  try {
    bad = s;
    Box b;
    b.size.y() = 0;
    bad.boxes.push_back(b);
    render(cam, bad, img.data(), img.size());
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scene.boxes[0].size"), std::string::npos) << e.what();
  }
  // A camera looking away from everything: background only, and the tracker is LOST.
  const Camera away = Camera::look_at(Vector3d(0.275, -1, 0), Vector3d(0.275, -2, 0), Vector3d::UnitZ(), 256, 256, 0.7);
  render(away, s, img.data(), img.size());
  for (auto p : img) ASSERT_EQ(p, 20);
  BlobTracker t(away);
  const BallMeasurement m = t.update(img.data(), 256, 256);
  EXPECT_FALSE(m.found);
  EXPECT_FALSE(m.world.has_value());
  // A primitive around / behind the camera draws nothing and does not crash.
  Scene around = ball_scene(Vector3d(0.275, -1.0, -0.07), 0.05);
  Capsule cap;
  cap.a = Vector3d(0.275, -1.5, -0.07);
  cap.b = Vector3d(0.275, 0.5, -0.07);  // through the camera
  around.capsules.push_back(cap);
  EXPECT_NO_THROW(render(cam, around, img.data(), img.size()));
}

// ----------------------------------------------------------------- tracker

namespace {

struct Errors {
  double max = 0, sum2 = 0;
  int n = 0;
  void add(double e) { max = std::max(max, e), sum2 += e * e, ++n; }
  double rms() const { return std::sqrt(sum2 / std::max(n, 1)); }
};

// Positions over the visible flight area, y = 0, with sub-pixel jitter.
std::vector<Vector3d> flight_positions(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> X(-0.02, 0.57), Z(-0.20, 0.09);
  std::vector<Vector3d> out;
  for (int k = 0; k < n; ++k) out.emplace_back(X(rng), 0.0, Z(rng));
  return out;
}

}  // namespace

TEST(BlobTracker, SubpixelOnNoiseFreeFrames) {
  const Camera cam = Camera::high_speed_default();
  BlobTracker t(cam);
  BlobTrackerOptions raw_opt;
  raw_opt.correct_bias = false;
  BlobTracker raw(cam, raw_opt);
  Errors corrected, centroid, uncorrected;
  for (const Vector3d& c : flight_positions(150, 3)) {
    const auto img = draw(cam, ball_scene(c));
    t.reset();
    const BallMeasurement m = t.update(img.data(), 256, 256);
    ASSERT_TRUE(m.found) << c.transpose() << " reason " << to_string(m.reason);
    EXPECT_EQ(m.state, TrackState::Acquired);
    EXPECT_GT(m.confidence, 0.8);
    corrected.add((Vector2d(m.u, m.v) - truth_uv(cam, c)).norm());
    centroid.add((Vector2d(m.blob_u, m.blob_v) - cam.sphere_image(c, kBall).center).norm());
    raw.reset();
    const BallMeasurement r = raw.update(img.data(), 256, 256);
    ASSERT_TRUE(r.found);
    uncorrected.add((Vector2d(r.u, r.v) - truth_uv(cam, c)).norm());
  }
  std::cout << "[ info ] noise-free, " << corrected.n << " poses: centre error max " << corrected.max << " rms "
            << corrected.rms() << " px; uncorrected max " << uncorrected.max << " rms " << uncorrected.rms()
            << "; centroid vs ellipse max " << centroid.max << " px\n";
  // The renderer samples each pixel at its centre, so the blob is the exact
  // silhouette on the pixel lattice: its centroid scatters around the ellipse
  // centroid by the lattice error (rms ~0.06 px, worst ~0.15 px for a 22 px ball).
  EXPECT_LE(corrected.rms(), 0.1);
  EXPECT_LE(corrected.max, 0.2);
  EXPECT_LE(centroid.max, 0.2);
  EXPECT_LT(corrected.rms(), uncorrected.rms());
}

TEST(BlobTracker, SubpixelWithDefaultNoiseWhileTracking) {
  const Camera cam = Camera::high_speed_default();
  Renderer r(cam);
  std::vector<std::uint8_t> img(r.image_size());
  std::mt19937_64 rng(7);
  RenderOptions o;
  o.noise_std = 2.0;
  o.rng = &rng;
  BlobTracker t(cam);
  Errors e;
  // A ballistic flight from the bounce toward the hand, 1 kHz frames.
  Vector3d p(0.50, 0, -0.20), v(-2.0, 0, 1.6);
  int tracking = 0;
  for (int f = 0; f < 220; ++f) {
    const Scene s = ball_scene(p);
    r.render(s, img.data(), img.size(), o);
    const BallMeasurement m = t.update(img.data(), 256, 256);
    ASSERT_TRUE(m.found) << "frame " << f;
    tracking += m.state == TrackState::Tracking;
    e.add((Vector2d(m.u, m.v) - truth_uv(cam, p)).norm());
    p += 1e-3 * v;
    v.z() -= 9.81e-3;
  }
  std::cout << "[ info ] noise std 2, " << e.n << " tracked frames: error max " << e.max << " rms " << e.rms()
            << " px\n";
  EXPECT_EQ(tracking, 219);  // acquired once, then tracked in the window
  EXPECT_LE(e.max, 0.3);
}

TEST(BlobTracker, WorldOnThePlaneNearTheCatchLine) {
  const Camera cam = Camera::high_speed_default();
  std::mt19937_64 rng(11);
  RenderOptions o;
  o.noise_std = 2.0;
  o.rng = &rng;
  BlobTracker t(cam);
  double worst = 0;
  for (double x = 0.05; x <= 0.15; x += 0.01)
    for (double z = -0.03; z <= 0.03; z += 0.01) {
      const Vector3d c(x + 0.0013, 0, z + 0.0007);
      const auto img = draw(cam, ball_scene(c), o);
      t.reset();
      const BallMeasurement m = t.update(img.data(), 256, 256);
      ASSERT_TRUE(m.found);
      ASSERT_TRUE(m.world.has_value());
      EXPECT_NEAR(m.world->y(), 0.0, 1e-12);
      worst = std::max(worst, (*m.world - c).norm());
    }
  std::cout << "[ info ] world error near the catch line (noise 2): max " << worst * 1e3 << " mm\n";
  EXPECT_LE(worst, 1e-3);
}

TEST(BlobTracker, OccludedBallIsLostNeverWrong) {
  const Camera cam = Camera::high_speed_default();
  const Vector3d c(0.12, 0, 0.0);
  BlobTracker t(cam);
  // A dark finger slides over the ball from above, nearer the camera.
  int found = 0, lost = 0;
  double worst = 0;
  for (double zc = 0.08; zc >= -0.02; zc -= 0.002) {
    Scene s = ball_scene(c);
    Capsule finger;
    finger.a = Vector3d(0.05, -0.05, zc);
    finger.b = Vector3d(0.20, -0.05, zc + 0.01);
    finger.radius = 0.012;
    finger.color = Vector3d::Constant(40);
    s.capsules.push_back(finger);
    std::vector<std::int32_t> ids;
    const auto img = draw(cam, s, {}, &ids);
    const double visible = id_pixels(cam, ids, 1).area / cam.sphere_image(c, kBall).area;
    const BallMeasurement m = t.update(img.data(), 256, 256);
    if (m.found) {
      ++found;
      worst = std::max(worst, (Vector2d(m.u, m.v) - truth_uv(cam, c)).norm());
      EXPECT_GT(visible, 0.8);
    } else {
      ++lost;
      EXPECT_FALSE(m.world.has_value());
      EXPECT_TRUE(std::isnan(m.u));
    }
    if (visible < 0.6) {
      EXPECT_FALSE(m.found) << "visible fraction " << visible;
    }
    if (visible < 0.6 && visible > 0.05) {
      EXPECT_EQ(m.reason, LostReason::Occluded) << to_string(m.reason);
    }
  }
  std::cout << "[ info ] finger sweep: " << found << " found (worst " << worst << " px), " << lost << " lost\n";
  EXPECT_GT(found, 5);
  EXPECT_GT(lost, 5);
  EXPECT_LE(worst, 1.0);
}

TEST(BlobTracker, BrightNeighboursDoNotFoolIt) {
  const Camera cam = Camera::high_speed_default();
  BlobTracker t(cam);
  const Vector3d c(0.3, 0, -0.1);
  // A small bright sphere next to the ball, and a bright bar elsewhere.
  Scene s = ball_scene(c);
  Sphere speck;
  speck.center = c + Vector3d(0.05, 0, 0.01);
  speck.radius = 0.012;
  s.spheres.push_back(speck);
  Capsule bar;
  bar.a = Vector3d(0.0, 0, -0.2);
  bar.b = Vector3d(0.2, 0, -0.2);
  bar.radius = 0.01;
  bar.color = Vector3d::Constant(255);
  s.capsules.push_back(bar);
  for (int f = 0; f < 3; ++f) {
    const auto img = draw(cam, s);
    const BallMeasurement m = t.update(img.data(), 256, 256);
    ASSERT_TRUE(m.found);
    EXPECT_LE((Vector2d(m.u, m.v) - truth_uv(cam, c)).norm(), 0.1);
  }
  // Touching the ball, a bright finger merges with it: lost, not wrong.
  Capsule touching;
  touching.a = c + Vector3d(0.0, -0.04, 0.035);
  touching.b = c + Vector3d(0.1, -0.04, 0.045);
  touching.radius = 0.01;
  touching.color = Vector3d::Constant(255);
  s.capsules.push_back(touching);
  const auto img = draw(cam, s);
  const BallMeasurement m = t.update(img.data(), 256, 256);
  EXPECT_FALSE(m.found) << "confidence " << m.confidence;
}

TEST(BlobTracker, OutOfViewIsLost) {
  const Camera cam = Camera::high_speed_default();
  BlobTracker t(cam);
  auto img = draw(cam, ball_scene(Vector3d(1.0, 0, 0)));  // far to the right, outside
  BallMeasurement m = t.update(img.data(), 256, 256);
  EXPECT_FALSE(m.found);
  EXPECT_EQ(m.reason, LostReason::NotFound);
  // Half out through the left border.
  const double x_left = (cam.ray(0, 128).direction * 1.0 / cam.ray(0, 128).direction.y() + cam.position()).x();
  img = draw(cam, ball_scene(Vector3d(x_left, 0, -0.07)));
  m = t.update(img.data(), 256, 256);
  EXPECT_FALSE(m.found);
  EXPECT_EQ(m.reason, LostReason::OutOfView);
  // Leaving the view while tracked.
  t.reset();
  int found_then_lost = 0;
  bool was_found = false;
  for (double x = x_left + 0.1; x > x_left - 0.1; x -= 0.003) {
    img = draw(cam, ball_scene(Vector3d(x, 0, -0.07)));
    m = t.update(img.data(), 256, 256);
    if (m.found) {
      EXPECT_LE((Vector2d(m.u, m.v) - truth_uv(cam, Vector3d(x, 0, -0.07))).norm(), 0.2);
      EXPECT_GT(m.u, 0.0);
    }
    if (was_found && !m.found) ++found_then_lost;
    was_found = m.found;
  }
  EXPECT_EQ(found_then_lost, 1);
  EXPECT_FALSE(m.found);
}

TEST(BlobTracker, DarkBallOnBrightBackground) {
  const Camera cam = Camera::high_speed_default();
  BlobTrackerOptions o;
  o.polarity = Polarity::Dark;
  o.threshold = 100;
  BlobTracker t(cam, o);
  const Vector3d c(0.4, 0, 0.02);
  Scene s = ball_scene(c);
  s.background = Vector3d::Constant(220);
  s.spheres[0].color = Vector3d::Constant(30);
  const auto img = draw(cam, s);
  const BallMeasurement m = t.update(img.data(), 256, 256);
  ASSERT_TRUE(m.found);
  EXPECT_LE((Vector2d(m.u, m.v) - truth_uv(cam, c)).norm(), 0.1);
}

TEST(BlobTracker, RgbInputAndBadInput) {
  const Camera cc = Camera::camcorder_default();
  BlobTracker t(cc);
  const Vector3d c(0.3, 0, -0.05);
  const auto img = draw(cc, ball_scene(c));
  const BallMeasurement m = t.update(img.data(), cc.width(), cc.height(), 3);
  ASSERT_TRUE(m.found);
  EXPECT_LE((*m.world - c).norm(), 1e-3);
  EXPECT_THROW(t.update(img.data(), 100, 100, 3), std::invalid_argument);
  EXPECT_THROW(t.update(nullptr, cc.width(), cc.height(), 3), std::invalid_argument);
  EXPECT_THROW(t.update(img.data(), 0, 0, 3), std::invalid_argument);
  EXPECT_THROW(t.update(img.data(), cc.width(), cc.height(), 2), std::invalid_argument);
  BlobTrackerOptions bad;
  bad.ball_radius = 0;
  EXPECT_THROW(BlobTracker(cc, bad), std::invalid_argument);
  bad = {};
  bad.plane_normal = Vector3d(NAN, 0, 0);
  EXPECT_THROW(BlobTracker(cc, bad), std::invalid_argument);
}

// ------------------------------------------------------------ triangulation

TEST(Triangulation, WithinAMillimetreOverTheWorkingVolume) {
  const Camera a = Camera::high_speed_default(), b = side_camera();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> X(-0.02, 0.57), Y(-0.05, 0.05), Z(-0.2, 0.09);
  std::uniform_real_distribution<double> noise(-0.1, 0.1);  // about the tracker's pixel accuracy
  double exact = 0, noisy = 0;
  for (int k = 0; k < 300; ++k) {
    const Vector3d p(X(rng), Y(rng), Z(rng));
    const Vector2d ua = truth_uv(a, p), ub = truth_uv(b, p);
    ASSERT_TRUE(a.in_image(ua.x(), ua.y()) && b.in_image(ub.x(), ub.y())) << p.transpose();
    exact = std::max(exact, (triangulate(a, ua, b, ub) - p).norm());
    const Vector2d na = ua + Vector2d(noise(rng), noise(rng)), nb = ub + Vector2d(noise(rng), noise(rng));
    noisy = std::max(noisy, (triangulate(a, na, b, nb) - p).norm());
  }
  std::cout << "[ info ] triangulation: exact " << exact << " m, 0.1 px noise max " << noisy * 1e3 << " mm\n";
  EXPECT_LE(exact, 1e-9);
  EXPECT_LE(noisy, 1e-3);
}

TEST(Triangulation, RenderedStereoPipeline) {
  const Camera a = Camera::high_speed_default(), b = side_camera();
  // Off the plane y = 0 by up to 3 cm the ball is up to ~15% larger or
  // smaller than the oblique camera b expects: accept that there.
  BlobTrackerOptions ob;
  ob.min_area_ratio = 0.75;
  ob.max_area_ratio = 1.3;
  ob.min_confidence = 0.3;
  BlobTracker ta(a), tb(b, ob);
  std::mt19937 rng(9);
  std::mt19937_64 nrng(10);
  std::uniform_real_distribution<double> X(0.0, 0.55), Y(-0.03, 0.03), Z(-0.18, 0.08);
  RenderOptions o;
  o.noise_std = 2.0;
  o.rng = &nrng;
  double worst = 0;
  for (int k = 0; k < 40; ++k) {
    const Vector3d p(X(rng), Y(rng), Z(rng));
    const auto ia = draw(a, ball_scene(p), o), ib = draw(b, ball_scene(p), o);
    ta.reset(), tb.reset();
    const BallMeasurement ma = ta.update(ia.data(), 256, 256), mb = tb.update(ib.data(), 256, 256);
    ASSERT_TRUE(ma.found && mb.found) << p.transpose() << " a: " << to_string(ma.reason) << " " << ma.area / ma.expected_area
                                      << " b: " << to_string(mb.reason) << " " << mb.area / mb.expected_area << " " << mb.confidence;
    worst = std::max(worst, (triangulate(a, Vector2d(ma.u, ma.v), b, Vector2d(mb.u, mb.v)) - p).norm());
  }
  std::cout << "[ info ] rendered stereo (noise 2): max error " << worst * 1e3 << " mm\n";
  EXPECT_LE(worst, 1e-3);
}

TEST(Triangulation, ClearErrors) {
  const Camera a = Camera::high_speed_default();
  EXPECT_THROW(triangulate(a, Vector2d(10, 10), a, Vector2d(10, 10)), std::invalid_argument);  // same ray
  EXPECT_THROW(triangulate(a, Vector2d(NAN, 10), a, Vector2d(10, 10)), std::invalid_argument);
  // Two cameras side by side looking the same way: parallel rays through the same pixel.
  Eigen::Isometry3d shifted = a.pose();
  shifted.translation().x() += 0.2;
  const Camera b(a.fx(), a.fy(), a.cx(), a.cy(), 256, 256, shifted);
  EXPECT_THROW(triangulate(a, Vector2d(100, 100), b, Vector2d(100, 100)), std::invalid_argument);
  // Diverging rays meet behind the cameras.
  EXPECT_THROW(triangulate(a, Vector2d(10, 128), b, Vector2d(250, 128)), std::invalid_argument);
  try {
    triangulate(a, Vector2d(10, 128), b, Vector2d(250, 128));
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("behind"), std::string::npos);
  }
}
