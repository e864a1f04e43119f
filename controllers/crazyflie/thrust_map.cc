#include "controllers/crazyflie/thrust_map.h"

#include <algorithm>
#include <cmath>

#include "controllers/crazyflie/params.h"

namespace pg::cf {

double PwmToThrust(double pwm) {
  const double p = std::clamp(pwm, 0.0, kPwmMax);
  if (p <= 0.0) return 0.0;
  return kThrustA * p * p + kThrustB * p + kThrustC;
}

double ThrustToPwm(double thrust_n) {
  if (thrust_n <= 0.0) return 0.0;
  // a p^2 + b p + (c - F) = 0, positive root
  const double disc =
      kThrustB * kThrustB - 4.0 * kThrustA * (kThrustC - thrust_n);
  const double p =
      (-kThrustB + std::sqrt(std::max(disc, 0.0))) / (2.0 * kThrustA);
  return std::clamp(p, 0.0, kPwmMax);
}

double PwmToOmega(double pwm) {
  const double p = std::clamp(pwm, 0.0, kPwmMax);
  if (p <= 0.0) return 0.0;
  return kOmegaD * p + kOmegaE;
}

double MaxMotorThrust() { return PwmToThrust(kPwmMax); }

double HoverPwm(double mass_kg, double gravity) {
  return ThrustToPwm(mass_kg * gravity / 4.0);
}

}  // namespace pg::cf
