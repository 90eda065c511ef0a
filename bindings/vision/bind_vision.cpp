// Vision layer bindings: Camera, Scene, render / Renderer, BlobTracker,
// triangulate. Rendered images are numpy arrays over a C++ buffer owned by a
// py::capsule (no copy); long calls release the GIL.
#include <pybind11/stl.h>

#include <memory>
#include <random>
#include <set>
#include <string>

#include "convert.hpp"
#include "ndacatch/vision/blob_tracker.hpp"
#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"
#include "ndacatch/vision/triangulation.hpp"

namespace py = pybind11;
using namespace ndacatch;

namespace {

Eigen::Vector3d vec3(const py::handle& h, const char* name) { return py_convert::vector(h, name, 3); }

// A 4 x 4 homogeneous transform (last row 0 0 0 1).
Eigen::Isometry3d pose_arg(const py::handle& h, const char* name) {
  const Eigen::Matrix4d M = py_convert::matrix(h, name, 2, 4, 4);
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-9)
    throw py::value_error(std::string(name) + " must be a 4 x 4 homogeneous transform (last row 0 0 0 1)");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = M;
  return T;
}

// A gray level (one number) or an RGB triple, each in [0, 255].
Eigen::Vector3d color_arg(const py::handle& h, const char* name) {
  if (py::isinstance<py::float_>(h) || py::isinstance<py::int_>(h)) {
    const double g = py_convert::scalar(h, name);
    return Eigen::Vector3d::Constant(g);
  }
  return vec3(h, name);
}

std::unique_ptr<std::vector<std::uint8_t>> render_buffer(const Camera& cam) {
  return std::make_unique<std::vector<std::uint8_t>>(static_cast<std::size_t>(cam.width()) * cam.height() *
                                                     cam.channels());
}

// H x W (gray) or H x W x 3 (RGB) uint8 array that owns the buffer.
py::array_t<std::uint8_t> as_array(const Camera& cam, std::unique_ptr<std::vector<std::uint8_t>> buf) {
  auto* raw = buf.release();
  py::capsule owner(raw, [](void* p) { delete static_cast<std::vector<std::uint8_t>*>(p); });
  const py::ssize_t H = cam.height(), W = cam.width(), C = cam.channels();
  if (C == 1) return py::array_t<std::uint8_t>({H, W}, {W, py::ssize_t(1)}, raw->data(), owner);
  return py::array_t<std::uint8_t>({H, W, C}, {W * C, C, py::ssize_t(1)}, raw->data(), owner);
}

RenderOptions options(double noise_std, double exposure, int subframes, std::mt19937_64* rng) {
  RenderOptions o;
  o.noise_std = noise_std;
  o.exposure = exposure;
  o.subframes = subframes;
  o.rng = rng;
  return o;
}

void add_sphere(Scene& s, const py::handle& center, double radius, const py::handle& color, int id, bool dynamic,
                const py::handle& velocity) {
  Sphere p;
  p.center = vec3(center, "center");
  p.radius = radius;
  p.color = color_arg(color, "color");
  p.id = id;
  p.dynamic = dynamic;
  if (!velocity.is_none()) p.velocity = vec3(velocity, "velocity");
  s.spheres.push_back(p);
}

void add_capsule(Scene& s, const py::handle& a, const py::handle& b, double radius, const py::handle& color, int id,
                 bool dynamic) {
  Capsule p;
  p.a = vec3(a, "a");
  p.b = vec3(b, "b");
  p.radius = radius;
  p.color = color_arg(color, "color");
  p.id = id;
  p.dynamic = dynamic;
  s.capsules.push_back(p);
}

void add_box(Scene& s, const py::handle& pose, const py::handle& size, const py::handle& color, int id, bool dynamic) {
  Box p;
  p.pose = pose_arg(pose, "pose");
  p.size = vec3(size, "size");
  p.color = color_arg(color, "color");
  p.id = id;
  p.dynamic = dynamic;
  s.boxes.push_back(p);
}

