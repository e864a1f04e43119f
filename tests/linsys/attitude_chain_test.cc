// Every number the seed (reference document 000) prints for the attitude
// chain. Tolerances: a value printed with k decimals is checked to half a
// unit of its last digit, 0.5 * 10^-k (it was rounded from the exact value
// to that many digits); values the seed only states roughly get the width
// of their one printed digit. See docs/ATTITUDE_ANALYSIS.md.
#include "src/linsys/attitude_chain.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/linsys/balance.h"
#include "src/linsys/step_metrics.h"

namespace pg::linsys {
namespace {

// |ours - seed| within half a unit of the seed's last printed decimal
void ExpectPrinted(double ours, double seed, int decimals, const char* what) {
  const double tol = 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9);
  EXPECT_NEAR(ours, seed, tol) << what;
}

class AttitudeChainTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    exact_ = new AttitudeChain(ComputeAttitudeChain());
    AttitudeChainParams p;
    p.seed_rounding = true;
    seed_ = new AttitudeChain(ComputeAttitudeChain(p));
  }
  static void TearDownTestSuite() {
    delete exact_;
    delete seed_;
  }
  static AttitudeChain* exact_;
  static AttitudeChain* seed_;
};
AttitudeChain* AttitudeChainTest::exact_ = nullptr;
AttitudeChain* AttitudeChainTest::seed_ = nullptr;

TEST_F(AttitudeChainTest, PidTransferFunctions) {
  // (2.5 s^2 + 250 s + 500)/s and (6 s + 3)/s, exact
  EXPECT_EQ(exact_->rate_pid.num(), Eigen::Vector3d(2.5, 250, 500));
  EXPECT_EQ(exact_->rate_pid.den(), Eigen::Vector2d(1, 0));
  EXPECT_EQ(exact_->attitude_pid.num(), Eigen::Vector2d(6, 3));
}

TEST_F(AttitudeChainTest, InnerClosedLoop) {
  // (0.7143 s^2 + 71.43 s + 142.9)/(s^2 + 71.43 s + 142.9)
  const TransferFunction& g = exact_->inner_closed_loop;
  ASSERT_EQ(g.num().size(), 3);
  ExpectPrinted(g.num()[0], 0.7143, 4, "num s^2");
  ExpectPrinted(g.num()[1], 71.43, 2, "num s");
  ExpectPrinted(g.num()[2], 142.9, 1, "num 1");
  ExpectPrinted(g.den()[1], 71.43, 2, "den s");
  ExpectPrinted(g.den()[2], 142.9, 1, "den 1");
  EXPECT_NEAR(g.DcGain(), 1.0, 1e-14);
}

TEST_F(AttitudeChainTest, OuterClosedLoop) {
  // (4.286 s^3 + 430.7 s^2 + 1071 s + 428.6)/
  // (s^4 + 75.71 s^3 + 573.6 s^2 + 1071 s + 428.6)
  const TransferFunction& g = exact_->outer_closed_loop;
  ASSERT_EQ(g.num().size(), 4);
  ASSERT_EQ(g.den().size(), 5);
  ExpectPrinted(g.num()[0], 4.286, 3, "num s^3");
  ExpectPrinted(g.num()[1], 430.7, 1, "num s^2");
  ExpectPrinted(g.num()[2], 1071, 0, "num s");
  ExpectPrinted(g.num()[3], 428.6, 1, "num 1");
  ExpectPrinted(g.den()[1], 75.71, 2, "den s^3");
  ExpectPrinted(g.den()[2], 573.6, 1, "den s^2");
  ExpectPrinted(g.den()[3], 1071, 0, "den s");
  ExpectPrinted(g.den()[4], 428.6, 1, "den 1");
  EXPECT_NEAR(g.DcGain(), 1.0, 1e-14);
  for (auto p : exact_->outer_poles) EXPECT_LT(p.real(), 0.0);
}

TEST_F(AttitudeChainTest, HankelSingularValues) {
  // seed: 0.5490, 0.0385, 0.0108, 0.0004
  ASSERT_EQ(exact_->hsv.size(), 4);
  ExpectPrinted(exact_->hsv[0], 0.5490, 4, "hsv 1");
  ExpectPrinted(exact_->hsv[2], 0.0108, 4, "hsv 3");
  ExpectPrinted(exact_->hsv[3], 0.0004, 4, "hsv 4");
  // documented difference: ours 0.038586 prints as 0.0386, the seed shows
  // 0.0385. The same system reproduces hsv 1, 3, 4 and the 5-digit first-order
  // model; no realisation or coefficient rounding moves hsv 2 alone (rounding
  // the 4-digit coefficients gives 0.038566 but hsv 4 -> 0.00046). Taken as
  // a transcription/OCR slip of one unit in the last digit.
  EXPECT_NEAR(exact_->hsv[1], 0.038586, 1e-6);
  EXPECT_NEAR(exact_->hsv[1], 0.0385, 1e-4);
}

