#pragma once

#include <cstddef>
#include <vector>

#include "navigation/memory/image_comparator.hpp"

namespace minav::navigation {

/// Where the current image sits in the memory: between key images `previous` (I_P) and `next`
/// (I_N), next == previous + 1 (section II.D, Fig. 2).
struct InitialLocalization {
  std::size_t best = 0;      ///< I_k, the key image of maximum registered MI.
  std::size_t previous = 0;  ///< I_P.
  std::size_t next = 1;      ///< I_N.
  std::vector<double> mi;    ///< Registered M̂I(I_a, I_k) for every key image k (Fig. 5/8 bars).
  std::vector<double> nmi;   ///< The same, normalized by MI(I_a, I_a).
  /// The registered horizontal translation of I_k (full-resolution pixels, content moved right):
  /// how far the current view is turned from I_k's.
  double best_tx_px = 0.0;
};

/// How the side of I_k is chosen once I_k is known.
enum class BracketRule {
  /// The paper's rule: the neighbour with the second-highest MI. With unevenly spaced key images
  /// (sparse on straight parts, dense in turns) the closer neighbour wins even when the image is
  /// on the other side of I_k.
  kSecondHighestMi,
  /// Each neighbour's MI with I_a relative to its MI with I_k: on the side where I_a lies, I_a is
  /// closer to the neighbour than I_k is, so the ratio M̂I(I_a, I_n) / M̂I(I_k, I_n) is the larger
  /// one whatever the spacing. Costs two fine registrations between key images.
  kKeyToKeyRatio,
};

/// Initial localization (section II.D): the current image (already set on the comparator) is
/// registered in fine mode to every reference; the maximum MI gives I_k and `rule` picks the
/// neighbour that fixes the pair (I_P, I_N). Needs at least two references.
[[nodiscard]] InitialLocalization localize_initially(
    ImageComparator& comparator, BracketRule rule = BracketRule::kKeyToKeyRatio);

/// The paper's decision alone, on given per-key-image MI values (at least two).
[[nodiscard]] InitialLocalization bracket_from_mi(std::vector<double> mi);

/// The key-to-key ratio decision: `mi` per key image with I_a, and the MI of I_k with its
/// previous and next neighbours (ignored where the neighbour does not exist).
[[nodiscard]] InitialLocalization bracket_from_mi_ratio(std::vector<double> mi,
                                                        double best_to_previous_mi,
                                                        double best_to_next_mi);

}  // namespace minav::navigation
