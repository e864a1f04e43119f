// Real polynomials stored as coefficient vectors, highest power first (the
// MATLAB convention): p = [p0, p1, ..., pn] means p0 s^n + p1 s^(n-1) + ... +
// pn. The variable is the Laplace variable s in rad/s unless a caller says
// otherwise; the helpers themselves are unit-free.
#ifndef PG_LINSYS_POLYNOMIAL_H_
#define PG_LINSYS_POLYNOMIAL_H_

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace pg::linsys {

// Degree of `p` after ignoring exactly-zero leading coefficients; -1 for the
// zero polynomial (all coefficients zero or empty).
int PolyDegree(const Eigen::VectorXd& p);

// Removes leading coefficients whose magnitude is <= rel_tol * max|p_i|.
// The zero polynomial becomes the single coefficient [0].
Eigen::VectorXd PolyTrim(const Eigen::VectorXd& p, double rel_tol = 0.0);

// Horner evaluation at a complex point.
std::complex<double> PolyEval(const Eigen::VectorXd& p, std::complex<double> s);

// Product and sum of two polynomials (sum aligns the constant terms).
Eigen::VectorXd PolyMul(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
Eigen::VectorXd PolyAdd(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// Roots via the eigenvalues of the companion matrix. Leading zeros are
// trimmed first; a constant polynomial has no roots.
std::vector<std::complex<double>> PolyRoots(const Eigen::VectorXd& p);

// Monic real polynomial with the given roots (complex roots must come in
// conjugate pairs; the tiny imaginary residue of the product is dropped).
Eigen::VectorXd PolyFromRoots(const std::vector<std::complex<double>>& roots);

}  // namespace pg::linsys

#endif  // PG_LINSYS_POLYNOMIAL_H_