TEST_F(AttitudeChainTest, FirstOrderReduction) {
  // 5.836/(s + 5.316); balanced A = -5.316, B = C = -2.416 (state sign is
  // arbitrary: ours has B = C = +2.416)
  const StateSpace& s = exact_->first_balanced;
  ExpectPrinted(s.a(0, 0), -5.316, 3, "A");
  ExpectPrinted(std::abs(s.b(0, 0)), 2.416, 3, "|B|");
  ExpectPrinted(std::abs(s.c(0, 0)), 2.416, 3, "|C|");
  EXPECT_GT(s.b(0, 0) * s.c(0, 0), 0.0);  // seed: both negative
  EXPECT_EQ(s.d(0, 0), 0.0);              // truncation, not MatchDC
  ExpectPrinted(exact_->first_tf.num()[0], 5.836, 3, "tf num");
  ExpectPrinted(exact_->first_tf.den()[1], 5.316, 3, "tf den");
  // phi' = -5.3155 phi + 5.8363 u, and its average 5.5759
  ExpectPrinted(exact_->first_a, 5.3155, 4, "A hat");
  ExpectPrinted(exact_->first_b, 5.8363, 4, "B hat");
  ExpectPrinted(exact_->first_avg, 5.5759, 4, "averaged");
  EXPECT_GT(exact_->first_b / exact_->first_a, 1.0);  // "phi > u"
  // the DC-matched alternative would have DC gain 1 and a different pole
  EXPECT_NEAR(DcGain(exact_->first_match_dc)(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(exact_->first_match_dc.a(0, 0), -7.5992, 1e-4);
}

TEST_F(AttitudeChainTest, FirstOrderRiseTimeAndDelay) {
  // "comparable rise time (~0.4 s)": ln(9)/5.5759 = 0.394 s
  StateSpace avg{Eigen::MatrixXd::Constant(1, 1, -exact_->first_avg),
                 Eigen::MatrixXd::Constant(1, 1, exact_->first_avg),
                 Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1)};
  EXPECT_NEAR(StepInfo(avg).rise_time, 0.4, 0.05);
  // "max diff in time delay ~ 2 ms"
  const AttitudeModelSeries b =
      AttitudeBode(*exact_, LogSpace(1e-2, 1e3, 5001));
  const double d_trunc = MaxDelayDifference(b.bode[0], b.bode[1]);
  const double d_avg = MaxDelayDifference(b.bode[0], b.bode[2]);
  EXPECT_NEAR(d_trunc, 0.002, 0.0005);
  EXPECT_NEAR(d_avg, 0.002, 0.0005);
  EXPECT_NEAR(d_trunc, 0.00216, 1e-5);
  EXPECT_NEAR(d_avg, 0.00224, 1e-5);
}

TEST_F(AttitudeChainTest, SecondOrderBalancedTruncationOfAngleAndRate) {
  // A = [-1.84 -15.68; 16.16 -71.24], B = [-3.337; 10.81],
  // C = [-1.031 0.08154; 3.174 10.81], D = [0; 4.286]. Our balanced state 1
  // has the opposite sign (B >= 0 convention); flip it to compare.
  StateSpace s = Similarity(exact_->second_balanced,
                            Eigen::Vector2d(-1.0, 1.0).asDiagonal());
  ExpectPrinted(s.a(0, 0), -1.84, 2, "A11");
  ExpectPrinted(s.a(0, 1), -15.68, 2, "A12");
  ExpectPrinted(s.a(1, 0), 16.16, 2, "A21");
  ExpectPrinted(s.a(1, 1), -71.24, 2, "A22");
  ExpectPrinted(s.b(0, 0), -3.337, 3, "B1");
  ExpectPrinted(s.b(1, 0), 10.81, 2, "B2");
  ExpectPrinted(s.c(0, 0), -1.031, 3, "C11");
  ExpectPrinted(s.c(0, 1), 0.08154, 5, "C12");
  ExpectPrinted(s.c(1, 0), 3.174, 3, "C21");
  ExpectPrinted(s.c(1, 1), 10.81, 2, "C22");
  EXPECT_EQ(s.d(0, 0), 0.0);
  ExpectPrinted(s.d(1, 0), 4.286, 3, "D2");
  // angle (4.321 s + 417)/(s^2 + 73.08 s + 384.4)
  const TransferFunction& ga = exact_->second_angle_tf;
  ASSERT_EQ(ga.num().size(), 2);
  ExpectPrinted(ga.num()[0], 4.321, 3, "angle num s");
  ExpectPrinted(ga.num()[1], 417, 0, "angle num 1");
  ExpectPrinted(ga.den()[1], 73.08, 2, "den s");
  ExpectPrinted(ga.den()[2], 384.4, 1, "den 1");
  // rate (4.286 s^2 + 419.4 s - 12.89)/(s^2 + 73.08 s + 384.4), OCR-garbled
  const TransferFunction& gr = exact_->second_rate_tf;
  ASSERT_EQ(gr.num().size(), 3);
  ExpectPrinted(gr.num()[0], 4.286, 3, "rate num s^2");
  ExpectPrinted(gr.num()[1], 419.4, 1, "rate num s");
  ExpectPrinted(gr.num()[2], -12.89, 2, "rate num 1");
  EXPECT_FALSE(gr.IsStrictlyProper());
}

TEST_F(AttitudeChainTest, StepInfoOfOuterLoop) {
  // Tr = 0.2948, Mp = 5.9900
  ExpectPrinted(exact_->outer_step.rise_time, 0.2948, 4, "Tr");  // 0.294788
  // exact peak: 5.990057 prints as 5.9901, one unit off the seed. MATLAB's
  // stepinfo works on the sampled step() response; sampled every 7.5 ms with
  // linear interpolation (StepMetricsFromSamples) the response gives
  // Tr = 0.294800 and Mp = 5.99003, both digits as printed, and 1.8/Tr =
  // 6.10584 (the seed's wn = 6.1058; exact Tr gives 6.1061).
  EXPECT_NEAR(exact_->outer_step.overshoot_pct, 5.990057, 1e-6);
  const StepData sd = StepResponse(exact_->outer_ss, 12.0, 0.0075);
  std::vector<double> y(sd.t.size());
  for (size_t i = 0; i < y.size(); ++i) y[i] = sd.y(i, 0);
  const StepMetrics m = StepMetricsFromSamples(sd.t, y, 1.0);
  ExpectPrinted(m.rise_time, 0.2948, 4, "sampled Tr");
  ExpectPrinted(m.overshoot_pct, 5.9900, 4, "sampled Mp");
  ExpectPrinted(1.8 / m.rise_time, 6.1058, 4, "sampled wn");
}

TEST_F(AttitudeChainTest, SecondOrderDesignWithSeedRounding) {
  // wn = 1.8/Tr = 6.1058, zeta = 0.6673 (seed prints -0.6673; the formula
  // with |ln| is positive, and the seed's own 8.1488 uses +0.6673)
  ExpectPrinted(seed_->wn, 6.1058, 4, "wn");
  ExpectPrinted(seed_->zeta, 0.6673, 4, "zeta");
  // 37.2808/(s^2 + 8.1488 s + 37.2808)
  const TransferFunction& g = seed_->second_design_tf;
  ExpectPrinted(g.num()[0], 37.2808, 4, "num");
  ExpectPrinted(g.den()[1], 8.1488, 4, "den s");
  ExpectPrinted(g.den()[2], 37.2808, 4, "den 1");
  // output coordinates: A hat = [0 1; -37.2808 -8.1488], B hat = [0; 37.2808]
  const StateSpace& o = seed_->second_design_output;
  EXPECT_NEAR(o.a(0, 0), 0.0, 1e-12);
  EXPECT_NEAR(o.a(0, 1), 1.0, 1e-12);
  ExpectPrinted(o.a(1, 0), -37.2808, 4, "Ahat21");
  ExpectPrinted(o.a(1, 1), -8.1488, 4, "Ahat22");
  EXPECT_NEAR(o.b(0, 0), 0.0, 1e-12);
  ExpectPrinted(o.b(1, 0), 37.2808, 4, "Bhat2");
}

TEST_F(AttitudeChainTest, SecondOrderDesignExactDiffersInFourthDecimal) {
  // without the seed's rounding: Tr = 0.294788 (exact) vs MATLAB's ~0.294802
  // implied by its wn^2 = 37.2808; wn = 6.1061, den 8.1497 s + 37.2843
  EXPECT_NEAR(exact_->wn, 6.10608, 1e-5);
  EXPECT_NEAR(exact_->zeta, 0.667344, 1e-6);
  EXPECT_NEAR(exact_->second_design_tf.den()[1], 8.1497, 1e-4);
  EXPECT_NEAR(exact_->second_design_tf.den()[2], 37.2843, 1e-4);
  // 2nd-order design reproduces the overshoot it was designed for
  const StepMetrics m = StepInfo(exact_->second_design_output);
  EXPECT_NEAR(m.overshoot_pct, exact_->overshoot_pct, 1e-6);
}

TEST_F(AttitudeChainTest, SecondOrderCanonicalFormMatlabScaling) {
  // seed: A = [-8.149 -4.66; 8 0], B = [8; 0], C = [0 0.5825; 4.66 0]. This
  // is our companion form after MATLAB ss()'s diagonal power-of-two scaling
  // x = diag(1/8, 1/64) z.
  const StateSpace s =
      Similarity(seed_->second_design_canonical,
                 Eigen::Vector2d(1.0 / 8, 1.0 / 64).asDiagonal());
  ExpectPrinted(s.a(0, 0), -8.149, 3, "A11");
  ExpectPrinted(s.a(0, 1), -4.66, 2, "A12");
  ExpectPrinted(s.a(1, 0), 8, 4, "A21");
  EXPECT_EQ(s.a(1, 1), 0.0);
  ExpectPrinted(s.b(0, 0), 8, 4, "B1");
  EXPECT_EQ(s.b(1, 0), 0.0);
  EXPECT_EQ(s.c(0, 0), 0.0);
  ExpectPrinted(s.c(0, 1), 0.5825, 4, "C12");
  ExpectPrinted(s.c(1, 0), 4.66, 2, "C21");
  EXPECT_NEAR(s.c(1, 1), 0.0, 1e-14);
  EXPECT_NEAR(s.d.norm(), 0.0, 1e-14);
}

TEST_F(AttitudeChainTest, SixStateDiscretisation) {
  const StateSpace& d = exact_->six_state_d;
  EXPECT_DOUBLE_EQ(d.ts, 0.01);
  // printed non-zero entries (row, col, value, decimals)
  struct E {
    int r, c;
    double v;
    int k;
  };
  const E ad[] = {{0, 0, 1, 4},     {0, 2, 0.01, 4},      {1, 1, 1, 4},
                  {1, 3, 0.01, 4},  {2, 2, 1, 4},         {2, 5, 0.001665, 6},
                  {3, 3, 1, 4},     {3, 4, -0.001665, 6}, {4, 4, 0.9458, 4},
                  {5, 5, 0.9458, 4}};
  Eigen::MatrixXd printed = Eigen::MatrixXd::Zero(6, 6);
  for (const E& e : ad) {
    ExpectPrinted(d.a(e.r, e.c), e.v, e.k, "Ad");
    printed(e.r, e.c) = 1;
  }
  // the seed's zeros: entries below the 4-decimal display (|x| < 5e-5),
  // e.g. Ad(x, theta) = 8.4e-6
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      if (printed(i, j) == 0) {
        EXPECT_LT(std::abs(d.a(i, j)), 5e-5);
      }
    }
  }
  ExpectPrinted(d.b(4, 0), 0.05423, 5, "Bd phi");
  ExpectPrinted(d.b(5, 1), 0.05423, 5, "Bd theta");
  EXPECT_LT(std::abs(d.b(2, 1)), 5e-5);  // 4.7e-5, shown as 0
  EXPECT_LT(std::abs(d.b(0, 1)), 5e-5);
}

