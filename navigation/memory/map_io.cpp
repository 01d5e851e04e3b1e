#include "navigation/memory/map_io.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/image_file.hpp"

namespace minav::navigation {
namespace {

constexpr int kFormatVersion = 1;

std::string exact(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string key_file_name(std::size_t k) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "key_%04zu.png", k);
  return buffer;
}

// Reads YAML nodes with errors of the form "<file>:<line>:<column>: <path>: <what>".
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& path,
                         const std::string& what) const {
    std::string where = file_;
    if (node.IsDefined() && node.Mark().line >= 0) {
      where +=
          ":" + std::to_string(node.Mark().line + 1) + ":" + std::to_string(node.Mark().column + 1);
    }
    throw InputError(where_what(where, path + ": " + what));
  }

  // Requires a map holding exactly the keys `required` plus any of `optional`.
  void expect_keys(const YAML::Node& node, const std::string& path,
                   const std::vector<std::string>& required,
                   const std::vector<std::string>& optional = {}) const {
    if (!node.IsMap())
      fail(node, path, "expected a mapping");
    std::set<std::string> allowed(required.begin(), required.end());
    allowed.insert(optional.begin(), optional.end());
    std::set<std::string> seen;
    for (const auto& item : node) {
      // A list or a mapping in a key's place ("? [a, b]: 1") has no name to check.
      if (item.first.IsSequence() || item.first.IsMap()) {
        fail(item.first, path,
             std::string("expected a key name, got ") +
                 (item.first.IsSequence() ? "a list" : "a mapping"));
      }
      const std::string key = item.first.as<std::string>();
      if (!allowed.contains(key))
        fail(item.first, path, "unknown key '" + key + "'");
      if (!seen.insert(key).second)
        fail(item.first, path, "duplicate key '" + key + "'");
    }
    for (const std::string& key : required) {
      if (!node[key])
        fail(node, path, "missing key '" + key + "'");
    }
  }

  template <typename T>
  T get(const YAML::Node& parent, const std::string& path, const std::string& key) const {
    const YAML::Node node = parent[key];
    const std::string full = path.empty() ? key : path + "." + key;
    if (!node)
      fail(parent, full, "missing");
    if (!node.IsScalar())
      fail(node, full, "expected a scalar");
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      fail(node, full, "cannot read '" + node.Scalar() + "' as " + type_name<T>());
    }
  }

 private:
  template <typename T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, double>)
      return "a number";
    if constexpr (std::is_same_v<T, std::string>)
      return "a string";
    return "a non-negative integer";
  }

  std::string file_;
};

KeyImagePose read_pose(const Reader& r, const YAML::Node& node, const std::string& path) {
  r.expect_keys(node, path, {"time_s", "x_m", "y_m", "z_m", "qx", "qy", "qz", "qw"});
  KeyImagePose p;
  p.time_s = r.get<double>(node, path, "time_s");
  p.x_m = r.get<double>(node, path, "x_m");
  p.y_m = r.get<double>(node, path, "y_m");
  p.z_m = r.get<double>(node, path, "z_m");
  p.qx = r.get<double>(node, path, "qx");
  p.qy = r.get<double>(node, path, "qy");
  p.qz = r.get<double>(node, path, "qz");
  p.qw = r.get<double>(node, path, "qw");
  return p;
}

KeyImageOdometry read_odometry(const Reader& r, const YAML::Node& node, const std::string& path) {
  r.expect_keys(node, path, {"distance_m", "x_m", "y_m", "yaw_rad"});
  KeyImageOdometry o;
  o.distance_m = r.get<double>(node, path, "distance_m");
  o.pose.x_m = r.get<double>(node, path, "x_m");
  o.pose.y_m = r.get<double>(node, path, "y_m");
  o.pose.yaw_rad = r.get<double>(node, path, "yaw_rad");
  return o;
}

}  // namespace

