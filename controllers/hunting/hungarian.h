// Linear assignment by the Hungarian method (Kuhn-Munkres with row and
// column potentials and shortest augmenting paths, O(n^2 m) for n rows and
// m >= n columns, O(n^3) when square).
#ifndef CONTROLLERS_HUNTING_HUNGARIAN_H_
#define CONTROLLERS_HUNTING_HUNGARIAN_H_

#include <Eigen/Dense>
#include <vector>

namespace pg::hunt {

struct Assignment {
  std::vector<int> col_of_row;  // column given to each row (all distinct)
  double cost = 0.0;            // sum of cost(i, col_of_row[i])
};

// Minimum-cost assignment of every row to a distinct column of `cost`
// (rows <= cols; in hunting, rows are hunters and columns vertices). Ties
// are broken towards lower column indices in a deterministic way. Throws
// pg::Error for rows > cols or a non-finite entry. An empty matrix gives an
// empty assignment.
Assignment SolveAssignment(const Eigen::MatrixXd& cost);

// Total cost of a given assignment (checks sizes and distinct columns).
double AssignmentCost(const Eigen::MatrixXd& cost,
                      const std::vector<int>& col_of_row);

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_HUNGARIAN_H_