TEST_F(AttitudeChainTest, EightStateDiscretisation) {
  const StateSpace& d = seed_->eight_state_d;
  struct E {
    int r, c;
    double v;
    int k;
  };
  // the OCR drops the minus of Ad(ydot, phi); y'' = -g phi requires it
  const E ad[] = {
      {2, 5, 0.001711, 6}, {3, 4, -0.001711, 6}, {4, 4, 0.9982, 4},
      {4, 6, 0.009597, 6}, {5, 5, 0.9982, 4},    {5, 7, 0.009597, 6},
      {6, 4, -0.3578, 4},  {6, 6, 0.92, 2},      {7, 5, -0.3578, 4},
      {7, 7, 0.92, 2},     {0, 2, 0.01, 4},      {1, 3, 0.01, 4}};
  for (const E& e : ad) {
    ExpectPrinted(d.a(e.r, e.c), e.v, e.k, "Ad8");
    // the exact design gives the same printed digits
    ExpectPrinted(exact_->eight_state_d.a(e.r, e.c), e.v, e.k, "exact Ad8");
  }
  EXPECT_NEAR(d.a(6, 6), 0.9200, 5e-5);  // printed "0.92": 0.91998
  ExpectPrinted(d.b(4, 0), 0.001814, 6, "Bd phi");
  ExpectPrinted(d.b(6, 0), 0.3578, 4, "Bd phidot");
  ExpectPrinted(d.b(7, 1), 0.3578, 4, "Bd thetadot");
  EXPECT_LT(std::abs(d.a(2, 7)), 5e-5);  // 8.3e-6, shown as 0
  EXPECT_LT(std::abs(d.b(2, 1)), 5e-5);
  ExpectPrinted(exact_->eight_state_d.b(4, 0), 0.001814, 6, "exact Bd8");
  ExpectPrinted(exact_->eight_state_d.b(6, 0), 0.3578, 4, "exact Bd8");
}

