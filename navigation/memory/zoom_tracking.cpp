// MiComparator's tracking of each key image's zoom (MiComparatorOptions::zoom_compensation):
// the translation registered on the current image magnified about its centre.
#include <algorithm>
#include <cmath>
#include <utility>

#include "navigation/memory/mi_comparator.hpp"
#include "navigation/mi/zoom_warp.hpp"

namespace minav::navigation {

namespace {

// The zoom range a key image is tracked in. The key images compared (I_N, I_NN) lie ahead, so the
// current image is magnified onto them (zoom >= 1); left free, the estimate drifted below 1 near
// the end wall of the room, where the MI varies little with the zoom, and biased the heading
// again. 2: the key image seen from half the depth.
constexpr double kMinZoom = 1.0;
constexpr double kMaxZoom = 2.0;
// The upper end of the scan that starts a stale estimate: I_NN lies at most about a metre
// ahead, so the scene at 2-3 m is magnified by less than this.
constexpr double kScanMaxZoom = 1.6;

}  // namespace

Translation MiComparator::track_zoom(Key& key, Lane& lane) {
  const double scale = std::ldexp(1.0, coarse_level_);
  if (key.zoom_frame == frame_)  // already tracked on this frame
    return Translation{key.zoomed->tx * scale, key.zoomed->ty * scale};
  const cv::Mat& current = coarse_level_ > 0 ? current_coarse_ : current_;
  const ReferenceImage& reference =
      coarse_level_ > 0 ? *key.prepared->reduced : key.prepared->reference;
  const double cx = coarse_level_ > 0 ? coarse_camera_.cx : camera_.cx;
  const double cy = coarse_level_ > 0 ? coarse_camera_.cy : camera_.cy;
  const auto register_at = [&](double zoom, const Translation& guess,
                               const RegistrationOptions& options) {
    internal::warp_axis_aligned(current, lane.zoomed, internal::zoom_shift(zoom, cx, cy, 0.0, 0.0));
    return register_translation(lane.zoomed, reference, options, guess, &lane.workspace);
  };
  // A stale estimate (the key image was out of use, or never used: the new I_NN after a switch)
  // restarts from a scan of the zoom range, each zoom registered from the translation found at
  // the one below (the translation follows the zoom continuously). Starting from no zoom left
  // the new I_NN with the translation-only bias for the dozen frames its estimate took to climb
  // to the zoom of a key image half a metre ahead (about 1.25 in the room). Each zoom of the
  // scan searches around its start (coarse_first): the translation-only registration of a new
  // I_NN can sit on a side maximum (61 px off, held for 16 frames, at 0.3 lighting), and the
  // plain Newton steps of the scan stayed on it.
  // The scan steps by zoom_step^4 (1.08: 6 zooms up to 1.6); the tracking below refines the
  // estimate by zoom_step from the frame on. Steps of zoom_step^2 gave the same drift in the five
  // scenarios at twice the cost of a switch frame.
  if (!key.zoomed || key.zoom_frame < frame_ - kRecentFrames) {
    Translation guess{key.last->tx / scale, key.last->ty / scale};
    double best_mi = -1.0;
    const double scan_step = std::pow(options_.zoom_step, 4);
    for (double zoom = kMinZoom; zoom <= kScanMaxZoom; zoom *= scan_step) {
      const RegistrationResult r = register_at(zoom, guess, options_.coarse_first);
      guess = Translation{r.tx, r.ty};
      if (r.mi > best_mi) {
        best_mi = r.mi;
        key.zoom = zoom;
        key.zoomed = guess;
      }
    }
  }
  // Register at the current zoom estimate and at a zoom_step smaller or larger; the best wins.
  // Each neighbour is registered: the translation that maximizes MI moves with the zoom by
  // several pixels per step wherever the scene is not centred on the image (0.06 rad of heading
  // between zoom 1 and 1.24 toward the end wall of the room), so MI at the translation carried
  // over favours the current zoom and kept the estimate at 1 there, with the heading bias the
  // zoom is meant to remove. With zoom_neighbours = 1 a frame registers one neighbour, the
  // smaller on even frames and the larger on odd ones (the one inside [kMinZoom, kMaxZoom] at a
  // bound): the estimate moved on a fifth to a quarter of the frames, nearly always down (the key
  // image is approached), so one step per direction every other frame keeps up with it.
  const RegistrationResult here = register_at(key.zoom, *key.zoomed, options_.coarse);
  double best_mi = here.mi;
  double best_zoom = key.zoom;
  Translation best{here.tx, here.ty};
  const double smaller = std::clamp(key.zoom / options_.zoom_step, kMinZoom, kMaxZoom);
  const double larger = std::clamp(key.zoom * options_.zoom_step, kMinZoom, kMaxZoom);
  bool try_smaller = smaller != key.zoom;
  bool try_larger = larger != key.zoom;
  if (options_.zoom_neighbours == 1 && try_smaller && try_larger) {
    try_smaller = frame_ % 2 == 0;
    try_larger = !try_smaller;
  }
  for (const auto& [zoom, tried] :
       {std::pair{smaller, try_smaller}, std::pair{larger, try_larger}}) {
    if (!tried)
      continue;
    const RegistrationResult r = register_at(zoom, Translation{here.tx, here.ty}, zoom_neighbour_);
    if (r.mi > best_mi) {
      best_mi = r.mi;
      best_zoom = zoom;
      best = Translation{r.tx, r.ty};
    }
  }
  key.zoom = best_zoom;
  key.zoomed = best;
  key.zoom_frame = frame_;
  return Translation{best.tx * scale, best.ty * scale};
}

}  // namespace minav::navigation
