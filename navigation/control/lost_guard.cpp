#include "navigation/control/lost_guard.hpp"

#include <string>

#include "core/error.hpp"

namespace minav::navigation {

void LostParameters::validate() const {
  if (!(nmi_floor >= 0.0 && nmi_floor < 1.0)) {
    throw InputError("lost.nmi_floor: expected a value in [0, 1), got " +
                     std::to_string(nmi_floor));
  }
  if (lost_frames < 1) {
    throw InputError("lost.lost_frames: expected at least 1, got " + std::to_string(lost_frames));
  }
  if (recover_frames < 1) {
    throw InputError("lost.recover_frames: expected at least 1, got " +
                     std::to_string(recover_frames));
  }
}

LostGuard::LostGuard(const LostParameters& parameters) : parameters_(parameters) {
  parameters_.validate();
}

bool LostGuard::update(bool bad_frame) {
  if (bad_frame) {
    ++bad_count_;
    good_count_ = 0;
    if (bad_count_ >= parameters_.lost_frames)
      lost_ = true;
  } else {
    ++good_count_;
    bad_count_ = 0;
    if (good_count_ >= parameters_.recover_frames)
      lost_ = false;
  }
  return lost_;
}

}  // namespace minav::navigation
