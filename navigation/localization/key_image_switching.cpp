#include "navigation/localization/key_image_switching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace minav::navigation {
namespace {

// A normalized MI no maximum reaches (the passed rule counts only the rise).
constexpr double kNever = std::numeric_limits<double>::infinity();

}  // namespace

void SwitchingParameters::validate() const {
  if (!(epsilon > 0.0 && epsilon < 1.0)) {
    throw InputError("switching.epsilon: expected a value in (0, 1), got " +
                     std::to_string(epsilon));
  }
  if (hold_frames < 1) {
    throw InputError("switching.hold_frames: expected at least 1, got " +
                     std::to_string(hold_frames));
  }
  if (!(passed_mi_drop_fraction >= 0.0 && passed_mi_drop_fraction < 1.0)) {
    throw InputError("switching.passed_mi_drop_fraction: expected a value in [0, 1), got " +
                     std::to_string(passed_mi_drop_fraction));
  }
  if (!(end_reached_nmi > 0.0)) {
    throw InputError("switching.end_reached_nmi: expected a positive value, got " +
                     std::to_string(end_reached_nmi));
  }
  for (const auto& [value, key] :
       {std::pair{end_min_rise_fraction, "end_min_rise_fraction"},
        std::pair{passed_min_rise_fraction, "passed_min_rise_fraction"}}) {
    if (!(value >= 0.0 && value < 10.0)) {
      throw InputError(std::string("switching.") + key + ": expected a value in [0, 10), got " +
                       std::to_string(value));
    }
  }
  if (!(end_mi_drop_fraction > 0.0 && end_mi_drop_fraction < 1.0)) {
    throw InputError("switching.end_mi_drop_fraction: expected a value in (0, 1), got " +
                     std::to_string(end_mi_drop_fraction));
  }
  if (!(end_mi_fall_fraction >= 0.0 && end_mi_fall_fraction < 1.0)) {
    throw InputError("switching.end_mi_fall_fraction: expected a value in [0, 1), got " +
                     std::to_string(end_mi_fall_fraction));
  }
}

KeyImageSwitcher::KeyImageSwitcher(const SwitchingParameters& parameters, std::size_t key_count,
                                   std::size_t previous)
    : parameters_(parameters), key_count_(key_count), previous_(previous) {
  parameters_.validate();
  if (key_count_ < 2 || previous_ + 1 >= key_count_) {
    throw std::invalid_argument("KeyImageSwitcher: previous key image " +
                                std::to_string(previous_) + " has no successor among " +
                                std::to_string(key_count_));
  }
}

std::optional<std::size_t> KeyImageSwitcher::next_next() const {
  if (previous_ + 2 < key_count_)
    return previous_ + 2;
  return std::nullopt;
}

void KeyImageSwitcher::reset_evidence() {
  switch_count_ = 0;
  end_count_ = 0;
  next_peak_mi_ = 0.0;
  next_peak_nmi_ = 0.0;
  next_start_mi_ = 0.0;
}

bool KeyImageSwitcher::track_peak(const Comparison& c, double drop_fraction,
                                  double min_rise_fraction, double reached_nmi) {
  if (!std::isfinite(c.mi))
    return false;
  if (next_start_mi_ <= 0.0)
    next_start_mi_ = c.mi;
  if (c.mi > next_peak_mi_) {
    next_peak_mi_ = c.mi;
    next_peak_nmi_ = c.nmi;
  }
  const bool risen =
      next_peak_mi_ >= (1.0 + min_rise_fraction) * next_start_mi_ || next_peak_nmi_ >= reached_nmi;
  return risen && c.mi < (1.0 - drop_fraction) * next_peak_mi_;
}

SwitchDecision KeyImageSwitcher::update(const Comparison& to_next,
                                        const std::optional<Comparison>& to_next_next,
                                        const SwitchBounds& bounds) {
  const double eps = parameters_.epsilon;
  if (bounds.must_pass) {
    if (!next_next())
      return SwitchDecision::kEnd;
    ++previous_;
    reset_evidence();
    return SwitchDecision::kSwitchOdometry;
  }
  if (!next_next()) {
    // End of the memory: I_N is the last image of the learning sequence. Stop once past it.
    const bool dropped = track_peak(to_next, parameters_.end_mi_drop_fraction,
                                    parameters_.end_min_rise_fraction, parameters_.end_reached_nmi);
    const bool fallen = parameters_.end_mi_fall_fraction > 0.0 && std::isfinite(to_next.mi) &&
                        to_next.mi < (1.0 - parameters_.end_mi_fall_fraction) * next_peak_mi_;
    const bool lost_sight = !(to_next.nmi >= eps);
    end_count_ = (dropped || fallen || lost_sight) ? end_count_ + 1 : 0;
    return end_count_ >= parameters_.hold_frames && bounds.may_pass ? SwitchDecision::kEnd
                                                                    : SwitchDecision::kKeep;
  }
  if (!to_next_next)
    throw std::invalid_argument("KeyImageSwitcher: I_NN exists but was not given");
  const Comparison& nn = *to_next_next;
  const bool mi_order = nn.mi > to_next.mi;
  const bool both_low = !(nn.nmi >= eps) && !(to_next.nmi >= eps);
  if (!both_low)
    blind_switch_armed_ = true;
  const bool blind_allowed = both_low && blind_switch_armed_;
  const bool dropped = track_peak(to_next, parameters_.passed_mi_drop_fraction,
                                  parameters_.passed_min_rise_fraction, kNever);
  const bool passed = parameters_.passed_mi_drop_fraction > 0.0 && dropped;
  if (mi_order || blind_allowed || passed) {
    ++switch_count_;
  } else {
    switch_count_ = 0;
  }
  if (switch_count_ < parameters_.hold_frames || !bounds.may_pass)
    return SwitchDecision::kKeep;

  // I_N becomes I_P, I_NN becomes I_N.
  ++previous_;
  reset_evidence();
  if (mi_order)
    return SwitchDecision::kSwitchMi;
  if (!both_low)
    return SwitchDecision::kSwitchPassed;
  blind_switch_armed_ = false;
  return SwitchDecision::kSwitchBothLow;
}

}  // namespace minav::navigation
