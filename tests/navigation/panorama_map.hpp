#pragma once

// Maps the panorama path with the real MI comparator (shared by the panorama tests).

#include <memory>
#include <vector>

#include "navigation/memory/key_image_selection.hpp"
#include "navigation/memory/mi_comparator.hpp"
#include "tests/navigation/panorama_views.hpp"

namespace minav::navigation::testing {

inline cv::Mat path_view(const PanoramaViews& views, const PanoramaPath& path, double p,
                         double heading_offset_rad = 0.0) {
  return views.view(path.x0, PanoramaPath::heading_rad(p) + heading_offset_rad,
                    PanoramaPath::zoom(p));
}

// `prepared`: when given, receives the key images as the mapping's comparator prepared them.
inline KeyImageMap map_panorama_path(
    const PanoramaViews& views, const MappingParameters& p = {},
    std::vector<SelectionRecord>* records = nullptr,
    std::vector<std::shared_ptr<const PreparedKeyImage>>* prepared = nullptr) {
  const PanoramaPath path;
  MiComparatorOptions options;
  options.bins = p.bins;
  options.levels = p.levels;
  MiComparator comparator(views.camera(), options);
  KeyImageSelector selector(p, views.camera(), comparator);
  for (int i = 0; i < PanoramaPath::kFrames; ++i)
    selector.add_frame(path_view(views, path, i));
  KeyImageMap map = selector.finish();
  if (records)
    *records = selector.records();
  if (prepared) {
    for (std::size_t k = 0; k < comparator.reference_count(); ++k)
      prepared->push_back(comparator.prepared(k));
  }
  return map;
}

}  // namespace minav::navigation::testing
