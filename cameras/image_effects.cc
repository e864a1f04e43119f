#include "cameras/image_effects.h"

#include <cmath>
#include <numbers>

namespace pg {

ImageRealism RealisticCamera() {
  ImageRealism r;
  r.noise_sigma = 3.0;
  r.gain_jitter = 0.05;
  r.gain_drift = 0.15;
  r.exposure_s = 0.003;
  r.subframes = 3;
  return r;
}

double FrameGain(const ImageRealism& r, double t, Rng& rng) {
  const double drift = 1.0 + r.gain_drift * std::sin(2 * std::numbers::pi * t /
                                                     r.drift_period_s);
  return r.gain * drift * (1.0 + r.gain_jitter * rng.Gaussian());
}

void ApplyGain(cv::Mat& bgr, double gain) {
  if (gain != 1.0) bgr.convertTo(bgr, -1, gain, 0.0);
}

void AddSensorNoise(cv::Mat& bgr, double sigma, Rng& rng) {
  if (sigma <= 0) return;
  cv::RNG cv_rng(rng.NextU64());
  cv::Mat noise(bgr.size(), CV_16SC(bgr.channels()));
  cv_rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat out;
  cv::add(bgr, noise, out, cv::noArray(), bgr.depth());
  bgr = out;
}

cv::Mat AverageFrames(const std::vector<cv::Mat>& frames) {
  if (frames.size() == 1) return frames[0].clone();
  cv::Mat sum = cv::Mat::zeros(frames[0].size(), CV_32FC(frames[0].channels()));
  for (const cv::Mat& f : frames)
    cv::add(sum, f, sum, cv::noArray(), sum.type());
  cv::Mat out;
  sum.convertTo(out, frames[0].type(),
                1.0 / static_cast<double>(frames.size()));
  return out;
}

std::vector<double> SubframeTimes(double t_mid, double exposure_s, int n) {
  std::vector<double> t;
  if (n <= 1 || exposure_s <= 0) return {t_mid};
  for (int j = 0; j < n; ++j) {
    t.push_back(t_mid - 0.5 * exposure_s + (j + 0.5) * exposure_s / n);
  }
  return t;
}

}  // namespace pg
