#pragma once
// A loaded world: triangle meshes grouped by material, materials with their textures, lights,
// walkers and the static collision triangles for the physics. Frame: x forward, y left, z up,
// metres. No assimp or OpenGL type appears here.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/world/walker.hpp"

namespace minav::world {

/// A diffuse material, optionally emissive. Textures are 8-bit RGB (channel order R, G, B);
/// an empty texture means the constant factor alone.
struct Material {
  std::string name;
  Eigen::Vector3f base_color{1.0f, 1.0f, 1.0f};  ///< Multiplies the base-colour texture.
  cv::Mat base_color_texture;                    ///< CV_8UC3, RGB order, or empty.
  Eigen::Vector3f emissive{0.0f, 0.0f, 0.0f};    ///< Multiplies the emissive texture.
  cv::Mat emissive_texture;                      ///< CV_8UC3, RGB order, or empty.
  /// Seen from both sides. A single-sided material shows only the front of its triangles, the
  /// side from which their vertices go round counter-clockwise; the renderer skips the backs.
  bool double_sided = true;

  [[nodiscard]] bool is_emissive() const { return emissive.maxCoeff() > 0.0f; }
};

/// Triangles of one material in world coordinates (all node transforms applied).
struct Mesh {
  std::string name;
  int material = 0;  ///< Index into World::materials.
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  ///< Unit, one per position.
  std::vector<Eigen::Vector2f> uvs;      ///< One per position (zero when the file has none).
  std::vector<std::uint32_t> indices;    ///< Three per triangle.
};

/// A punctual light. Brightness model of the renderer: a white diffuse surface at distance d
/// facing the light gets the value intensity / d^2 (1.0 is full white before the lighting scale).
struct Light {
  enum class Type { kPoint, kSpot };
  std::string name;
  Type type = Type::kPoint;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  ///< Spot axis (unit), world frame.
  Eigen::Vector3f color{1.0f, 1.0f, 1.0f};
  double intensity = 1.0;
  double range_m = 0.0;          ///< 0: unlimited.
  double inner_cone_deg = 30.0;  ///< Spot: full intensity inside this half-angle.
  double outer_cone_deg = 45.0;  ///< Spot: zero outside this half-angle.
};

/// Static triangles for the physics engine (world frame, metres): three indices per triangle.
struct CollisionMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::uint32_t> indices;

  [[nodiscard]] std::size_t triangle_count() const { return indices.size() / 3; }
};

/// Which axis of the file points up. glTF 2.0 is y-up by specification; OBJ has no convention
/// and most tools (Blender's default export) write it y-up too.
enum class UpAxis { kY, kZ };

/// Options of load_world().
struct WorldOptions {
  UpAxis up_axis = UpAxis::kY;
  /// Metres per file unit (0.001 for a file in millimetres).
  double scale = 1.0;
  /// Draw every surface from both sides; otherwise glTF's doubleSided flags decide, and other
  /// formats are drawn from both sides.
  bool two_sided = false;
  /// When non-empty, these lights replace the file's lights (a scenario's `lights` list).
  std::vector<Light> lights;
  /// Multiplies every light intensity read from the file (for worlds exported with other units).
  double file_light_scale = 1.0;
  /// Ambient term (a white diffuse surface reads ambient before the lighting scale); when unset,
  /// the world's README value (extras of the glTF scene) or 0.25.
  std::optional<double> ambient;
  /// Nodes, meshes or materials whose name contains one of these (case-insensitive) stay out of
  /// the collision triangles: the floor is a plane in the physics.
  std::vector<std::string> collision_exclude_names{"floor"};
  /// Triangles entirely below this height also stay out of the collision (floor geometry).
  double collision_floor_z_m = 0.01;
  /// Triangle edges longer than this are split for rendering (per-vertex lighting needs
  /// vertices about this close); 0 keeps the file's triangles. Collision keeps the originals.
  double max_render_edge_m = 0.75;
  /// Walkers to add (people walking along polylines).
  std::vector<WalkerSpec> walkers;
};

/// A person mesh and its motion.
struct Walker {
  WalkerSpec spec;
  std::vector<Mesh> meshes;  ///< In the walker's own frame (feet at the origin, facing +x).
  std::vector<Material> materials;
};

/// Everything the renderer and the physics need from a world file.
struct World {
  std::string source_path;
  std::vector<Material> materials;
  std::vector<Mesh> meshes;  ///< One per material that has triangles.
  std::vector<Light> lights;
  double ambient = 0.25;
  CollisionMesh collision;
  std::vector<Walker> walkers;
  Eigen::Vector3d bounds_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d bounds_max = Eigen::Vector3d::Zero();
  bool default_lighting = false;  ///< True when the lights are the default ceiling lighting.

  /// Number of triangles of all meshes (walkers excluded).
  [[nodiscard]] std::size_t triangle_count() const;
};

/// Loads a world file (glTF 2.0 .gltf/.glb, OBJ+MTL, or anything assimp reads) with its textures.
/// Lights: options.lights if given, else the file's (glTF KHR_lights_punctual), else a default
/// ceiling lighting over the world's extent. Throws minav::InputError naming the file and the
/// reason when the file or one of its textures cannot be read.
[[nodiscard]] World load_world(const std::string& path, const WorldOptions& options = {});

/// Adds a walker with the built-in person mesh (or spec.mesh_path when set).
void add_walker(World& world, const WalkerSpec& spec);

/// The default ceiling lighting for a box: point lights on a grid of about 3 m at the ceiling.
[[nodiscard]] std::vector<Light> default_ceiling_lights(const Eigen::Vector3d& bounds_min,
                                                        const Eigen::Vector3d& bounds_max);

}  // namespace minav::world
