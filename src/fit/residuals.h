// Ceres residual functors, one residual block per measurement. Every
// residual is (model - measurement) / sigma, sigma the standard deviation
// of that measurement's noise [units of the measurement], so that
// ceres::Covariance (estimate.h) gives parameter uncertainties directly.
// Each functor has a static Create() returning the autodiff cost function.
#ifndef PG_FIT_RESIDUALS_H_
#define PG_FIT_RESIDUALS_H_

#include <ceres/ceres.h>

#include <memory>
#include <vector>

#include "src/fit/models.h"

namespace pg::fit {

// A piecewise-constant input: u(t) = u0 for t < times[0], then levels[j]
// from times[j] on (times ascending, seconds).
struct StepInput {
  double u0 = 0.0;
  std::vector<double> times;
  std::vector<double> levels;
  // level just before step j (u0 for j = 0)
  double Before(size_t j) const { return j == 0 ? u0 : levels[j - 1]; }
};

// y = k x: parameter block {k}.
struct ProportionalResidual {
  ProportionalResidual(double x, double y, double sigma)
      : x_(x), y_(y), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* k, T* r) const {
    r[0] = (k[0] * T(x_) - T(y_)) / T(sigma_);
    return true;
  }
  static ceres::CostFunction* Create(double x, double y, double sigma) {
    return new ceres::AutoDiffCostFunction<ProportionalResidual, 1, 1>(
        new ProportionalResidual(x, y, sigma));
  }

 private:
  double x_, y_, sigma_;
};

// y = p0 + p1 x: parameter block {p0, p1}.
struct AffineResidual {
  AffineResidual(double x, double y, double sigma)
      : x_(x), y_(y), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* p, T* r) const {
    r[0] = (p[0] + p[1] * T(x_) - T(y_)) / T(sigma_);
    return true;
  }
  static ceres::CostFunction* Create(double x, double y, double sigma) {
    return new ceres::AutoDiffCostFunction<AffineResidual, 1, 2>(
        new AffineResidual(x, y, sigma));
  }

 private:
  double x_, y_, sigma_;
};

// y = a x^2 + b x + c: parameter block {a, b, c}.
struct QuadraticResidual {
  QuadraticResidual(double x, double y, double sigma)
      : x_(x), y_(y), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* p, T* r) const {
    const T x(x_);
    r[0] = ((p[0] * x + p[1]) * x + p[2] - T(y_)) / T(sigma_);
    return true;
  }
  static ceres::CostFunction* Create(double x, double y, double sigma) {
    return new ceres::AutoDiffCostFunction<QuadraticResidual, 1, 3>(
        new QuadraticResidual(x, y, sigma));
  }

 private:
  double x_, y_, sigma_;
};

// Response at time t of a first-order model K / (tau s + 1) with delay d to
// a piecewise-constant input that was at u0 since long before (superposition
// of step responses). Blocks {K, tau} and {d}.
struct FirstOrderStepResidual {
  FirstOrderStepResidual(std::shared_ptr<const StepInput> u, double t, double y,
                         double sigma)
      : u_(std::move(u)), t_(t), y_(y), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* p, const T* d, T* r) const {
    T y = p[0] * T(u_->u0);
    for (size_t j = 0; j < u_->times.size(); ++j) {
      const double du = u_->levels[j] - u_->Before(j);
      y += p[0] * T(du) * FirstOrderUnitStep(T(t_ - u_->times[j]) - d[0], p[1]);
    }
    r[0] = (y - T(y_)) / T(sigma_);
    return true;
  }
  static ceres::CostFunction* Create(std::shared_ptr<const StepInput> u,
                                     double t, double y, double sigma) {
    return new ceres::AutoDiffCostFunction<FirstOrderStepResidual, 1, 2, 1>(
        new FirstOrderStepResidual(std::move(u), t, y, sigma));
  }

 private:
  std::shared_ptr<const StepInput> u_;
  double t_, y_, sigma_;
};

