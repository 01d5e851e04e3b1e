#pragma once
// Spatial chunks of a mesh and view-frustum tests: the renderer draws static geometry chunk by
// chunk, skipping the chunks outside the view and drawing the others nearest first. Private to
// engine/render.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/world/world.hpp"

namespace minav::render::internal {

/// A run of a mesh's triangles that lie close together: indices [first_index, first_index +
/// index_count) of the reordered index list, and the bounding box of their vertices.
struct Chunk {
  std::size_t first_index = 0;
  std::size_t index_count = 0;
  Eigen::AlignedBox3f box;  ///< Mesh frame (the world frame for static geometry).
};

/// Reorders the mesh's triangles cell by cell of a horizontal grid of `cell_m` (each triangle in
/// the cell of its centroid; cells in a fixed order) and appends one chunk per non-empty cell to
/// `chunks`; cell_m <= 0 makes a single chunk. Each chunk gets its own contiguous vertices
/// (llvmpipe processes a draw's whole index range): `vertices` receives, for each new vertex, its
/// index in the mesh (vertices on a cell border are duplicated). Returns the new index list.
[[nodiscard]] std::vector<std::uint32_t> chunk_triangles(const world::Mesh& mesh, float cell_m,
                                                         std::vector<Chunk>& chunks,
                                                         std::vector<std::uint32_t>& vertices);

/// The six clip planes (n, d) of a view-projection matrix (Gribb & Hartmann): a point p is in
/// the view volume when n . p + d >= 0 for all of them.
[[nodiscard]] std::array<Eigen::Vector4f, 6> frustum_planes(const Eigen::Matrix4f& view_proj);

/// True when the box lies entirely on the outer side of one of the planes. Conservative: a box
/// near an edge of the frustum may be kept although it is not visible.
[[nodiscard]] bool outside(const std::array<Eigen::Vector4f, 6>& planes,
                           const Eigen::AlignedBox3f& box);

/// The axis-aligned box around the box transformed by the affine matrix m.
[[nodiscard]] Eigen::AlignedBox3f transformed(const Eigen::AlignedBox3f& box,
                                              const Eigen::Matrix4f& m);

}  // namespace minav::render::internal
