#include "experiments/cf_attitude_analysis/seed_table.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/linsys/state_space.h"

namespace pg::att {
namespace {

using linsys::StateSpace;

// collects rows of one section at a time
class RowWriter {
 public:
  explicit RowWriter(std::vector<SeedRow>& out) : out_(out) {}
  void Section(const std::string& s) { section_ = s; }
  // a value printed with `decimals` decimals
  void Add(const std::string& q, double seed, int decimals, double ours,
           const std::string& note = "") {
    out_.push_back({section_, q, seed, decimals, ours, 0.0, false, note});
  }
  // an approximate statement ("~0.4 s"): within one unit of its digit
  void Rough(const std::string& q, double seed, int decimals, double ours,
             const std::string& note) {
    out_.push_back({section_, q, seed, decimals, ours,
                    std::pow(10.0, -decimals), false, note});
  }
  void Magnitude(const std::string& q, double seed, int decimals, double ours,
                 const std::string& note) {
    out_.push_back({section_, q, seed, decimals, ours, 0.0, true, note});
  }

 private:
  std::vector<SeedRow>& out_;
  std::string section_;
};

// flips the first balanced state when its B sign differs from the seed's
StateSpace MatchStateSign(const StateSpace& s, double seed_b0) {
  if ((s.b(0, 0) < 0) == (seed_b0 < 0)) return s;
  Eigen::VectorXd d = Eigen::VectorXd::Ones(s.states());
  d[0] = -1.0;
  return linsys::Similarity(s, d.asDiagonal());
}

}  // namespace

double SeedRow::Difference() const {
  return compare_abs ? std::abs(ours) - std::abs(seed) : ours - seed;
}

double SeedRow::Tolerance() const {
  if (tolerance > 0) return tolerance;
  return 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9);
}

bool SeedRow::Agrees() const { return std::abs(Difference()) <= Tolerance(); }

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