// As FirstOrderStepResidual for K wn^2 / (s^2 + 2 zeta wn s + wn^2) with
// delay d. Blocks {K, wn, zeta} and {d}.
struct SecondOrderStepResidual {
  SecondOrderStepResidual(std::shared_ptr<const StepInput> u, double t,
                          double y, double sigma)
      : u_(std::move(u)), t_(t), y_(y), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* p, const T* d, T* r) const {
    T y = p[0] * T(u_->u0);
    for (size_t j = 0; j < u_->times.size(); ++j) {
      const double du = u_->levels[j] - u_->Before(j);
      y += p[0] * T(du) *
           SecondOrderUnitStep(T(t_ - u_->times[j]) - d[0], p[1], p[2]);
    }
    r[0] = (y - T(y_)) / T(sigma_);
    return true;
  }
  static ceres::CostFunction* Create(std::shared_ptr<const StepInput> u,
                                     double t, double y, double sigma) {
    return new ceres::AutoDiffCostFunction<SecondOrderStepResidual, 1, 3, 1>(
        new SecondOrderStepResidual(std::move(u), t, y, sigma));
  }

 private:
  std::shared_ptr<const StepInput> u_;
  double t_, y_, sigma_;
};

// A static quadratic map f(x) = a x^2 + b x + c followed by a first-order
// lag (a Hammerstein model, e.g. PWM -> motor thrust), driven by a
// piecewise-constant x that was at u0 since long before; `count` identical
// channels are summed (four motors on one force sensor). Blocks {a, b, c}
// and {tau}.
struct LaggedQuadraticResidual {
  LaggedQuadraticResidual(std::shared_ptr<const StepInput> x, double count,
                          double t, double y, double sigma)
      : x_(std::move(x)), count_(count), t_(t), y_(y), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* p, const T* tau, T* r) const {
    auto f = [p](double x) { return (p[0] * T(x) + p[1]) * T(x) + p[2]; };
    T y = f(x_->u0);
    for (size_t j = 0; j < x_->times.size(); ++j) {
      const T jump = f(x_->levels[j]) - f(x_->Before(j));
      y += jump * FirstOrderUnitStep(T(t_ - x_->times[j]), tau[0]);
    }
    r[0] = (T(count_) * y - T(y_)) / T(sigma_);
    return true;
  }
  static ceres::CostFunction* Create(std::shared_ptr<const StepInput> x,
                                     double count, double t, double y,
                                     double sigma) {
    return new ceres::AutoDiffCostFunction<LaggedQuadraticResidual, 1, 3, 1>(
        new LaggedQuadraticResidual(std::move(x), count, t, y, sigma));
  }

 private:
  std::shared_ptr<const StepInput> x_;
  double count_, t_, y_, sigma_;
};

// One measured frequency-response point G(jw) = re + j im (sigma for each
// part) against the first-order model with delay. Blocks {K, tau} and {d}.
struct FirstOrderFrequencyResidual {
  FirstOrderFrequencyResidual(double w, double re, double im, double sigma)
      : w_(w), re_(re), im_(im), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* p, const T* d, T* r) const {
    T re, im;
    FirstOrderFrequency(w_, p[0], p[1], d[0], &re, &im);
    r[0] = (re - T(re_)) / T(sigma_);
    r[1] = (im - T(im_)) / T(sigma_);
    return true;
  }
  static ceres::CostFunction* Create(double w, double re, double im,
                                     double sigma) {
    return new ceres::AutoDiffCostFunction<FirstOrderFrequencyResidual, 2, 2,
                                           1>(
        new FirstOrderFrequencyResidual(w, re, im, sigma));
  }

 private:
  double w_, re_, im_, sigma_;
};

// As above for the second-order model. Blocks {K, wn, zeta} and {d}.
struct SecondOrderFrequencyResidual {
  SecondOrderFrequencyResidual(double w, double re, double im, double sigma)
      : w_(w), re_(re), im_(im), sigma_(sigma) {}
  template <typename T>
  bool operator()(const T* p, const T* d, T* r) const {
    T re, im;
    SecondOrderFrequency(w_, p[0], p[1], p[2], d[0], &re, &im);
    r[0] = (re - T(re_)) / T(sigma_);
    r[1] = (im - T(im_)) / T(sigma_);
    return true;
  }
  static ceres::CostFunction* Create(double w, double re, double im,
                                     double sigma) {
    return new ceres::AutoDiffCostFunction<SecondOrderFrequencyResidual, 2, 3,
                                           1>(
        new SecondOrderFrequencyResidual(w, re, im, sigma));
  }

 private:
  double w_, re_, im_, sigma_;
};

}  // namespace pg::fit

#endif  // PG_FIT_RESIDUALS_H_