// Entries of a dict, with unknown keys (typos) rejected by name.
py::object get(const py::dict& d, const char* key, const std::set<std::string>& allowed, const std::string& where,
               py::object fallback = py::none()) {
  for (const auto& kv : d) {
    const std::string k = py::str(kv.first);
    if (!allowed.count(k)) throw py::value_error(where + ": unknown key '" + k + "'");
  }
  return d.contains(key) ? py::reinterpret_borrow<py::object>(d[key]) : fallback;
}

py::dict as_dict(const py::handle& h, const std::string& where) {
  if (!py::isinstance<py::dict>(h)) throw py::type_error(where + " must be a dict");
  return h.cast<py::dict>();
}

Scene scene_from_dict(const py::dict& d) {
  const std::set<std::string> top{"background", "light_direction", "ambient", "spheres", "capsules", "boxes"};
  Scene s;
  if (auto v = get(d, "background", top, "scene"); !v.is_none()) s.background = color_arg(v, "background");
  if (auto v = get(d, "light_direction", top, "scene"); !v.is_none()) s.light_direction = vec3(v, "light_direction");
  if (auto v = get(d, "ambient", top, "scene"); !v.is_none()) s.ambient = py_convert::scalar(v, "ambient");
  const auto list = [&](const char* key) {
    py::object v = get(d, key, top, "scene", py::list());
    if (!py::isinstance<py::sequence>(v) || py::isinstance<py::str>(v))
      throw py::type_error(std::string("scene['") + key + "'] must be a list of dicts");
    return v.cast<py::sequence>();
  };
  int i = 0;
  for (const auto& h : list("spheres")) {
    const std::string w = "scene['spheres'][" + std::to_string(i++) + "]";
    const py::dict e = as_dict(h, w);
    const std::set<std::string> keys{"center", "radius", "color", "id", "dynamic", "velocity"};
    add_sphere(s, get(e, "center", keys, w), py_convert::scalar(get(e, "radius", keys, w, py::float_(0.031)), "radius"),
               get(e, "color", keys, w, py::int_(255)), py_convert::integer(get(e, "id", keys, w, py::int_(0)), w + "['id']"),
               py_convert::boolean(get(e, "dynamic", keys, w, py::bool_(false)), w + "['dynamic']"), get(e, "velocity", keys, w));
  }
  i = 0;
  for (const auto& h : list("capsules")) {
    const std::string w = "scene['capsules'][" + std::to_string(i++) + "]";
    const py::dict e = as_dict(h, w);
    const std::set<std::string> keys{"a", "b", "radius", "color", "id", "dynamic"};
    add_capsule(s, get(e, "a", keys, w), get(e, "b", keys, w), py_convert::scalar(get(e, "radius", keys, w), "radius"),
                get(e, "color", keys, w, py::int_(128)), py_convert::integer(get(e, "id", keys, w, py::int_(0)), w + "['id']"),
                py_convert::boolean(get(e, "dynamic", keys, w, py::bool_(false)), w + "['dynamic']"));
  }
  i = 0;
  for (const auto& h : list("boxes")) {
    const std::string w = "scene['boxes'][" + std::to_string(i++) + "]";
    const py::dict e = as_dict(h, w);
    const std::set<std::string> keys{"pose", "size", "color", "id", "dynamic"};
    add_box(s, get(e, "pose", keys, w), get(e, "size", keys, w), get(e, "color", keys, w, py::int_(128)),
            py_convert::integer(get(e, "id", keys, w, py::int_(0)), w + "['id']"), py_convert::boolean(get(e, "dynamic", keys, w, py::bool_(false)), w + "['dynamic']"));
  }
  return s;
}

