// minav map: builds a key-image map (section II.C) from a recorded image sequence.
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "navigation/camera_intrinsics.hpp"
#include "navigation/memory/key_image_selection.hpp"
#include "navigation/memory/map_io.hpp"
#include "navigation/memory/mi_comparator.hpp"
#include "tools/minav/command.hpp"
#include "tools/minav/image_sequence.hpp"
#include "tools/minav/json_output.hpp"

namespace minav::cli {
namespace {

struct MapOptions {
  std::vector<std::string> images;
  std::string dir;
  int every = 1;
  std::string out;
  double hfov_deg = 60.0;
  navigation::MappingParameters mapping;
};

int run_map(const MapOptions& o) {
  std::vector<std::filesystem::path> files;
  if (!o.dir.empty()) {
    if (!o.images.empty())
      throw InputError("map: give either IMAGES or --dir, not both");
    files = list_images(o.dir);
  } else {
    if (o.images.empty())
      throw InputError("map: no images (give IMAGES... or --dir DIR)");
    files.assign(o.images.begin(), o.images.end());
  }
  o.mapping.validate();

  // The camera is fixed by the first image; every other one must have its size.
  const cv::Mat first = read_gray(files.front());
  const navigation::CameraIntrinsics camera =
      navigation::CameraIntrinsics::from_hfov(first.cols, first.rows, o.hfov_deg);
  navigation::MiComparatorOptions mi;
  mi.bins = o.mapping.bins;
  mi.levels = o.mapping.levels;
  mi.omega_level = 0;
  navigation::MiComparator comparator(camera, mi);
  navigation::KeyImageSelector selector(o.mapping, camera, comparator);

  // Source frame numbers are positions in the given list, so key images trace back to files.
  std::size_t used = 0;
  for (std::size_t i = 0; i < files.size(); i += static_cast<std::size_t>(o.every)) {
    const cv::Mat image = i == 0 ? first : read_gray(files[i]);
    if (image.size() != first.size()) {
      throw InputError(where_what(
          files[i].string(), "image is " + std::to_string(image.cols) + " x " +
                                 std::to_string(image.rows) + ", the first one is " +
                                 std::to_string(first.cols) + " x " + std::to_string(first.rows)));
    }
    selector.add_frame(image);
    ++used;
  }
  navigation::KeyImageMap map = selector.finish();
  // Renumber the source frames into the original list.
  for (navigation::KeyImage& key : map.key_images)
    key.source_frame *= o.every;
  map.frame_count = files.size();
  navigation::save_map(map, o.out);

  nlohmann::ordered_json json;
  json["frames"] = used;
  json["key_images"] = map.key_images.size();
  json["key_frames"] = map.key_frames();
  json["out"] = o.out;
  print_json(json);
  return kExitOk;
}

}  // namespace

Command add_map_command(CLI::App& root) {
  auto options = std::make_shared<MapOptions>();
  CLI::App* app = root.add_subcommand(
      "map",
      "Build a key-image map (folder of PNGs + map.yaml) from an image sequence in path order. "
      "A frame becomes a key image when its registered normalized MI with the last key image "
      "drops below --nmi-threshold or its registered translation exceeds --max-heading-deg; the "
      "first and last frames always are. Prints JSON: frames, key_images, key_frames (0-based "
      "positions in the given list).");
  app->add_option("images", options->images, "Images in path order");
  app->add_option("--dir", options->dir, "Folder of images, sorted by file name");
  app->add_option("--every", options->every, "Use every N-th image (default 1)")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  app->add_option("--out", options->out, "Map folder to write")->required()->check(not_an_option());
  app->add_option("--hfov-deg", options->hfov_deg,
                  "Horizontal field of view of the camera, degrees (default 60)");
  // The ranges of MappingParameters::validate(), checked here so that an error names the flag.
  app->add_option("--nmi-threshold", options->mapping.nmi_threshold,
                  "New key image below this registered normalized MI (default 0.45)")
      ->check(open_interval(0.0, 1.0));
  app->add_option("--max-heading-deg", options->mapping.max_heading_change_deg,
                  "New key image when atan(|tx|/fx) exceeds this, degrees (default 3)")
      ->check(open_interval(0.0, 90.0));
  app->add_option("--bins", options->mapping.bins, "MI histogram bins (default 8)")
      ->check(CLI::Range(2, 64));
  app->add_option("--levels", options->mapping.levels, "Registration pyramid levels (default 3)")
      ->check(CLI::Range(1, 8));
  return Command{app, [options] { return run_map(*options); }};
}

}  // namespace minav::cli
