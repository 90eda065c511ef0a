#include "ndacatch/vision/blob_tracker.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace ndacatch {

const char* to_string(TrackState s) {
  switch (s) {
    case TrackState::Lost: return "lost";
    case TrackState::Acquired: return "acquired";
    case TrackState::Tracking: return "tracking";
  }
  return "?";
}

const char* to_string(LostReason r) {
  switch (r) {
    case LostReason::None: return "none";
    case LostReason::NotFound: return "not_found";
    case LostReason::Occluded: return "occluded";
    case LostReason::OutOfView: return "out_of_view";
    case LostReason::Misshapen: return "misshapen";
    case LostReason::OffPlane: return "off_plane";
  }
  return "?";
}

namespace {

// Binary blob statistics in image pixels (camera.hpp's convention).
struct Blob {
  double area = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity();
  bool touches_image = false;   // reaches the image border: partly out of view
  bool touches_window = false;  // reaches the window border inside the image: truncated
};

// Blob statistics of the non-zero pixels of `mask`, whose top-left pixel is
// image pixel `origin`.
Blob blob_of(const cv::Mat& mask, cv::Point origin, cv::Size image) {
  Blob b;
  const cv::Moments m = cv::moments(mask, true);
  b.area = m.m00;
  if (m.m00 <= 0) return b;
  // Pixel (i, j) has its centre at (i + 0.5, j + 0.5).
  b.centroid << m.m10 / m.m00 + 0.5 + origin.x, m.m01 / m.m00 + 0.5 + origin.y;
  // Each pixel is a unit square: its own variance 1/12 adds to the point moments.
  b.cov << m.mu20 / m.m00 + 1.0 / 12, m.mu11 / m.m00, m.mu11 / m.m00, m.mu02 / m.m00 + 1.0 / 12;
  const auto edge = [&](const cv::Mat& line) { return cv::countNonZero(line) > 0; };
  const bool left = edge(mask.col(0)), right = edge(mask.col(mask.cols - 1));
  const bool top = edge(mask.row(0)), bottom = edge(mask.row(mask.rows - 1));
  const bool at_left = origin.x == 0, at_top = origin.y == 0;
  const bool at_right = origin.x + mask.cols == image.width, at_bottom = origin.y + mask.rows == image.height;
  b.touches_image = (left && at_left) || (right && at_right) || (top && at_top) || (bottom && at_bottom);
  b.touches_window = (left && !at_left) || (right && !at_right) || (top && !at_top) || (bottom && !at_bottom);
  return b;
}

// Blob statistics of the pixels of gray(win) on the ball's side of the
// threshold, without a mask: one pass of integer sums (exact), then the same
// moments cv::moments(mask, true) gives.
Blob window_blob(const cv::Mat& gray, const cv::Rect& win, int thresh, bool bright) {
  Blob b;
  std::int64_t n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  bool left = false, right = false, top = false, bottom = false;
  const int w = win.width, h = win.height;
  for (int j = 0; j < h; ++j) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(win.y + j) + win.x;
    // Per row: count, sum of x, sum of x^2 (fits in int32 for any row).
    int c = 0, s1 = 0, s2 = 0;
    if (bright) {
      for (int i = 0; i < w; ++i) {
        const int m = row[i] > thresh;
        c += m, s1 += m * i, s2 += m * i * i;
      }
    } else {
      for (int i = 0; i < w; ++i) {
        const int m = row[i] <= thresh;
        c += m, s1 += m * i, s2 += m * i * i;
      }
    }
    if (c == 0) continue;
    n += c, sx += s1, sxx += s2, sy += static_cast<std::int64_t>(c) * j;
    syy += static_cast<std::int64_t>(c) * j * j, sxy += static_cast<std::int64_t>(s1) * j;
    top = top || j == 0;
    bottom = bottom || j == h - 1;
    const bool l = bright ? row[0] > thresh : row[0] <= thresh;
    const bool r = bright ? row[w - 1] > thresh : row[w - 1] <= thresh;
    left = left || l;
    right = right || r;
  }
  b.area = static_cast<double>(n);
  if (n == 0) return b;
  const double m00 = b.area, xm = sx / m00, ym = sy / m00;
  b.centroid << xm + 0.5 + win.x, ym + 0.5 + win.y;
  const double mu20 = sxx - xm * sx, mu11 = sxy - xm * sy, mu02 = syy - ym * sy;
  b.cov << mu20 / m00 + 1.0 / 12, mu11 / m00, mu11 / m00, mu02 / m00 + 1.0 / 12;
  const bool at_left = win.x == 0, at_top = win.y == 0;
  const bool at_right = win.x + w == gray.cols, at_bottom = win.y + h == gray.rows;
  b.touches_image = (left && at_left) || (right && at_right) || (top && at_top) || (bottom && at_bottom);
  b.touches_window = (left && !at_left) || (right && !at_right) || (top && !at_top) || (bottom && !at_bottom);
  return b;
}

