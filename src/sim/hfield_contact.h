#pragma once
// The tyre (sphere) against a terrain height field: one contact at the height field's closest
// point to the sphere centre, installed in MuJoCo's collision table in place of 2.2.2's own
// sphere-hfield test. Why (docs/design.md, "Terrain"): MuJoCo 2.2.2 collides a convex geom with a
// height field prism by prism (mjc_ConvexHField, general convex MPR per triangle prism), one
// contact per prism the sphere reaches, so the number of contacts under a tyre changes as it
// rolls, and MuJoCo's soft contacts do not add up to the force of one contact: two coincident
// contacts carry 4/3 of one's force at this tyre's solimp. Boxes joined end to end do the same at
// each join (the 16 % front-load dip on the old box ramp). The closest point of a triangulated
// surface moves continuously as the sphere rolls, so the depth, hence the force, is continuous,
// and its normal turns by at most the fold between two triangles (cell / curve radius).
#include <mujoco/mujoco.h>

namespace gs {

// Installs the function for every sphere-hfield pair of the process (idempotent; MuJoCo's
// collision table is global). Beyond the grid's edges the surface continues at the edge rows'
// heights, so a profile's level ends reach past the drawn field. Call before mj_step.
void installHFieldSphereContact();

// Clears the bounding-sphere filter of the model's height fields (geom_rbound = 0): the contact
// reaches past the grid's edges, where MuJoCo's filter would drop the pair.
void unboundHFields(mjModel* m);

}  // namespace gs
