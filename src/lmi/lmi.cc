#include "src/lmi/lmi.h"

#include <sdpa_call.h>

#include <Eigen/Eigenvalues>
#include <chrono>
#include <map>
#include <stdexcept>

namespace pg::lmi {

void LmiBlock::Put(int var, int i, int j, double v) {
  if (v == 0.0 || i > j) return;  // i > j: the mirror of an upper entry
  entries_.push_back({var, i, j, v});
}

void LmiBlock::AddSym(int r, int c, const Eigen::MatrixXd& L,
                      const MatrixVar& v, const Eigen::MatrixXd& R) {
  for (int a = 0; a < v.rows; ++a) {
    for (int b = 0; b < v.cols; ++b) {
      const int k = v.at(a, b);
      if (k < 0) continue;
      // L e_a e_b^T R = L.col(a) R.row(b)
      for (int i = 0; i < L.rows(); ++i) {
        if (L(i, a) == 0.0) continue;
        for (int j = 0; j < R.cols(); ++j) {
          const double t = L(i, a) * R(b, j);
          Put(k, r + i, c + j, t);
          Put(k, c + j, r + i, t);
        }
      }
    }
  }
}

void LmiBlock::AddScalar(int r, int c, int var, const Eigen::MatrixXd& C) {
  for (int i = 0; i < C.rows(); ++i) {
    for (int j = 0; j < C.cols(); ++j) {
      Put(var, r + i, c + j, C(i, j));
      if (r != c) Put(var, c + j, r + i, C(i, j));
    }
  }
}

void LmiBlock::AddConstant(int r, int c, const Eigen::MatrixXd& C) {
  AddScalar(r, c, -1, C);
}

Eigen::MatrixXd LmiBlock::Evaluate(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(size_, size_);
  for (const Entry& e : entries_)
    g(e.i, e.j) += e.var < 0 ? e.value : e.value * x[e.var];
  for (int i = 0; i < size_; ++i)
    for (int j = i + 1; j < size_; ++j) g(j, i) = g(i, j);
  return g;
}

int LmiProblem::AddScalar() { return num_vars_++; }

MatrixVar LmiProblem::AddSymmetric(int n) {
  MatrixVar v{n, n, true, std::vector<int>(n * n)};
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j)
      v.index[i * n + j] = v.index[j * n + i] = num_vars_++;
  return v;
}

MatrixVar LmiProblem::AddFull(int rows, int cols) {
  MatrixVar v{rows, cols, false, std::vector<int>(rows * cols)};
  for (int& k : v.index) k = num_vars_++;
  return v;
}

LmiBlock& LmiProblem::AddBlock(int size, Sign sign) {
  blocks_.emplace_back(size, sign);
  return blocks_.back();
}

void LmiProblem::SetObjective(int var, double c) {
  objective_.push_back({var, c});
}

Eigen::MatrixXd ValueOf(const MatrixVar& v, const Eigen::VectorXd& x) {
  Eigen::MatrixXd m(v.rows, v.cols);
  for (int i = 0; i < v.rows; ++i)
    for (int j = 0; j < v.cols; ++j)
      m(i, j) = v.at(i, j) < 0 ? 0.0 : x[v.at(i, j)];
  return m;
}

namespace {

// entries of one block merged by (variable, i, j), in a fixed order
std::map<std::tuple<int, int, int>, double> Merge(const LmiBlock& b) {
  std::map<std::tuple<int, int, int>, double> m;
  for (const auto& e : b.entries()) m[{e.var, e.i, e.j}] += e.value;
  return m;
}

}  // namespace

SolveResult LmiProblem::Solve(const SolveOptions& o) const {
  if (num_vars_ == 0 || blocks_.empty())
    throw std::invalid_argument("lmi: empty problem");
  const auto t0 = std::chrono::steady_clock::now();
  SDPA p;
  p.setDisplay(o.verbose ? stdout : nullptr);
  p.setParameterType(o.stable ? SDPA::PARAMETER_STABLE_BUT_SLOW
                              : SDPA::PARAMETER_DEFAULT);
  p.setParameterMaxIteration(o.max_iterations);
  p.setParameterEpsilonStar(o.epsilon);
  p.setParameterEpsilonDash(o.epsilon);
  p.setParameterLambdaStar(o.lambda_star);
  p.setNumThreads(1);
  p.inputConstraintNumber(num_vars_);
  p.inputBlockNumber(static_cast<int>(blocks_.size()));
  for (size_t l = 0; l < blocks_.size(); ++l) {
    p.inputBlockSize(l + 1, blocks_[l].size());
    p.inputBlockType(l + 1, SDPA::SDP);
  }
  p.initializeUpperTriangleSpace();
  std::vector<double> c(num_vars_, 0.0);
  for (const auto& [k, v] : objective_) c[k] += v;
  for (int k = 0; k < num_vars_; ++k) p.inputCVec(k + 1, c[k]);
  for (size_t l = 0; l < blocks_.size(); ++l) {
    const LmiBlock& b = blocks_[l];
    // negative: F_k = -G_k, F0 = G0 + margin I; positive: F_k = G_k,
    // F0 = -G0 + margin I
    const double s = b.sign() == Sign::kNegative ? -1.0 : 1.0;
    auto f = Merge(b);
    for (auto& [key, v] : f) v *= std::get<0>(key) < 0 ? -s : s;
    for (int i = 0; i < b.size(); ++i) f[{-1, i, i}] += o.margin;
    for (const auto& [key, v] : f) {
      const auto [k, i, j] = key;
      if (v != 0.0) p.inputElement(k + 1, l + 1, i + 1, j + 1, v);
    }
  }
  p.initializeUpperTriangle();
  p.initializeSolve();
  p.solve();

  SolveResult r;
  char phase[64] = {0};
  p.getPhaseString(phase);
  r.status = phase;
  r.solver_optimal = p.getPhaseValue() == SDPA::pdOPT;
  r.iterations = p.getIteration();
  r.objective = p.getPrimalObj();
  r.x = Eigen::Map<const Eigen::VectorXd>(p.getResultXVec(), num_vars_);
  p.terminate();
  r.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
          .count();
  // the solver's answer is checked here, block by block
  r.verified = r.x.allFinite();
  for (const LmiBlock& b : blocks_) {
    const Eigen::VectorXd ev =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(b.Evaluate(r.x))
            .eigenvalues();
    const double worst =
        b.sign() == Sign::kNegative ? ev.maxCoeff() : -ev.minCoeff();
    r.worst_eigenvalue.push_back(worst);
    if (!(worst <= -0.5 * o.margin)) r.verified = false;
  }
  return r;
}

}  // namespace pg::lmi
