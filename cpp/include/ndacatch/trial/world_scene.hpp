// What the cameras see: the world's bodies as render primitives. The ball is
// bright (a white rubber ball under the seed's lighting), the hand, the table
// and the backdrop darker, so a threshold separates the ball.
#pragma once

#include <Eigen/Core>

#include "ndacatch/kinematics/hand_model.hpp"
#include "ndacatch/vision/render.hpp"
#include "ndacatch/sim/world.hpp"

namespace ndacatch {

struct SceneColors {
  double ball = 235, hand = 70, palm = 55, table = 45, backdrop = 25;
};

// The scene with the hand at q and the ball at `ball` (moving at
// `ball_velocity`, for exposure blur). The ball is dynamic; the hand is
// dynamic only when `hand_moving` (the renderer then casts it every frame,
// ~0.1 ms) and otherwise part of the cached static image (one rebuild,
// ~1 ms, when it stops). HandPoseCache decides.
Scene make_scene(const HandModel& hand, const Eigen::VectorXd& q, const Eigen::Vector3d& ball,
                 const Eigen::Vector3d& ball_velocity, const WorldOptions& world, const SceneColors& colors = {},
                 const std::vector<Box>& extra_boxes = {}, bool hand_moving = false);

// The same world without the hand: the ball (still) at `ball`, the table,
// the backdrop and the extra boxes (a calibration target on a thin stick).
Scene world_without_hand(const Eigen::Vector3d& ball, const WorldOptions& world, const SceneColors& colors = {},
                         const std::vector<Box>& extra_boxes = {});

// Holds the hand pose used for rendering until the real one moved by more
// than `tolerance` rad on some joint (1e-3 rad at 0.1 m is 0.1 mm, far below a
// pixel), so a hand holding still does not invalidate the static cache.
// It also tells whether the hand is moving: it moved within the last
// `settle_ticks` ticks. The renderer adds a hand that went static to its
// cached image by casting only the hand (about one moving frame's work), so
// the default settles at once: the hand is cast per frame only on ticks where
// its rendered pose changed.
class HandPoseCache {
 public:
  explicit HandPoseCache(double tolerance = 2e-3, int settle_ticks = 1)
      : tolerance_(tolerance), settle_ticks_(settle_ticks) {}
  const Eigen::VectorXd& update(const Eigen::VectorXd& q);
  bool moving() const { return still_ticks_ < settle_ticks_; }

 private:
  double tolerance_;
  int settle_ticks_;
  int still_ticks_ = 0;
  Eigen::VectorXd q_;
};

}  // namespace ndacatch
