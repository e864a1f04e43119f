// Colour tracker for the orange ball with seed 004's dynamic windowing:
// a whole-frame search until the ball is found, then a search only in a
// window around the position predicted for the next frame, sized from the
// predicted uncertainty and the ball's image speed. A miss widens the
// window; after `max_misses` misses in a row the track is declared lost and
// the next frame is searched whole again (re-acquisition).
//
// Candidates are colour blobs (HSV threshold) that look like a ball: area
// within bounds, bounding box fill near pi/4 (a disc; a box of the same
// colour fills ~1), limited elongation (motion blur stretches the disc).
// Among candidates the one nearest the prediction wins, else the most
// disc-like. The centroid is the mask's first moment.
//
// Pixels: OpenCV pixel-centre coordinates (u right, v down). Times: the
// frame's timestamp in seconds (simulated time), strictly increasing.
#ifndef PG_CAMERAS_BALL_TRACKER_H_
#define PG_CAMERAS_BALL_TRACKER_H_

#include <deque>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "cameras/color_blob.h"

namespace pg {

struct TrackerOptions {
  HsvRange color = OrangeBall();
  double min_area_px = 6;     // px^2, mask pixels of one blob
  double max_area_px = 4000;  // px^2
  double min_fill = 0.5;      // blob area / bounding-box area
  double max_fill = 0.93;
  double max_elongation = 3.5;  // longer / shorter bounding-box side
  // whole-frame search on every coarse_step-th pixel (1: full resolution),
  // then a full-resolution window around the coarse hit
  int coarse_step = 2;
  // window half-size: ball radius + margin + k_sigma * sigma + speed term
  double margin_px = 6;
  double k_sigma = 4;
  double sigma_px = 1.0;         // prediction uncertainty after a hit, px
  double sigma_growth_px = 4.0;  // added per missed frame, px
  double speed_gain = 0.5;       // half-window grows by this x predicted step
  int max_misses = 4;            // misses in a row before the track is lost
  // a candidate farther than this many sigmas from the prediction is not
  // taken while tracking (keeps the window off a distractor)
  double gate_sigmas = 8;
  // while tracking, a blob whose area differs from the last hit's by more
  // than this factor is not the ball alone (merged with a distractor, or a
  // fragment): a miss rather than a biased centroid
  double area_ratio_gate = 1.8;
};

enum class TrackState { kSearching, kTracking, kLost };

struct TrackResult {
  bool found = false;
  Blob blob;              // full-image coordinates
  cv::Rect searched;      // the part of the image that was searched
  bool windowed = false;  // searched a window (not the whole frame)
  TrackState state = TrackState::kSearching;  // after this frame
  cv::Point2d predicted{NAN, NAN};  // px, where the window was centred
  double predicted_sigma = NAN;     // px
};

// One colour blob candidate, for callers that search themselves.
struct BlobCandidate {
  Blob blob;
  double fill = 0;        // area / bounding-box area
  double elongation = 1;  // longer / shorter side
};

// Ball-like blobs in `roi` of `bgr` (full-image coordinates). `step` > 1
// thresholds every step-th pixel (areas and boxes then in full-image px).
std::vector<BlobCandidate> FindBallCandidates(const cv::Mat& bgr,
                                              const TrackerOptions& o,
                                              cv::Rect roi, int step = 1);

class BallTracker {
 public:
  explicit BallTracker(TrackerOptions options = {}) : o_(options) {}

  // Processes one frame taken at time t (s).
  TrackResult Track(const cv::Mat& bgr, double t);

  // Optional external prediction for the frame at time t (e.g. the flight
  // model projected into this camera); used for the next Track() instead
  // of the tracker's own image-plane extrapolation.
  void SetPrediction(double t, const cv::Point2d& px, double sigma_px);

  // Forgets the track: the next frame is searched whole.
  void Reset();

  TrackState state() const { return state_; }
  const TrackerOptions& options() const { return o_; }

  // The image-plane prediction for time t from the last hits (constant
  // acceleration through the last three, constant velocity through two);
  // nullopt before the first hit.
  std::optional<cv::Point2d> PredictPixel(double t) const;

 private:
  struct Hit {
    double t;
    cv::Point2d c;
  };
  std::optional<BlobCandidate> Search(const cv::Mat& bgr, cv::Rect roi,
                                      const std::optional<cv::Point2d>& near,
                                      double gate_px, double area) const;

  TrackerOptions o_;
  TrackState state_ = TrackState::kSearching;
  std::deque<Hit> hits_;  // the last three hits of the current track
  int misses_ = 0;
  double last_radius_px_ = 4;
  double last_area_px_ = 0;  // of the last hit, 0 before one
  double last_t_ = NAN;
  std::optional<double> external_t_;
  cv::Point2d external_px_;
  double external_sigma_ = 0;
};

}  // namespace pg

#endif  // PG_CAMERAS_BALL_TRACKER_H_