// Both generalised eigenvalues l of (M, E) (det(M - l E) = 0; M, E symmetric
// 2 x 2, E positive definite), in closed form.
Eigen::Vector2d generalized_eigenvalues(const Eigen::Matrix2d& M, const Eigen::Matrix2d& E) {
  const double a = E.determinant(), b = -(M(0, 0) * E(1, 1) + M(1, 1) * E(0, 0) - 2 * M(0, 1) * E(0, 1)),
               c = M.determinant();
  const double disc = std::sqrt(std::max(0.0, b * b - 4 * a * c));
  // The root of larger magnitude without cancellation, the other from the product.
  const double q = -0.5 * (b + (b >= 0 ? disc : -disc));
  const double l1 = q / a, l2 = q != 0 ? c / q : 0.0;
  return Eigen::Vector2d(std::min(l1, l2), std::max(l1, l2));
}

// What the camera model expects under a blob centroid: the ball centred on
// the plane, its image, and the image of its centre.
struct Expected {
  bool ok = false;
  Eigen::Vector2d center_uv;
  Eigen::Vector3d world;
  SphereImage image;
};

}  // namespace

struct BlobTracker::Impl {
  Camera camera;
  BlobTrackerOptions opt;
  TrackState state = TrackState::Lost;
  int history = 0;  // consecutive found frames (capped at 2)
  Eigen::Vector2d last = Eigen::Vector2d::Zero(), prev = Eigen::Vector2d::Zero();
  cv::Mat gray, mask, isolated;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<std::uint8_t> col_extreme;  // per column: brightest (Bright) or darkest (Dark) candidate row pixel

  Impl(const Camera& c, const BlobTrackerOptions& o) : camera(c), opt(o) {}

  int thresh_type() const { return opt.polarity == Polarity::Bright ? cv::THRESH_BINARY : cv::THRESH_BINARY_INV; }

  // rough: one step without the bias correction (enough for a window size).
  Expected expect(const Eigen::Vector2d& centroid, bool rough = false) const {
    Expected e;
    Eigen::Vector2d p = centroid;
    // Fixed point: find the centre image p whose ball (on the plane) has its
    // ellipse centroid at the measured centroid. The offset changes slowly
    // with p, so three steps reach << 0.01 px.
    const bool correct = opt.correct_bias && !rough;
    const int steps = correct ? 3 : 1;
    for (int it = 0; it < steps; ++it) {
      const auto X = intersect_plane(camera.ray(p.x(), p.y()), opt.plane_point, opt.plane_normal);
      if (!X) return e;
      const SphereImage s = camera.sphere_image(*X, opt.ball_radius);
      if (!s.valid) return e;
      e.world = *X;
      e.image = s;
      if (correct) p = centroid - (s.center - s.center_image);
    }
    if (correct) {  // the ball under the final p
      const auto X = intersect_plane(camera.ray(p.x(), p.y()), opt.plane_point, opt.plane_normal);
      if (!X) return e;
      e.image = camera.sphere_image(*X, opt.ball_radius);
      if (!e.image.valid) return e;
      e.world = *X;
    }
    e.center_uv = p;
    e.ok = true;
    return e;
  }

