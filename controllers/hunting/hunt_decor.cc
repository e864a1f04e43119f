#include "controllers/hunting/hunt_decor.h"

#include "src/render/scene_decor.h"

namespace pg::hunt {
namespace {

using Vec = Eigen::Vector3d;

DecorPoint P(const Vec& v) { return {v.x(), v.y(), v.z()}; }

void AddSphere(mjvScene* scene, const Vec& p, double r, const float rgba[4]) {
  AddDecorSphere(scene, P(p), r, rgba);
}

void AddSegment(mjvScene* scene, const Vec& a, const Vec& b, double width,
                const float rgba[4]) {
  AddDecorSegment(scene, P(a), P(b), width, rgba);
}

}  // namespace

void DrawHunt(const HuntView& world, bool formed, mjvScene* scene) {
  const HuntPlanner& planner = world.planner();
  if (!world.hunting()) return;
  const int n = world.hunters();
  const std::vector<Vec> vertices = planner.Vertices(world.Position(n));
  static const float kVertex[4] = {1.0f, 0.85f, 0.1f, 0.6f};
  static const float kGhost[4] = {0.8f, 0.8f, 0.8f, 0.25f};
  static const float kEdge[4] = {0.1f, 1.0f, 0.2f, 0.9f};
  for (const Vec& v : vertices) AddSphere(scene, v, 0.015, kVertex);
  if (formed) {
    // hunter of each vertex, then the edges between the hunters
    std::vector<int> hunter_of(vertices.size(), -1);
    const std::vector<int>& assign = planner.assignment();
    for (int i = 0; i < n; ++i) hunter_of[assign[i]] = i;
    for (const auto& [a, b] : planner.edges()) {
      if (hunter_of[a] < 0 || hunter_of[b] < 0) continue;
      AddSegment(scene, world.Position(hunter_of[a]),
                 world.Position(hunter_of[b]), 0.006, kEdge);
    }
  } else {
    for (const auto& [a, b] : planner.edges()) {
      AddSegment(scene, vertices[a], vertices[b], 0.002, kGhost);
    }
  }
}

}  // namespace pg::hunt
