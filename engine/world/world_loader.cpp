// load_world(): assimp scene -> minav::world::World (z-up, one mesh per material, collision).
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <atomic>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/error.hpp"
#include "core/image_file.hpp"
#include "core/log.hpp"
#include "engine/world/person_mesh.hpp"
#include "engine/world/subdivide.hpp"
#include "engine/world/world.hpp"

namespace minav::world {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool name_matches(const std::vector<std::string>& patterns, const std::string& name) {
  const std::string l = lower(name);
  return std::any_of(patterns.begin(), patterns.end(), [&](const std::string& p) {
    return !p.empty() && l.find(lower(p)) != std::string::npos;
  });
}

// glTF 2.0 (.gltf, .glb): its materials say whether they are double-sided.
bool is_gltf(const std::string& path) {
  const std::string extension = lower(fs::path(path).extension().string());
  return extension == ".gltf" || extension == ".glb";
}

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d e;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c)
      e(r, c) = m[r][c];
  }
  return e;
}

// The file's frame to the world frame (x forward, y left, z up, metres). A y-up file maps as
// (x, y, z)_file -> (x, -z, y)_world, the same as Blender's glTF importer; then the file's
// units are scaled to metres.
Eigen::Matrix4d file_to_world(UpAxis up, double scale) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  if (up == UpAxis::kY) {
    t.topLeftCorner<3, 3>() << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  }
  t.topLeftCorner<3, 3>() *= scale;
  return t;
}

class Loader {
 public:
  Loader(const std::string& path, const WorldOptions& options)
      : path_(path), options_(options), dir_(fs::path(path).parent_path()), gltf_(is_gltf(path)) {}

