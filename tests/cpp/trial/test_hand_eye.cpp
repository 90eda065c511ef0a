// The hand-eye calibration of the stereo pair (hand_eye.hpp): it finds the
// rig's bias, and a trial's triangulated points, corrected by it, are unbiased
// against the true ball (the simulator's, which the calibration never reads).
#include <gtest/gtest.h>

#include <cmath>

#include "ndacatch/trial/hand_eye.hpp"
#include "ndacatch/trial/trial.hpp"

#include "fixtures.hpp"

using namespace ndacatch;
using ndacatch::test::nda;
using ndacatch::test::predictive;
using ndacatch::test::predictive_plan;

namespace {

Scenario with_hand_eye(Scenario s, bool on) {
  s.camera.hand_eye = on;
  return s;
}

// The mean triangulated-minus-true position over a trial's measured frames
// before the closing (where the ball flies near the catching point).
Eigen::Vector3d mean_error(const TrialResult& r) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (Eigen::Index i = 0; i < r.log.t.size(); ++i) {
    if (!(r.log.t(i) < r.t_close) || std::isnan(r.log.ball_measured(i, 0))) continue;
    if (r.log.ball_true(i, 0) > 0.25) continue;  // the last 0.18 m of the flight
    sum += (r.log.ball_measured.row(i) - r.log.ball_true.row(i)).transpose();
    ++n;
  }
  EXPECT_GT(n, 20);
  return sum / n;
}

}  // namespace

TEST(HandEye, TheDefaultRigsBiasIsMeasuredAndRemovedAtItsPoints) {
  const HandEyeCorrection c = calibrate_hand_eye(predictive());
  EXPECT_GE(c.points, 12);
  EXPECT_GT(c.rms_before, 2e-3);        // the drawn calibration error: millimetres near the catch
  EXPECT_LT(c.rms_after, 0.5e-3);       // an affine map takes nearly all of it
  EXPECT_GT(c.b.norm(), 2e-3);
  EXPECT_LT((c.A - Eigen::Matrix3d::Identity()).norm(), 0.05);  // a small correction, not a remap
}

TEST(HandEye, APerfectRigNeedsAlmostNoCorrection) {
  Scenario s = predictive();
  s.camera.calibration = CalibrationSpread{};
  const HandEyeCorrection c = calibrate_hand_eye(s);
  EXPECT_LT(c.rms_before, 0.5e-3);  // the tracker's own error on sharp frames
  EXPECT_LT(c.b.norm(), 0.5e-3);
  EXPECT_LT((c.A - Eigen::Matrix3d::Identity()).norm(), 0.01);
}

TEST(HandEye, PaperModeHasNoStereoPairToCorrect) {
  Scenario s = predictive();
  s.mode = Mode::Paper;
  const HandEyeCorrection c = calibrate_hand_eye(s);
  EXPECT_EQ(c.points, 0);
  EXPECT_EQ(c.A, Eigen::Matrix3d::Identity());
  EXPECT_EQ(c.b, Eigen::Vector3d::Zero());
}

TEST(HandEye, ARigThatCannotSeeThePointsIsAClearError) {
  Scenario s = predictive();
  s.camera.stereo_target = s.camera.stereo_eye + Eigen::Vector3d(0.0, -1.0, 0.0);  // looking away
  try {
    calibrate_hand_eye(s);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("hand-eye calibration: both cameras saw 0"), std::string::npos) << e.what();
  }
}

TEST(HandEye, ATrialsTriangulatedPointsAreUnbiasedOnceCorrected) {
  for (std::uint64_t seed : {3u, 11u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Eigen::Vector3d raw = mean_error(run_trial(with_hand_eye(predictive(), false), nda(), predictive_plan(), seed));
    const Eigen::Vector3d fixed = mean_error(run_trial(with_hand_eye(predictive(), true), nda(), predictive_plan(), seed));
    EXPECT_GT(raw.norm(), 2e-3) << raw.transpose();
    EXPECT_LT(fixed.norm(), 1e-3) << fixed.transpose();
  }
}

TEST(HandEye, IsComputedOncePerRig) {
  const HandEyeCorrection& a = hand_eye_correction(predictive());
  EXPECT_EQ(&a, &hand_eye_correction(predictive()));
  Scenario other = predictive();
  other.camera.calibration_seed += 1;  // another rig
  EXPECT_NE(&a, &hand_eye_correction(other));
}
