#pragma once

#include "common/core/TriangleMesh.h"

namespace rmpd {

/** A cleaned copy of `mesh` for geometric queries: vertices closer than `tolerance` (snapped to a
 * grid of that size) become one, degenerate triangles are dropped, and a triangle found c times (in
 * either orientation) is kept max(1, c / 2) times.
 *
 * Why: SketchUp-made Collada files such as OMPL.app's export every face twice, once per side, so a
 * surface comes as a pair. For the parity of ray crossings (inside/outside of the signed distance
 * field) each surface must count once; but where two solids touch, their shared face is two
 * surfaces (two pairs), whose crossings must cancel. */
TriangleMesh weldMesh(const TriangleMesh& mesh, double tolerance);

}  // namespace rmpd
