#include "navigation/navigator.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "navigation/localization/initial_localization.hpp"
#include "navigation/memory/mi_comparator.hpp"

namespace minav::navigation {

void NavigatorParameters::validate() const {
  switching.validate();
  control.validate();
  lost.validate();
  if (switch_iterations < 1) {
    throw InputError("navigator.switch_iterations: expected at least 1, got " +
                     std::to_string(switch_iterations));
  }
  if (!(closed_memory_nmi >= 0.0 && closed_memory_nmi < 1.0)) {
    throw InputError("navigator.closed_memory_nmi: expected a value in [0, 1), got " +
                     std::to_string(closed_memory_nmi));
  }
}

const char* to_string(NavigatorState state) {
  switch (state) {
    case NavigatorState::kLocalizing:
      return "localizing";
    case NavigatorState::kNavigating:
      return "navigating";
    case NavigatorState::kLost:
      return "lost";
    case NavigatorState::kFinished:
      return "finished";
  }
  return "unknown";
}

Navigator::Navigator(std::unique_ptr<ImageComparator> comparator, const CameraIntrinsics& camera,
                     const NavigatorParameters& parameters)
    : parameters_(parameters),
      camera_(camera),
      comparator_(std::move(comparator)),
      lost_guard_(parameters.lost) {
  parameters_.validate();
  camera_.validate();
  if (!comparator_)
    throw std::invalid_argument("Navigator: no comparator");
  key_count_ = comparator_->reference_count();
  if (key_count_ < 2) {
    throw InputError("navigator: the memory needs at least two key images, got " +
                     std::to_string(key_count_));
  }
}

namespace {

bool same_pixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type())
    return false;
  for (int y = 0; y < a.rows; ++y) {
    if (!std::equal(a.ptr<std::uint8_t>(y), a.ptr<std::uint8_t>(y) + a.cols * a.elemSize(),
                    b.ptr<std::uint8_t>(y)))
      return false;
  }
  return true;
}

std::unique_ptr<ImageComparator> mi_comparator_for(
    const KeyImageMap& map, const NavigatorParameters& parameters,
    const std::vector<std::shared_ptr<const PreparedKeyImage>>& prepared) {
  map.validate();
  MiComparatorOptions options;
  options.bins = map.parameters.bins;
  options.levels = map.parameters.levels;
  options.omega_level = parameters.omega_level;
  options.coarse.max_iterations = parameters.switch_iterations;
  options.coarse_first.max_iterations = parameters.switch_iterations;
  options.zoom_in_switching = parameters.zoom_in_switching;
  auto comparator = std::make_unique<MiComparator>(map.camera, options);
  if (!prepared.empty() && prepared.size() != map.key_images.size()) {
    throw std::invalid_argument("Navigator: " + std::to_string(prepared.size()) +
                                " prepared key images for a map of " +
                                std::to_string(map.key_images.size()));
  }
  for (std::size_t k = 0; k < map.key_images.size(); ++k) {
    const std::shared_ptr<const PreparedKeyImage>& p = k < prepared.size() ? prepared[k] : nullptr;
    if (p && comparator->accepts(*p) && same_pixels(p->image, map.key_images[k].image))
      comparator->add_reference(p);
    else
      comparator->add_reference(map.key_images[k].image);
  }
  return comparator;
}

}  // namespace

Navigator::Navigator(const KeyImageMap& map, const NavigatorParameters& parameters)
    : Navigator(mi_comparator_for(map, parameters, {}), map.camera, parameters) {}

Navigator::Navigator(const KeyImageMap& map, const NavigatorParameters& parameters,
                     const std::vector<std::shared_ptr<const PreparedKeyImage>>& prepared)
    : Navigator(mi_comparator_for(map, parameters, prepared), map.camera, parameters) {}

Navigator::~Navigator() = default;
Navigator::Navigator(Navigator&&) noexcept = default;
Navigator& Navigator::operator=(Navigator&&) noexcept = default;

