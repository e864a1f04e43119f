#include "src/fit/estimate.h"

#include <cmath>
#include <limits>
#include <utility>

namespace pg::fit {

double FitResult::ScaledStddev(int i) const {
  return stddev.at(i) * std::sqrt(std::max(reduced_chi2, 0.0));
}

int FitResult::Index(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

bool StandardDeviations(ceres::Problem& problem,
                        const std::vector<Block>& blocks,
                        std::vector<double>* stddev) {
  stddev->clear();
  // the diagonal blocks of the free parameter blocks
  std::vector<std::pair<const double*, const double*>> pairs;
  for (const Block& b : blocks) {
    if (!problem.IsParameterBlockConstant(b.values)) {
      pairs.emplace_back(b.values, b.values);
    }
  }
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  // rank-deficient directions (unidentifiable parameters) come out as
  // large variances instead of a failure
  options.null_space_rank = -1;
  options.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance covariance(options);
  const bool ok = pairs.empty() || covariance.Compute(pairs, &problem);
  for (const Block& b : blocks) {
    const bool constant = problem.IsParameterBlockConstant(b.values);
    std::vector<double> cov(static_cast<size_t>(b.size) * b.size, 0.0);
    if (ok && !constant) {
      covariance.GetCovarianceBlock(b.values, b.values, cov.data());
    }
    for (int i = 0; i < b.size; ++i) {
      double s = std::numeric_limits<double>::quiet_NaN();
      if (constant) {
        s = 0.0;
      } else if (ok) {
        s = std::sqrt(std::max(cov[static_cast<size_t>(i) * b.size + i], 0.0));
      }
      stddev->push_back(s);
    }
  }
  return ok;
}

FitResult Solve(ceres::Problem& problem, const std::vector<Block>& blocks,
                const FitOptions& options) {
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.gradient_tolerance = options.gradient_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.minimizer_progress_to_stdout = options.verbose;
  so.logging_type =
      options.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;
  // one thread: results must not depend on scheduling
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  FitResult r;
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  r.failed = summary.termination_type == ceres::FAILURE;
  r.iterations = static_cast<int>(summary.iterations.size());
  r.num_residuals = summary.num_residuals_reduced;
  r.num_parameters = summary.num_effective_parameters_reduced;
  r.final_cost = summary.final_cost;
  const int dof = r.num_residuals - r.num_parameters;
  r.reduced_chi2 = dof > 0 ? 2.0 * r.final_cost / dof : 0.0;
  r.message = summary.message;
  for (const Block& b : blocks) {
    for (int i = 0; i < b.size; ++i) {
      r.value.push_back(b.values[i]);
      r.names.push_back(i < static_cast<int>(b.names.size()) ? b.names[i] : "");
    }
  }
  r.covariance_ok = StandardDeviations(problem, blocks, &r.stddev);
  return r;
}

}  // namespace pg::fit
