#include "navigation/control/omega_law.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.hpp"
#include "navigation/control/lost_guard.hpp"

namespace minav::navigation {
namespace {

// Derivatives of a peak MI(δ) = -(a/2)(δ - δ*)² + c at δ = 0: L = a δ*, H = -a.
OmegaDerivatives peak_at(double delta_star, double curvature = 10.0) {
  OmegaDerivatives d;
  d.mi = 1.0;
  d.gradient = curvature * delta_star;
  d.hessian = -curvature;
  return d;
}

TEST(OmegaLaw, SingleTermIsANewtonStepTowardTheMaximum) {
  ControlParameters p;
  const VelocityCommand c = compute_velocity(p, peak_at(0.1), std::nullopt);
  EXPECT_DOUBLE_EQ(c.omega_radps, 0.1);  // eq. (25) with λ = 1: ω = -L/H
  EXPECT_EQ(c.terms_used, 1);
  const VelocityCommand back = compute_velocity(p, peak_at(-0.02), std::nullopt);
  EXPECT_DOUBLE_EQ(back.omega_radps, -0.02);
}

TEST(OmegaLaw, WeightsTheNextAndNextNextKeyImages) {
  ControlParameters p;  // λ = 1, h1 = 0.7, h2 = 0.3
  const VelocityCommand c = compute_velocity(p, peak_at(0.02, 5.0), peak_at(0.1, 20.0));
  EXPECT_NEAR(c.omega_radps, 0.7 * 0.02 + 0.3 * 0.1, 1e-15);  // eq. (26)
  EXPECT_EQ(c.terms_used, 2);
  p.lambda = 0.5;
  EXPECT_NEAR(compute_velocity(p, peak_at(0.02, 5.0), peak_at(0.1, 20.0)).omega_radps,
              0.5 * (0.7 * 0.02 + 0.3 * 0.1), 1e-15);
}

TEST(OmegaLaw, AnINNStepFarFromINsIsLeftOut) {
  ControlParameters p;  // max_step_disagreement_rad = 0.15
  // As measured before a spin in the room-to-corridor turn: I_N +0.03 rad, I_NN -0.30 rad.
  const VelocityCommand c = compute_velocity(p, peak_at(0.03), peak_at(-0.30));
  EXPECT_DOUBLE_EQ(c.omega_radps, 0.03);
  EXPECT_EQ(c.terms_used, 1);
  // Within the bound both count (a turn: I_NN a few degrees further round).
  EXPECT_NEAR(compute_velocity(p, peak_at(0.03), peak_at(0.17)).omega_radps,
              0.7 * 0.03 + 0.3 * 0.17, 1e-15);
  p.max_step_disagreement_rad = 0.0;
  EXPECT_THROW(p.validate(), InputError);
}

TEST(OmegaLaw, TermsWithoutAMaximumAreLeftOut) {
  ControlParameters p;
  OmegaDerivatives flat = peak_at(0.2);
  flat.hessian = 0.0;
  OmegaDerivatives valley = peak_at(0.2);
  valley.hessian = 3.0;
  OmegaDerivatives broken = peak_at(0.2);
  broken.gradient = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(compute_velocity(p, peak_at(0.04), valley).omega_radps, 0.04);
  EXPECT_DOUBLE_EQ(compute_velocity(p, broken, peak_at(0.03)).omega_radps, 0.03);
  const VelocityCommand none = compute_velocity(p, flat, valley);
  EXPECT_EQ(none.terms_used, 0);
  EXPECT_EQ(none.omega_radps, 0.0);
}

TEST(OmegaLaw, SlowsDownWhileTurningAndSaturates) {
  ControlParameters p;
  const VelocityCommand straight = compute_velocity(p, peak_at(0.01), std::nullopt);
  EXPECT_FALSE(straight.turning);
  EXPECT_DOUBLE_EQ(straight.v_mps, 0.08);
  const VelocityCommand turn = compute_velocity(p, peak_at(-0.2), std::nullopt);
  EXPECT_TRUE(turn.turning);
  EXPECT_DOUBLE_EQ(turn.v_mps, 0.05);
  const VelocityCommand hard = compute_velocity(p, peak_at(-3.0), std::nullopt);
  EXPECT_TRUE(hard.saturated);
  EXPECT_DOUBLE_EQ(hard.omega_radps, -p.max_omega_radps);
  EXPECT_DOUBLE_EQ(compute_velocity(p, peak_at(3.0), std::nullopt).omega_radps, p.max_omega_radps);
}

TEST(OmegaLaw, RejectsBadParameters) {
  ControlParameters p;
  p.max_omega_radps = 0.0;
  EXPECT_THROW(p.validate(), InputError);
  p = {};
  p.h2 = -0.1;
  EXPECT_THROW(p.validate(), InputError);
}

TEST(LostGuard, LostAfterConsecutiveBadFramesAndBackAfterGoodOnes) {
  LostGuard g(LostParameters{});  // 3 bad frames to be lost, 2 good ones to recover
  EXPECT_FALSE(g.update(true));
  EXPECT_FALSE(g.update(true));
  EXPECT_FALSE(g.update(false));  // the count restarts
  EXPECT_FALSE(g.update(true));
  EXPECT_FALSE(g.update(true));
  EXPECT_TRUE(g.update(true));
  EXPECT_TRUE(g.update(false));
  EXPECT_TRUE(g.update(true));
  EXPECT_TRUE(g.update(false));
  EXPECT_FALSE(g.update(false));
  EXPECT_FALSE(g.lost());
}

}  // namespace
}  // namespace minav::navigation
