#include "controllers/formation/henneberg.h"

#include <algorithm>
#include <string>

#include "src/sim/error.h"

namespace pg::formation {

Graph HennebergGraph(const std::vector<HennebergStep>& steps) {
  std::vector<Edge> edges = {{1, 0}};
  int n = 2;
  for (size_t s = 0; s < steps.size(); ++s) {
    const HennebergStep& st = steps[s];
    const std::string where = "Henneberg step " + std::to_string(s + 1);
    auto exists = [&](int v) { return v >= 0 && v < n; };
    const int k = n++;
    if (st.kind == HennebergStep::Kind::kVertexAddition) {
      if (!exists(st.a) || !exists(st.b) || st.a == st.b) {
        throw Error(where + ": vertex addition needs two distinct vertices");
      }
      edges.push_back({k, st.a});
      edges.push_back({k, st.b});
      continue;
    }
    if (!exists(st.a) || !exists(st.b) || !exists(st.c) || st.b == st.c) {
      throw Error(where + ": edge split needs existing vertices a, b, c");
    }
    const auto out = std::count_if(edges.begin(), edges.end(),
                                   [&](const Edge& e) { return e.i == st.a; });
    auto it = std::find_if(edges.begin(), edges.end(), [&](const Edge& e) {
      return e.i == st.a && e.j == st.b;
    });
    if (it == edges.end() || out != 2) {
      throw Error(where + ": vertex " + std::to_string(st.a) +
                  " must have two neighbours, one of them " +
                  std::to_string(st.b));
    }
    edges.erase(it);
    edges.push_back({k, st.b});
    edges.push_back({k, st.c});
    edges.push_back({st.a, k});
  }
  return Graph(n, std::move(edges), /*directed=*/true);
}

std::vector<HennebergStep> SeedSquareSteps() {
  using K = HennebergStep::Kind;
  return {{K::kVertexAddition, 1, 0, 0}, {K::kEdgeSplit, 2, 1, 0}};
}

std::vector<HennebergStep> ChainSteps(int n) {
  std::vector<HennebergStep> steps;
  for (int k = 2; k < n; ++k)
    steps.push_back({HennebergStep::Kind::kVertexAddition, k - 1, k - 2, 0});
  return steps;
}

}  // namespace pg::formation
