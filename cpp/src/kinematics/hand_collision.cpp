#include "ndacatch/kinematics/hand_collision.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ndacatch {
namespace {

// A primitive placed in the world: a capsule (segment a-b, radius; a == b for
// a sphere) or a box.
struct Placed {
  bool box = false;
  Eigen::Vector3d a, b;
  double radius = 0;
  Eigen::Isometry3d pose;
  Eigen::Vector3d size;
  int link = 0;
};

Placed place(const Primitive& p, const Eigen::Isometry3d& link_pose, int link) {
  Placed w;
  w.link = link;
  const Eigen::Isometry3d T = link_pose * p.origin;
  switch (p.kind) {
    case Primitive::Kind::Sphere:
      w.a = w.b = T.translation();
      w.radius = p.radius;
      break;
    case Primitive::Kind::Cylinder: {
      const Eigen::Vector3d half = T.linear().col(2) * (p.length / 2);
      w.a = T.translation() - half;
      w.b = T.translation() + half;
      w.radius = p.radius;
      break;
    }
    case Primitive::Kind::Box:
      w.box = true;
      w.pose = T;
      w.size = p.size;
      break;
  }
  return w;
}

// Signed distance of a point in the box's own frame to the box.
double local_box_distance(const Eigen::Vector3d& local, const Eigen::Vector3d& size) {
  const Eigen::Vector3d d = local.cwiseAbs() - size / 2;
  const double outside = d.cwiseMax(0.0).norm();
  const double inside = std::min(d.maxCoeff(), 0.0);
  return outside + inside;
}

// Gap between a capsule and a box: the distance to a convex set is convex
// along the segment, so a ternary search finds its minimum.
double capsule_box(const Placed& c, const Placed& box) {
  const Eigen::Isometry3d to_box = box.pose.inverse();
  auto f = [&](double t) { return local_box_distance(to_box * (c.a + t * (c.b - c.a)), box.size); };
  double lo = 0, hi = 1;
  for (int i = 0; i < 40 && (c.b - c.a).norm() > 0; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) < f(m2))
      hi = m2;
    else
      lo = m1;
  }
  return std::min({f(0), f(1), f((lo + hi) / 2)}) - c.radius;
}

double gap(const Placed& x, const Placed& y) {
  if (x.box && y.box) return INFINITY;  // boxes belong to the palm only
  if (x.box) return capsule_box(y, x);
  if (y.box) return capsule_box(x, y);
  return segment_segment_distance(x.a, x.b, y.a, y.b) - x.radius - y.radius;
}

}  // namespace

double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Closest points of two segments (Ericson, Real-Time Collision Detection, 5.1.9).
double segment_segment_distance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s, t;
  if (a <= 1e-300 && e <= 1e-300) return r.norm();
  if (a <= 1e-300) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-300) {
      t = 0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-300 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

double point_box_distance(const Eigen::Vector3d& p, const Eigen::Isometry3d& box, const Eigen::Vector3d& size) {
  return local_box_distance(box.inverse() * p, size);
}

namespace {

// The point of a primitive (placed by T) nearest to p: the solid's, so p
// itself when inside.
Eigen::Vector3d closest_point(const Primitive& prim, const Eigen::Isometry3d& T, const Eigen::Vector3d& p) {
  const Eigen::Isometry3d X = T * prim.origin;
  const Eigen::Vector3d local = X.inverse() * p;
  Eigen::Vector3d c = local;
  switch (prim.kind) {
    case Primitive::Kind::Sphere: {
      const double n = local.norm();
      c = n > prim.radius ? Eigen::Vector3d(local * (prim.radius / n)) : local;
      break;
    }
    case Primitive::Kind::Cylinder: {  // axis along local z
      const Eigen::Vector2d radial = local.head<2>();
      const double n = radial.norm();
      c.head<2>() = n > prim.radius ? Eigen::Vector2d(radial * (prim.radius / n)) : radial;
      c.z() = std::clamp(local.z(), -prim.length / 2, prim.length / 2);
      break;
    }
    case Primitive::Kind::Box:
      c = local.cwiseMax(-prim.size / 2).cwiseMin(prim.size / 2);
      break;
  }
  return X * c;
}

}  // namespace

Eigen::Vector3d closest_point_on_link(const HandModel& hand, const std::vector<Eigen::Isometry3d>& T, int link,
                                      const Eigen::Vector3d& p) {
  if (link < 0 || link >= static_cast<int>(hand.links().size()) || T.size() != hand.links().size())
    throw std::invalid_argument("closest_point_on_link: link " + std::to_string(link) + " or the link poses (" +
                                std::to_string(T.size()) + ") do not match the hand's " +
                                std::to_string(hand.links().size()) + " links");
  Eigen::Vector3d best = Eigen::Vector3d::Constant(NAN);
  double best_d = INFINITY;
  for (const Primitive& prim : hand.links()[link].collisions) {
    const Eigen::Vector3d c = closest_point(prim, T[link], p);
    const double d = (c - p).norm();
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

Clearance hand_clearance(const HandModel& hand, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Vector3d& ball_center, double ball_radius,
                         const std::vector<int>& touching) {
  const auto T = hand.link_poses(q);
  const auto& links = hand.links();
  std::vector<std::vector<Placed>> by_finger(hand.n_fingers());
  std::vector<Placed> palm;
  for (int l = 0; l < static_cast<int>(links.size()); ++l)
    for (const auto& p : links[l].collisions) {
      Placed w = place(p, T[l], l);
      (links[l].finger < 0 ? palm : by_finger[links[l].finger]).push_back(w);
    }
  Clearance c;
  auto consider = [&](double d, const std::string& a, const std::string& b) {
    if (d < c.distance) {
      c.distance = d;
      c.pair = a + " / " + b;
    }
  };
  Placed ball;
  ball.a = ball.b = ball_center;
  ball.radius = ball_radius;
  for (const auto& w : palm) consider(gap(ball, w), "ball", links[w.link].name);
  for (int f = 0; f < hand.n_fingers(); ++f) {
    const bool touches = std::find(touching.begin(), touching.end(), f) != touching.end();
    const int tip = hand.fingers()[f].tip_link;
    const int first = hand.fingers()[f].joints.empty() ? -1 : hand.joints()[hand.fingers()[f].joints[0]].link;
    for (const auto& w : by_finger[f]) {
      if (!(touches && w.link == tip)) consider(gap(ball, w), "ball", links[w.link].name);
      if (w.link != first)
        for (const auto& p : palm) consider(gap(w, p), links[w.link].name, links[p.link].name);
      for (int g = f + 1; g < hand.n_fingers(); ++g)
        for (const auto& v : by_finger[g]) consider(gap(w, v), links[w.link].name, links[v.link].name);
    }
  }
  return c;
}

}  // namespace ndacatch
