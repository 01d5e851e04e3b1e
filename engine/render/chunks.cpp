#include "engine/render/chunks.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace minav::render::internal {

std::vector<std::uint32_t> chunk_triangles(const world::Mesh& m, float cell_m,
                                           std::vector<Chunk>& chunks,
                                           std::vector<std::uint32_t>& vertices) {
  const std::size_t n = m.indices.size() / 3;
  std::vector<std::pair<std::int64_t, std::uint32_t>> keyed(n);  // (cell, triangle)
  for (std::size_t t = 0; t < n; ++t) {
    std::int64_t key = 0;
    if (cell_m > 0.0f) {
      const Eigen::Vector3f c = (m.positions[m.indices[3 * t]] + m.positions[m.indices[3 * t + 1]] +
                                 m.positions[m.indices[3 * t + 2]]) /
                                3.0f;
      const auto ix = static_cast<std::int64_t>(std::floor(c.x() / cell_m));
      const auto iy = static_cast<std::int64_t>(std::floor(c.y() / cell_m));
      key = (ix + (1 << 20)) * (std::int64_t{1} << 22) + (iy + (1 << 20));
    }
    keyed[t] = {key, static_cast<std::uint32_t>(t)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint32_t> out;
  out.reserve(m.indices.size());
  vertices.clear();
  std::vector<std::size_t> owner(m.positions.size(), SIZE_MAX);  // Chunk holding its copy.
  std::vector<std::uint32_t> renamed(m.positions.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first)
      chunks.push_back(Chunk{out.size(), 0, Eigen::AlignedBox3f()});
    Chunk& c = chunks.back();
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.indices[3 * keyed[i].second + static_cast<std::size_t>(k)];
      if (owner[v] != chunks.size()) {
        owner[v] = chunks.size();
        renamed[v] = static_cast<std::uint32_t>(vertices.size());
        vertices.push_back(v);
      }
      out.push_back(renamed[v]);
      c.box.extend(m.positions[v]);
    }
    c.index_count += 3;
  }
  return out;
}

std::array<Eigen::Vector4f, 6> frustum_planes(const Eigen::Matrix4f& view_proj) {
  std::array<Eigen::Vector4f, 6> planes;
  for (int i = 0; i < 3; ++i) {
    planes[static_cast<std::size_t>(2 * i)] = (view_proj.row(3) + view_proj.row(i)).transpose();
    planes[static_cast<std::size_t>(2 * i + 1)] = (view_proj.row(3) - view_proj.row(i)).transpose();
  }
  return planes;
}

bool outside(const std::array<Eigen::Vector4f, 6>& planes, const Eigen::AlignedBox3f& box) {
  for (const Eigen::Vector4f& q : planes) {
    const Eigen::Vector3f n = q.head<3>();
    // The corner furthest along n: if even it is outside, the whole box is.
    const Eigen::Vector3f corner = (n.array() >= 0.0f).select(box.max(), box.min());
    if (n.dot(corner) + q.w() < 0.0f)
      return true;
  }
  return false;
}

Eigen::AlignedBox3f transformed(const Eigen::AlignedBox3f& box, const Eigen::Matrix4f& m) {
  Eigen::AlignedBox3f out;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f c = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(i));
    out.extend((m * c.homogeneous()).head<3>());
  }
  return out;
}

}  // namespace minav::render::internal
