#include "navigation/control/omega_law.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace minav::navigation {
namespace {

void require_positive(double value, const char* key) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(std::string("control.") + key + ": expected a positive value, got " +
                     std::to_string(value));
  }
}

}  // namespace

void ControlParameters::validate() const {
  require_positive(lambda, "lambda");
  require_positive(h1, "h1");
  if (!(h2 >= 0.0))
    throw InputError("control.h2: expected a value >= 0, got " + std::to_string(h2));
  require_positive(speed_mps, "speed_mps");
  require_positive(turn_speed_mps, "turn_speed_mps");
  require_positive(turn_omega_threshold_radps, "turn_omega_threshold_radps");
  require_positive(max_omega_radps, "max_omega_radps");
  require_positive(max_step_disagreement_rad, "max_step_disagreement_rad");
}

bool has_maximum(const OmegaDerivatives& d) {
  return std::isfinite(d.gradient) && std::isfinite(d.hessian) && std::isfinite(d.offset_rad) &&
         d.hessian < 0.0;
}

double newton_step(const OmegaDerivatives& d) {
  return d.offset_rad - d.gradient / d.hessian;
}

VelocityCommand compute_velocity(const ControlParameters& p, const OmegaDerivatives& to_next,
                                 const std::optional<OmegaDerivatives>& to_next_next) {
  VelocityCommand command;
  double weighted_step = 0.0;
  double weight_sum = 0.0;
  if (has_maximum(to_next)) {
    weighted_step += p.h1 * newton_step(to_next);
    weight_sum += p.h1;
    ++command.terms_used;
  }
  const bool agrees =
      !has_maximum(to_next) || !to_next_next ||
      std::abs(newton_step(*to_next_next) - newton_step(to_next)) <= p.max_step_disagreement_rad;
  if (to_next_next && has_maximum(*to_next_next) && p.h2 > 0.0 && agrees) {
    weighted_step += p.h2 * newton_step(*to_next_next);
    weight_sum += p.h2;
    ++command.terms_used;
  }
  // eq. (26); with h1 + h2 = 1 and both terms the renormalization is the identity.
  const double omega = weight_sum > 0.0 ? p.lambda * weighted_step / weight_sum : 0.0;
  command.saturated = std::abs(omega) > p.max_omega_radps;
  command.omega_radps = std::clamp(omega, -p.max_omega_radps, p.max_omega_radps);
  command.turning = std::abs(command.omega_radps) > p.turn_omega_threshold_radps;
  command.v_mps = command.turning ? p.turn_speed_mps : p.speed_mps;
  return command;
}

}  // namespace minav::navigation
