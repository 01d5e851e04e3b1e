#include "engine/world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/image_stats.hpp"
#include "engine/render/renderer.hpp"
#include "engine/world/subdivide.hpp"
#include "engine/world/walker.hpp"
#include "tests/engine/render/obj_scene.hpp"

namespace {

using namespace minav;
using test::ObjMaterial;
using test::ObjQuad;

std::string shipped(const std::string& name) {
  return std::string(MINAV_SOURCE_DIR) + "/worlds/" + name + "/" + name + ".glb";
}

struct ShippedWorld {
  const char* name;
  Eigen::Vector3d min, max;                  // expected extent (z-up after conversion)
  std::vector<std::array<double, 3>> poses;  // x, y, yaw_deg along the taught path
};

const ShippedWorld kWorlds[] = {
    {"room",
     {0, 0, 0},
     {8, 6, 2.7},
     {{1.0, 1.5, 0}, {6.5, 1.5, 90}, {6.5, 4.5, 180}, {2.0, 4.5, 180}}},
    {"corridor", {0, -1.1, 0}, {30, 1.1, 2.6}, {{1.0, 0, 0}, {15, 0, 0}, {20, 0, 0}, {29, 0, 180}}},
    {"room_corridor",
     {-8, 0, 0},
     {8, 8.2, 2.7},
     {{1, 3, 0}, {5, 3, 90}, {5, 7.1, 180}, {-6.5, 7.1, 180}}},
    {"corridor_windows",
     {-12, -1.2, -1},
     {43, 7, 14},
     {{1, 0, 0}, {15, 0, 0}, {29.5, 0, 0}, {15, 0, 90}}},
};

TEST(ShippedWorlds, LoadRenderAndHaveCollision) {
  for (const ShippedWorld& sw : kWorlds) {
    SCOPED_TRACE(sw.name);
    const world::World w = world::load_world(shipped(sw.name));
    EXPECT_FALSE(w.default_lighting) << "lights come from KHR_lights_punctual";
    EXPECT_GE(w.lights.size(), 4u);
    for (const auto& l : w.lights)
      EXPECT_GT(l.position_m.z(), 2.0);  // y-up converted
    for (std::size_t i = 0; i < w.lights.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_GT((w.lights[i].position_m - w.lights[j].position_m).norm(), 0.1)
            << w.lights[i].name << " and " << w.lights[j].name << " coincide";
      }
    }
    EXPECT_TRUE(w.bounds_min.isApprox(sw.min, 1e-3) || (w.bounds_min - sw.min).norm() < 0.1)
        << w.bounds_min.transpose();
    EXPECT_LT((w.bounds_max - sw.max).norm(), 0.1) << w.bounds_max.transpose();
    // Collision: walls and furniture, never the floor.
    ASSERT_GT(w.collision.triangle_count(), 100u);
    for (std::size_t i = 0; i < w.collision.indices.size(); i += 3) {
      double top = -1e9;
      for (int j = 0; j < 3; ++j)
        top = std::max(top, w.collision.vertices[w.collision.indices[i + j]].z());
      ASSERT_GE(top, 0.01);
    }
    render::Renderer r(w, render::PinholeCamera::from_hfov(160, 120, 60.0));
    for (const auto& p : sw.poses) {
      const cv::Mat img = r.render_gray(render::planar_pose(p[0], p[1], p[2] * M_PI / 180.0) *
                                        render::CameraMount{}.X_RC());
      cv::Scalar mean, stddev;
      cv::meanStdDev(img, mean, stddev);
      const double h = render::image_entropy_bits(img);
      std::printf("%s at (%g, %g, %g deg): entropy %.2f bits, mean %.1f, std %.1f\n", sw.name, p[0],
                  p[1], p[2], h, mean[0], stddev[0]);
      EXPECT_GT(h, 5.0);
      EXPECT_GT(stddev[0], 15.0);
      EXPECT_GT(mean[0], 30.0);
      EXPECT_LT(mean[0], 225.0);
    }
  }
}

