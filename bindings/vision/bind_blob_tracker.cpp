#include <pybind11/stl.h>

#include <string>

#include "convert.hpp"
#include "ndacatch/vision/blob_tracker.hpp"
#include "vision/vision_args.hpp"

namespace py = pybind11;
using namespace ndacatch;
using namespace ndacatch::py_vision;

namespace {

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

Polarity polarity_arg(const std::string& p) {
  if (p == "bright") return Polarity::Bright;
  if (p == "dark") return Polarity::Dark;
  throw py::value_error("polarity must be 'bright' or 'dark', got '" + p + "'");
}

}  // namespace

void init_blob_tracker(py::module_& m) {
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
}
