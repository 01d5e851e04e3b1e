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
};

/// Initial localization (section II.D): the current image (already set on the comparator) is
/// registered in fine mode to every reference; the maximum MI gives I_k and the neighbour of I_k
/// with the larger MI fixes the pair (I_P, I_N). Needs at least two references.
[[nodiscard]] InitialLocalization localize_initially(ImageComparator& comparator);

/// The decision alone, on given per-key-image MI values (at least two).
[[nodiscard]] InitialLocalization bracket_from_mi(std::vector<double> mi);

}  // namespace minav::navigation
