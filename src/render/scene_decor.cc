#include "src/render/scene_decor.h"

namespace pg {
namespace {

mjvGeom* NewGeom(mjvScene* scene) {
  if (scene->ngeom >= scene->maxgeom) return nullptr;
  return scene->geoms + scene->ngeom++;
}

}  // namespace

void AddDecorSphere(mjvScene* scene, const DecorPoint& p, double r,
                    const float rgba[4]) {
  mjvGeom* g = NewGeom(scene);
  if (!g) return;
  const mjtNum size[3] = {r, r, r};
  const mjtNum pos[3] = {p[0], p[1], p[2]};
  mjv_initGeom(g, mjGEOM_SPHERE, size, pos, nullptr, rgba);
  g->category = mjCAT_DECOR;
}

void AddDecorSegment(mjvScene* scene, const DecorPoint& a, const DecorPoint& b,
                     double width, const float rgba[4]) {
  mjvGeom* g = NewGeom(scene);
  if (!g) return;
  mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(g, mjGEOM_CAPSULE, width, a[0], a[1], a[2], b[0], b[1],
                    b[2]);
  g->category = mjCAT_DECOR;
}

}  // namespace pg
