// Leader-first-follower graphs by Henneberg construction (seed 002, section
// 5.1.1): start with the leader 0 and the first follower 1 (edge 1 -> 0:
// "1 senses 0"), then
//   vertex addition (i, j): a new vertex k with k -> i and k -> j;
//   edge split (a, b, c): remove a -> b, add k -> b, k -> c and a -> k.
// Every vertex but the leader (none) and the first follower (one) then
// has exactly two neighbours. Fig. 5.1's square: addition (1, 0), then
// split (2, 1, 0) (0-indexed: the seed's v3 -> v2 removed, v4 -> v1,
// v4 -> v2, v3 -> v4 added).
#ifndef CONTROLLERS_FORMATION_HENNEBERG_H_
#define CONTROLLERS_FORMATION_HENNEBERG_H_

#include <vector>

#include "controllers/formation/graph.h"

namespace pg::formation {

struct HennebergStep {
  enum class Kind { kVertexAddition, kEdgeSplit };
  Kind kind = Kind::kVertexAddition;
  int a = 0, b = 0, c = 0;  // addition: (a, b); split: (a, b, c)
};

// The directed graph after `steps`; throws pg::Error naming the step that
// refers to a missing vertex or edge, or splits a vertex without two
// neighbours.
Graph HennebergGraph(const std::vector<HennebergStep>& steps);

// The seed's steps for Fig. 5.1's square (4 agents).
std::vector<HennebergStep> SeedSquareSteps();
// n >= 2 agents: vertex additions onto the two previous vertices.
std::vector<HennebergStep> ChainSteps(int n);

}  // namespace pg::formation

#endif  // CONTROLLERS_FORMATION_HENNEBERG_H_
