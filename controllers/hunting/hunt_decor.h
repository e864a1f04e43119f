// Video decorations of a hunt (HuntView): the current encirclement
// vertices as small markers, the solid's edges as thin grey lines until it
// has formed, then as green lines between the hunters (mjvGeom, category
// decor; geoms past the scene's maxgeom are dropped).
#ifndef CONTROLLERS_HUNTING_HUNT_DECOR_H_
#define CONTROLLERS_HUNTING_HUNT_DECOR_H_

#include <mujoco/mujoco.h>

#include "controllers/hunting/hunt_view.h"

namespace pg::hunt {

// Adds the decorations for the current state of `view` to `scene`.
void DrawHunt(const HuntView& view, bool formed, mjvScene* scene);

}  // namespace pg::hunt

#endif  // CONTROLLERS_HUNTING_HUNT_DECOR_H_