  World load() {
    if (const std::string why = unreadable_file_reason(path_); !why.empty())
      throw InputError(where_what(path_, "cannot read world file: " + why));
    Assimp::Importer importer;
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene =
        importer.ReadFile(path_, aiProcess_Triangulate | aiProcess_GenNormals |
                                     aiProcess_SortByPType | aiProcess_JoinIdenticalVertices);
    if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 ||
        scene->mRootNode == nullptr) {
      const std::string why = importer.GetErrorString();
      throw InputError(where_what(
          path_,
          "cannot load world: " +
              (why.empty()
                   ? std::string("the importer found no complete scene in it (expected a mesh "
                                 "file such as glTF 2.0 or OBJ with triangles)")
                   : why)));
    }
    scene_ = scene;
    world_.source_path = path_;
    decode_textures();
    load_materials();
    buckets_.resize(world_.materials.size());
    visit(scene->mRootNode, file_to_world(options_.up_axis, options_.scale));
    for (std::size_t m = 0; m < buckets_.size(); ++m) {
      if (buckets_[m].indices.empty())
        continue;
      buckets_[m].material = static_cast<int>(m);
      buckets_[m].name = world_.materials[m].name;
      // Unlit surfaces (black base colour: emissive windows, skies) need no lighting vertices.
      if (world_.materials[m].base_color.maxCoeff() > 0.0f) {
        if (!internal::subdivide_long_edges(buckets_[m], options_.max_render_edge_m)) {
          log::warning(path_ + ": material '" + world_.materials[m].name + "': edges longer than " +
                       number_text(options_.max_render_edge_m) + " m remain after splitting to " +
                       std::to_string(buckets_[m].indices.size() / 3) +
                       " triangles; its lighting is coarser (is the world's scale right?)");
        }
      }
      world_.meshes.push_back(std::move(buckets_[m]));
    }
    if (world_.meshes.empty())
      throw InputError(where_what(path_, "the world has no triangles"));
    compute_bounds();
    load_lights();
    world_.ambient = options_.ambient.value_or(0.25);
    for (const WalkerSpec& spec : options_.walkers)
      add_walker(world_, spec);
    return std::move(world_);
  }

 private:
  // The base colour texture of a material (glTF's base colour, else the diffuse one), if any.
  static std::optional<aiString> base_texture(const aiMaterial* am) {
    aiString tex;
    if (am->GetTexture(aiTextureType_BASE_COLOR, 0, &tex) == AI_SUCCESS ||
        am->GetTexture(aiTextureType_DIFFUSE, 0, &tex) == AI_SUCCESS) {
      return tex;
    }
    return std::nullopt;
  }
  static std::optional<aiString> emissive_texture(const aiMaterial* am) {
    aiString tex;
    if (am->GetTexture(aiTextureType_EMISSIVE, 0, &tex) == AI_SUCCESS)
      return tex;
    return std::nullopt;
  }

  // Decodes every texture the materials use into textures_, on this thread and one more: about
  // 70 ms of decoding for room_corridor's on one core; load_texture() looks them up. A
  // texture that cannot be read throws, the first one in material order as when they were
  // decoded one by one.
  void decode_textures() {
    std::vector<std::string> keys;
    const auto add = [&](const std::optional<aiString>& ref) {
      if (ref && std::find(keys.begin(), keys.end(), ref->C_Str()) == keys.end())
        keys.emplace_back(ref->C_Str());
    };
    for (unsigned i = 0; i < scene_->mNumMaterials; ++i) {
      add(base_texture(scene_->mMaterials[i]));
      add(emissive_texture(scene_->mMaterials[i]));
    }
    std::vector<cv::Mat> decoded(keys.size());
    std::vector<std::exception_ptr> errors(keys.size());
    std::atomic<std::size_t> next{0};
    const auto work = [&] {
      for (std::size_t i = next++; i < keys.size(); i = next++) {
        try {
          decoded[i] = decode_texture(keys[i]);
        } catch (...) {
          errors[i] = std::current_exception();
        }
      }
    };
    if (keys.size() > 1) {
      std::thread helper(work);
      work();
      helper.join();
    } else {
      work();
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (errors[i])
        std::rethrow_exception(errors[i]);
      textures_[keys[i]] = decoded[i];
    }
  }

  // A texture of a material, decoded by decode_textures().
  const cv::Mat& load_texture(const aiString& ref) const { return textures_.at(ref.C_Str()); }

  // Reads and decodes one texture (embedded or a file next to the world) as RGB. Thread-safe.
  cv::Mat decode_texture(const std::string& key) const {
    cv::Mat bgr;
    std::string source;
    if (const aiTexture* embedded = scene_->GetEmbeddedTexture(key.c_str())) {
      source = path_ + " (embedded texture " + key + ")";
      if (embedded->mHeight == 0) {
        bgr = io::decode_image(
            {reinterpret_cast<const std::uint8_t*>(embedded->pcData), embedded->mWidth},
            io::ImageMode::kColor);
      } else {
        // Raw ARGB8888 texels (aiTexel is b, g, r, a).
        const cv::Mat bgra(static_cast<int>(embedded->mHeight), static_cast<int>(embedded->mWidth),
                           CV_8UC4, const_cast<aiTexel*>(embedded->pcData));
        cv::cvtColor(bgra, bgr, cv::COLOR_BGRA2BGR);
      }
    } else {
      std::string rel = key;
      std::replace(rel.begin(), rel.end(), '\\', '/');
      const fs::path file = fs::path(rel).is_absolute() ? fs::path(rel) : dir_ / rel;
      source = file.string();
      if (const std::string why = unreadable_file_reason(file); !why.empty()) {
        throw InputError(
            where_what(source, "cannot read texture (referenced by " + path_ + "): " + why));
      }
      bgr = io::read_image(file, io::ImageMode::kColor);
    }
    if (bgr.empty()) {
      throw InputError(where_what(source, "cannot decode texture (not a readable image)"));
    }
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return rgb;
  }

  void load_materials() {
    for (unsigned i = 0; i < scene_->mNumMaterials; ++i) {
      const aiMaterial* am = scene_->mMaterials[i];
      Material m;
      aiString name;
      if (am->Get(AI_MATKEY_NAME, name) == AI_SUCCESS)
        m.name = name.C_Str();
      aiColor4D color;
      if (am->Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS ||
          am->Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
        m.base_color = {color.r, color.g, color.b};
      }
      if (const std::optional<aiString> tex = base_texture(am))
        m.base_color_texture = load_texture(*tex);
      aiColor3D emissive(0, 0, 0);
      if (am->Get(AI_MATKEY_COLOR_EMISSIVE, emissive) == AI_SUCCESS) {
        m.emissive = {emissive.r, emissive.g, emissive.b};
      }
      float strength = 1.0f;
      if (am->Get(AI_MATKEY_EMISSIVE_INTENSITY, strength) == AI_SUCCESS)
        m.emissive *= strength;
      if (const std::optional<aiString> tex = emissive_texture(am))
        m.emissive_texture = load_texture(*tex);
      // glTF materials are single-sided unless marked doubleSided. Other formats have no such
      // flag that assimp reports reliably: their triangles are drawn from both sides.
      int two_sided = 0;
      m.double_sided = options_.two_sided || !gltf_ ||
                       (am->Get(AI_MATKEY_TWOSIDED, two_sided) == AI_SUCCESS && two_sided != 0);
      world_.materials.push_back(std::move(m));
    }
  }

  void visit(const aiNode* node, const Eigen::Matrix4d& parent) {
    const Eigen::Matrix4d transform = parent * to_eigen(node->mTransformation);
    const Eigen::Matrix3d normal_matrix = transform.topLeftCorner<3, 3>().inverse().transpose();
    // A mirroring transform turns the fronts of triangles to their backs; reversing the order
    // of their vertices turns them back (glTF 2.0, 3.7.4).
    const bool mirrored = transform.topLeftCorner<3, 3>().determinant() < 0.0;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* am = scene_->mMeshes[node->mMeshes[k]];
      if ((am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0)
        continue;
      Mesh& bucket = buckets_[am->mMaterialIndex];
      const auto base = static_cast<std::uint32_t>(bucket.positions.size());
      std::vector<Eigen::Vector3d> world_positions(am->mNumVertices);
      for (unsigned v = 0; v < am->mNumVertices; ++v) {
        const aiVector3D& p = am->mVertices[v];
        world_positions[v] = (transform * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>();
        const Eigen::Vector3f position = world_positions[v].cast<float>();
        if (!position.allFinite()) {
          throw InputError(where_what(
              path_, "mesh '" + std::string(am->mName.C_Str()) + "': vertex " + std::to_string(v) +
                         " is not finite in the world frame (a NaN or infinite coordinate, or "
                         "one beyond the range of a float after its node's transform)"));
        }
        bucket.positions.push_back(position);
        Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
        if (am->mNormals != nullptr) {
          n = (normal_matrix *
               Eigen::Vector3d(am->mNormals[v].x, am->mNormals[v].y, am->mNormals[v].z))
                  .normalized();
        }
        bucket.normals.push_back(n.cast<float>());
        if (am->mTextureCoords[0] != nullptr) {
          bucket.uvs.emplace_back(am->mTextureCoords[0][v].x, am->mTextureCoords[0][v].y);
        } else {
          bucket.uvs.emplace_back(0.0f, 0.0f);
        }
      }
      const std::string material_name = world_.materials[am->mMaterialIndex].name;
      const bool excluded = name_matches(options_.collision_exclude_names, node->mName.C_Str()) ||
                            name_matches(options_.collision_exclude_names, am->mName.C_Str()) ||
                            name_matches(options_.collision_exclude_names, material_name);
      auto& col = world_.collision;
      for (unsigned f = 0; f < am->mNumFaces; ++f) {
        const aiFace& face = am->mFaces[f];
        if (face.mNumIndices != 3)
          continue;
        for (const unsigned j :
             mirrored ? std::array<unsigned, 3>{0, 2, 1} : std::array<unsigned, 3>{0, 1, 2})
          bucket.indices.push_back(base + face.mIndices[j]);
        if (excluded)
          continue;
        const double top =
            std::max({world_positions[face.mIndices[0]].z(), world_positions[face.mIndices[1]].z(),
                      world_positions[face.mIndices[2]].z()});
        if (top < options_.collision_floor_z_m)
          continue;
        for (unsigned j = 0; j < 3; ++j) {
          col.indices.push_back(static_cast<std::uint32_t>(col.vertices.size()));
          col.vertices.push_back(world_positions[face.mIndices[j]]);
        }
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c)
      visit(node->mChildren[c], transform);
  }

  void compute_bounds() {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
    Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
    for (const Mesh& m : world_.meshes) {
      for (const auto& p : m.positions) {
        lo = lo.cwiseMin(p.cast<double>());
        hi = hi.cwiseMax(p.cast<double>());
      }
    }
    world_.bounds_min = lo;
    world_.bounds_max = hi;
  }

  Eigen::Matrix4d node_transform(const aiNode* node) const {
    Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
    for (const aiNode* n = node; n != nullptr; n = n->mParent) {
      t = to_eigen(n->mTransformation) * t;
    }
    return file_to_world(options_.up_axis, options_.scale) * t;
  }

  void load_lights() {
    if (!options_.lights.empty()) {
      world_.lights = options_.lights;
      return;
    }
    for (unsigned i = 0; i < scene_->mNumLights; ++i) {
      const aiLight* al = scene_->mLights[i];
      if (al->mType != aiLightSource_POINT && al->mType != aiLightSource_SPOT) {
        log::warning(path_ + ": light '" + al->mName.C_Str() +
                     "' is neither a point nor a spot light; ignored");
        continue;
      }
      const aiNode* node = scene_->mRootNode->FindNode(al->mName);
      const Eigen::Matrix4d t =
          node != nullptr ? node_transform(node) : file_to_world(options_.up_axis, options_.scale);
      Light l;
      l.name = al->mName.C_Str();
      l.type = al->mType == aiLightSource_SPOT ? Light::Type::kSpot : Light::Type::kPoint;
      l.position_m =
          (t * Eigen::Vector4d(al->mPosition.x, al->mPosition.y, al->mPosition.z, 1.0)).head<3>();
      l.direction = (t.topLeftCorner<3, 3>() *
                     Eigen::Vector3d(al->mDirection.x, al->mDirection.y, al->mDirection.z))
                        .normalized();
      // assimp folds the intensity into the colour.
      const aiColor3D& c = al->mColorDiffuse;
      const std::string where = path_ + ": light '" + l.name + "'";
      if (!l.position_m.allFinite() || !std::isfinite(c.r) || !std::isfinite(c.g) ||
          !std::isfinite(c.b) || (l.type == Light::Type::kSpot && !l.direction.allFinite())) {
        throw InputError(where + ": a position, direction or intensity that is not finite");
      }
      const double peak = std::max({c.r, c.g, c.b});
      if (peak <= 0.0 || std::min({c.r, c.g, c.b}) < 0.0) {
        log::warning(where + " has no positive intensity (negative or zero colour); ignored");
        continue;
      }
      l.color = Eigen::Vector3f(c.r, c.g, c.b) / static_cast<float>(peak);
      l.intensity = peak * options_.file_light_scale;
      if (l.type == Light::Type::kSpot) {
        l.inner_cone_deg = al->mAngleInnerCone * 180.0 / 3.14159265358979323846;
        l.outer_cone_deg = al->mAngleOuterCone * 180.0 / 3.14159265358979323846;
        // glTF allows pi / 2, which assimp's float makes 90.0000025 deg.
        if (l.outer_cone_deg > 90.0 && l.outer_cone_deg <= 90.0 + 1e-4)
          l.outer_cone_deg = 90.0;
        if (!(l.outer_cone_deg > 0.0 && l.outer_cone_deg <= 90.0) ||
            !(l.inner_cone_deg >= 0.0 && l.inner_cone_deg <= l.outer_cone_deg)) {
          throw InputError(where + ": spot cone angles inner " + number_text(l.inner_cone_deg) +
                           " and outer " + number_text(l.outer_cone_deg) +
                           " deg (expected 0 <= inner <= outer, 0 < outer <= 90)");
        }
      }
      world_.lights.push_back(l);
    }
    if (world_.lights.empty()) {
      world_.lights = default_ceiling_lights(world_.bounds_min, world_.bounds_max);
      world_.default_lighting = true;
    }
  }

  std::string path_;
  const WorldOptions& options_;
  fs::path dir_;
  bool gltf_ = false;
  const aiScene* scene_ = nullptr;
  World world_;
  std::vector<Mesh> buckets_;
  std::map<std::string, cv::Mat> textures_;
};

}  // namespace

