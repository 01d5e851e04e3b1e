#pragma once

#include <optional>

#include "navigation/memory/image_comparator.hpp"

namespace minav::navigation {

/// Parameters of the velocity command (section II.F, section III-B).
struct ControlParameters {
  double lambda = 1.0;                       ///< Gain λ of eq. (26).
  double h1 = 0.7;                           ///< Weight of the I_N term of eq. (26).
  double h2 = 0.3;                           ///< Weight of the I_NN (feed-forward) term.
  double speed_mps = 0.08;                   ///< Forward speed on straight parts.
  double turn_speed_mps = 0.05;              ///< Forward speed while turning.
  double turn_omega_threshold_radps = 0.05;  ///< |ω| above this counts as turning.
  double max_omega_radps = 0.5;              ///< ω is saturated to ± this (the robot's limit).
  /// The I_NN term is left out when its heading step differs from I_N's by more than this (an
  /// addition to the paper). Consecutive key images differ by a few degrees, so a larger gap means
  /// the registration to I_NN sits on a false maximum (a periodic or bare view); in the runs it
  /// was 0.2-0.3 rad just before the robot spun off its path. I_N, the nearer one, is kept.
  double max_step_disagreement_rad = 0.15;

  /// Throws minav::InputError when a value is out of range.
  void validate() const;
};

/// The command of one frame.
struct VelocityCommand {
  double v_mps = 0.0;
  double omega_radps = 0.0;
  bool turning = false;    ///< |ω| above the turn threshold: reduced speed.
  bool saturated = false;  ///< ω was clipped to the limit.
  int terms_used = 0;      ///< How many of the I_N / I_NN terms had a maximum (H < 0).
};

/// True when the derivatives describe a maximum (finite, H < 0), so that -L/H is a step toward it.
[[nodiscard]] bool has_maximum(const OmegaDerivatives& d);

/// The heading change toward the MI maximum, eq. (25) without λ: offset_rad - L / H.
[[nodiscard]] double newton_step(const OmegaDerivatives& d);

/// ω = -λ (h1 L(I_a, I_N)/H(I_a, I_N) + h2 L(I_a, I_NN)/H(I_a, I_NN)), eq. (26), each L/H ratio
/// taken as the Newton step of newton_step() (derivatives evaluated at offset_rad, which the MI
/// comparator sets from the registration); only the I_N term (eq. 25) when I_NN does not exist or
/// its step is more than max_step_disagreement_rad away from I_N's. A
/// term whose Hessian is not negative is left out and the weights of the others renormalized; with
/// no term left, ω = 0 and terms_used = 0 (the navigator's "lost" guard decides what to do). v is
/// speed_mps, or turn_speed_mps when the commanded |ω| exceeds the turn threshold; ω is saturated
/// to ±max_omega_radps.
[[nodiscard]] VelocityCommand compute_velocity(const ControlParameters& parameters,
                                               const OmegaDerivatives& to_next,
                                               const std::optional<OmegaDerivatives>& to_next_next);

}  // namespace minav::navigation