  // Scores a blob against the model; found only when it passes every check.
  BallMeasurement evaluate(const Blob& b) const {
    BallMeasurement m;
    m.area = b.area;
    if (b.area <= 0) return m;
    m.blob_u = b.centroid.x();
    m.blob_v = b.centroid.y();
    if (b.touches_image) {
      m.reason = LostReason::OutOfView;
      return m;
    }
    const Expected e = expect(b.centroid);
    if (!e.ok) {
      m.reason = LostReason::OffPlane;
      return m;
    }
    m.expected_area = e.image.area;
    const double r = b.area / e.image.area;
    // Both generalised eigenvalues of (measured, expected) second moments
    // equal the area ratio for a ball's ellipse at another distance; a cut or
    // merged blob breaks that.
    const Eigen::Vector2d l = generalized_eigenvalues(b.cov, e.image.covariance()) / r;
    const double shape_err = std::max(std::abs(l(0) - 1), std::abs(l(1) - 1));
    const double c_area = std::clamp(1.0 - std::abs(r - 1) / 0.3, 0.0, 1.0);
    const double c_shape = std::clamp(1.0 - shape_err / 0.3, 0.0, 1.0);
    m.confidence = c_area * c_shape;
    if (r < opt.min_area_ratio) {
      m.reason = LostReason::Occluded;
    } else if (r > opt.max_area_ratio || m.confidence < opt.min_confidence || b.touches_window) {
      m.reason = LostReason::Misshapen;
    } else {
      m.found = true;
      m.reason = LostReason::None;
      m.u = e.center_uv.x();
      m.v = e.center_uv.y();
      m.world = e.world;
    }
    return m;
  }

  Eigen::Vector2d predicted() const { return history >= 2 ? Eigen::Vector2d(2 * last - prev) : last; }

  // The window around a predicted position (empty: no ball expected there).
  cv::Rect track_rect(const Eigen::Vector2d& pred) const {
    const Expected e = expect(pred, true);
    if (!e.ok) return {};
    const Eigen::Vector2d h = e.image.half_extent() * 1.3 + Eigen::Vector2d::Constant(opt.window_margin);
    const cv::Rect image_rect(0, 0, camera.width(), camera.height());
    const int x0 = static_cast<int>(std::floor(pred.x() - h.x())), y0 = static_cast<int>(std::floor(pred.y() - h.y()));
    const int x1 = static_cast<int>(std::ceil(pred.x() + h.x())), y1 = static_cast<int>(std::ceil(pred.y() + h.y()));
    const cv::Rect win = cv::Rect(x0, y0, x1 - x0, y1 - y0) & image_rect;
    if (win.width < 3 || win.height < 3) return {};
    return win;
  }

  // The window around the prediction (empty before a first track).
  cv::Rect window_rect() const { return history == 0 ? cv::Rect() : track_rect(predicted()); }
  // Fast path: threshold + moments in a window around the prediction.
  BallMeasurement track_in(const cv::Rect& win) {
    if (win.empty()) return {};
    return evaluate(window_blob(gray, win, static_cast<int>(std::floor(opt.threshold)), opt.polarity == Polarity::Bright));
  }

  // The track's state after a frame's measurement.
  void settle(BallMeasurement& m, bool tracked) {
    if (m.found) {
      m.state = tracked ? TrackState::Tracking : TrackState::Acquired;
      prev = last;
      last = Eigen::Vector2d(m.blob_u, m.blob_v);
      history = std::min(history + 1, 2);
    } else {
      m.state = TrackState::Lost;
      m.u = m.v = NAN;
      m.world.reset();
      history = 0;
    }
    state = m.state;
  }