std::size_t World::triangle_count() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes)
    n += m.indices.size() / 3;
  return n;
}

World load_world(const std::string& path, const WorldOptions& options) {
  return Loader(path, options).load();
}

std::vector<Light> default_ceiling_lights(const Eigen::Vector3d& bounds_min,
                                          const Eigen::Vector3d& bounds_max) {
  const Eigen::Vector3d extent = bounds_max - bounds_min;
  const double height = std::max(extent.z(), 1.0);
  const double z = bounds_max.z() - 0.05 * height;
  // At most 64 lights a side: a world kilometres wide (a file in millimetres read as metres)
  // would otherwise get millions of lights, and the renderer draws 32 of them.
  constexpr double kMaxPerSide = 64.0;
  const int nx = static_cast<int>(std::lround(std::clamp(extent.x() / 3.0, 1.0, kMaxPerSide)));
  const int ny = static_cast<int>(std::lround(std::clamp(extent.y() / 3.0, 1.0, kMaxPerSide)));
  std::vector<Light> lights;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      Light l;
      l.name = "default_ceiling_" + std::to_string(i) + "_" + std::to_string(j);
      l.position_m = {bounds_min.x() + (i + 0.5) * extent.x() / nx,
                      bounds_min.y() + (j + 0.5) * extent.y() / ny, z};
      // About 0.6 on the floor right below the light.
      l.intensity = 0.6 * (z - bounds_min.z()) * (z - bounds_min.z());
      lights.push_back(l);
    }
  }
  return lights;
}

void add_walker(World& world, const WalkerSpec& spec) {
  validate(spec);
  Walker walker;
  walker.spec = spec;
  if (spec.mesh_path.empty()) {
    internal::build_person_mesh(spec.height_m, walker.meshes, walker.materials);
  } else {
    WorldOptions o;
    o.collision_exclude_names.clear();
    World person = load_world(spec.mesh_path, o);
    walker.meshes = std::move(person.meshes);
    walker.materials = std::move(person.materials);
  }
  world.walkers.push_back(std::move(walker));
}

}  // namespace minav::world
