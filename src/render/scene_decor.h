// Decorations drawn into a rendered scene (a Renderer's decorator): marker
// spheres and line segments as mjvGeom of category decor, world frame [m].
// Geoms past the scene's maxgeom are dropped.
#ifndef PG_RENDER_SCENE_DECOR_H_
#define PG_RENDER_SCENE_DECOR_H_

#include <mujoco/mujoco.h>

#include <array>

namespace pg {

using DecorPoint = std::array<double, 3>;

// A sphere of radius r [m] at p.
void AddDecorSphere(mjvScene* scene, const DecorPoint& p, double r,
                    const float rgba[4]);
// A capsule of `width` [m] from a to b.
void AddDecorSegment(mjvScene* scene, const DecorPoint& a, const DecorPoint& b,
                     double width, const float rgba[4]);

}  // namespace pg

#endif  // PG_RENDER_SCENE_DECOR_H_
