#include "ndacatch/trial/world_scene.hpp"

namespace ndacatch {

namespace {

// The table, the backdrop, the extra boxes and, last, the ball.
void add_world(Scene& s, const Eigen::Vector3d& ball, const Eigen::Vector3d& ball_velocity, const WorldOptions& world,
               const SceneColors& colors, const std::vector<Box>& extra_boxes) {
  const TableParams& t = world.table;
  Box table;
  table.pose = Eigen::Isometry3d(Eigen::Translation3d((t.x_min + t.x_max) / 2, 0.0, t.top_z - 0.02));
  table.size = Eigen::Vector3d(t.x_max - t.x_min, 2 * t.y_half, 0.04);
  table.color = Eigen::Vector3d::Constant(colors.table);
  table.id = 2;
  s.boxes.push_back(table);
  Box wall;
  wall.pose = Eigen::Isometry3d(Eigen::Translation3d(0.4, t.backdrop_y + 0.01, 0.0));
  wall.size = Eigen::Vector3d(2.0, 0.02, 1.2);
  wall.color = Eigen::Vector3d::Constant(colors.backdrop);
  wall.id = 3;
  s.boxes.push_back(wall);
  s.boxes.insert(s.boxes.end(), extra_boxes.begin(), extra_boxes.end());
  Sphere b;
  b.center = ball;
  b.radius = world.ball.radius;
  b.color = Eigen::Vector3d::Constant(colors.ball);
  b.velocity = ball_velocity;
  b.dynamic = true;
  b.id = 1;
  s.spheres.push_back(b);
}

}  // namespace

Scene make_scene(const HandModel& hand, const Eigen::VectorXd& q, const Eigen::Vector3d& ball,
                 const Eigen::Vector3d& ball_velocity, const WorldOptions& world, const SceneColors& colors,
                 const std::vector<Box>& extra_boxes, bool hand_moving) {
  Scene s;
  s.background = Eigen::Vector3d::Constant(colors.backdrop);
  const auto T = hand.link_poses(q);
  const auto& links = hand.links();
  std::size_t n = 0;  // one allocation per list
  for (const auto& l : links) n += l.collisions.size();
  s.spheres.reserve(n + 1);
  s.capsules.reserve(n);
  s.boxes.reserve(n + 2 + extra_boxes.size());
  int id = 10;
  for (std::size_t l = 0; l < links.size(); ++l) {
    const double gray = links[l].finger < 0 ? colors.palm : colors.hand;
    const bool moves = hand_moving && (links[l].finger >= 0 || hand.n_arm_joints() > 0);  // the palm moves on an arm
    const auto tagged = [&](auto primitive) {  // what every primitive of this link shares
      primitive.color = Eigen::Vector3d::Constant(gray);
      primitive.id = id++;
      primitive.dynamic = moves;
      return primitive;
    };
    for (const auto& p : links[l].collisions) {
      const Eigen::Isometry3d P = T[l] * p.origin;
      switch (p.kind) {
        case Primitive::Kind::Sphere: {
          Sphere sp;
          sp.center = P.translation();
          sp.radius = p.radius;
          s.spheres.push_back(tagged(sp));
          break;
        }
        case Primitive::Kind::Cylinder: {
          Capsule c;  // a capsule covers the cylinder; its caps hide inside the joints
          const Eigen::Vector3d half = P.linear().col(2) * (p.length / 2);
          c.a = P.translation() - half;
          c.b = P.translation() + half;
          c.radius = p.radius;
          s.capsules.push_back(tagged(c));
          break;
        }
        case Primitive::Kind::Box: {
          Box b;
          b.pose = P;
          b.size = p.size;
          s.boxes.push_back(tagged(b));
          break;
        }
      }
    }
  }
  add_world(s, ball, ball_velocity, world, colors, extra_boxes);
  return s;
}

const Eigen::VectorXd& HandPoseCache::update(const Eigen::VectorXd& q) {
  if (q_.size() != q.size() || (q - q_).cwiseAbs().maxCoeff() > tolerance_) {
    q_ = q;
    still_ticks_ = 0;
  } else if (still_ticks_ < settle_ticks_) {
    ++still_ticks_;
  }
  return q_;
}

Scene world_without_hand(const Eigen::Vector3d& ball, const WorldOptions& world, const SceneColors& colors,
                         const std::vector<Box>& extra_boxes) {
  Scene s;
  s.background = Eigen::Vector3d::Constant(colors.backdrop);
  add_world(s, ball, Eigen::Vector3d::Zero(), world, colors, extra_boxes);
  return s;
}

}  // namespace ndacatch