NavigationCommand Navigator::localize(NavigationCommand command) {
  InitialLocalization found = localize_initially(*comparator_);
  // At the end of a closed memory: the end is also the start, and the repeat goes round.
  if (found.next + 1 == key_count_ && key_count_ > 2 && parameters_.closed_memory_nmi > 0.0) {
    const Comparison closing = comparator_->compare_references(key_count_ - 1, 0);
    if (closing.nmi >= parameters_.closed_memory_nmi) {
      found.previous = 0;
      found.next = 1;
    }
  }
  switcher_.emplace(parameters_.switching, key_count_, found.previous);
  state_ = NavigatorState::kLocalizing;
  command.state = state_;
  command.previous = static_cast<int>(found.previous);
  command.next = static_cast<int>(found.next);
  if (auto nn = switcher_->next_next())
    command.next_next = static_cast<int>(*nn);
  command.mi_next = found.mi[found.next];
  command.nmi_next = found.nmi[found.next];
  if (auto nn = switcher_->next_next()) {
    command.mi_next_next = found.mi[*nn];
    command.nmi_next_next = found.nmi[*nn];
  }
  command.localization_mi = std::move(found.mi);
  return command;  // zero velocity: the robot starts moving on the next frame
}

NavigationCommand Navigator::step(const cv::Mat& image, double time_s) {
  if (image.empty() || image.type() != CV_8UC1 || image.cols != camera_.width ||
      image.rows != camera_.height) {
    throw InputError("navigator: expected an 8-bit gray image of " + std::to_string(camera_.width) +
                     " x " + std::to_string(camera_.height));
  }
  if (last_time_s_ && time_s < *last_time_s_) {
    throw InputError("navigator: time went back from " + std::to_string(*last_time_s_) + " to " +
                     std::to_string(time_s) + " s");
  }
  last_time_s_ = time_s;

  NavigationCommand command;
  command.time_s = time_s;
  if (state_ == NavigatorState::kFinished) {
    command.state = state_;
    command.previous = static_cast<int>(switcher_->previous());
    command.next = static_cast<int>(switcher_->next());
    return command;
  }
  comparator_->set_current(image);
  if (!switcher_)
    return localize(std::move(command));

  // Successive localization (section II.E): coarse registration to I_N and I_NN.
  const std::size_t next = switcher_->next();
  const std::optional<std::size_t> next_next = switcher_->next_next();
  const auto [to_next, to_next_next] =
      comparator_->compare_pair(next, next_next, RegistrationMode::kCoarse);
  command.mi_next = to_next.mi;
  command.nmi_next = to_next.nmi;
  if (to_next_next) {
    command.mi_next_next = to_next_next->mi;
    command.nmi_next_next = to_next_next->nmi;
  }
  const double best_nmi = std::max(to_next.nmi, to_next_next ? to_next_next->nmi : to_next.nmi);

  // While lost the memory does not advance: the evidence for a switch is not to be trusted.
  if (state_ != NavigatorState::kLost) {
    const SwitchDecision decision = switcher_->update(to_next, to_next_next);
    if (decision == SwitchDecision::kEnd) {
      state_ = NavigatorState::kFinished;
      command.state = state_;
      command.previous = static_cast<int>(switcher_->previous());
      command.next = static_cast<int>(switcher_->next());
      return command;
    }
    if (decision != SwitchDecision::kKeep) {
      command.switched = true;
      // The old I_NN is the new I_N; its registration of this frame carries over.
      command.mi_next = command.mi_next_next;
      command.nmi_next = command.nmi_next_next;
      command.mi_next_next = NavigationCommand::kNan;
      command.nmi_next_next = NavigationCommand::kNan;
    }
  }
  command.previous = static_cast<int>(switcher_->previous());
  command.next = static_cast<int>(switcher_->next());
  const std::optional<std::size_t> target_nn = switcher_->next_next();
  if (target_nn)
    command.next_next = static_cast<int>(*target_nn);

  // Control (section II.F), eq. (26).
  const auto [d_next, d_next_next] =
      comparator_->omega_derivatives_pair(switcher_->next(), target_nn);
  const VelocityCommand velocity = compute_velocity(parameters_.control, d_next, d_next_next);
  if (has_maximum(d_next))
    command.step_next_rad = newton_step(d_next);
  if (d_next_next && has_maximum(*d_next_next))
    command.step_next_next_rad = newton_step(*d_next_next);

  const bool bad_frame = velocity.terms_used == 0 || !(best_nmi >= parameters_.lost.nmi_floor);
  const bool was_lost = state_ == NavigatorState::kLost;
  const bool lost = lost_guard_.update(bad_frame);
  if (lost) {
    state_ = NavigatorState::kLost;
    command.state = state_;
    return command;  // zero velocity
  }
  if (was_lost)
    switcher_->reset_evidence();
  state_ = NavigatorState::kNavigating;
  command.state = state_;
  command.v_mps = velocity.v_mps;
  command.omega_radps = velocity.omega_radps;
  command.turning = velocity.turning;
  return command;
}

}  // namespace minav::navigation
