#include "controllers/ball/flight_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "controllers/ball/flight_residuals.h"
#include "controllers/ball/seed_estimator.h"

namespace pg {
namespace {

// double-precision state advanced by the fitted model
void Advance(const FlightConstants& c, double cd, const double* w, double h,
             double* p, double* v) {
  FlightRk4Step(c, cd, w, h, p, v);
}

void Propagate(const FlightConstants& c, double cd, const double* w, double t0,
               double t1, double max_step, double* p, double* v) {
  const double span = t1 - t0;
  const int n = static_cast<int>(std::ceil(std::abs(span) / max_step - 1e-9));
  for (int k = 0; k < n; ++k) Advance(c, cd, w, span / n, p, v);
}

}  // namespace

BallFlightModel FlightFitResult::Model(const FlightFitOptions& o) const {
  BallFlightModel m = o.model;
  m.aero.drag_coefficient = drag_coefficient;
  m.spin = spin;
  return m;
}

BallState FlightFitResult::State() const {
  BallState s;
  s.t = t_ref;
  s.pos = pos;
  s.vel = vel;
  return s;
}

double FlightFitResult::Stddev(int i) const {
  return std::sqrt(
      std::max(cov[static_cast<size_t>(i * kFlightParams + i)], 0.0));
}

FlightFitResult FitFlight(const std::vector<BallObservation>& obs,
                          const FlightFitOptions& o,
                          const FlightFitResult* warm) {
  FlightFitResult fit;
  fit.observations = static_cast<int>(obs.size());
  if (obs.size() < 4) return fit;
  const FlightConstants c = MakeFlightConstants(o.model);
  double t_ref = obs[0].t;
  for (const auto& b : obs) t_ref = std::max(t_ref, b.t);
  fit.t_ref = t_ref;

  // start values at t_ref
  double p[3], v[3], cd = o.model.aero.drag_coefficient, w[3];
  for (int i = 0; i < 3; ++i) w[i] = o.model.spin[i];
  if (warm != nullptr && warm->ok) {
    cd = warm->drag_coefficient;
    for (int i = 0; i < 3; ++i) {
      p[i] = warm->pos[i];
      v[i] = warm->vel[i];
      w[i] = warm->spin[i];
    }
    Propagate(c, cd, w, warm->t_ref, t_ref, o.max_step, p, v);
  } else {
    std::vector<BallObservation> sorted = obs;
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.t < b.t; });
    SeedEstimatorOptions so;
    so.window = static_cast<int>(sorted.size());
    const auto s = SeedInitialState(sorted, so);
    for (int i = 0; i < 3; ++i) {
      p[i] = s->pos[i];
      v[i] = s->vel[i];
    }
  }

  // one residual block per observation on a shared trajectory cache
  std::vector<double> times;
  for (const auto& b : obs) times.push_back(b.t);
  auto cache =
      std::make_shared<FlightSensitivities>(c, t_ref, times, o.max_step);
  ceres::Problem problem;
  ceres::LossFunction* loss = nullptr;
  for (size_t i = 0; i < obs.size(); ++i) {
    if (o.huber_sigmas > 0) loss = new ceres::HuberLoss(o.huber_sigmas);
    problem.AddResidualBlock(
        ObservationResidual::Create(cache, static_cast<int>(i), obs[i]), loss,
        p, v, &cd, w);
  }
  if (o.fit_drag) {
    problem.SetParameterLowerBound(&cd, 0, 0.0);
    problem.SetParameterUpperBound(&cd, 0, 5.0);
    if (o.drag_prior_sigma > 0) {
      problem.AddResidualBlock(
          GaussianPrior<1>::Create({o.model.aero.drag_coefficient},
                                   {o.drag_prior_sigma}),
          nullptr, &cd);
    }
  } else {
    problem.SetParameterBlockConstant(&cd);
  }
  std::vector<int> fixed_spin;
  for (int i = 0; i < 3; ++i) {
    if (!o.fit_spin[i]) fixed_spin.push_back(i);
  }
  if (fixed_spin.size() == 3) {
    problem.SetParameterBlockConstant(w);
  } else {
    if (!fixed_spin.empty()) {
      problem.SetManifold(w, new ceres::SubsetManifold(3, fixed_spin));
    }
    if (o.spin_prior_sigma > 0) {
      const double s = o.spin_prior_sigma;
      problem.AddResidualBlock(
          GaussianPrior<3>::Create(o.model.spin, {s, s, s}), nullptr, w);
    }
  }

  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  fit.ok =
      summary.termination_type != ceres::FAILURE && summary.IsSolutionUsable();
  fit.iterations = static_cast<int>(summary.iterations.size());
  fit.rms = std::sqrt(2.0 * summary.final_cost /
                      std::max(summary.num_residuals_reduced, 1));
  for (int i = 0; i < 3; ++i) {
    fit.pos[i] = p[i];
    fit.vel[i] = v[i];
    fit.spin[i] = w[i];
  }
  fit.drag_coefficient = cd;

  // full covariance over the free blocks (ambient coordinates)
  fit.cov.fill(0.0);
  if (o.covariance && fit.ok) {
    double* blocks[4] = {p, v, &cd, w};
    const int offset[4] = {0, 3, 6, 7}, size[4] = {3, 3, 1, 3};
    std::vector<std::pair<const double*, const double*>> pairs;
    for (int a = 0; a < 4; ++a) {
      for (int b = a; b < 4; ++b) {
        if (problem.IsParameterBlockConstant(blocks[a]) ||
            problem.IsParameterBlockConstant(blocks[b])) {
          continue;
        }
        pairs.emplace_back(blocks[a], blocks[b]);
      }
    }
    ceres::Covariance::Options co;
    co.algorithm_type = ceres::DENSE_SVD;
    co.null_space_rank = -1;
    co.min_reciprocal_condition_number = 1e-14;
    ceres::Covariance covariance(co);
    fit.covariance_ok = covariance.Compute(pairs, &problem);
    for (const auto& [a_ptr, b_ptr] : pairs) {
      int a = 0, b = 0;
      for (int k = 0; k < 4; ++k) {
        if (blocks[k] == a_ptr) a = k;
        if (blocks[k] == b_ptr) b = k;
      }
      double buf[9];
      if (!fit.covariance_ok ||
          !covariance.GetCovarianceBlock(a_ptr, b_ptr, buf)) {
        std::fill(buf, buf + 9, std::numeric_limits<double>::quiet_NaN());
      }
      for (int i = 0; i < size[a]; ++i) {
        for (int j = 0; j < size[b]; ++j) {
          const double x = buf[i * size[b] + j];
          fit.cov[(offset[a] + i) * kFlightParams + offset[b] + j] = x;
          fit.cov[(offset[b] + j) * kFlightParams + offset[a] + i] = x;
        }
      }
    }
  }
  return fit;
}

