// The trial's cameras: each renders through its true camera (nominal +
// calibration error) and tracks, estimates on the plane and triangulates
// with the nominal one, as a real rig does.
#pragma once

#include <cstdint>
#include <vector>

#include "ndacatch/trial/scenario.hpp"
#include "ndacatch/vision/blob_tracker.hpp"
#include "ndacatch/vision/calibration_error.hpp"
#include "ndacatch/vision/camera.hpp"
#include "ndacatch/vision/render.hpp"

namespace ndacatch {

// One camera of the trial: its renderer (through the true camera), tracker
// (with the nominal one), image and latest measurement.
struct Eye {
  // `off_plane`: the ball may fly well off y = 0 (predictive mode), where its
  // image is up to ~20 % larger or smaller than the plane model expects.
  Eye(const Camera& c, const CalibrationError& error, double ball_radius, bool off_plane);
  Camera camera;  // nominal: what the tracker, the plane estimate and triangulation use
  Camera truth;   // nominal + calibration error: what images the world
  double k1;      // the true lens's residual radial distortion
  Renderer renderer;
  BlobTracker tracker;
  std::vector<std::uint8_t> image;
  bool image_whole = true;  // `image` is the whole frame (not only the tracker's window or rows)
  BallMeasurement m;
};

// The measurement as the true lens's distortion moves it: the image point
// shifts as the ball's centre would, and the plane estimate follows through
// the nominal camera (the tracker's plane, y = 0).
BallMeasurement distorted(const Eye& e, BallMeasurement m);

// The seed's camera; the predictive modes add the second of a stereo pair.
std::vector<Eye> make_eyes(const Scenario& sc);

}  // namespace ndacatch
