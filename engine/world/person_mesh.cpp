#include "engine/world/person_mesh.hpp"

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace minav::world::internal {

void append_box(Mesh& mesh, const Eigen::Vector3f& centre, const Eigen::Vector3f& size) {
  const Eigen::Vector3f h = 0.5f * size;
  // Each face: normal axis, sign; corners spanned by the two other axes.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int a = (axis + 1) % 3;
      const int b = (axis + 2) % 3;
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      const std::array<std::array<float, 2>, 4> corners{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
      for (const auto& c : corners) {
        Eigen::Vector3f p = centre;
        p[axis] += sign * h[axis];
        p[a] += c[0] * h[a];
        p[b] += c[1] * h[b];
        mesh.positions.push_back(p);
        mesh.normals.push_back(n);
        mesh.uvs.emplace_back((c[0] + 1.0f) * h[a], (c[1] + 1.0f) * h[b]);
      }
      // Counter-clockwise seen from outside.
      if (sign > 0) {
        mesh.indices.insert(mesh.indices.end(),
                            {base, base + 1, base + 2, base, base + 2, base + 3});
      } else {
        mesh.indices.insert(mesh.indices.end(),
                            {base, base + 2, base + 1, base, base + 3, base + 2});
      }
    }
  }
}

namespace {

// A plaid pattern (stripes at two scales) so the clothing is not a uniform patch.
cv::Mat plaid_texture(const cv::Vec3b& a, const cv::Vec3b& b) {
  cv::Mat tex(64, 64, CV_8UC3);
  for (int y = 0; y < tex.rows; ++y) {
    for (int x = 0; x < tex.cols; ++x) {
      const bool coarse = ((x / 16) + (y / 16)) % 2 == 0;
      const bool fine = (x % 8) < 2 || (y % 8) < 2;
      cv::Vec3f c = coarse ? cv::Vec3f(a) : cv::Vec3f(b);
      if (fine)
        c *= 0.6f;
      tex.at<cv::Vec3b>(y, x) = cv::Vec3b(c);
    }
  }
  return tex;
}

}  // namespace

void build_person_mesh(double height_m, std::vector<Mesh>& meshes,
                       std::vector<Material>& materials) {
  const float s = static_cast<float>(height_m / 1.75);
  const int first = static_cast<int>(materials.size());
  Material shirt;
  shirt.name = "walker_shirt";
  shirt.base_color_texture = plaid_texture({200, 60, 50}, {240, 220, 200});
  Material trousers;
  trousers.name = "walker_trousers";
  trousers.base_color_texture = plaid_texture({40, 50, 110}, {70, 80, 140});
  Material skin;
  skin.name = "walker_skin";
  skin.base_color = {0.85f, 0.65f, 0.5f};
  materials.push_back(shirt);
  materials.push_back(trousers);
  materials.push_back(skin);

  Mesh top;
  top.name = "walker_top";
  top.material = first;
  append_box(top, Eigen::Vector3f(0, 0, 1.17f) * s, Eigen::Vector3f(0.24f, 0.42f, 0.56f) * s);
  append_box(top, Eigen::Vector3f(0, 0.26f, 1.15f) * s, Eigen::Vector3f(0.1f, 0.1f, 0.58f) * s);
  append_box(top, Eigen::Vector3f(0, -0.26f, 1.15f) * s, Eigen::Vector3f(0.1f, 0.1f, 0.58f) * s);
  Mesh legs;
  legs.name = "walker_legs";
  legs.material = first + 1;
  append_box(legs, Eigen::Vector3f(0, 0.1f, 0.45f) * s, Eigen::Vector3f(0.16f, 0.15f, 0.9f) * s);
  append_box(legs, Eigen::Vector3f(0, -0.1f, 0.45f) * s, Eigen::Vector3f(0.16f, 0.15f, 0.9f) * s);
  Mesh head;
  head.name = "walker_head";
  head.material = first + 2;
  append_box(head, Eigen::Vector3f(0, 0, 1.6f) * s, Eigen::Vector3f(0.2f, 0.18f, 0.26f) * s);
  meshes.push_back(std::move(top));
  meshes.push_back(std::move(legs));
  meshes.push_back(std::move(head));
}

}  // namespace minav::world::internal
