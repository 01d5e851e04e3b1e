#include "navigation/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>

#include "core/error.hpp"
#include "navigation/localization/initial_localization.hpp"
#include "navigation/memory/mi_comparator.hpp"

namespace minav::navigation {
namespace {

// The share of the robot's turn-rate limit that following the taught curvature may take.
constexpr double kCurvatureShare = 0.8;
// With frames that are not confident but say something, the whole memory is checked every this
// distance driven, once the robot has driven that far blind.
constexpr double kUnsureCheckM = 0.05;
// A key image elsewhere along the memory must match this much better than any near the estimated
// distance for the appearance to overrule the odometry.
constexpr double kRelocalizeMargin = 1.2;

}  // namespace

void NavigatorParameters::validate() const {
  switching.validate();
  control.validate();
  lost.validate();
  progress.validate();
  if (!(min_image_information >= 0.0)) {
    throw InputError("navigator.min_image_information: expected a value >= 0, got " +
                     std::to_string(min_image_information));
  }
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
    case NavigatorState::kBlind:
      return "blind";
    case NavigatorState::kLost:
      return "lost";
    case NavigatorState::kFinished:
      return "finished";
  }
  return "unknown";
}

Navigator::Navigator(std::unique_ptr<ImageComparator> comparator, const CameraIntrinsics& camera,
                     const NavigatorParameters& parameters, std::vector<KeyImageOdometry> taught)
    : parameters_(parameters),
      camera_(camera),
      comparator_(std::move(comparator)),
      lost_guard_(parameters.lost),
      taught_(std::move(taught)) {
  parameters_.validate();
  camera_.validate();
  if (!comparator_)
    throw std::invalid_argument("Navigator: no comparator");
  key_count_ = comparator_->reference_count();
  if (key_count_ < 2) {
    throw InputError("navigator: the memory needs at least two key images, got " +
                     std::to_string(key_count_));
  }
  if (!taught_.empty() && taught_.size() != key_count_) {
    throw std::invalid_argument("Navigator: odometry for " + std::to_string(taught_.size()) +
                                " key images, the memory has " + std::to_string(key_count_));
  }
  if (!parameters_.progress.enabled)
    taught_.clear();
  if (uses_odometry()) {
    progress_.emplace(taught_, parameters_.progress);
    // Registrations of a key image not seen lately start from its neighbour's by the taught
    // turn between them (a registration of the two key images can sit on a false maximum).
    std::vector<double> headings;
    for (std::size_t k = 0; k < key_count_; ++k) {
      headings.push_back(progress_->key_heading_rad(k));
      key_information_.push_back(comparator_->reference_information(k));
    }
    comparator_->set_reference_headings(headings);
    std::vector<double> sorted = key_information_;
    std::nth_element(sorted.begin(),
                     sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    typical_information_ = sorted[sorted.size() / 2];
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

std::vector<KeyImageOdometry> taught_odometry(const KeyImageMap& map) {
  std::vector<KeyImageOdometry> taught;
  if (map.has_odometry()) {
    for (const KeyImage& key : map.key_images)
      taught.push_back(*key.odometry);
  }
  return taught;
}

}  // namespace

Navigator::Navigator(const KeyImageMap& map, const NavigatorParameters& parameters)
    : Navigator(mi_comparator_for(map, parameters, {}), map.camera, parameters,
                taught_odometry(map)) {}

Navigator::Navigator(const KeyImageMap& map, const NavigatorParameters& parameters,
                     const std::vector<std::shared_ptr<const PreparedKeyImage>>& prepared)
    : Navigator(mi_comparator_for(map, parameters, prepared), map.camera, parameters,
                taught_odometry(map)) {}

Navigator::~Navigator() = default;
Navigator::Navigator(Navigator&&) noexcept = default;
Navigator& Navigator::operator=(Navigator&&) noexcept = default;

std::pair<Comparison, std::optional<Comparison>> Navigator::register_targets(
    NavigationCommand& command) {
  auto both = comparator_->compare_pair(switcher_->next(), switcher_->next_next(),
                                        RegistrationMode::kCoarse);
  command.mi_next = both.first.mi;
  command.nmi_next = both.first.nmi;
  if (both.second) {
    command.mi_next_next = both.second->mi;
    command.nmi_next_next = both.second->nmi;
  }
  return both;
}

void Navigator::name_targets(NavigationCommand& command) const {
  command.previous = static_cast<int>(switcher_->previous());
  command.next = static_cast<int>(switcher_->next());
  if (const std::optional<std::size_t> nn = switcher_->next_next())
    command.next_next = static_cast<int>(*nn);
}

bool Navigator::apply_switch(SwitchDecision decision, NavigationCommand& command) {
  if (decision == SwitchDecision::kEnd) {
    state_ = NavigatorState::kFinished;
    command.state = state_;
    command.previous = static_cast<int>(switcher_->previous());
    command.next = static_cast<int>(switcher_->next());
    return true;
  }
  if (decision != SwitchDecision::kKeep) {
    command.switched = true;
    // The old I_NN is the new I_N; its registration of this frame carries over.
    command.mi_next = command.mi_next_next;
    command.nmi_next = command.nmi_next_next;
    command.mi_next_next = NavigationCommand::kNan;
    command.nmi_next_next = NavigationCommand::kNan;
  }
  return false;
}

NavigationCommand Navigator::localize(NavigationCommand command,
                                      const std::optional<OdometryPose>& odometry,
                                      std::optional<InitialLocalization> given) {
  InitialLocalization found = given ? std::move(*given) : localize_initially(*comparator_);
  // At the end of a closed memory: the end is also the start, and the repeat goes round.
  if (found.next + 1 == key_count_ && key_count_ > 2 && parameters_.closed_memory_nmi > 0.0) {
    const Comparison closing = comparator_->compare_references(key_count_ - 1, 0);
    if (closing.nmi >= parameters_.closed_memory_nmi) {
      found.previous = 0;
      found.next = 1;
    }
  }
  switcher_.emplace(parameters_.switching, key_count_, found.previous);
  if (progress_ && odometry) {
    // The closed memory restarts at its beginning; otherwise the best match fixes the distance.
    const std::size_t at = found.previous == 0 && found.best + 1 == key_count_ ? 0 : found.best;
    // Turned left of I_k, the current view is I_k's content moved right: I_k is reached by
    // turning right, atan(tx / fx).
    const double offset = at == found.best ? std::atan(-found.best_tx_px / camera_.fx) : 0.0;
    progress_->start(std::clamp(at, found.previous, found.next), *odometry, offset);
    command.distance_m = progress_->distance_m();
    command.blind_m = 0.0;
  }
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

NavigationCommand Navigator::step(const cv::Mat& image, double time_s,
                                  const std::optional<OdometryPose>& odometry) {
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
  const bool with_odometry = progress_ && progress_->started();
  if (switcher_ && progress_ && with_odometry != odometry.has_value()) {
    throw InputError("navigator: odometry came on some frames only");
  }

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
    return localize(std::move(command), odometry);
  if (with_odometry)
    return step_with_odometry(std::move(command), *odometry);

  // Successive localization (section II.E): coarse registration to I_N and I_NN.
  const auto [to_next, to_next_next] = register_targets(command);
  const double best_nmi = std::max(to_next.nmi, to_next_next ? to_next_next->nmi : to_next.nmi);

  // While lost the memory does not advance: the evidence for a switch is not to be trusted.
  if (state_ != NavigatorState::kLost) {
    if (apply_switch(switcher_->update(to_next, to_next_next), command))
      return command;
  }
  const std::optional<std::size_t> target_nn = switcher_->next_next();
  name_targets(command);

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

NavigationCommand Navigator::step_with_odometry(NavigationCommand command,
                                                const OdometryPose& odometry) {
  PathProgress& progress = *progress_;
  const ProgressParameters& rules = parameters_.progress;
  // A key image guides while it carries information and is not behind the robot: past its
  // place, the view is a part of it seen closer (parallax and zoom bias the registration).
  const auto ahead = [&](std::size_t k) {
    return progress.distance_m() <= progress.key_distance_m(k) + rules.switch_window_m;
  };
  const auto usable = [&](std::optional<std::size_t> k) {
    return k && key_information_[*k] >= parameters_.min_image_information && ahead(*k);
  };
  // Where the memory's own images say nothing (a blank end wall, a last key image far behind),
  // the teach had only its odometry too: driving on it there is not blind.
  const auto guides = [&](std::optional<std::size_t> k) {
    return k && key_information_[*k] >= rules.min_key_information && ahead(*k);
  };
  progress.advance(odometry, guides(switcher_->next()) || guides(switcher_->next_next()));

  // A frame whose own information MI(I_a, I_a) is next to nothing (black, flat, saturated) is not
  // registered at all: the robot drives it through on the odometry.
  const bool seen = comparator_->current_information() >= parameters_.min_image_information;
  Comparison to_next;
  std::optional<Comparison> to_next_next;
  bool informative = false;
  if (seen) {
    std::tie(to_next, to_next_next) = register_targets(command);
    const double best_nmi = std::max(to_next.nmi, to_next_next ? to_next_next->nmi : to_next.nmi);
    informative = best_nmi >= rules.confident_nmi;
  }

  // Switching within the odometry's bounds; the appearance has no say on a frame that says
  // nothing, nor while lost.
  SwitchBounds bounds;
  bounds.may_pass =
      informative && state_ != NavigatorState::kLost && progress.may_pass(switcher_->next());
  bounds.must_pass = progress.must_pass(switcher_->next());
  SwitchDecision decision = SwitchDecision::kKeep;
  if (seen || bounds.must_pass)
    decision = switcher_->update(to_next, to_next_next, bounds);
  if (decision != SwitchDecision::kKeep && decision != SwitchDecision::kEnd &&
      decision != SwitchDecision::kSwitchOdometry)
    progress.on_switch(switcher_->next());
  command.distance_m = progress.distance_m();
  if (apply_switch(decision, command))
    return command;
  const std::optional<std::size_t> target_nn = switcher_->next_next();
  name_targets(command);

  // The heading measured by each key image's MI maximum: its taught heading less the step to it.
  const ControlParameters& control = parameters_.control;
  double measured = 0.0;
  double weights = 0.0;
  if (seen) {
    const auto [d_next, d_next_next] =
        comparator_->omega_derivatives_pair(switcher_->next(), target_nn);
    const auto measure = [&](const OmegaDerivatives& d, std::size_t key,
                             double& step_out) -> std::optional<double> {
      if (!has_maximum(d))
        return std::nullopt;
      step_out = newton_step(d);
      if (!usable(key))
        return std::nullopt;
      const double heading = progress.key_heading_rad(key) - step_out;
      if (!progress.plausible(heading)) {
        // A false maximum: the next registration starts where the odometry expects the true one.
        comparator_->expect_step(key,
                                 progress.key_heading_rad(key) - progress.predicted_heading_rad());
        return std::nullopt;
      }
      return heading;
    };
    const std::optional<double> by_next = measure(d_next, switcher_->next(), command.step_next_rad);
    std::optional<double> by_next_next;
    if (d_next_next && control.h2 > 0.0)
      by_next_next = measure(*d_next_next, *target_nn, command.step_next_next_rad);
    // Two headings that disagree: one of them is on a false maximum; I_N, the nearer, is kept.
    if (by_next && by_next_next && std::abs(*by_next - *by_next_next) > rules.heading_gate_rad)
      by_next_next.reset();
    if (by_next) {
      measured += control.h1 * *by_next;
      weights += control.h1;
    }
    if (by_next_next) {
      measured += control.h2 * *by_next_next;
      weights += control.h2;
    }
  }
  const bool confident = informative && weights > 0.0;
  if (confident)
    progress.correct(measured / weights);
  good_frames_ = confident ? good_frames_ + 1 : 0;

  // Where the appearance and the odometry disagree (the robot was carried elsewhere), the whole
  // memory decides where it is: the initial localization again.
  if (seen && relocalization_wanted(confident)) {
    if (std::optional<InitialLocalization> found = relocalization()) {
      command = localize(std::move(command), odometry, std::move(found));
      command.relocalized = true;
      return command;
    }
  }

  // State: confident frames navigate; without them the robot drives on blind for a bounded
  // distance, then stops until the images recover.
  const bool was_lost = state_ == NavigatorState::kLost;
  if (was_lost) {
    if (good_frames_ >= parameters_.lost.recover_frames) {
      switcher_->reset_evidence();
      state_ = NavigatorState::kNavigating;
    }
  } else if (confident) {
    state_ = NavigatorState::kNavigating;
  } else {
    state_ = progress.blind_m() <= rules.blind_distance_m ? NavigatorState::kBlind
                                                          : NavigatorState::kLost;
  }
  command.state = state_;
  command.distance_m = progress.distance_m();
  command.blind_m = progress.blind_m();
  const double heading_error = progress.reference_heading_rad() - progress.heading_rad();
  command.heading_error_rad = heading_error;
  if (state_ == NavigatorState::kLost)
    return command;  // zero velocity

  // ω: the taught turn rate at this distance plus λ times the heading error (eq. 26 with the
  // heading taken from the memory's taught headings rather than from I_N's alone).
  const double feedback = control.lambda * heading_error;
  const double tightest = progress.curvature_ahead_per_m();
  command.turning = tightest * control.speed_mps > control.turn_omega_threshold_radps ||
                    std::abs(feedback) > control.turn_omega_threshold_radps;
  command.v_mps = command.turning ? control.turn_speed_mps : control.speed_mps;
  // Slower where the taught path turns tighter than the robot can at that speed (a teach that
  // turned nearly on the spot): its turn rate must fit within the limit, with room for the
  // feedback.
  if (tightest * command.v_mps > kCurvatureShare * control.max_omega_radps)
    command.v_mps = kCurvatureShare * control.max_omega_radps / tightest;
  const double omega = command.v_mps * progress.curvature_per_m() + feedback;
  command.omega_radps = std::clamp(omega, -control.max_omega_radps, control.max_omega_radps);
  return command;
}

bool Navigator::relocalization_wanted(bool confident) {
  const PathProgress& progress = *progress_;
  const ProgressParameters& rules = parameters_.progress;
  const bool lost = state_ == NavigatorState::kLost;
  // While the frames are confident, now and then; while they are not (but say something), often.
  const double interval = confident ? rules.relocalize_check_m : kUnsureCheckM;
  const double since = progress.travelled_m() - last_check_m_;
  if (!lost && !(since >= interval && (confident || progress.blind_m() >= kUnsureCheckM)))
    return false;
  last_check_m_ = progress.travelled_m();

  const std::vector<Comparison> all = comparator_->compare_all(RegistrationMode::kCoarse);
  std::vector<double> mi;
  std::vector<double> nmi;
  for (const Comparison& c : all) {
    mi.push_back(c.mi);
    nmi.push_back(c.nmi);
  }
  const std::optional<std::size_t> best = match_elsewhere(mi, nmi);
  if (!best) {
    suspected_.reset();
    return false;
  }
  // Carried elsewhere, the robot is the same distance off wherever it drives; a view that merely
  // looks like another place is not. Stopped and lost, one check is enough; driving, the checks
  // must agree on the offset over relocalize_distance_m.
  const double offset = progress.key_distance_m(*best) - progress.distance_m();
  if (!suspected_ || std::abs(suspected_->offset_m - offset) > rules.relocalize_distance_m / 2.0) {
    suspected_ = Suspicion{offset, progress.travelled_m()};
  }
  if (!lost && progress.travelled_m() - suspected_->since_m < rules.relocalize_distance_m)
    return false;
  suspected_.reset();
  return true;
}

bool Navigator::near_estimate(std::size_t k) const {
  // I_P, I_N, I_NN, and any key image within relocalize_distance_m of the estimated distance.
  const std::size_t previous = switcher_->previous();
  return (k >= previous && k <= previous + 2) ||
         std::abs(progress_->key_distance_m(k) - progress_->distance_m()) <=
             parameters_.progress.relocalize_distance_m;
}

std::optional<std::size_t> Navigator::match_elsewhere(const std::vector<double>& mi,
                                                      const std::vector<double>& nmi) const {
  // The best of the informative key images (a view that says little matches many), if it is not
  // near the estimate, matches confidently, and clearly better than every key image near it.
  std::optional<std::size_t> best;
  double near_mi = 0.0;
  for (std::size_t k = 0; k < key_count_; ++k) {
    if (!std::isfinite(mi[k]))
      continue;
    if (near_estimate(k))
      near_mi = std::max(near_mi, mi[k]);
    if (key_information_[k] >= typical_information_ / 2.0 && (!best || mi[k] > mi[*best]))
      best = k;
  }
  if (best && !near_estimate(*best) && nmi[*best] >= parameters_.progress.relocalize_nmi &&
      mi[*best] > kRelocalizeMargin * near_mi)
    return best;
  return std::nullopt;
}

std::optional<InitialLocalization> Navigator::relocalization() {
  // The fine registrations of the initial localization decide, the match normalized by either
  // image's information.
  InitialLocalization found = localize_initially(*comparator_);
  const std::optional<std::size_t> best = match_elsewhere(found.mi, found.nmi);
  if (best && *best == found.best &&
      found.mi[*best] >= parameters_.progress.relocalize_nmi * key_information_[*best])
    return found;
  return std::nullopt;
}

}  // namespace minav::navigation
