#include <pybind11/stl.h>

#include <string>

#include "convert.hpp"
#include "ndacatch/vision/camera.hpp"
#include "vision/vision_args.hpp"

namespace py = pybind11;
using namespace ndacatch;
using namespace ndacatch::py_vision;

void init_camera(py::module_& m) {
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
}