  // The smallest rectangle holding every pixel on the ball's side of the
  // threshold (empty when there is none), from per-row and per-column
  // extrema (vectorised loops).
  cv::Rect candidates() {
    const int W = gray.cols, H = gray.rows, t = static_cast<int>(std::floor(opt.threshold));
    const bool bright = opt.polarity == Polarity::Bright;
    col_extreme.assign(W, bright ? 0 : 255);
    int ya = -1, yb = -1;
    for (int j = 0; j < H; ++j) {
      const std::uint8_t* row = gray.ptr<std::uint8_t>(j);
      std::uint8_t* col = col_extreme.data();
      bool hit;
      if (bright) {
        std::uint8_t m = 0;
        for (int i = 0; i < W; ++i) m = std::max(m, row[i]);
        hit = m > t;
        if (hit)
          for (int i = 0; i < W; ++i) col[i] = std::max(col[i], row[i]);
      } else {
        std::uint8_t m = 255;
        for (int i = 0; i < W; ++i) m = std::min(m, row[i]);
        hit = m <= t;
        if (hit)
          for (int i = 0; i < W; ++i) col[i] = std::min(col[i], row[i]);
      }
      if (hit) {
        if (ya < 0) ya = j;
        yb = j;
      }
    }
    if (ya < 0) return {};
    int xa = 0, xb = W - 1;
    const auto pass = [&](int i) { return bright ? col_extreme[i] > t : col_extreme[i] <= t; };
    while (!pass(xa)) ++xa;
    while (!pass(xb)) --xb;
    // One pixel of margin so that no contour is cut by the rectangle.
    return cv::Rect(xa - 1, ya - 1, xb - xa + 3, yb - ya + 3) & cv::Rect(0, 0, W, H);
  }

  // Whole frame: threshold + contours, inside the rectangle of candidate
  // pixels; each plausible contour is isolated (filled into its own mask,
  // ANDed with the threshold) and scored.
  BallMeasurement acquire() {
    const cv::Rect roi = candidates();
    if (roi.empty()) return {};
    cv::threshold(gray(roi), mask, opt.threshold, 255, thresh_type());
    contours.clear();
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, roi.tl());
    BallMeasurement best;
    const int max_candidates = 64;  // noise can make many specks: score only the biggest
    if (static_cast<int>(contours.size()) > max_candidates)
      std::partial_sort(contours.begin(), contours.begin() + max_candidates, contours.end(),
                        [](const auto& a, const auto& b) { return a.size() > b.size(); });
    const int n = std::min<int>(static_cast<int>(contours.size()), max_candidates);
    for (int k = 0; k < n; ++k) {
      const auto& c = contours[k];
      const cv::Rect box = cv::boundingRect(c);
      const Expected e = expect(Eigen::Vector2d(box.x + 0.5 * box.width, box.y + 0.5 * box.height));
      if (!e.ok) continue;
      // Cheap rejections: size of the bounding box and circularity 4 pi A / P^2
      // (about 0.8-0.9 for a digitised disc, low for lines and clutter).
      const double box_ratio = box.area() / (e.image.area * 4 / M_PI);
      if (box_ratio < 0.3 || box_ratio > 3.0) {
        if (best.area == 0 && box_ratio < 0.3 && box.area() > 4) best.reason = LostReason::Occluded;
        continue;
      }
      const double perimeter = cv::arcLength(c, true);
      const double circularity = perimeter > 0 ? 4 * M_PI * cv::contourArea(c) / (perimeter * perimeter) : 0;
      if (circularity < 0.5) continue;
      Blob b;
      if (contours.size() == 1) {  // alone: its filled contour holds every candidate pixel of its box
        b = window_blob(gray, box, static_cast<int>(std::floor(opt.threshold)), opt.polarity == Polarity::Bright);
      } else {
        isolated.create(box.size(), CV_8U);
        isolated.setTo(0);
        cv::drawContours(isolated, contours, k, cv::Scalar(255), cv::FILLED, cv::LINE_8, cv::noArray(), 0, -box.tl());
        cv::bitwise_and(isolated, mask(box - roi.tl()), isolated);
        b = blob_of(isolated, box.tl(), gray.size());
      }
      b.touches_window = false;  // the box is the contour's own extent
      const BallMeasurement m = evaluate(b);
      if ((m.found && (!best.found || m.confidence > best.confidence)) ||
          (!best.found && m.area > best.area))
        best = m;
    }
    return best;
  }
};

