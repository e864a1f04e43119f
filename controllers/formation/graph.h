// Interaction graph of a multi-agent formation (seed 002, chapters 3-5).
// Agents are numbered 0..n-1. An undirected graph (chapters 3-4) stores
// each edge once as (i, j) with i < j and gives both agents each other as
// neighbours; a directed graph (chapter 5) stores (i, j) as "i senses j".
#ifndef CONTROLLERS_FORMATION_GRAPH_H_
#define CONTROLLERS_FORMATION_GRAPH_H_

#include <string>
#include <vector>

namespace pg::formation {

struct Edge {
  int i = 0;
  int j = 0;
};

class Graph {
 public:
  // Throws pg::Error naming the edge for an index outside [0, n), a
  // self-loop or a repeated edge, and for n < 2.
  Graph(int n, std::vector<Edge> edges, bool directed = false);

  // Every pair once (always infinitesimally bearing rigid).
  static Graph Complete(int n);
  // The cycle 0-1-...-(n-1)-0.
  static Graph Cycle(int n);

  int agents() const { return n_; }
  int edge_count() const { return static_cast<int>(edges_.size()); }
  bool directed() const { return directed_; }
  const std::vector<Edge>& edges() const { return edges_; }
  // Agents whose information agent i receives.
  const std::vector<int>& neighbours(int i) const { return neighbours_[i]; }
  bool HasEdge(int i, int j) const;
  // "0-1 1-2 2-0" (directed: "0->1 ...").
  std::string Describe() const;

 private:
  int n_;
  bool directed_;
  std::vector<Edge> edges_;
  std::vector<std::vector<int>> neighbours_;
};

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_GRAPH_H_