BallPrediction PredictFlight(const FlightFitResult& fit,
                             const FlightFitOptions& o,
                             const PredictionTarget& target, double step,
                             double max_horizon) {
  BallPrediction out;
  if (!fit.ok) return out;
  const FlightConstants c = MakeFlightConstants(o.model);
  const double cd = fit.drag_coefficient;
  const double* w = fit.spin.data();
  double p[3] = {fit.pos[0], fit.pos[1], fit.pos[2]};
  double v[3] = {fit.vel[0], fit.vel[1], fit.vel[2]};
  double t = fit.t_ref;
  double t_hit = NAN;
  if (target.kind == PredictionTarget::Kind::kTime) {
    t_hit = target.time;
  } else {
    // march to the step that crosses the plane, then bisect inside it
    const int ax = target.axis;
    while (t < fit.t_ref + max_horizon) {
      double pn[3] = {p[0], p[1], p[2]}, vn[3] = {v[0], v[1], v[2]};
      Advance(c, cd, w, step, pn, vn);
      const double a = p[ax] - target.value, b = pn[ax] - target.value;
      if (a == 0 || a * b < 0) {
        double lo = 0, hi = step;
        for (int it = 0; it < 50; ++it) {
          const double mid = 0.5 * (lo + hi);
          double pm[3] = {p[0], p[1], p[2]}, vm[3] = {v[0], v[1], v[2]};
          Advance(c, cd, w, mid, pm, vm);
          ((pm[ax] - target.value) * a > 0 ? lo : hi) = mid;
        }
        t_hit = t + 0.5 * (lo + hi);
        break;
      }
      std::copy(pn, pn + 3, p);
      std::copy(vn, vn + 3, v);
      t += step;
    }
    if (std::isnan(t_hit)) return out;
  }

  // state and sensitivities at t_hit from t_ref
  FlightSensitivities sens(c, fit.t_ref, {t_hit}, step);
  double theta[kFlightParams];
  std::copy(fit.pos.begin(), fit.pos.end(), theta);
  std::copy(fit.vel.begin(), fit.vel.end(), theta + 3);
  theta[6] = cd;
  std::copy(fit.spin.begin(), fit.spin.end(), theta + 7);
  sens.Update(theta);
  out.ok = true;
  out.t = t_hit;
  for (int i = 0; i < 3; ++i) {
    out.pos[i] = sens.Position(0)[i];
    out.vel[i] = sens.Velocity(0)[i];
  }
  if (target.kind == PredictionTarget::Kind::kPlane)
    out.pos[target.axis] = target.value;
  // J C J^T; for a plane the crossing time moves too: J - v e_axis^T J / v_axis
  double jac[3][kFlightParams];
  for (int r = 0; r < 3; ++r) {
    for (int j = 0; j < kFlightParams; ++j)
      jac[r][j] = sens.Jacobian(0)[r * kFlightParams + j];
  }
  if (target.kind == PredictionTarget::Kind::kPlane) {
    const int ax = target.axis;
    double row[kFlightParams];
    std::copy(jac[ax], jac[ax] + kFlightParams, row);
    for (int r = 0; r < 3; ++r) {
      for (int j = 0; j < kFlightParams; ++j)
        jac[r][j] -= out.vel[r] * row[j] / out.vel[ax];
    }
  }
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      double s = 0;
      for (int i = 0; i < kFlightParams; ++i) {
        for (int j = 0; j < kFlightParams; ++j) {
          s += jac[a][i] * fit.cov[i * kFlightParams + j] * jac[b][j];
        }
      }
      out.cov[a * 3 + b] = fit.covariance_ok ? s : NAN;
    }
  }
  return out;
}

}  // namespace pg