TEST_F(AttitudeChainTest, LqrGainIsTheContinuousOne) {
  // K_lqr = [0 10 0 17.4568 -0.7527 0; -10 0 -17.4568 0 0 -0.7527], u = K x
  const Eigen::MatrixXd& k = exact_->k_seed_convention;
  Eigen::MatrixXd seed(2, 6);
  seed << 0, 10, 0, 17.4568, -0.7527, 0, -10, 0, -17.4568, 0, 0, -0.7527;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 6; ++j) ExpectPrinted(k(i, j), seed(i, j), 4, "K");
  }
  const auto& l = exact_->lqr_continuous;
  EXPECT_LT(
      CareResidual(exact_->six_state.a, exact_->six_state.b,
                   exact_->params.q_diag.asDiagonal(),
                   Eigen::MatrixXd(exact_->params.r_diag.asDiagonal()), l.x),
      1e-13);
  // dlqr on the dt = 0.01 model (the seed's written DARE) gives a different,
  // 2-3% smaller gain, so the printed K is not from it
  const Eigen::MatrixXd& kd = exact_->lqr_discrete.k;
  EXPECT_NEAR(kd(1, 0), 9.7924, 1e-4);
  EXPECT_NEAR(kd(1, 2), 17.1437, 1e-4);
  EXPECT_NEAR(kd(0, 4), 0.7311, 1e-4);
  EXPECT_LT(DareResidual(exact_->six_state_d.a, exact_->six_state_d.b,
                         exact_->params.q_diag.asDiagonal(),
                         Eigen::MatrixXd(exact_->params.r_diag.asDiagonal()),
                         exact_->lqr_discrete.x),
            1e-13);
}