Scene scene_arg(const py::handle& h) {
  if (py::isinstance<Scene>(h)) return h.cast<Scene>();
  if (py::isinstance<py::dict>(h)) return scene_from_dict(h.cast<py::dict>());
  throw py::type_error("scene must be an ndacatch.Scene or a dict");
}

// A uint8 image of the camera's size: H x W, or H x W x 3.
py::array_t<std::uint8_t, py::array::c_style> image_arg(const py::handle& h, const Camera& cam) {
  py::array a = py::array::ensure(h);
  if (!a || a.dtype().kind() != 'u' || a.dtype().itemsize() != 1)
    throw py::type_error("image must be a uint8 numpy array");
  if (a.ndim() != 2 && !(a.ndim() == 3 && a.shape(2) == 3))
    throw py::value_error("image must be H x W or H x W x 3");
  if (a.shape(0) != cam.height() || a.shape(1) != cam.width())
    throw py::value_error("image is " + std::to_string(a.shape(0)) + " x " + std::to_string(a.shape(1)) +
                          " (H x W), the camera's is " + std::to_string(cam.height()) + " x " +
                          std::to_string(cam.width()));
  return py::array_t<std::uint8_t, py::array::c_style>::ensure(a);
}

// The Python Renderer: a Renderer and the generator its noise continues from.
struct FrameRenderer {
  Renderer renderer;
  std::mt19937_64 rng;
};

Polarity polarity_arg(const std::string& p) {
  if (p == "bright") return Polarity::Bright;
  if (p == "dark") return Polarity::Dark;
  throw py::value_error("polarity must be 'bright' or 'dark', got '" + p + "'");
}

}  // namespace

