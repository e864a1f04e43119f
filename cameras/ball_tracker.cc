#include "cameras/ball_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace pg {
namespace {

constexpr double kDiscFill = std::numbers::pi / 4;

// prediction uncertainty with a single hit: the ball's speed is unknown
constexpr double kAcquireSigmaPx = 12.0;

}  // namespace

std::vector<BlobCandidate> FindBallCandidates(const cv::Mat& bgr,
                                              const TrackerOptions& o,
                                              cv::Rect roi, int step) {
  std::vector<BlobCandidate> out;
  if (roi.area() == 0) roi = cv::Rect(0, 0, bgr.cols, bgr.rows);
  roi &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (roi.width < 2 || roi.height < 2) return out;
  step = std::max(step, 1);
  cv::Mat src = bgr(roi), small, hsv, mask;
  if (step > 1) {
    // nearest neighbour keeps pixel colours (no blending with background)
    cv::resize(src, small, cv::Size(roi.width / step, roi.height / step), 0, 0,
               cv::INTER_NEAREST);
    src = small;
  }
  cv::cvtColor(src, hsv, cv::COLOR_BGR2HSV);
  cv::inRange(hsv, o.color.lo, o.color.hi, mask);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  const double s2 = static_cast<double>(step) * step;
  for (const auto& contour : contours) {
    const cv::Rect box = cv::boundingRect(contour);
    const cv::Moments mo = cv::moments(mask(box), true);
    if (mo.m00 <= 0) continue;
    BlobCandidate c;
    c.blob.area = mo.m00 * s2;
    if (c.blob.area < o.min_area_px || c.blob.area > o.max_area_px) continue;
    c.fill = mo.m00 / box.area();
    c.elongation = static_cast<double>(std::max(box.width, box.height)) /
                   std::min(box.width, box.height);
    // shape tests only where the blob is large enough to have a shape
    if (std::min(box.width, box.height) >= 5) {
      if (c.fill < o.min_fill || c.fill > o.max_fill) continue;
      if (c.elongation > o.max_elongation) continue;
    }
    c.blob.centroid = {roi.x + step * (box.x + mo.m10 / mo.m00),
                       roi.y + step * (box.y + mo.m01 / mo.m00)};
    c.blob.box = cv::Rect(roi.x + step * box.x, roi.y + step * box.y,
                          step * box.width, step * box.height);
    out.push_back(c);
  }
  return out;
}

std::optional<BlobCandidate> BallTracker::Search(
    const cv::Mat& bgr, cv::Rect roi, const std::optional<cv::Point2d>& near,
    double gate_px, double area) const {
  const bool whole = roi.area() == 0;
  const int step = whole ? o_.coarse_step : 1;
  std::vector<BlobCandidate> found = FindBallCandidates(bgr, o_, roi, step);
  if (step > 1) {
    // refine every coarse hit at full resolution around its box
    std::vector<BlobCandidate> fine;
    for (const BlobCandidate& c : found) {
      const int pad = 3 * step + 2;
      const cv::Rect w(c.blob.box.x - pad, c.blob.box.y - pad,
                       c.blob.box.width + 2 * pad, c.blob.box.height + 2 * pad);
      for (const BlobCandidate& f : FindBallCandidates(bgr, o_, w, 1)) {
        fine.push_back(f);
      }
    }
    found = std::move(fine);
  }
  std::optional<BlobCandidate> best;
  double best_score = std::numeric_limits<double>::infinity();
  for (const BlobCandidate& c : found) {
    double score;
    if (near) {
      score = cv::norm(c.blob.centroid - *near);
      if (score > gate_px) continue;
      if (area > 0 && (c.blob.area > o_.area_ratio_gate * area ||
                       c.blob.area * o_.area_ratio_gate < area)) {
        continue;
      }
    } else {
      score = std::abs(c.fill - kDiscFill) - 1e-6 * c.blob.area;
    }
    if (score < best_score) {
      best_score = score;
      best = c;
    }
  }
  return best;
}