TEST_F(AttitudeChainTest, PlotDataShapes) {
  const std::vector<double> w = LogSpace(0.1, 100, 50);
  const AttitudeModelSeries b = AttitudeBode(*exact_, w);
  ASSERT_EQ(static_cast<int>(b.bode.size()), kAttitudeModelCount);
  for (const BodeData& d : b.bode) {
    ASSERT_EQ(d.mag_db.size(), w.size());
  }
  const AttitudeModelSeries s = AttitudeStep(*exact_, 3.0, 0.01);
  ASSERT_EQ(s.t.size(), 301u);
  ASSERT_EQ(static_cast<int>(s.y.size()), kAttitudeModelCount);
  // samples are exact ZOH values of the continuous responses
  EXPECT_NEAR(s.y[0].back(), StepValueAt(exact_->outer_ss, 3.0)[0], 1e-12);
  EXPECT_NEAR(s.y[2].back(), 1.0, 1e-6);  // averaged: no steady-state error
  EXPECT_NEAR(s.y[1].back(), 5.8363 / 5.3155, 1e-4);  // truncated: 1.098
  // lqr regulation from a 1 m offset in x converges
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(6);
  x0[0] = 1.0;
  const Eigen::MatrixXd x = SimulateStateFeedback(
      exact_->six_state_d, exact_->lqr_continuous.k, x0, 1000);
  EXPECT_LT(std::abs(x(1000, 0)), 1e-3);
}

}  // namespace
}  // namespace pg::linsys
