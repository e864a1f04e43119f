// Image realism for rendered frames: sensor noise, exposure gain and its
// frame-to-frame and slow (lighting) variation, and motion blur from an
// exposure averaged over several sub-frame renders. Images are 8-bit BGR;
// noise and gain act on the 0-255 digital numbers (DN) and saturate.
// Every random draw comes from a pg::Rng, so a seed gives the same frames.
#ifndef PG_CAMERAS_IMAGE_EFFECTS_H_
#define PG_CAMERAS_IMAGE_EFFECTS_H_

#include <opencv2/core.hpp>
#include <vector>

#include "src/sim/random.h"

namespace pg {

struct ImageRealism {
  double noise_sigma = 0;       // DN, Gaussian per pixel and channel
  double gain = 1.0;            // mean exposure gain
  double gain_jitter = 0;       // relative standard deviation, frame to frame
  double gain_drift = 0;        // relative amplitude of a slow lighting change
  double drift_period_s = 0.8;  // s, period of that change
  double exposure_s = 0;        // s, shutter open time (0: no motion blur)
  int subframes = 1;            // renders averaged over the exposure
};

// Seed 004's camera with a realistic setting: 3 DN noise, +-5% gain jitter,
// 15% lighting drift, 3 ms exposure in 3 sub-frames.
ImageRealism RealisticCamera();

// The gain for the frame at time t (s): gain * (1 + drift sin(2 pi t / T))
// * (1 + jitter N(0, 1)).
double FrameGain(const ImageRealism& r, double t, Rng& rng);

// bgr *= gain, saturating.
void ApplyGain(cv::Mat& bgr, double gain);

// Adds N(0, sigma^2) DN to every pixel and channel (saturating); the noise
// field is drawn by cv::RNG seeded from `rng`.
void AddSensorNoise(cv::Mat& bgr, double sigma, Rng& rng);

// Pixel-wise mean of equally sized 8-bit images (rounded).
cv::Mat AverageFrames(const std::vector<cv::Mat>& frames);

// Times (s) of the sub-frames of an exposure centred on t_mid: the middle
// of n equal slices of [t_mid - exposure/2, t_mid + exposure/2].
std::vector<double> SubframeTimes(double t_mid, double exposure_s, int n);

}  // namespace pg

#endif  // PG_CAMERAS_IMAGE_EFFECTS_H_
