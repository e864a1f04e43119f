// Reporting helpers of cf_sysid: "value ± sigma" cells, the markdown table
// sysid_table.md, metrics entries, and the seed's analytic attitude models
// (reference document 000) as printed there, for comparison.
#ifndef EXPERIMENTS_CF_SYSID_REPORT_H_
#define EXPERIMENTS_CF_SYSID_REPORT_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/fit/estimate.h"
#include "src/fit/residuals.h"

namespace pg::sysid {

// The seed's printed reductions of the attitude loop (deg -> deg).
struct SeedModels {
  // balanced truncation 5.836 / (s + 5.316)
  double k1 = 5.836 / 5.316, tau1 = 1.0 / 5.316;
  // its averaged form 5.5759 / (s + 5.5759)
  double k1_avg = 1.0, tau1_avg = 1.0 / 5.5759;
  // second order from rise time and overshoot, wn^2 / (s^2 + 2 zeta wn s +
  // wn^2)
  double wn = 6.1058, zeta = 0.6673;
  // the full outer closed loop (4th order), highest power first
  std::vector<double> num{4.286, 430.7, 1071.0, 428.6};
  std::vector<double> den{1.0, 75.71, 573.6, 1071.0, 428.6};
};

// Response of num/den (monic den, proper) to a piecewise-constant input,
// sampled at t (ascending) [RK4, 0.25 ms sub-steps].
std::vector<double> SimulateTransferFunction(const std::vector<double>& num,
                                             const std::vector<double>& den,
                                             const fit::StepInput& u,
                                             const std::vector<double>& t);
// |G(jw)| and phase [rad] of num/den.
void TransferFunctionAt(const std::vector<double>& num,
                        const std::vector<double>& den, double w, double* mag,
                        double* phase);

// "v ± s" with 5 significant digits (s with 2); "-" for a missing fit.
std::string Pm(double v, double s);

// A recorded time t [s] as the CSVs print it: its step count times the
// step dt (0.01, not the accumulated 0.010000000000000002).
double LoggedTime(double t, double dt);

// The i-th entry of a fit as a table cell: a-posteriori sigma (nominal
// residual scale) when `scaled`, the covariance sigma otherwise.
std::string Cell(const fit::FitResult& r, const std::string& name, bool scaled,
                 double scale = 1.0);

// metrics[key] = {value: {name: v}, stddev: {name: s}, reduced_chi2, ...}
void PutFit(nlohmann::json& metrics, const std::string& key,
            const fit::FitResult& r, bool scaled);

// Markdown table from a header row and body rows.
std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows);

}  // namespace pg::sysid

#endif  // EXPERIMENTS_CF_SYSID_REPORT_H_
