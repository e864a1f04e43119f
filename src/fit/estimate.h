// Solving a Ceres problem and reading back parameter estimates with their
// standard deviations from ceres::Covariance.
//
// The covariance is only meaningful when every residual is already divided
// by the standard deviation of its measurement noise (the functors in
// residuals.h take that sigma). It is computed with DENSE_SVD, which copes
// with the small, possibly rank-deficient problems of system identification.
#ifndef PG_FIT_ESTIMATE_H_
#define PG_FIT_ESTIMATE_H_

#include <ceres/ceres.h>

#include <string>
#include <vector>

namespace pg::fit {

// A parameter block the caller owns and wants estimates for.
struct Block {
  double* values;
  int size;
  // one name per entry, for reports (may be left empty)
  std::vector<std::string> names;
};

struct FitOptions {
  int max_iterations = 200;
  double function_tolerance = 1e-14;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-14;
  bool verbose = false;  // Ceres progress to stderr
};

struct FitResult {
  bool converged = false;      // Ceres reported CONVERGENCE
  bool failed = false;         // Ceres reported FAILURE (e.g. non-finite)
  bool covariance_ok = false;  // Covariance::Compute succeeded
  int iterations = 0;
  int num_residuals = 0;
  int num_parameters = 0;   // free (non-constant) parameters
  double final_cost = 0.0;  // 0.5 * sum of squared (robustified) residuals
  // final_cost * 2 / (residuals - parameters): about 1 when the sigmas
  // given to the residuals are right and the model fits
  double reduced_chi2 = 0.0;
  std::vector<std::string> names;  // the blocks' entries, in order
  std::vector<double> value;
  // from the covariance, assuming the residuals are scaled by the true noise
  std::vector<double> stddev;
  std::string message;  // Ceres' termination message

  // stddev times sqrt(reduced_chi2): the a-posteriori spread, for fits whose
  // residual sigma is nominal (noise-free data, model mismatch)
  double ScaledStddev(int i) const;
  // index of a named entry, or -1
  int Index(const std::string& name) const;
};

// Solves `problem` with a trust-region (Levenberg-Marquardt, dense QR)
// minimiser, so bounds are honoured, then fills value and stddev for the
// entries of `blocks` (constant blocks get stddev 0).
FitResult Solve(ceres::Problem& problem, const std::vector<Block>& blocks,
                const FitOptions& options = {});

// Standard deviations of the entries of `blocks` at the current parameter
// values (DENSE_SVD covariance). Returns false if the covariance could not
// be computed; then `stddev` is filled with NaN.
bool StandardDeviations(ceres::Problem& problem,
                        const std::vector<Block>& blocks,
                        std::vector<double>* stddev);

}  // namespace pg::fit

#endif  // PG_FIT_ESTIMATE_H_