// Every surface of a shipped world faces where it is seen from: drawing the single-sided
// materials from their fronts only changes nothing but slivers where coplanar faces meet (which of
// two equal depths wins). A wall, poster or shelf facing the wrong way would be missing: tens
// of percent of the pixels.
TEST(ShippedWorlds, SurfacesFaceWhereTheyAreSeenFrom) {
  for (const ShippedWorld& sw : kWorlds) {
    SCOPED_TRACE(sw.name);
    const world::World w = world::load_world(shipped(sw.name));
    int single_sided = 0;
    for (const world::Material& m : w.materials)
      single_sided += m.double_sided ? 0 : 1;
    EXPECT_GT(single_sided, static_cast<int>(w.materials.size()) / 2);
    const auto camera = render::PinholeCamera::from_hfov(320, 240, 60.0);
    render::Renderer culled(w, camera);
    render::RenderOptions two_sided_options;
    two_sided_options.back_face_culling = false;
    render::Renderer two_sided(w, camera, two_sided_options);
    for (const auto& p : sw.poses) {
      for (const double turn_deg : {-60.0, 0.0, 60.0}) {
        const Eigen::Isometry3d X_WC =
            render::planar_pose(p[0], p[1], (p[2] + turn_deg) * M_PI / 180.0) *
            render::CameraMount{}.X_RC();
        cv::Mat differ;
        cv::compare(culled.render_gray(X_WC), two_sided.render_gray(X_WC), differ, cv::CMP_NE);
        const double fraction = cv::countNonZero(differ) / static_cast<double>(differ.total());
        EXPECT_LT(fraction, 0.01) << "at (" << p[0] << ", " << p[1] << ", " << p[2] + turn_deg
                                  << " deg)";
      }
    }
  }
}

TEST(WorldLoader, GltfIsConvertedFromYUp) {
  const world::World w = world::load_world(shipped("room"));
  // The whiteboard spot light looks down and towards -x in the world frame.
  bool found = false;
  for (const auto& l : w.lights) {
    if (l.name != "whiteboard_spot")
      continue;
    found = true;
    EXPECT_EQ(l.type, world::Light::Type::kSpot);
    EXPECT_NEAR(l.direction.x(), -0.6, 1e-3);
    EXPECT_NEAR(l.direction.z(), -0.8, 1e-3);
    EXPECT_NEAR(l.position_m.x(), 1.2, 1e-4);
    EXPECT_NEAR(l.position_m.y(), 4.0, 1e-4);
    EXPECT_NEAR(l.outer_cone_deg, 45.0, 1e-3);
  }
  EXPECT_TRUE(found);
  int textured = 0;
  for (const auto& m : w.materials)
    textured += !m.base_color_texture.empty();
  EXPECT_GT(textured, 8);
}

TEST(WorldLoader, ObjWithoutLightsGetsDefaultCeilingLighting) {
  const auto dir = test::test_dir("bare_obj");
  const std::string path = test::write_obj(
      dir, "bare",
      {ObjQuad{"floor_slab", "floor", {0, 0, 0}, {6, 0, 0}, {0, 4, 0}},
       ObjQuad{"wall", "paint", {0, 4, 0}, {6, 0, 0}, {0, 0, 2.5}},
       ObjQuad{"low_step", "paint", {1, 1, 0.005}, {0.5, 0, 0}, {0, 0.5, 0}}},
      {ObjMaterial{"floor", {0.5, 0.5, 0.5}, ""}, ObjMaterial{"paint", {0.8, 0.8, 0.8}, ""}});
  world::WorldOptions o;
  o.up_axis = world::UpAxis::kZ;
  const world::World w = world::load_world(path, o);
  EXPECT_TRUE(w.default_lighting);
  EXPECT_FALSE(w.lights.empty());
  // Only the wall collides: the floor by its name, the low quad by the z threshold.
  EXPECT_EQ(w.collision.triangle_count(), 2u);
  render::Renderer r(w, render::PinholeCamera::from_hfov(80, 60, 60.0));
  const cv::Mat img = r.render_gray(render::planar_pose(1.0, 2.0, 90.0 * M_PI / 180.0) *
                                    render::CameraMount{}.X_RC());
  EXPECT_GT(cv::mean(img)[0], 40.0);

  world::WorldOptions by_z = o;
  by_z.collision_exclude_names.clear();
  by_z.collision_floor_z_m = 0.01;
  EXPECT_EQ(world::load_world(path, by_z).collision.triangle_count(), 2u);
  by_z.collision_floor_z_m = -1.0;
  EXPECT_EQ(world::load_world(path, by_z).collision.triangle_count(), 6u);
}