void save_map(const KeyImageMap& map, const std::filesystem::path& folder) {
  map.validate();
  std::error_code ec;
  // A map saved here before: its key images past this map's are removed below.
  const bool replaces_a_map = std::filesystem::exists(folder / kMapFileName, ec);
  std::filesystem::create_directories(folder, ec);
  if (ec)
    throw InputError(where_what(folder.string(), "cannot create folder: " + ec.message()));

  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "minav-map";
  out << YAML::Key << "version" << YAML::Value << kFormatVersion;
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "nmi_threshold" << YAML::Value << exact(map.parameters.nmi_threshold);
  out << YAML::Key << "max_heading_change_deg" << YAML::Value
      << exact(map.parameters.max_heading_change_deg);
  out << YAML::Key << "bins" << YAML::Value << map.parameters.bins;
  out << YAML::Key << "levels" << YAML::Value << map.parameters.levels;
  out << YAML::EndMap;
  out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "width" << YAML::Value << map.camera.width;
  out << YAML::Key << "height" << YAML::Value << map.camera.height;
  out << YAML::Key << "fx" << YAML::Value << exact(map.camera.fx);
  out << YAML::Key << "fy" << YAML::Value << exact(map.camera.fy);
  out << YAML::Key << "cx" << YAML::Value << exact(map.camera.cx);
  out << YAML::Key << "cy" << YAML::Value << exact(map.camera.cy);
  out << YAML::EndMap;
  out << YAML::Key << "frame_count" << YAML::Value << map.frame_count;
  out << YAML::Key << "key_images" << YAML::Value << YAML::BeginSeq;
  for (std::size_t k = 0; k < map.key_images.size(); ++k) {
    const KeyImage& key = map.key_images[k];
    const std::string name = key_file_name(k);
    const std::filesystem::path image_path = folder / name;
    std::string why;
    if (!io::write_image(image_path, key.image, &why))
      throw InputError(where_what(image_path.string(), "cannot write the key image: " + why));
    out << YAML::BeginMap;
    out << YAML::Key << "file" << YAML::Value << name;
    out << YAML::Key << "source_frame" << YAML::Value << key.source_frame;
    if (key.pose) {
      const KeyImagePose& p = *key.pose;
      out << YAML::Key << "pose" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "time_s" << YAML::Value << exact(p.time_s);
      out << YAML::Key << "x_m" << YAML::Value << exact(p.x_m);
      out << YAML::Key << "y_m" << YAML::Value << exact(p.y_m);
      out << YAML::Key << "z_m" << YAML::Value << exact(p.z_m);
      out << YAML::Key << "qx" << YAML::Value << exact(p.qx);
      out << YAML::Key << "qy" << YAML::Value << exact(p.qy);
      out << YAML::Key << "qz" << YAML::Value << exact(p.qz);
      out << YAML::Key << "qw" << YAML::Value << exact(p.qw);
      out << YAML::EndMap;
    }
    if (key.odometry) {
      const KeyImageOdometry& o = *key.odometry;
      out << YAML::Key << "odometry" << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "distance_m" << YAML::Value << exact(o.distance_m);
      out << YAML::Key << "x_m" << YAML::Value << exact(o.pose.x_m);
      out << YAML::Key << "y_m" << YAML::Value << exact(o.pose.y_m);
      out << YAML::Key << "yaw_rad" << YAML::Value << exact(o.pose.yaw_rad);
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;

  const std::filesystem::path yaml_path = folder / kMapFileName;
  std::ofstream file(yaml_path);
  file << "# minav key-image map (section II.C): images in path order.\n" << out.c_str() << "\n";
  file.close();
  if (!file)
    throw InputError(where_what(yaml_path.string(), "cannot write the map description"));
  // Key images of a longer map saved here before are not this map's: they go (only where a
  // map was: other key_NNNN.png files of a folder, e.g. the frames mapped, are not a map's).
  for (std::size_t k = map.key_images.size(); replaces_a_map; ++k) {
    const std::filesystem::path stale = folder / key_file_name(k);
    if (!std::filesystem::exists(std::filesystem::symlink_status(stale, ec)))
      break;
    std::filesystem::remove(stale, ec);
  }
}

KeyImageMap load_map(const std::filesystem::path& folder) {
  const std::filesystem::path yaml_path = folder / kMapFileName;
  const std::string file = yaml_path.string();
  if (const std::string why = unreadable_file_reason(yaml_path); !why.empty()) {
    throw InputError(
        where_what(file, "no map here (" +
                             (why == "no such file" ? "missing " + std::string(kMapFileName)
                                                    : std::string(kMapFileName) + ": " + why) +
                             ")"));
  }
  YAML::Node root;
  const auto at = [&file](const YAML::Mark& mark) {
    return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  };
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's message for it is "bad file".
    throw InputError(where_what(at(e.mark), "YAML collections nested more than " +
                                                std::to_string(e.depth()) +
                                                " deep (expected a map.yaml)"));
  } catch (const YAML::ParserException& e) {
    throw InputError(where_what(at(e.mark), e.msg));
  } catch (const YAML::Exception& e) {
    throw InputError(where_what(file, e.what()));
  }
  const Reader r(file);
  r.expect_keys(root, "map",
                {"format", "version", "parameters", "camera", "frame_count", "key_images"});
  if (r.get<std::string>(root, "", "format") != "minav-map") {
    r.fail(root["format"], "format", "expected 'minav-map'");
  }
  if (r.get<int>(root, "", "version") != kFormatVersion) {
    r.fail(root["version"], "version", "expected " + std::to_string(kFormatVersion));
  }

  KeyImageMap map;
  const YAML::Node parameters = root["parameters"];
  r.expect_keys(parameters, "parameters",
                {"nmi_threshold", "max_heading_change_deg", "bins", "levels"});
  map.parameters.bins = r.get<int>(parameters, "parameters", "bins");
  map.parameters.levels = r.get<int>(parameters, "parameters", "levels");
  map.parameters.nmi_threshold = r.get<double>(parameters, "parameters", "nmi_threshold");
  map.parameters.max_heading_change_deg =
      r.get<double>(parameters, "parameters", "max_heading_change_deg");
  // Checked here, at the node, so that the message names the line and the key of map.yaml.
  try {
    map.parameters.validate();
  } catch (const InputError& e) {
    // The message is "mapping.<key>: <expectation>": located at that key of the parameters.
    const std::string what = e.what();
    const std::size_t dot = what.find('.');
    const std::size_t colon = what.find(": ");
    if (dot == std::string::npos || colon == std::string::npos || colon < dot)
      r.fail(parameters, "parameters", what);
    const std::string key = what.substr(dot + 1, colon - dot - 1);
    r.fail(parameters[key], "parameters." + key, what.substr(colon + 2));
  }

  const YAML::Node camera = root["camera"];
  r.expect_keys(camera, "camera", {"width", "height", "fx", "fy", "cx", "cy"});
  map.camera.width = r.get<int>(camera, "camera", "width");
  map.camera.height = r.get<int>(camera, "camera", "height");
  map.camera.fx = r.get<double>(camera, "camera", "fx");
  map.camera.fy = r.get<double>(camera, "camera", "fy");
  map.camera.cx = r.get<double>(camera, "camera", "cx");
  map.camera.cy = r.get<double>(camera, "camera", "cy");
  try {
    map.camera.validate();
  } catch (const InputError& e) {
    const std::string what = e.what();  // "camera: <expectation>"
    r.fail(camera, "camera", what.substr(what.find(':') + 2));
  }
  map.frame_count = r.get<std::size_t>(root, "", "frame_count");

  const YAML::Node keys = root["key_images"];
  if (!keys.IsSequence())
    r.fail(keys, "key_images", "expected a sequence");
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const YAML::Node node = keys[k];
    const std::string path = "key_images[" + std::to_string(k) + "]";
    r.expect_keys(node, path, {"file", "source_frame"}, {"pose", "odometry"});
    KeyImage key;
    const std::string name = r.get<std::string>(node, path, "file");
    const std::filesystem::path image_path = folder / name;
    if (const std::string why = unreadable_file_reason(image_path); !why.empty())
      r.fail(node["file"], path + ".file", "cannot read image " + image_path.string() + ": " + why);
    key.image = io::read_image(image_path, io::ImageMode::kUnchanged);
    if (key.image.empty()) {
      r.fail(node["file"], path + ".file", "cannot read image " + image_path.string());
    }
    if (key.image.type() != CV_8UC1) {
      r.fail(node["file"], path + ".file",
             "expected an 8-bit gray image in " + image_path.string());
    }
    key.source_frame = r.get<std::size_t>(node, path, "source_frame");
    if (node["pose"])
      key.pose = read_pose(r, node["pose"], path + ".pose");
    if (node["odometry"])
      key.odometry = read_odometry(r, node["odometry"], path + ".odometry");
    map.key_images.push_back(std::move(key));
  }
  try {
    map.validate();
  } catch (const InputError& e) {
    throw InputError(where_what(file, e.what()));
  }
  return map;
}

}  // namespace minav::navigation
