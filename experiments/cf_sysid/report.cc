#include "experiments/cf_sysid/report.h"

#include <cmath>
#include <complex>
#include <cstdio>

#include "src/sim/error.h"
#include "src/sim/simulation.h"

namespace pg::sysid {
namespace {

double Get(const fit::FitResult& r, const std::string& name, bool sigma,
           bool scaled) {
  const int i = r.Index(name);
  if (i < 0) throw Error("cf_sysid: fit has no entry '" + name + "'");
  if (!sigma) return r.value[i];
  return scaled ? r.ScaledStddev(i) : r.stddev[i];
}

}  // namespace

std::vector<double> SimulateTransferFunction(const std::vector<double>& num,
                                             const std::vector<double>& den,
                                             const fit::StepInput& u,
                                             const std::vector<double>& t) {
  // controllable canonical form of num/den (den monic, order n)
  const int n = static_cast<int>(den.size()) - 1;
  std::vector<double> b(n + 1, 0.0);  // numerator padded to order n
  for (size_t i = 0; i < num.size(); ++i) b[n + 1 - num.size() + i] = num[i];
  const double d = b[0];
  // y = c x + d u with c_i = b_{n-i} - a_{n-i} d (state x_1 lowest power)
  std::vector<double> c(n);
  for (int i = 0; i < n; ++i) c[i] = b[n - i] - den[n - i] * d;
  auto deriv = [&](const std::vector<double>& x, double ui) {
    std::vector<double> dx(n);
    for (int i = 0; i + 1 < n; ++i) dx[i] = x[i + 1];
    double acc = ui;
    for (int i = 0; i < n; ++i) acc -= den[n - i] * x[i];
    dx[n - 1] = acc;
    return dx;
  };
  auto input_at = [&u](double tt) {
    double v = u.u0;
    for (size_t j = 0; j < u.times.size(); ++j) {
      if (tt >= u.times[j]) v = u.levels[j];
    }
    return v;
  };
  // start in equilibrium with u0: x_1 = u0 / a_n
  std::vector<double> x(n, 0.0);
  x[0] = u.u0 / den[n];
  std::vector<double> y;
  double now = t.empty() ? 0.0 : t.front();
  const double h = 0.00025;
  for (double target : t) {
    while (now < target - 1e-12) {
      const double step = std::min(h, target - now);
      const double ui = input_at(now + 0.5 * step);
      auto k1 = deriv(x, ui);
      std::vector<double> x2(n), x3(n), x4(n);
      for (int i = 0; i < n; ++i) x2[i] = x[i] + 0.5 * step * k1[i];
      auto k2 = deriv(x2, ui);
      for (int i = 0; i < n; ++i) x3[i] = x[i] + 0.5 * step * k2[i];
      auto k3 = deriv(x3, ui);
      for (int i = 0; i < n; ++i) x4[i] = x[i] + step * k3[i];
      auto k4 = deriv(x4, ui);
      for (int i = 0; i < n; ++i) {
        x[i] += step / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      }
      now += step;
    }
    double yi = d * input_at(now);
    for (int i = 0; i < n; ++i) yi += c[i] * x[i];
    y.push_back(yi);
  }
  return y;
}

void TransferFunctionAt(const std::vector<double>& num,
                        const std::vector<double>& den, double w, double* mag,
                        double* phase) {
  auto poly = [w](const std::vector<double>& p) {
    std::complex<double> s(0.0, w), v(0.0, 0.0);
    for (double c : p) v = v * s + c;
    return v;
  };
  const std::complex<double> g = poly(num) / poly(den);
  *mag = std::abs(g);
  *phase = std::arg(g);
}

std::string Pm(double v, double s) {
  char buf[64];
  if (std::isnan(v)) return "-";
  std::snprintf(buf, sizeof(buf), "%.5g ± %.2g", v, s);
  return buf;
}

double LoggedTime(double t, double dt) {
  return StepsToTime(std::llround(t / dt), dt);
}

std::string Cell(const fit::FitResult& r, const std::string& name, bool scaled,
                 double scale) {
  return Pm(Get(r, name, false, scaled) * scale,
            Get(r, name, true, scaled) * scale);
}

void PutFit(nlohmann::json& metrics, const std::string& key,
            const fit::FitResult& r, bool scaled) {
  nlohmann::json j;
  for (size_t i = 0; i < r.names.size(); ++i) {
    j["value"][r.names[i]] = r.value[i];
    j["stddev"][r.names[i]] =
        scaled ? r.ScaledStddev(static_cast<int>(i)) : r.stddev[i];
  }
  j["stddev_kind"] =
      scaled ? "a posteriori (covariance x reduced chi2)" : "covariance";
  j["reduced_chi2"] = r.reduced_chi2;
  j["converged"] = r.converged;
  j["covariance_ok"] = r.covariance_ok;
  j["residuals"] = r.num_residuals;
  metrics[key] = j;
}

std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows) {
  std::string s = "|";
  for (const auto& h : header) s += " " + h + " |";
  s += "\n|";
  for (size_t i = 0; i < header.size(); ++i) s += " --- |";
  s += "\n";
  for (const auto& row : rows) {
    s += "|";
    for (const auto& c : row) s += " " + c + " |";
    s += "\n";
  }
  return s;
}

}  // namespace pg::sysid
