#include "engine/render/chunks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "engine/render/camera.hpp"

namespace {

using namespace minav;

// A row of n unit squares (two triangles each) along x, at z = 0.
world::Mesh strip(int n) {
  world::Mesh m;
  for (int i = 0; i <= n; ++i) {
    m.positions.emplace_back(static_cast<float>(i), 0.0f, 0.0f);
    m.positions.emplace_back(static_cast<float>(i), 1.0f, 0.0f);
  }
  for (int i = 0; i < n; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i);
    m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
  }
  return m;
}

// Each triangle as its three corner positions, sorted, for comparing triangle sets.
std::vector<std::array<float, 9>> triangles(const std::vector<Eigen::Vector3f>& positions,
                                            const std::vector<std::uint32_t>& indices) {
  std::vector<std::array<float, 9>> out;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    std::array<float, 9> tri{};
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c)
        tri[static_cast<std::size_t>(3 * k + c)] =
            positions[indices[t + static_cast<std::size_t>(k)]][c];
    }
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Chunks, EveryTriangleOnceInTheChunkOfItsCell) {
  const world::Mesh m = strip(6);  // x in [0, 6]
  std::vector<render::internal::Chunk> chunks;
  std::vector<std::uint32_t> vertices;
  const auto indices = render::internal::chunk_triangles(m, 2.0f, chunks, vertices);
  ASSERT_EQ(chunks.size(), 3u);  // cells x in [0,2), [2,4), [4,6)
  std::vector<Eigen::Vector3f> positions;
  for (const std::uint32_t v : vertices)
    positions.push_back(m.positions[v]);
  EXPECT_EQ(triangles(positions, indices), triangles(m.positions, m.indices));
  std::size_t covered = 0;
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    const auto& c = chunks[i];
    EXPECT_EQ(c.first_index, covered);
    covered += c.index_count;
    EXPECT_NEAR(c.box.min().x(), 2.0f * static_cast<float>(i), 1e-6f);
    EXPECT_NEAR(c.box.max().x(), 2.0f * static_cast<float>(i) + 2.0f, 1e-6f);
    // A chunk's indices stay within its own vertices.
    for (std::size_t k = c.first_index; k < c.first_index + c.index_count; ++k)
      EXPECT_TRUE(positions[indices[k]].x() >= c.box.min().x() - 1e-6f);
  }
  EXPECT_EQ(covered, m.indices.size());
  EXPECT_EQ(vertices.size(), 3u * 6u);  // border vertices duplicated: 3 chunks x 3 columns x 2

  std::vector<render::internal::Chunk> one;
  const auto same = render::internal::chunk_triangles(m, 0.0f, one, vertices);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].index_count, m.indices.size());
  EXPECT_EQ(same.size(), m.indices.size());
}

TEST(Chunks, FrustumKeepsWhatTheCameraCanSee) {
  const auto k = render::PinholeCamera::from_hfov(640, 480, 60.0);
  const Eigen::Matrix4f proj = render::projection_matrix(k, 0.05, 200.0);
  const Eigen::Isometry3d X_WC = render::planar_pose(0, 0, 0) * render::CameraMount{}.X_RC();
  const Eigen::Matrix4f view_proj = proj * X_WC.inverse().matrix().cast<float>();
  const auto planes = render::internal::frustum_planes(view_proj);
  auto box = [](float x, float y) {
    return Eigen::AlignedBox3f(Eigen::Vector3f(x - 0.1f, y - 0.1f, 0.3f),
                               Eigen::Vector3f(x + 0.1f, y + 0.1f, 0.6f));
  };
  EXPECT_FALSE(render::internal::outside(planes, box(3.0f, 0.0f)));   // ahead
  EXPECT_TRUE(render::internal::outside(planes, box(-3.0f, 0.0f)));   // behind
  EXPECT_TRUE(render::internal::outside(planes, box(1.0f, 3.0f)));    // far to the left (60 deg)
  EXPECT_FALSE(render::internal::outside(planes, box(3.0f, 1.5f)));   // left, inside 30 deg
  EXPECT_TRUE(render::internal::outside(planes, box(300.0f, 0.0f)));  // beyond the far plane

  Eigen::Matrix4f turn = Eigen::Matrix4f::Identity();  // 180 deg about z
  turn(0, 0) = turn(1, 1) = -1.0f;
  const auto moved = render::internal::transformed(box(-3.0f, 0.0f), turn);
  EXPECT_NEAR(moved.min().x(), 2.9f, 1e-5f);
  EXPECT_FALSE(render::internal::outside(planes, moved));
}

}  // namespace
