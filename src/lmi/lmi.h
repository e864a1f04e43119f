// A small linear-matrix-inequality layer over SDPA (libsdpa-dev, SDPA 7.3):
// scalar and matrix decision variables, LMI blocks written as sums of
// L V R terms, solved as an SDPA problem, and every returned solution
// checked here again by the eigenvalues of each block.
//
// An LMI block is G(x) = G0 + sum_k x_k G_k of size n, symmetric, and is
// required to be negative definite (Sign::kNegative, G(x) <= -margin I) or
// positive definite (Sign::kPositive, G(x) >= margin I). SDPA's primal is
// min c^T x s.t. sum_k F_k x_k - F0 >= 0, so a negative block enters as
// F_k = -G_k, F0 = G0 + margin I.
#ifndef PG_SRC_LMI_LMI_H_
#define PG_SRC_LMI_LMI_H_

#include <Eigen/Core>
#include <string>
#include <vector>

namespace pg::lmi {

// a matrix decision variable: element (i, j) is the scalar variable
// index(i, j), or -1 for a structural zero
struct MatrixVar {
  int rows = 0, cols = 0;
  bool symmetric = false;
  std::vector<int> index;  // row-major, rows x cols
  int at(int i, int j) const { return index[i * cols + j]; }
};

enum class Sign { kNegative, kPositive };

class LmiBlock {
 public:
  LmiBlock(int size, Sign sign) : size_(size), sign_(sign) {}
  int size() const { return size_; }
  Sign sign() const { return sign_; }

  // block (r, c) of G += L V R, and its transpose at (c, r); with r == c
  // this adds L V R + (L V R)^T. Offsets are element offsets.
  void AddSym(int r, int c, const Eigen::MatrixXd& L, const MatrixVar& v,
              const Eigen::MatrixXd& R);
  // block (r, c) += x_k C, transpose mirrored (C symmetric when r == c)
  void AddScalar(int r, int c, int var, const Eigen::MatrixXd& C);
  // constant part: block (r, c) += C, mirrored likewise
  void AddConstant(int r, int c, const Eigen::MatrixXd& C);

  // G(x) as a dense matrix
  Eigen::MatrixXd Evaluate(const Eigen::VectorXd& x) const;

  struct Entry {
    int var;   // -1: the constant G0
    int i, j;  // i <= j
    double value;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  void Put(int var, int i, int j, double v);
  int size_;
  Sign sign_;
  std::vector<Entry> entries_;
};

struct SolveOptions {
  double margin = 1e-7;   // strictness, G <= -margin I
  double epsilon = 1e-7;  // SDPA's epsilonStar / epsilonDash
  int max_iterations = 200;
  bool verbose = false;
  bool stable = false;
  double lambda_star = 100;  // SDPA's initial point scale       // SDPA's
                             // PARAMETER_STABLE_BUT_SLOW
};

struct SolveResult {
  std::string status;  // SDPA's phase, e.g. "pdOPT"
  bool solver_optimal = false;
  Eigen::VectorXd x;     // decision variables
  double objective = 0;  // c^T x
  int iterations = 0;
  double seconds = 0;  // wall time of the solve
  // checked here: max eigenvalue of each negative block (min of each
  // positive block, negated), so all <= 0 means every LMI holds
  std::vector<double> worst_eigenvalue;
  bool verified = false;  // every block holds with the requested margin/2
};

class LmiProblem {
 public:
  int AddScalar();
  MatrixVar AddSymmetric(int n);
  MatrixVar AddFull(int rows, int cols);
  int num_variables() const { return num_vars_; }

  LmiBlock& AddBlock(int size, Sign sign);
  const std::vector<LmiBlock>& blocks() const { return blocks_; }
  // minimise sum c_k x_k
  void SetObjective(int var, double c);

  SolveResult Solve(const SolveOptions& options = {}) const;

 private:
  int num_vars_ = 0;
  std::vector<LmiBlock> blocks_;
  std::vector<std::pair<int, double>> objective_;
};

// value of a matrix variable in a solution
Eigen::MatrixXd ValueOf(const MatrixVar& v, const Eigen::VectorXd& x);

}  // namespace pg::lmi

#endif  // PG_SRC_LMI_LMI_H_