namespace {

// the PIDs, the closed loops and their Hankel singular values
void LoopRows(RowWriter& w, const Analysis& a) {
  const linsys::AttitudeChain& c = a.chain;
  w.Section("PIDs");
  w.Add("rate PID num s^2", 2.5, 1, c.rate_pid.num()[0]);
  w.Add("rate PID num s", 250, 0, c.rate_pid.num()[1]);
  w.Add("rate PID num 1", 500, 0, c.rate_pid.num()[2]);
  w.Add("attitude PID num s", 6, 0, c.attitude_pid.num()[0]);
  w.Add("attitude PID num 1", 3, 0, c.attitude_pid.num()[1]);

  w.Section("inner closed loop");
  const auto& gi = c.inner_closed_loop;
  w.Add("num s^2", 0.7143, 4, gi.num()[0]);
  w.Add("num s", 71.43, 2, gi.num()[1]);
  w.Add("num 1", 142.9, 1, gi.num()[2]);
  w.Add("den s", 71.43, 2, gi.den()[1]);
  w.Add("den 1", 142.9, 1, gi.den()[2]);

  w.Section("outer closed loop");
  const auto& go = c.outer_closed_loop;
  const double on[4] = {4.286, 430.7, 1071, 428.6};
  const int ond[4] = {3, 1, 0, 1};
  const double od[4] = {75.71, 573.6, 1071, 428.6};
  const int odd[4] = {2, 1, 0, 1};
  for (int i = 0; i < 4; ++i) {
    w.Add("num s^" + std::to_string(3 - i), on[i], ond[i], go.num()[i]);
  }
  for (int i = 0; i < 4; ++i) {
    w.Add("den s^" + std::to_string(3 - i), od[i], odd[i], go.den()[i + 1]);
  }

  w.Section("Hankel singular values");
  const double hsv[4] = {0.5490, 0.0385, 0.0108, 0.0004};
  for (int i = 0; i < 4; ++i) {
    w.Add("sigma " + std::to_string(i + 1), hsv[i], 4, c.hsv[i],
          i == 1 ? "one unit of the last digit off; realisation-invariant, the "
                   "other three and the 1st-order model match: "
                   "OCR/transcription slip"
                 : "");
  }
}

// the first-order models
void FirstOrderRows(RowWriter& w, const Analysis& a) {
  const linsys::AttitudeChain& c = a.chain;
  w.Section("first order (balanced truncation)");
  w.Add("TF num", 5.836, 3, c.first_tf.num()[0]);
  w.Add("TF den 1", 5.316, 3, c.first_tf.den()[1]);
  const StateSpace f1 = MatchStateSign(c.first_balanced, -2.416);
  const std::string sign = "balanced state sign flipped to the seed's";
  w.Add("balanced A", -5.316, 3, f1.a(0, 0));
  w.Add("balanced B", -2.416, 3, f1.b(0, 0), sign);
  w.Add("balanced C", -2.416, 3, f1.c(0, 0), sign);
  w.Add("A hat = C A C^-1", -5.3155, 4, -c.first_a);
  w.Add("B hat = C B", 5.8363, 4, c.first_b);
  w.Add("averaged coefficient", 5.5759, 4, c.first_avg);
  w.Rough("max time-delay difference, truncated [s]", 0.002, 3,
          a.delay_truncated, "~2 ms; phase gap / omega at the largest gap");
  w.Rough("max time-delay difference, averaged [s]", 0.002, 3, a.delay_averaged,
          "~2 ms");
  w.Rough("averaged model rise time [s]", 0.4, 1, a.step_metrics[2].rise_time,
          "~0.4 s; ln 9 / 5.5759");
}

// the balanced second-order model
void SecondOrderRows(RowWriter& w, const Analysis& a) {
  const linsys::AttitudeChain& c = a.chain;
  w.Section("second order (balanced truncation of angle, rate)");
  const StateSpace s2 = MatchStateSign(c.second_balanced, -3.337);
  const std::string sign2 = "state 1 sign flipped to the seed's";
  w.Add("A11", -1.84, 2, s2.a(0, 0));
  w.Add("A12", -15.68, 2, s2.a(0, 1), sign2);
  w.Add("A21", 16.16, 2, s2.a(1, 0), sign2);
  w.Add("A22", -71.24, 2, s2.a(1, 1));
  w.Add("B1", -3.337, 3, s2.b(0, 0), sign2);
  w.Add("B2", 10.81, 2, s2.b(1, 0));
  w.Add("C11", -1.031, 3, s2.c(0, 0), sign2);
  w.Add("C12", 0.08154, 5, s2.c(0, 1));
  w.Add("C21", 3.174, 3, s2.c(1, 0), sign2);
  w.Add("C22", 10.81, 2, s2.c(1, 1));
  w.Add("D1", 0, 0, s2.d(0, 0));
  w.Add("D2", 4.286, 3, s2.d(1, 0));
  const auto& ga = c.second_angle_tf;
  const auto& gr = c.second_rate_tf;
  w.Add("angle TF num s", 4.321, 3, ga.num()[0]);
  w.Add("angle TF num 1", 417, 0, ga.num()[1]);
  w.Add("angle TF den s", 73.08, 2, ga.den()[1]);
  w.Add("angle TF den 1", 384.4, 1, ga.den()[2]);
  const std::string garbled =
      "OCR scatters it over two lines; read as (4.286s^2 + 419.4s - "
      "12.89)/(...)";
  w.Add("rate TF num s^2", 4.286, 3, gr.num()[0], garbled);
  w.Add("rate TF num s", 419.4, 1, gr.num()[1]);
  w.Add("rate TF num 1", -12.89, 2, gr.num()[2]);
}

// the second-order design from stepinfo
void StepinfoRows(RowWriter& w, const Analysis& a) {
  const linsys::AttitudeChain& c = a.chain;
  w.Section("second order from stepinfo");
  w.Add("Tr, exact [s]", 0.2948, 4, c.outer_step.rise_time);
  w.Add("Tr, sampled every 7.5 ms [s]", 0.2948, 4,
        a.outer_step_sampled.rise_time,
        "MATLAB stepinfo works on the sampled step()");
  w.Add("Mp, exact [%]", 5.9900, 4, c.outer_step.overshoot_pct,
        "exact peak 5.990057 prints 5.9901");
  w.Add("Mp, sampled every 7.5 ms [%]", 5.9900, 4,
        a.outer_step_sampled.overshoot_pct);
  w.Add("wn = 1.8 / Tr", 6.1058, 4, c.wn,
        c.params.seed_rounding ? "from Tr rounded to 4 decimals"
                               : "exact Tr (analysis.seed_rounding = false)");
  w.Magnitude(
      "zeta", -0.6673, 4, c.zeta,
      "compared in magnitude: the |ln| formula is positive and the seed's "
      "own 8.1488 = 2 * 0.6673 * 6.1058 uses +0.6673");
  const auto& g2 = c.second_design_tf;
  w.Add("TF num", 37.2808, 4, g2.num()[0]);
  w.Add("TF den s", 8.1488, 4, g2.den()[1]);
  w.Add("TF den 1", 37.2808, 4, g2.den()[2]);
  const StateSpace cc =
      linsys::Similarity(c.second_design_canonical,
                         Eigen::Vector2d(1.0 / 8, 1.0 / 64).asDiagonal());
  const std::string scale = "ours after MATLAB's scaling x = diag(1/8, 1/64) z";
  w.Add("companion A11", -8.149, 3, cc.a(0, 0), scale);
  w.Add("companion A12", -4.66, 2, cc.a(0, 1));
  w.Add("companion A21", 8, 0, cc.a(1, 0));
  w.Add("companion B1", 8, 0, cc.b(0, 0));
  w.Add("companion C12", 0.5825, 4, cc.c(0, 1));
  w.Add("companion C21", 4.66, 2, cc.c(1, 0));
  const StateSpace& o = c.second_design_output;
  w.Add("A hat 12", 1, 0, o.a(0, 1));
  w.Add("A hat 21", -37.2808, 4, o.a(1, 0));
  w.Add("A hat 22", -8.1488, 4, o.a(1, 1));
  w.Add("B hat 2", 37.2808, 4, o.b(1, 0));
  w.Rough("overshoot of the design [%]", 5, 0, a.step_metrics[3].overshoot_pct,
          "~5 %; the design reproduces Mp = 5.99 % by construction");
}

// the 6- and 8-state ZOH models and the LQR gain
void StateSpaceRows(RowWriter& w, const Analysis& a) {
  const linsys::AttitudeChain& c = a.chain;
  w.Section("6-state model, ZOH at dt");
  const StateSpace& d6 = c.six_state_d;
  w.Add("Ad(x, xd)", 0.01, 4, d6.a(0, 2));
  w.Add("Ad(xd, theta)", 0.001665, 6, d6.a(2, 5), "needs g = 9.81");
  w.Add("Ad(yd, phi)", -0.001665, 6, d6.a(3, 4));
  w.Add("Ad(phi, phi)", 0.9458, 4, d6.a(4, 4));
  w.Add("Ad(theta, theta)", 0.9458, 4, d6.a(5, 5));
  w.Add("Ad(x, theta)", 0, 4, d6.a(0, 5), "below the 4-decimal display");
  w.Add("Bd(phi, u_phi)", 0.05423, 5, d6.b(4, 0));
  w.Add("Bd(xd, u_theta)", 0, 4, d6.b(2, 1), "below the 4-decimal display");

  w.Section("8-state model, ZOH at dt");
  const StateSpace& d8 = c.eight_state_d;
  w.Add("Ad(xd, theta)", 0.001711, 6, d8.a(2, 5));
  w.Add("Ad(yd, phi)", -0.001711, 6, d8.a(3, 4),
        "OCR drops the minus; y'' = -g phi needs it");
  w.Add("Ad(phi, phi)", 0.9982, 4, d8.a(4, 4));
  w.Add("Ad(phi, phid)", 0.009597, 6, d8.a(4, 6));
  w.Add("Ad(phid, phi)", -0.3578, 4, d8.a(6, 4));
  w.Add("Ad(phid, phid)", 0.92, 2, d8.a(6, 6));
  w.Add("Ad(xd, thetad)", 0, 4, d8.a(2, 7), "below the 4-decimal display");
  w.Add("Bd(phi, u_phi)", 0.001814, 6, d8.b(4, 0));
  w.Add("Bd(phid, u_phi)", 0.3578, 4, d8.b(6, 0));

  w.Section("LQR (u = K x)");
  const Eigen::MatrixXd& k = c.k_seed_convention;
  const std::string cont = "the continuous lqr() gain, sign flipped to u = K x";
  w.Add("K(u_phi, y)", 10, 4, k(0, 1), cont);
  w.Add("K(u_phi, yd)", 17.4568, 4, k(0, 3));
  w.Add("K(u_phi, phi)", -0.7527, 4, k(0, 4));
  w.Add("K(u_theta, x)", -10, 4, k(1, 0));
  w.Add("K(u_theta, xd)", -17.4568, 4, k(1, 2));
  w.Add("K(u_theta, theta)", -0.7527, 4, k(1, 5));
  w.Add("K(u_phi, x)", 0, 4, k(0, 0));
}

}  // namespace

