#include "controllers/hunting/hungarian.h"

#include <cmath>
#include <limits>
#include <string>

#include "src/sim/error.h"

namespace pg::hunt {

Assignment SolveAssignment(const Eigen::MatrixXd& cost) {
  const int n = static_cast<int>(cost.rows());
  const int m = static_cast<int>(cost.cols());
  if (n > m) {
    throw pg::Error("SolveAssignment: " + std::to_string(n) +
                    " rows but only " + std::to_string(m) + " columns");
  }
  if (!cost.allFinite())
    throw pg::Error("SolveAssignment: non-finite cost entry");
  Assignment out;
  out.col_of_row.assign(n, -1);
  if (n == 0) return out;

  const double inf = std::numeric_limits<double>::infinity();
  // potentials: row_pot[i] + col_pot[j] <= cost(i, j), tight on matches.
  // index 0 of the column arrays is a virtual column holding the row being
  // inserted; rows are 1-based inside the loop.
  std::vector<double> row_pot(n + 1, 0.0), col_pot(m + 1, 0.0);
  std::vector<int> row_of_col(m + 1, 0), prev_col(m + 1, 0);
  for (int row = 1; row <= n; ++row) {
    row_of_col[0] = row;
    int col = 0;
    std::vector<double> slack(m + 1, inf);
    std::vector<char> visited(m + 1, 0);
    // grow a shortest-path tree of tight edges until a free column is hit
    do {
      visited[col] = 1;
      const int i = row_of_col[col];
      double delta = inf;
      int next = 0;
      for (int j = 1; j <= m; ++j) {
        if (visited[j]) continue;
        const double reduced = cost(i - 1, j - 1) - row_pot[i] - col_pot[j];
        if (reduced < slack[j]) {
          slack[j] = reduced;
          prev_col[j] = col;
        }
        if (slack[j] < delta) {
          delta = slack[j];
          next = j;
        }
      }
      // shift potentials so that the cheapest frontier edge becomes tight
      for (int j = 0; j <= m; ++j) {
        if (visited[j]) {
          row_pot[row_of_col[j]] += delta;
          col_pot[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      col = next;
    } while (row_of_col[col] != 0);
    // flip the augmenting path back to the virtual column
    while (col != 0) {
      const int back = prev_col[col];
      row_of_col[col] = row_of_col[back];
      col = back;
    }
  }
  for (int j = 1; j <= m; ++j) {
    if (row_of_col[j] != 0) out.col_of_row[row_of_col[j] - 1] = j - 1;
  }
  out.cost = AssignmentCost(cost, out.col_of_row);
  return out;
}

double AssignmentCost(const Eigen::MatrixXd& cost,
                      const std::vector<int>& col_of_row) {
  if (static_cast<int>(col_of_row.size()) != cost.rows()) {
    throw pg::Error(
        "AssignmentCost: assignment size differs from the cost rows");
  }
  std::vector<char> taken(cost.cols(), 0);
  double sum = 0.0;
  for (int i = 0; i < static_cast<int>(col_of_row.size()); ++i) {
    const int j = col_of_row[i];
    if (j < 0 || j >= cost.cols() || taken[j]) {
      throw pg::Error("AssignmentCost: column " + std::to_string(j) +
                      " of row " + std::to_string(i) +
                      " is out of range or used twice");
    }
    taken[j] = 1;
    sum += cost(i, j);
  }
  return sum;
}

}  // namespace pg::hunt
