// The ball tracker: finds the ball (a blob brighter, or darker, than its
// surroundings) in each image of one camera and reports the image of its
// centre with a confidence, or LOST.
//
// Acquisition (no track): threshold the whole frame, cv::findContours, and for
// every contour of plausible size and circularity measure it as below; the
// best-scoring one that passes wins. Tracking: threshold a window around the
// position predicted at constant velocity from the last two measurements and
// take the binary cv::moments: area, subpixel centroid, second moments.
//
// The blob is compared with the ellipse the camera model predicts for a ball
// of the given radius whose centre lies on the flight plane (default y = 0)
// under the blob: the area ratio and the second moments (both eigenvalues of
// expected^-1 * measured, scaled by the area ratio, should be 1) give the
// confidence; a blob touching the image border (leaving the view), too small
// (occluded), too large or misshapen (merged with something) is LOST.
//
// Bias: an off-axis sphere's image is an ellipse whose centroid lies farther
// from the principal point than the image of the sphere's centre (by ~0.1 px
// at the default camera's edge). With correct_bias, u, v are the image of
// the centre of the ball on the plane whose ellipse centroid is the measured
// centroid (three fixed-point steps); blob_u, blob_v keep the raw centroid.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

#include "ndacatch/vision/camera.hpp"

namespace ndacatch {

enum class Polarity { Bright, Dark };

// Lost: not found in this image. Acquired: found by a whole-frame search.
// Tracking: found in the window predicted from the previous frames.
enum class TrackState { Lost, Acquired, Tracking };

// Why a measurement is LOST (None when found).
enum class LostReason { None, NotFound, Occluded, OutOfView, Misshapen, OffPlane };

const char* to_string(TrackState s);
const char* to_string(LostReason r);

struct BlobTrackerOptions {
  double ball_radius = 0.031;  // m
  Polarity polarity = Polarity::Bright;
  // Ball pixels are > threshold (Bright) or <= threshold (Dark). It must lie
  // between the background's level and the ball's darkest shaded level; with
  // render.hpp's defaults (background 20, white ball, ambient 0.5, so the
  // ball is >= 127) 80 is in the middle.
  double threshold = 80.0;
  // The plane the ball's centre is assumed to lie on: expected blob size and
  // `world`.
  Eigen::Vector3d plane_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitY();
  // Found only with measured / expected area in [min_area_ratio, max_area_ratio]
  // and confidence >= min_confidence.
  double min_area_ratio = 0.85;
  double max_area_ratio = 1.2;
  double min_confidence = 0.5;
  int window_margin = 6;  // px beyond the predicted ellipse
  bool correct_bias = true;
};

struct BallMeasurement {
  bool found = false;
  TrackState state = TrackState::Lost;
  LostReason reason = LostReason::NotFound;
  double u = NAN, v = NAN;            // image of the ball's centre (px, camera.hpp's convention)
  double blob_u = NAN, blob_v = NAN;  // raw blob centroid (px)
  double confidence = 0.0;            // in [0, 1]
  double area = 0.0;                  // blob area (px), also when lost if a blob was seen
  double expected_area = 0.0;         // area predicted by the camera model (px)
  // The ball's centre on the plane (intersection of the ray through (u, v)
  // with it); empty when lost.
  std::optional<Eigen::Vector3d> world;
};

class BlobTracker {
 public:
  // Throws std::invalid_argument for a non-positive radius, a non-finite or
  // zero plane normal, thresholds outside [0, 255], or inconsistent ratios.
  explicit BlobTracker(const Camera& camera, const BlobTrackerOptions& options = {});
  ~BlobTracker();
  BlobTracker(BlobTracker&&) noexcept;
  BlobTracker& operator=(BlobTracker&&) noexcept;

  // One image: width x height (must equal the camera's), 1 (gray) or 3
  // (RGB, converted to gray) channels, row stride in bytes (0: packed).
  // Throws std::invalid_argument for a null or mismatched image.
  BallMeasurement update(const std::uint8_t* image, int width, int height, int channels = 1, std::size_t stride = 0);

  // The pixels the next update reads first: the window around the predicted
  // position while it tracks; empty when it will search the whole frame.
  PixelRect window() const;
  // update() on a grayscale image of which only window() holds the frame:
  // the same measurement and state when the ball is found in the window;
  // otherwise nothing, the state unchanged (then call update() with the
  // whole frame). Throws as update() does, and for an empty window().
  std::optional<BallMeasurement> update_window(const std::uint8_t* image, int width, int height);

  // Forget the track: the next update searches the whole frame.
  void reset();

  TrackState state() const;
  const Camera& camera() const;
  const BlobTrackerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ndacatch
