#include "navigation/localization/initial_localization.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace minav::navigation {

InitialLocalization bracket_from_mi(std::vector<double> mi) {
  if (mi.size() < 2)
    throw std::invalid_argument("initial localization: needs two key images");
  InitialLocalization result;
  // First maximum wins ties, so the answer does not depend on floating-point noise ordering.
  // A NaN (failed registration) never wins.
  const auto value = [&](std::size_t k) {
    return std::isnan(mi[k]) ? -std::numeric_limits<double>::infinity() : mi[k];
  };
  std::size_t best = 0;
  for (std::size_t k = 1; k < mi.size(); ++k) {
    if (value(k) > value(best))
      best = k;
  }
  result.best = best;
  bool next_side;
  if (best == 0) {
    next_side = true;
  } else if (best + 1 == mi.size()) {
    next_side = false;
  } else {
    next_side = value(best + 1) >= value(best - 1);
  }
  result.previous = next_side ? best : best - 1;
  result.next = result.previous + 1;
  result.mi = std::move(mi);
  return result;
}

InitialLocalization bracket_from_mi_ratio(std::vector<double> mi, double best_to_previous_mi,
                                          double best_to_next_mi) {
  InitialLocalization result = bracket_from_mi(std::move(mi));
  const std::size_t best = result.best;
  if (best == 0 || best + 1 == result.mi.size())
    return result;  // one side only
  const auto ratio = [](double to_current, double to_key) {
    const double r = to_current / to_key;
    return std::isfinite(r) ? r : -std::numeric_limits<double>::infinity();
  };
  const bool next_side = ratio(result.mi[best + 1], best_to_next_mi) >=
                         ratio(result.mi[best - 1], best_to_previous_mi);
  result.previous = next_side ? best : best - 1;
  result.next = result.previous + 1;
  return result;
}

InitialLocalization localize_initially(ImageComparator& comparator, BracketRule rule) {
  const std::size_t count = comparator.reference_count();
  std::vector<double> mi(count);
  std::vector<double> nmi(count);
  const std::vector<Comparison> all = comparator.compare_all(RegistrationMode::kFine);
  for (std::size_t k = 0; k < count; ++k) {
    mi[k] = all.at(k).mi;
    nmi[k] = all.at(k).nmi;
  }
  InitialLocalization result = bracket_from_mi(mi);
  const std::size_t best = result.best;
  if (rule == BracketRule::kKeyToKeyRatio && best > 0 && best + 1 < count) {
    const double to_previous = comparator.compare_references(best, best - 1).mi;
    const double to_next = comparator.compare_references(best, best + 1).mi;
    result = bracket_from_mi_ratio(std::move(mi), to_previous, to_next);
  }
  result.nmi = std::move(nmi);
  result.best_tx_px = all.at(result.best).tx_px;
  return result;
}

}  // namespace minav::navigation
