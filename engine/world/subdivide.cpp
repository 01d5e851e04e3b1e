#include "engine/world/subdivide.hpp"

#include <map>
#include <utility>

namespace minav::world::internal {

bool subdivide_long_edges(Mesh& mesh, double max_edge_m, std::size_t max_triangles) {
  if (!(max_edge_m > 0.0))
    return true;
  const float max2 = static_cast<float>(max_edge_m * max_edge_m);
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
  auto too_long = [&](std::uint32_t a, std::uint32_t b) {
    return (mesh.positions[a] - mesh.positions[b]).squaredNorm() > max2;
  };
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto key = std::minmax(a, b);
    if (auto it = midpoints.find(key); it != midpoints.end())
      return it->second;
    const auto m = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(0.5f * (mesh.positions[a] + mesh.positions[b]));
    mesh.normals.push_back((mesh.normals[a] + mesh.normals[b]).normalized());
    mesh.uvs.push_back(0.5f * (mesh.uvs[a] + mesh.uvs[b]));
    midpoints.emplace(key, m);
    return m;
  };
  bool changed = true;
  for (int round = 0; changed && round < 16; ++round) {
    // A round at most quadruples the triangles.
    if (mesh.indices.size() / 3 > max_triangles / 4)
      return false;
    changed = false;
    std::vector<std::uint32_t> out;
    out.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      std::uint32_t v[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
      bool split[3];
      int n = 0;
      for (int e = 0; e < 3; ++e)
        n += split[e] = too_long(v[e], v[(e + 1) % 3]);
      if (n == 0) {
        out.insert(out.end(), {v[0], v[1], v[2]});
        continue;
      }
      changed = true;
      if (n == 3) {
        const std::uint32_t m0 = midpoint(v[0], v[1]), m1 = midpoint(v[1], v[2]),
                            m2 = midpoint(v[2], v[0]);
        out.insert(out.end(), {v[0], m0, m2, m0, v[1], m1, m2, m1, v[2], m0, m1, m2});
        continue;
      }
      // Rotate so that edge (v0, v1) is split (and, with two, edge (v1, v2) too).
      int r = 0;
      if (n == 1) {
        r = split[0] ? 0 : (split[1] ? 1 : 2);
      } else {
        r = !split[2] ? 0 : (!split[0] ? 1 : 2);
      }
      const std::uint32_t a = v[r], b = v[(r + 1) % 3], c = v[(r + 2) % 3];
      const std::uint32_t mab = midpoint(a, b);
      if (n == 1) {
        out.insert(out.end(), {a, mab, c, mab, b, c});
      } else {
        const std::uint32_t mbc = midpoint(b, c);
        out.insert(out.end(), {a, mab, c, mab, b, mbc, mab, mbc, c});
      }
    }
    mesh.indices = std::move(out);
  }
  return !changed;
}

}  // namespace minav::world::internal