std::optional<cv::Point2d> BallTracker::PredictPixel(double t) const {
  if (hits_.empty()) return std::nullopt;
  const Hit& c = hits_.back();
  if (hits_.size() == 1) return c.c;
  const Hit& b = hits_[hits_.size() - 2];
  if (hits_.size() == 2) {
    return c.c + (c.c - b.c) * ((t - c.t) / (c.t - b.t));
  }
  // lagrange quadratic through the last three hits
  const Hit& a = hits_[hits_.size() - 3];
  const double la = (t - b.t) * (t - c.t) / ((a.t - b.t) * (a.t - c.t));
  const double lb = (t - a.t) * (t - c.t) / ((b.t - a.t) * (b.t - c.t));
  const double lc = (t - a.t) * (t - b.t) / ((c.t - a.t) * (c.t - b.t));
  return a.c * la + b.c * lb + c.c * lc;
}

void BallTracker::SetPrediction(double t, const cv::Point2d& px,
                                double sigma_px) {
  external_t_ = t;
  external_px_ = px;
  external_sigma_ = sigma_px;
}

void BallTracker::Reset() {
  state_ = TrackState::kSearching;
  hits_.clear();
  misses_ = 0;
  last_area_px_ = 0;
  external_t_.reset();
}

TrackResult BallTracker::Track(const cv::Mat& bgr, double t) {
  TrackResult r;
  const cv::Rect image(0, 0, bgr.cols, bgr.rows);
  std::optional<cv::Point2d> pred;
  double sigma = 0;
  if (external_t_ && std::abs(*external_t_ - t) < 1e-9) {
    pred = external_px_;
    sigma = external_sigma_;
  } else if (!hits_.empty()) {
    pred = PredictPixel(t);
    sigma = (hits_.size() == 1 ? kAcquireSigmaPx : o_.sigma_px) +
            misses_ * o_.sigma_growth_px;
  }
  external_t_.reset();

  std::optional<BlobCandidate> hit;
  if (pred && state_ == TrackState::kTracking) {
    // dynamic window around the prediction
    const double move = hits_.empty() ? 0.0 : cv::norm(*pred - hits_.back().c);
    const double half = last_radius_px_ + o_.margin_px + o_.k_sigma * sigma +
                        o_.speed_gain * move;
    const int h = static_cast<int>(std::ceil(half));
    r.searched = cv::Rect(static_cast<int>(std::lround(pred->x)) - h,
                          static_cast<int>(std::lround(pred->y)) - h, 2 * h + 1,
                          2 * h + 1) &
                 image;
    r.windowed = true;
    const double gate = o_.gate_sigmas * sigma + last_radius_px_;
    if (r.searched.area() > 0)
      hit = Search(bgr, r.searched, pred, gate, last_area_px_);
  } else {
    // whole frame: acquisition or re-acquisition
    r.searched = image;
    hit = Search(bgr, cv::Rect(), std::nullopt, 0, 0);
  }
  r.predicted = pred.value_or(cv::Point2d(NAN, NAN));
  r.predicted_sigma = pred ? sigma : NAN;

  if (hit) {
    r.found = true;
    r.blob = hit->blob;
    hits_.push_back({t, hit->blob.centroid});
    while (hits_.size() > 3) hits_.pop_front();
    misses_ = 0;
    last_radius_px_ = std::sqrt(hit->blob.area / std::numbers::pi);
    last_area_px_ = hit->blob.area;
    state_ = TrackState::kTracking;
  } else if (state_ == TrackState::kTracking) {
    if (++misses_ > o_.max_misses) {
      state_ = TrackState::kLost;
      hits_.clear();
      last_area_px_ = 0;
      misses_ = 0;
    }
  }
  last_t_ = t;
  r.state = state_;
  return r;
}

}  // namespace pg
