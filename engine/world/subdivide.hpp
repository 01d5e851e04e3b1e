#pragma once

#include "engine/world/world.hpp"

namespace minav::world::internal {

/// Splits every triangle edge longer than max_edge_m at its midpoint (repeatedly), so that
/// per-vertex lighting has vertices close enough together. Edges are split by a rule that
/// depends on the edge alone and midpoints are shared, so neighbouring triangles stay watertight.
/// A round that could take the mesh past `max_triangles` is not started (a world in the wrong
/// units would otherwise be split without end): returns false when edges longer than
/// max_edge_m remain.
bool subdivide_long_edges(Mesh& mesh, double max_edge_m, std::size_t max_triangles = 1000000);

}  // namespace minav::world::internal