BlobTracker::BlobTracker(const Camera& camera, const BlobTrackerOptions& o)
    : impl_(std::make_unique<Impl>(camera, o)) {
  static std::once_flag once;
  std::call_once(once, [] { cv::setNumThreads(1); });  // trials run in parallel processes / threads
  if (!std::isfinite(o.ball_radius) || o.ball_radius <= 0)
    throw std::invalid_argument("ball_radius must be finite and > 0");
  if (!std::isfinite(o.threshold) || o.threshold < 0 || o.threshold > 255)
    throw std::invalid_argument("threshold must be in [0, 255]");
  if (!o.plane_point.allFinite()) throw std::invalid_argument("plane_point must be finite");
  if (!o.plane_normal.allFinite() || o.plane_normal.norm() < 1e-12)
    throw std::invalid_argument("plane_normal must be finite and non-zero");
  if (!(o.min_area_ratio > 0 && o.min_area_ratio < 1 && o.max_area_ratio > 1 && std::isfinite(o.max_area_ratio)))
    throw std::invalid_argument("min_area_ratio must be in (0, 1) and max_area_ratio finite and > 1");
  if (!(o.min_confidence >= 0 && o.min_confidence <= 1)) throw std::invalid_argument("min_confidence must be in [0, 1]");
  if (o.window_margin < 0 || o.window_margin > 1000) throw std::invalid_argument("window_margin must be in [0, 1000]");
}

BlobTracker::~BlobTracker() = default;
BlobTracker::BlobTracker(BlobTracker&&) noexcept = default;
BlobTracker& BlobTracker::operator=(BlobTracker&&) noexcept = default;

void BlobTracker::reset() {
  impl_->state = TrackState::Lost;
  impl_->history = 0;
}

TrackState BlobTracker::state() const { return impl_->state; }
const Camera& BlobTracker::camera() const { return impl_->camera; }
const BlobTrackerOptions& BlobTracker::options() const { return impl_->opt; }

namespace {
// An image of the camera's size, not null.
void check_image(const Camera& camera, const std::uint8_t* image, int width, int height) {
  if (!image) throw std::invalid_argument("image must not be null");
  if (width <= 0 || height <= 0) throw std::invalid_argument("image is empty (zero width or height)");
  if (width != camera.width() || height != camera.height())
    throw std::invalid_argument("image is " + std::to_string(width) + " x " + std::to_string(height) +
                                ", the camera's is " + std::to_string(camera.width()) + " x " +
                                std::to_string(camera.height()));
}
}  // namespace

BallMeasurement BlobTracker::update(const std::uint8_t* image, int width, int height, int channels,
                                    std::size_t stride) {
  Impl& s = *impl_;
  check_image(s.camera, image, width, height);
  if (channels != 1 && channels != 3) throw std::invalid_argument("channels must be 1 or 3");
  const std::size_t row = static_cast<std::size_t>(width) * channels;
  if (stride == 0) stride = row;
  if (stride < row) throw std::invalid_argument("stride must be >= width * channels");

  // A header over the caller's pixels (no copy; OpenCV only reads them).
  const cv::Mat in(height, width, channels == 1 ? CV_8UC1 : CV_8UC3, const_cast<std::uint8_t*>(image), stride);
  if (channels == 1)
    s.gray = in;
  else
    cv::cvtColor(in, s.gray, cv::COLOR_RGB2GRAY);

  BallMeasurement m;
  bool tracked = false;
  if (s.history > 0) {
    m = s.track_in(s.window_rect());
    tracked = m.found;
  }
  if (!m.found) {
    const BallMeasurement a = s.acquire();
    // Keep the window's diagnosis (e.g. occluded) when the full search finds nothing better.
    if (a.found || a.area > 0 || m.area == 0) m = a;
  }
  s.settle(m, tracked);
  if (channels == 1) s.gray = cv::Mat();  // drop the header over the caller's pixels
  return m;
}

PixelRect BlobTracker::window() const {
  const cv::Rect r = impl_->window_rect();
  if (r.empty()) return {};
  return {r.x, r.y, r.x + r.width, r.y + r.height};
}

std::optional<BallMeasurement> BlobTracker::update_window(const std::uint8_t* image, int width, int height) {
  Impl& s = *impl_;
  check_image(s.camera, image, width, height);
  const cv::Rect win = s.window_rect();
  if (win.empty()) throw std::invalid_argument("update_window: the tracker has no window (it must search the whole frame)");
  s.gray = cv::Mat(height, width, CV_8UC1, const_cast<std::uint8_t*>(image));
  BallMeasurement m = s.track_in(win);
  s.gray = cv::Mat();
  if (!m.found) return std::nullopt;
  s.settle(m, true);
  return m;
}

}  // namespace ndacatch