void init_vision(py::module_& m) {
  // ------------------------------------------------------------ Camera
  py::class_<Camera>(m, "Camera",
                     "Pinhole camera. Camera frame: x right, y down, z forward (optical axis). Pixel (i, j)\n"
                     "covers [i, i+1) x [j, j+1) in (u, v); its centre is (i + 0.5, j + 0.5). pose is the\n"
                     "camera frame in the world (4 x 4). Camera() is the seed's 1 kHz camera: 256 x 256\n"
                     "gray, 1 m in front of the flight plane y = 0 on the -y side, world +x to the right\n"
                     "of the image, +z up; it sees x in [-0.09, 0.64] and z in [-0.43, 0.29] m at y = 0.")
      .def(py::init([](const py::handle& fx, const py::handle& fy, const py::handle& cx, const py::handle& cy,
                       const py::handle& width, const py::handle& height, const py::handle& pose,
                       const py::handle& color) {
             const Camera d = Camera::high_speed_default();
             const auto num = [](const py::handle& h, const char* n, double dflt) {
               return h.is_none() ? dflt : py_convert::scalar(h, n);
             };
             const auto size = [](const py::handle& h, const char* n, int dflt) {
               if (h.is_none()) return dflt;
               return py_convert::integer(h, n);
             };
             return Camera(num(fx, "fx", d.fx()), num(fy, "fy", d.fy()), num(cx, "cx", d.cx()), num(cy, "cy", d.cy()),
                           size(width, "width", d.width()), size(height, "height", d.height()),
                           pose.is_none() ? d.pose() : pose_arg(pose, "pose"),
                           color.is_none() ? d.color() : py_convert::boolean(color, "color"));
           }),
           py::kw_only(), py::arg("fx") = py::none(), py::arg("fy") = py::none(), py::arg("cx") = py::none(),
           py::arg("cy") = py::none(), py::arg("width") = py::none(), py::arg("height") = py::none(),
           py::arg("pose") = py::none(), py::arg("color") = py::none(),
           "The default high-speed camera, with any of the given keywords replacing its values\n"
           "(fx, fy, cx, cy in px; width, height; pose 4 x 4 camera -> world; color: RGB images).")
      .def_static("high_speed", &Camera::high_speed_default, py::arg("width") = 256, py::arg("height") = 256,
                  "The seed's 1 kHz camera (same as Camera()), at any resolution with the same view.")
      .def_static("camcorder", &Camera::camcorder_default,
                  "A 480 x 360 RGB camera viewing hand, table and flight obliquely from the front right.")
      .def_static(
          "look_at",
          [](const py::handle& eye, const py::handle& target, const py::handle& up, int width, int height, double fov_y,
             bool color) {
            return Camera::look_at(vec3(eye, "eye"), vec3(target, "target"), vec3(up, "up"), width, height, fov_y, color);
          },
          py::arg("eye"), py::arg("target"), py::arg("up") = Eigen::Vector3d::UnitZ(), py::arg("width") = 256,
          py::arg("height") = 256, py::arg("fov_y") = 40.0 * M_PI / 180.0, py::arg("color") = false,
          "A camera at eye looking at target with up up in the image; fov_y: full vertical field\n"
          "of view (rad); square pixels, principal point at the image centre.")
      .def_property_readonly("fx", &Camera::fx)
      .def_property_readonly("fy", &Camera::fy)
      .def_property_readonly("cx", &Camera::cx)
      .def_property_readonly("cy", &Camera::cy)
      .def_property_readonly("width", &Camera::width)
      .def_property_readonly("height", &Camera::height)
      .def_property_readonly("color", &Camera::color, "True for RGB images.")
      .def_property_readonly("channels", &Camera::channels)
      .def_property_readonly("K", &Camera::K, "Intrinsic matrix (3, 3).")
      .def_property_readonly("pose", [](const Camera& c) { return Eigen::Matrix4d(c.pose().matrix()); },
                             "Camera frame in the world (4, 4).")
      .def_property_readonly("position", &Camera::position, "Camera centre in the world (3,).")
      .def(
          "project",
          [](const Camera& c, const py::handle& points) {
            const py::array a = py::array::ensure(points);
            if (a && a.ndim() == 1) {
              const Projection p = c.project(vec3(points, "points"));
              return py::cast(Eigen::Vector2d(p.uv.col(0)));
            }
            const Eigen::MatrixXd P = py_convert::matrix(points, "points", 2, -1, 3);
            return py::cast(Eigen::MatrixX2d(c.project(P.transpose()).uv.transpose()));
          },
          py::arg("points"),
          "Pixel coordinates (N, 2) [u, v] of world points (N, 3) (a single (3,) point gives (2,)).\n"
          "Points not in front of the camera give NaN: see in_front().")
      .def(
          "in_front",
          [](const Camera& c, const py::handle& points) {
            const Eigen::MatrixXd P = py_convert::matrix(points, "points", 2, -1, 3);
            const Projection p = c.project(P.transpose());
            return Eigen::Array<bool, Eigen::Dynamic, 1>(p.in_front);
          },
          py::arg("points"), "Whether each world point (N, 3) is in front of the camera (N,).")
      .def(
          "ray",
          [](const Camera& c, double u, double v) {
            const Ray r = c.ray(u, v);
            return py::make_tuple(r.origin, r.direction);
          },
          py::arg("u"), py::arg("v"), "(origin, unit direction) in the world of the ray through pixel (u, v).")
      .def(
          "sphere_image",
          [](const Camera& c, const py::handle& center, double radius) {
            const SphereImage s = c.sphere_image(vec3(center, "center"), radius);
            py::dict d;
            d["valid"] = s.valid;
            d["center"] = s.center;
            d["center_image"] = s.center_image;
            d["shape"] = s.shape;
            d["area"] = s.area;
            return d;
          },
          py::arg("center"), py::arg("radius"),
          "The analytic image of a sphere: the ellipse (p - center)^T shape (p - center) <= 1 in px,\n"
          "its area, and center_image, the projection of the sphere's centre (they differ off axis).\n"
          "valid is False unless the sphere is entirely in front of the camera.")
      .def("__repr__", [](const Camera& c) {
        const Eigen::Vector3d p = c.position();
        return "Camera(" + std::to_string(c.width()) + "x" + std::to_string(c.height()) +
               (c.color() ? " rgb" : " gray") + ", f=" + std::to_string(c.fx()) + ", at [" + std::to_string(p.x()) +
               ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + "])";
      });

  // ------------------------------------------------------------ Scene
  py::class_<Scene>(m, "Scene",
                    "World-frame primitives for render(): spheres, capsules, boxes. Colours are a gray\n"
                    "level or an RGB triple in [0, 255]. Primitives marked dynamic are re-cast every frame\n"
                    "by a Renderer; the others are cached (table, backdrop, a hand that does not move).")
      .def(py::init([](const py::handle& background, const py::handle& light_direction, double ambient) {
             Scene s;
             s.background = color_arg(background, "background");
             if (!light_direction.is_none()) s.light_direction = vec3(light_direction, "light_direction");
             s.ambient = ambient;
             return s;
           }),
           py::arg("background") = 20, py::arg("light_direction") = py::none(), py::arg("ambient") = 0.5,
           "An empty scene. light_direction: towards the light (world, default (0, -1, 1)/sqrt 2);\n"
           "shade = ambient + (1 - ambient) max(0, n . light_direction).")
      .def_static("from_dict", [](const py::dict& d) { return scene_from_dict(d); }, py::arg("d"),
                  "A scene from {'background', 'light_direction', 'ambient', 'spheres': [{'center',\n"
                  "'radius', 'color', 'id', 'dynamic', 'velocity'}], 'capsules': [{'a', 'b', 'radius', ...}],\n"
                  "'boxes': [{'pose' (4 x 4), 'size' (full extents), ...}]}. Unknown keys raise ValueError.")
      .def("add_sphere", &add_sphere, py::arg("center"), py::arg("radius") = 0.031, py::arg("color") = 255,
           py::arg("id") = 0, py::arg("dynamic") = false, py::arg("velocity") = py::none(),
           "Add a sphere (m); velocity (m/s) is used for exposure blur.")
      .def("add_capsule", &add_capsule, py::arg("a"), py::arg("b"), py::arg("radius"), py::arg("color") = 128,
           py::arg("id") = 0, py::arg("dynamic") = false, "Add a capsule: points within radius of segment a-b.")
      .def("add_box", &add_box, py::arg("pose"), py::arg("size"), py::arg("color") = 128, py::arg("id") = 0,
           py::arg("dynamic") = false, "Add a box: pose (4 x 4) of its centre and axes, size (full extents).")
      .def(
          "move_sphere",
          [](Scene& s, int index, const py::handle& center, const py::handle& velocity) {
            if (index < 0 || index >= static_cast<int>(s.spheres.size()))
              throw py::index_error("index " + std::to_string(index) + " out of range");
            s.spheres[index].center = vec3(center, "center");
            if (!velocity.is_none()) s.spheres[index].velocity = vec3(velocity, "velocity");
          },
          py::arg("index"), py::arg("center"), py::arg("velocity") = py::none(),
          "Move sphere `index` (e.g. the ball, each frame).")
      .def_property(
          "background", [](const Scene& s) { return s.background; },
          [](Scene& s, const py::handle& c) { s.background = color_arg(c, "background"); })
      .def_property(
          "light_direction", [](const Scene& s) { return s.light_direction; },
          [](Scene& s, const py::handle& l) { s.light_direction = vec3(l, "light_direction"); })
      .def_readwrite("ambient", &Scene::ambient)
      .def_property_readonly("n_spheres", [](const Scene& s) { return s.spheres.size(); })
      .def_property_readonly("n_capsules", [](const Scene& s) { return s.capsules.size(); })
      .def_property_readonly("n_boxes", [](const Scene& s) { return s.boxes.size(); })
      .def("__repr__", [](const Scene& s) {
        return "Scene(spheres=" + std::to_string(s.spheres.size()) + ", capsules=" + std::to_string(s.capsules.size()) +
               ", boxes=" + std::to_string(s.boxes.size()) + ")";
      });

  // ------------------------------------------------------------ rendering
  m.def(
      "render",
      [](const Camera& camera, const py::handle& scene, double noise_std, std::uint64_t seed, double exposure,
         int subframes) {
        const Scene s = scene_arg(scene);
        auto buf = render_buffer(camera);
        std::mt19937_64 rng(seed);
        {
          py::gil_scoped_release nogil;
          render(camera, s, buf->data(), buf->size(), options(noise_std, exposure, subframes, &rng));
        }
        return as_array(camera, std::move(buf));
      },
      py::arg("camera"), py::arg("scene"), py::arg("noise_std") = 0.0, py::arg("seed") = 0, py::arg("exposure") = 0.0,
      py::arg("subframes") = 4,
      "Render a Scene (or a dict, see Scene.from_dict) with the camera: uint8 array H x W (gray)\n"
      "or H x W x 3 (RGB). noise_std: Gaussian sensor noise (gray levels) from a generator seeded\n"
      "with seed (same seed, same image). exposure (s): blur moving spheres along their velocity\n"
      "by averaging `subframes` sub-frame renders.");

  py::class_<FrameRenderer>(m, "Renderer",
                            "A renderer for a sequence of frames: caches the static primitives (rendered again\n"
                            "only when they change) and owns a noise generator seeded once.")
      .def(py::init([](const Camera& camera, std::uint64_t seed) {
             return std::make_unique<FrameRenderer>(FrameRenderer{Renderer(camera), std::mt19937_64(seed)});
           }),
           py::arg("camera"), py::arg("seed") = 0, "Renderer for camera; noise drawn from a generator seeded with seed.")
      .def(
          "render",
          [](FrameRenderer& r, const py::handle& scene, double noise_std, double exposure, int subframes) {
            const Scene s = scene_arg(scene);
            auto buf = render_buffer(r.renderer.camera());
            {
              py::gil_scoped_release nogil;
              r.renderer.render(s, buf->data(), buf->size(), options(noise_std, exposure, subframes, &r.rng));
            }
            return as_array(r.renderer.camera(), std::move(buf));
          },
          py::arg("scene"), py::arg("noise_std") = 0.0, py::arg("exposure") = 0.0, py::arg("subframes") = 4,
          "Render the next frame (as ndacatch.render; the noise continues the generator's stream).")
      .def_property_readonly("camera", [](const FrameRenderer& r) { return r.renderer.camera(); })
      .def_property_readonly("static_renders", [](const FrameRenderer& r) { return r.renderer.static_renders(); },
                             "How many times the static layer was rendered.");

  // ------------------------------------------------------------ tracking
  py::class_<BallMeasurement>(m, "BallMeasurement",
                              "One tracker result: found, state ('lost', 'acquired', 'tracking'), reason when\n"
                              "lost ('not_found', 'occluded', 'out_of_view', 'misshapen', 'off_plane'), u, v (image\n"
                              "of the ball's centre, NaN when lost), blob_u, blob_v (raw centroid), confidence in\n"
                              "[0, 1], area and expected_area (px), world ((3,) on the plane, None when lost).")
      .def_readonly("found", &BallMeasurement::found)
      .def_property_readonly("state", [](const BallMeasurement& b) { return to_string(b.state); })
      .def_property_readonly("reason", [](const BallMeasurement& b) { return to_string(b.reason); })
      .def_readonly("u", &BallMeasurement::u)
      .def_readonly("v", &BallMeasurement::v)
      .def_readonly("blob_u", &BallMeasurement::blob_u)
      .def_readonly("blob_v", &BallMeasurement::blob_v)
      .def_readonly("confidence", &BallMeasurement::confidence)
      .def_readonly("area", &BallMeasurement::area)
      .def_readonly("expected_area", &BallMeasurement::expected_area)
      .def_readonly("world", &BallMeasurement::world)
      .def("__repr__", [](const BallMeasurement& b) {
        if (!b.found) return std::string("BallMeasurement(lost: ") + to_string(b.reason) + ")";
        return "BallMeasurement(" + std::string(to_string(b.state)) + ", u=" + std::to_string(b.u) +
               ", v=" + std::to_string(b.v) + ", confidence=" + std::to_string(b.confidence) + ")";
      });

  py::class_<BlobTracker>(m, "BlobTracker",
                          "Ball tracker for one camera: whole-frame acquisition (threshold + contours), then a\n"
                          "window around the constant-velocity prediction (threshold + moments). The blob must\n"
                          "match the ellipse the camera model predicts for a ball of ball_radius centred on the\n"
                          "plane (plane_point, plane_normal; default y = 0); else it is reported lost.")
      .def(py::init([](const Camera& camera, double ball_radius, double threshold, const std::string& polarity,
                       const py::handle& plane_point, const py::handle& plane_normal, double min_area_ratio,
                       double max_area_ratio, double min_confidence, int window_margin, bool correct_bias) {
             BlobTrackerOptions o;
             o.ball_radius = ball_radius;
             o.threshold = threshold;
             o.polarity = polarity_arg(polarity);
             o.plane_point = vec3(plane_point, "plane_point");
             o.plane_normal = vec3(plane_normal, "plane_normal");
             o.min_area_ratio = min_area_ratio;
             o.max_area_ratio = max_area_ratio;
             o.min_confidence = min_confidence;
             o.window_margin = window_margin;
             o.correct_bias = correct_bias;
             return std::make_unique<BlobTracker>(camera, o);
           }),
           py::arg("camera"), py::arg("ball_radius") = 0.031, py::kw_only(), py::arg("threshold") = 80.0,
           py::arg("polarity") = "bright", py::arg("plane_point") = Eigen::Vector3d::Zero(),
           py::arg("plane_normal") = Eigen::Vector3d::UnitY(), py::arg("min_area_ratio") = 0.85,
           py::arg("max_area_ratio") = 1.2, py::arg("min_confidence") = 0.5, py::arg("window_margin") = 6,
           py::arg("correct_bias") = true,
           "threshold: gray level between the background and the ball's darkest shade; polarity\n"
           "'bright' (ball above it) or 'dark'. correct_bias: report the image of the ball's centre\n"
           "rather than the (off-axis, slightly displaced) centroid of its elliptic image.")
      .def(
          "update",
          [](BlobTracker& t, const py::handle& image) {
            const auto a = image_arg(image, t.camera());
            const int channels = a.ndim() == 3 ? 3 : 1;
            py::gil_scoped_release nogil;
            return t.update(a.data(), t.camera().width(), t.camera().height(), channels);
          },
          py::arg("image"), "Measure the ball in the next image (uint8, H x W or H x W x 3): a BallMeasurement.")
      .def("reset", &BlobTracker::reset, "Forget the track: the next update searches the whole frame.")
      .def_property_readonly("state", [](const BlobTracker& t) { return to_string(t.state()); })
      .def_property_readonly("camera", &BlobTracker::camera);

  m.def(
      "triangulate",
      [](const Camera& camera_a, const py::handle& uv_a, const Camera& camera_b, const py::handle& uv_b) {
        return triangulate(camera_a, py_convert::vector(uv_a, "uv_a", 2), camera_b, py_convert::vector(uv_b, "uv_b", 2));
      },
      py::arg("camera_a"), py::arg("uv_a"), py::arg("camera_b"), py::arg("uv_b"),
      "World point (3,) seen at pixel uv_a by camera_a and uv_b by camera_b: the midpoint of the\n"
      "shortest segment between the two rays. ValueError for (nearly) parallel rays, rays meeting\n"
      "behind a camera, or non-finite input.");
}
