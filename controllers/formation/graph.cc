#include "controllers/formation/graph.h"

#include <algorithm>
#include <set>
#include <utility>

#include "src/sim/error.h"

namespace pg::formation {
namespace {

std::string EdgeName(const Edge& e, bool directed) {
  return std::to_string(e.i) + (directed ? "->" : "-") + std::to_string(e.j);
}

}  // namespace

Graph::Graph(int n, std::vector<Edge> edges, bool directed)
    : n_(n), directed_(directed), neighbours_(n > 0 ? n : 0) {
  if (n < 2) {
    throw Error("formation graph: needs at least 2 agents, got " +
                std::to_string(n));
  }
  std::set<std::pair<int, int>> seen;
  for (Edge e : edges) {
    if (e.i < 0 || e.i >= n || e.j < 0 || e.j >= n) {
      throw Error("formation graph: edge " + EdgeName(e, directed) +
                  " names an agent outside 0.." + std::to_string(n - 1));
    }
    if (e.i == e.j) {
      throw Error("formation graph: edge " + EdgeName(e, directed) +
                  " is a self-loop");
    }
    if (!directed && e.i > e.j) std::swap(e.i, e.j);
    if (!seen.insert({e.i, e.j}).second) {
      throw Error("formation graph: edge " + EdgeName(e, directed) +
                  " appears twice");
    }
    edges_.push_back(e);
    neighbours_[e.i].push_back(e.j);
    if (!directed) neighbours_[e.j].push_back(e.i);
  }
  for (auto& list : neighbours_) std::sort(list.begin(), list.end());
}

Graph Graph::Complete(int n) {
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) edges.push_back({i, j});
  }
  return Graph(n, std::move(edges));
}

Graph Graph::Cycle(int n) {
  std::vector<Edge> edges;
  for (int i = 0; i < n; ++i) edges.push_back({i, (i + 1) % n});
  if (n == 2) edges.pop_back();
  return Graph(n, std::move(edges));
}

bool Graph::HasEdge(int i, int j) const {
  if (i < 0 || i >= n_) return false;
  const auto& list = neighbours_[i];
  if (std::binary_search(list.begin(), list.end(), j)) return true;
  return false;
}

std::string Graph::Describe() const {
  std::string out;
  for (const Edge& e : edges_) {
    if (!out.empty()) out += ' ';
    out += EdgeName(e, directed_);
  }
  return out;
}

}  // namespace pg::formation