std::vector<SeedRow> SeedRows(const Analysis& a) {
  std::vector<SeedRow> rows;
  RowWriter w(rows);
  LoopRows(w, a);
  FirstOrderRows(w, a);
  SecondOrderRows(w, a);
  StepinfoRows(w, a);
  StateSpaceRows(w, a);
  return rows;
}

std::string SeedTableMarkdown(const Analysis& a,
                              const std::vector<SeedRow>& rows) {
  const linsys::AttitudeChainParams& p = a.chain.params;
  std::ostringstream s;
  s << "# Seed 000 attitude chain: seed vs ours\n\n"
    << "Generated by `cf_attitude_analysis`. Rate PID " << Fixed(p.rate.kp, 2)
    << " / " << Fixed(p.rate.ki, 2) << " / " << Fixed(p.rate.kd, 3)
    << ", attitude PID " << Fixed(p.attitude.kp, 2) << " / "
    << Fixed(p.attitude.ki, 2) << " / " << Fixed(p.attitude.kd, 3)
    << ", plant gain " << Fixed(p.plant_gain, 4) << ", g "
    << Fixed(p.gravity, 3) << ", dt " << Fixed(p.dt, 4) << " s, Q diag (";
  for (int i = 0; i < p.q_diag.size(); ++i) s << (i ? ", " : "") << p.q_diag[i];
  s << "), R diag (";
  for (int i = 0; i < p.r_diag.size(); ++i) s << (i ? ", " : "") << p.r_diag[i];
  s << "), seed_rounding " << (p.seed_rounding ? "on" : "off") << ".\n\n"
    << "A printed value agrees when |ours - seed| is at most half a unit of "
       "its "
       "last printed digit; an approximate statement (~) when it is within one "
       "unit. Readings of garbled OCR: docs/ATTITUDE_ANALYSIS.md.\n\n"
    << "| section | quantity | seed | ours | ours - seed | tolerance | agrees "
       "| note |\n"
    << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  int agree = 0;
  char diff[32], tol[32];
  for (const SeedRow& r : rows) {
    std::snprintf(diff, sizeof(diff), "%+.2e", r.Difference());
    std::snprintf(tol, sizeof(tol), "%.1e", r.Tolerance());
    agree += r.Agrees() ? 1 : 0;
    s << "| " << r.section << " | " << r.quantity << " | "
      << (r.tolerance > 0 ? "~" : "") << Fixed(r.seed, r.decimals) << " | "
      << Fixed(r.ours, r.decimals + 2) << " | " << diff << " | " << tol << " | "
      << (r.Agrees() ? "yes" : "**no**") << " | " << r.note << " |\n";
  }
  s << "\n" << agree << " of " << rows.size() << " seed numbers agree.\n";
  return s.str();
}

nlohmann::json SeedRowsJson(const std::vector<SeedRow>& rows) {
  nlohmann::json j = nlohmann::json::array();
  for (const SeedRow& r : rows) {
    j.push_back({{"section", r.section},
                 {"quantity", r.quantity},
                 {"seed", r.seed},
                 {"ours", r.ours},
                 {"difference", r.Difference()},
                 {"tolerance", r.Tolerance()},
                 {"agrees", r.Agrees()}});
  }
  return j;
}

}  // namespace pg::att
