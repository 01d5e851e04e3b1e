#pragma once

#include "engine/world/world.hpp"

namespace minav::world::internal {

/// Splits every triangle edge longer than max_edge_m at its midpoint (repeatedly), so that
/// per-vertex lighting has vertices close enough together. Edges are split by a rule that
/// depends on the edge alone and midpoints are shared, so neighbouring triangles stay watertight.
void subdivide_long_edges(Mesh& mesh, double max_edge_m);

}  // namespace minav::world::internal