// Seen under tests/fuzz/fuzz_world (out of memory): the default lighting put a light every 3 m of
// the world's extent, 10^8 of them for one triangle 30 km wide (a file in millimetres read as
// metres is as wide). It has at most 64 lights a side.
TEST(WorldLoader, DefaultLightingOfAHugeWorldStaysBounded) {
  const auto dir = test::test_dir("huge_obj");
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "huge.obj").string();
  std::ofstream(path) << "v 0 0 0\nv 30000 0 0\nv 0 0 30000\nf 1 2 3\n";
  world::WorldOptions o;
  o.max_render_edge_m = 0.0;  // the file's one triangle, unsplit
  const world::World w = world::load_world(path, o);
  EXPECT_TRUE(w.default_lighting);
  EXPECT_EQ(w.lights.size(), 64u * 64u);
  // A room keeps a light every 3 m or so.
  EXPECT_EQ(world::default_ceiling_lights({0, 0, 0}, {9, 6, 2.5}).size(), 6u);
}

// One triangle, counter-clockwise around its normal +z (glTF frame, y up), drawn by three nodes:
// as it is, mirrored by a negative scale, and with a double-sided material.
constexpr const char* kSidedGltf = R"({
  "asset": {"version": "2.0"},
  "buffers": [{"byteLength": 80, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAABAAIAAAA="}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 72, "byteLength": 6}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}],
  "materials": [{"name": "one_side"}, {"name": "both_sides", "doubleSided": true}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]},
             {"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 1}]}],
  "nodes": [{"mesh": 0}, {"mesh": 0, "scale": [-1, 1, 1], "translation": [3, 0, 0]},
            {"mesh": 1, "translation": [0, 0, 2]}],
  "scenes": [{"nodes": [0, 1, 2]}],
  "scene": 0
})";

TEST(WorldLoader, GltfMaterialsAreSingleSidedUnlessDoubleSided) {
  const auto dir = test::test_dir("sided_gltf");
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "sided.gltf").string();
  std::ofstream(path) << kSidedGltf;
  world::WorldOptions keep_triangles;
  keep_triangles.max_render_edge_m = 0.0;
  const world::World w = world::load_world(path, keep_triangles);
  int checked = 0;
  for (const world::Mesh& m : w.meshes) {
    const world::Material& material = w.materials[static_cast<std::size_t>(m.material)];
    if (material.name == "one_side") {
      EXPECT_FALSE(material.double_sided);
      EXPECT_EQ(m.indices.size(), 6u);  // the triangle and its mirror image
    } else {
      EXPECT_EQ(material.name, "both_sides");
      EXPECT_TRUE(material.double_sided);
    }
    // Each triangle still goes round counter-clockwise seen from its normal's side, the
    // mirrored one too.
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      const Eigen::Vector3f& a = m.positions[m.indices[t]];
      const Eigen::Vector3f& b = m.positions[m.indices[t + 1]];
      const Eigen::Vector3f& c = m.positions[m.indices[t + 2]];
      EXPECT_GT((b - a).cross(c - a).dot(m.normals[m.indices[t]]), 0.0f)
          << material.name << " triangle " << t / 3;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3);

  // OBJ has no such flag: its materials are seen from both sides.
  const std::string obj =
      test::write_obj(dir, "quad", {ObjQuad{"wall", "w", {0, 0, 0}, {1, 0, 0}, {0, 0, 1}}},
                      {ObjMaterial{"w", {1, 1, 1}, ""}});
  for (const world::Material& m : world::load_world(obj).materials)
    EXPECT_TRUE(m.double_sided) << m.name;
}

