#pragma once

#include <vector>

#include "engine/world/world.hpp"

namespace minav::world::internal {

/// A blocky person (legs, torso, arms, head) of the given height, feet at the origin, facing +x,
/// with textured clothing so that it carries image gradients. Appends to meshes/materials.
void build_person_mesh(double height_m, std::vector<Mesh>& meshes,
                       std::vector<Material>& materials);

/// Appends an axis-aligned box (centre, size) with outward normals and per-face UVs in metres.
void append_box(Mesh& mesh, const Eigen::Vector3f& centre, const Eigen::Vector3f& size);

}  // namespace minav::world::internal
