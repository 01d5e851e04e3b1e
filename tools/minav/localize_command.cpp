// minav localize: initial localization of one image in a key-image map (section II.D).
#include <memory>
#include <string>

#include "core/error.hpp"
#include "navigation/localization/initial_localization.hpp"
#include "navigation/memory/map_io.hpp"
#include "navigation/memory/mi_comparator.hpp"
#include "tools/minav/command.hpp"
#include "tools/minav/image_sequence.hpp"
#include "tools/minav/json_output.hpp"

namespace minav::cli {
namespace {

struct LocalizeOptions {
  std::string map_dir;
  std::string image;
};

int run_localize(const LocalizeOptions& o) {
  const navigation::KeyImageMap map = navigation::load_map(o.map_dir);
  const cv::Mat image = read_gray(o.image);
  if (image.cols != map.camera.width || image.rows != map.camera.height) {
    throw InputError(where_what(o.image, "image is " + std::to_string(image.cols) + " x " +
                                             std::to_string(image.rows) + ", the map's camera is " +
                                             std::to_string(map.camera.width) + " x " +
                                             std::to_string(map.camera.height)));
  }
  navigation::MiComparatorOptions mi;
  mi.bins = map.parameters.bins;
  mi.levels = map.parameters.levels;
  mi.omega_level = 0;
  navigation::MiComparator comparator(map.camera, mi);
  for (const navigation::KeyImage& key : map.key_images)
    comparator.add_reference(key.image);
  comparator.set_current(image);
  const navigation::InitialLocalization found = navigation::localize_initially(comparator);

  nlohmann::ordered_json json;
  json["previous"] = found.previous;
  json["next"] = found.next;
  json["best"] = found.best;
  json["mi"] = found.mi;
  json["nmi"] = found.nmi;
  print_json(json);
  return kExitOk;
}

}  // namespace

Command add_localize_command(CLI::App& root) {
  auto options = std::make_shared<LocalizeOptions>();
  CLI::App* app = root.add_subcommand(
      "localize",
      "Initial localization of IMAGE in the map MAPDIR: fine MI registration against every key "
      "image; the best one and its better neighbour bracket the image. Prints JSON: previous, "
      "next (0-based key-image numbers of I_P and I_N), best, mi and nmi (one per key image).");
  app->add_option("mapdir", options->map_dir, "Map folder written by 'minav map'")->required();
  app->add_option("image", options->image, "Image to localize (the map's size)")->required();
  return Command{app, [options] { return run_localize(*options); }};
}

}  // namespace minav::cli