TEST(WorldLoader, MissingFilesNameTheFile) {
  try {
    (void)world::load_world("/nonexistent/world.glb");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/world.glb"), std::string::npos);
  }
  const auto dir = test::test_dir("missing_texture");
  const std::string path =
      test::write_obj(dir, "m", {ObjQuad{"wall", "w", {0, 0, 0}, {1, 0, 0}, {0, 0, 1}}},
                      {ObjMaterial{"w", {1, 1, 1}, "no_such_texture.png"}});
  try {
    (void)world::load_world(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_texture.png"), std::string::npos) << e.what();
  }
  const std::string corrupt = (dir / "corrupt.glb").string();
  std::ofstream(corrupt) << "glTF this is not a binary glTF";
  try {
    (void)world::load_world(corrupt);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt.glb"), std::string::npos) << e.what();
  }
}

// The InputError load_world gives for `path`, or "(loaded)".
std::string load_error(const std::string& path) {
  try {
    (void)world::load_world(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(loaded)";
}

// Vertices the renderer and the physics cannot take, and a texture name that is a folder, are
// input errors naming the file.
TEST(WorldLoader, NonFiniteVerticesAndFolderTexturesAreRefused) {
  const auto dir = test::test_dir("non_finite");
  std::filesystem::create_directories(dir);
  for (const char* vertex : {"nan 0 0", "1e39 0 0"}) {
    const std::string path = (dir / "bad.obj").string();
    std::ofstream(path) << "v " << vertex << "\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    const std::string error = load_error(path);
    EXPECT_NE(error.find(path + ": mesh "), std::string::npos) << error;
    EXPECT_NE(error.find("vertex 0 is not finite"), std::string::npos) << error;
  }
  std::filesystem::create_directories(dir / "folder.png");
  const std::string path =
      test::write_obj(dir, "m", {ObjQuad{"wall", "w", {0, 0, 0}, {1, 0, 0}, {0, 0, 1}}},
                      {ObjMaterial{"w", {1, 1, 1}, "folder.png"}});
  const std::string error = load_error(path);
  EXPECT_NE(error.find("folder.png: cannot read texture"), std::string::npos) << error;
  EXPECT_NE(error.find("is a folder"), std::string::npos) << error;
}

// room.glb with the first occurrence of `from` in its JSON replaced by `to` (the same length, so
// the chunk sizes stay right), written as NAME.glb.
std::string edited_room(const std::string& name, const std::string& from, const std::string& to) {
  std::ifstream in(shipped("room"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = bytes.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(from.size(), to.size());
  bytes.replace(at, from.size(), to);
  const auto dir = test::test_dir("edited_room");
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".glb")).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// A light of the file that cannot shine is left out with a warning; one whose cone is no cone is
// an input error naming the light.
TEST(WorldLoader, FileLightsThatCannotShineAreLeftOutOrRefused) {
  const std::size_t lights = world::load_world(shipped("room")).lights.size();
  const std::string dark = edited_room("dark", "\"intensity\":3.2", "\"intensity\":-32");
  EXPECT_EQ(world::load_world(dark).lights.size(), lights - 1);
  // glTF's widest cone, pi / 2, which assimp's float makes a hair over 90 degrees.
  const std::string widest = edited_room("widest", "\"outerConeAngle\":1.4835298641951802",
                                         "\"outerConeAngle\":1.5707963267948966");
  EXPECT_EQ(world::load_world(widest).lights.size(), lights);
  const std::string no_cone = edited_room("no_cone", "\"outerConeAngle\":1.4835298641951802",
                                          "\"outerConeAngle\":0.0000000000000000");
  const std::string error = load_error(no_cone);
  EXPECT_NE(error.find(no_cone + ": light 'ceiling_light_0': spot cone angles"), std::string::npos)
      << error;
}

TEST(WorldLoader, TexturesAreDecodedOnceAndTheFirstBadOneIsNamed) {
  const auto dir = test::test_dir("many_textures");
  std::filesystem::create_directories(dir);
  for (int i = 0; i < 4; ++i) {
    cv::Mat bgr(16, 8, CV_8UC3, cv::Scalar(10 * i, 20 * i, 30 * i));
    cv::imwrite((dir / ("t" + std::to_string(i) + ".png")).string(), bgr);
  }
  std::ofstream(dir / "broken.png") << "not a PNG";
  const std::vector<ObjQuad> quads = {ObjQuad{"a", "m0", {0, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                                      ObjQuad{"b", "m1", {1, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                                      ObjQuad{"c", "m2", {2, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                                      ObjQuad{"d", "m3", {3, 0, 0}, {1, 0, 0}, {0, 0, 1}},
                                      ObjQuad{"e", "m4", {4, 0, 0}, {1, 0, 0}, {0, 0, 1}}};
  // Five materials on four textures: m4 reuses m1's, and shares its pixels.
  const std::string good = test::write_obj(
      dir, "good", quads,
      {ObjMaterial{"m0", {1, 1, 1}, "t0.png"}, ObjMaterial{"m1", {1, 1, 1}, "t1.png"},
       ObjMaterial{"m2", {1, 1, 1}, "t2.png"}, ObjMaterial{"m3", {1, 1, 1}, "t3.png"},
       ObjMaterial{"m4", {1, 1, 1}, "t1.png"}});
  const world::World w = world::load_world(good);
  std::map<std::string, const world::Material*> by_name;
  for (const world::Material& m : w.materials)
    by_name[m.name] = &m;
  for (int i = 0; i < 4; ++i) {
    const world::Material& m = *by_name.at("m" + std::to_string(i));
    ASSERT_EQ(m.base_color_texture.size(), cv::Size(8, 16)) << m.name;
    // RGB: red is the third channel written above.
    EXPECT_EQ(m.base_color_texture.at<cv::Vec3b>(0, 0), cv::Vec3b(30 * i, 20 * i, 10 * i))
        << m.name;
  }
  EXPECT_EQ(by_name.at("m4")->base_color_texture.data, by_name.at("m1")->base_color_texture.data);

  // The first texture that cannot be read, in material order, is the one named.
  const std::string bad = test::write_obj(
      dir, "bad", quads,
      {ObjMaterial{"m0", {1, 1, 1}, "t0.png"}, ObjMaterial{"m1", {1, 1, 1}, "broken.png"},
       ObjMaterial{"m2", {1, 1, 1}, "t2.png"}, ObjMaterial{"m3", {1, 1, 1}, "missing.png"},
       ObjMaterial{"m4", {1, 1, 1}, "t3.png"}});
  try {
    (void)world::load_world(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot decode texture"), std::string::npos) << e.what();
  }
}

TEST(Walker, PoseIsAPureFunctionOfTime) {
  world::WalkerSpec s;
  s.waypoints_m = {{0, 0}, {4, 0}, {4, 3}};
  s.speed_mps = 1.0;
  s.start_time_s = 1.0;
  auto at = [&](double t) { return world::walker_pose(s, t); };
  EXPECT_TRUE(at(0.0).translation().isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_NEAR(at(3.0).translation().x(), 2.0, 1e-12);
  EXPECT_NEAR(at(6.0).translation().y(), 1.0, 1e-12);
  EXPECT_NEAR(at(6.0).translation().x(), 4.0, 1e-12);
  // Heading follows the segment: +y on the second one.
  EXPECT_TRUE(at(6.0).linear().col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // The end of an open path: standing still, no bobbing.
  EXPECT_TRUE(at(100.0).translation().isApprox(Eigen::Vector3d(4, 3, 0)));
  // Bobbing while walking, bounded by the amplitude.
  double max_z = 0.0;
  for (double t = 1.0; t < 8.0; t += 0.01)
    max_z = std::max(max_z, at(t).translation().z());
  EXPECT_GT(max_z, 0.9 * s.bob_amplitude_m);
  EXPECT_LE(max_z, s.bob_amplitude_m + 1e-12);
  // Same t, same pose (bit for bit), whatever was asked before.
  const Eigen::Isometry3d a = at(4.321);
  (void)at(7.0);
  EXPECT_EQ((a.matrix() - at(4.321).matrix()).norm(), 0.0);
  // Looping: back to the start after the closed length (4 + 3 + 5 = 12 m).
  s.loop = true;
  EXPECT_TRUE(at(13.0).translation().head<2>().isApprox(Eigen::Vector2d(0, 0), 1e-9));
  EXPECT_NEAR(at(15.0).translation().x(), 2.0, 1e-9);
}

TEST(Walker, InvalidSpecsAreRejected) {
  world::World w;
  world::WalkerSpec s;
  EXPECT_THROW(world::add_walker(w, s), InputError);
  s.waypoints_m = {{0, 0}};
  s.speed_mps = 0.0;
  EXPECT_THROW(world::add_walker(w, s), InputError);
  s.speed_mps = 1.0;
  world::add_walker(w, s);
  ASSERT_EQ(w.walkers.size(), 1u);
  EXPECT_FALSE(w.walkers[0].meshes.empty());
}

}  // namespace

namespace {

// A world in the wrong units (millimetres read as metres) must not be split without end.
TEST(Subdivide, StopsAtItsTriangleBudget) {
  minav::world::Mesh mesh;
  mesh.positions = {{0, 0, 0}, {5000, 0, 0}, {5000, 0, 2500}, {0, 0, 2500}};
  mesh.normals.assign(4, Eigen::Vector3f(0, -1, 0));
  mesh.uvs.assign(4, Eigen::Vector2f(0, 0));
  mesh.indices = {0, 1, 2, 0, 2, 3};
  EXPECT_FALSE(minav::world::internal::subdivide_long_edges(mesh, 0.75, 10000));
  EXPECT_LE(mesh.indices.size() / 3, 10000u);
  EXPECT_GT(mesh.indices.size() / 3, 10000u / 16);
  // A room-sized quad is split until no edge is longer than 0.75 m.
  minav::world::Mesh small;
  small.positions = {{0, 0, 0}, {3, 0, 0}, {3, 0, 2.5}, {0, 0, 2.5}};
  small.normals.assign(4, Eigen::Vector3f(0, -1, 0));
  small.uvs.assign(4, Eigen::Vector2f(0, 0));
  small.indices = {0, 1, 2, 0, 2, 3};
  EXPECT_TRUE(minav::world::internal::subdivide_long_edges(small, 0.75));
}

}  // namespace
