// minav drive: the simulated Pioneer 3-DX from rest under a constant velocity command.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/log.hpp"
#include "engine/io/tum.hpp"
#include "engine/physics/physics_world.hpp"
#include "tools/minav/command.hpp"
#include "tools/minav/json_output.hpp"

namespace minav::cli {
namespace {

constexpr double kMaxSeconds = 3600.0;
// The shortest physics step (the scenario's physics.dt_s has the same bound).
constexpr double kMinDtS = 1e-5;
// The most trajectory lines --out writes (at 1/240 s, an hour is 864 000).
constexpr double kMaxTrajectoryLines = 2e7;

struct DriveOptions {
  double v_mps = 0.0;
  double w_radps = 0.0;
  double seconds = 0.0;
  double dt_s = engine::PioneerParams{}.time_step_s;
  std::uint64_t seed = 0;
  double encoder_noise = 0.0;
  std::string out;
};

void check(const DriveOptions& o) {
  require_finite("--v", o.v_mps);
  require_finite("--w", o.w_radps);
  require_finite("--seconds", o.seconds);
  require_finite("--dt", o.dt_s);
  require_finite("--encoder-noise", o.encoder_noise);
  if (o.seconds < 0.0 || o.seconds > kMaxSeconds) {
    throw InputError(where_what(
        "--seconds", "value " + number_text(o.seconds) + ", expected 0 <= seconds <= 3600"));
  }
  if (!(o.dt_s >= kMinDtS) || o.dt_s > 1.0 / 240.0) {
    throw InputError(
        where_what("--dt", "value " + number_text(o.dt_s) + ", expected 1e-05 <= dt <= 1/240 s"));
  }
  if (!o.out.empty() && o.seconds / o.dt_s > kMaxTrajectoryLines) {
    throw InputError(where_what(
        "--dt", "--seconds " + number_text(o.seconds) + " at a step of " + number_text(o.dt_s) +
                    " s would write " + std::to_string(std::llround(o.seconds / o.dt_s)) +
                    " trajectory lines to --out (expected at most 20000000: a longer step or a "
                    "shorter time)"));
  }
  if (o.encoder_noise < 0.0 || o.encoder_noise > 0.5) {
    throw InputError(where_what("--encoder-noise", "value " + number_text(o.encoder_noise) +
                                                       ", expected 0 <= fraction <= 0.5"));
  }
}

// Fails before the simulation runs when the output cannot be written. An existing file keeps
// its content until the trajectory replaces it; a probe file that did not exist is removed (a
// symbolic link, even one to nothing yet, is left: the trajectory is written where it points).
void check_writable(const std::string& file) {
  std::error_code ec;
  const bool existed = std::filesystem::exists(std::filesystem::symlink_status(file, ec));
  {
    std::ofstream probe(file, std::ios::binary | std::ios::app);
    if (!probe)
      throw InputError(where_what(file, "cannot open for writing (--out)"));
  }
  if (!existed)
    std::filesystem::remove(file, ec);
}

int run_drive(const DriveOptions& o) {
  check(o);
  if (!o.out.empty())
    check_writable(o.out);

  engine::PioneerParams params;
  params.time_step_s = o.dt_s;
  params.encoder_noise_fraction = o.encoder_noise;
  if (std::abs(o.v_mps) > params.max_speed_mps) {
    log::warning("--v " + number_text(o.v_mps) + " m/s saturates at the robot's " +
                 number_text(params.max_speed_mps) + " m/s");
  }
  if (std::abs(o.w_radps) > params.max_yaw_rate_radps) {
    log::warning("--w " + number_text(o.w_radps) + " rad/s saturates at the robot's " +
                 number_text(params.max_yaw_rate_radps) + " rad/s");
  }

  std::mt19937_64 rng(o.seed);
  engine::PhysicsWorld world(params, rng);
  world.spawn_robot(0.0, 0.0, 0.0);
  world.set_command(o.v_mps, o.w_radps);
  const auto steps = static_cast<std::int64_t>(std::llround(o.seconds / params.time_step_s));
  std::vector<engine::StampedPose> trajectory;
  if (!o.out.empty())
    trajectory.reserve(static_cast<std::size_t>(steps) + 1);
  if (!o.out.empty())
    trajectory.push_back(world.ground_truth());
  for (std::int64_t i = 0; i < steps; ++i) {
    world.step();
    if (!o.out.empty())
      trajectory.push_back(world.ground_truth());
  }
  if (!o.out.empty())
    engine::write_tum(o.out, trajectory);

  const engine::Pose2D truth = world.ground_truth_2d();
  const engine::Pose2D odometry = world.odometry();
  nlohmann::ordered_json result;
  result["x"] = truth.x_m;
  result["y"] = truth.y_m;
  result["yaw_rad"] = truth.yaw_rad;
  result["odom_x"] = odometry.x_m;
  result["odom_y"] = odometry.y_m;
  result["odom_yaw_rad"] = odometry.yaw_rad;
  result["sim_time_s"] = world.time_s();
  print_json(result);
  return kExitOk;
}

}  // namespace

Command add_drive_command(CLI::App& root) {
  auto options = std::make_shared<DriveOptions>();
  CLI::App* app = root.add_subcommand(
      "drive",
      "Drive the simulated Pioneer 3-DX from rest with a constant command; print the final "
      "ground-truth and odometry poses as JSON, optionally write the ground-truth trajectory "
      "(TUM, one line per physics step from t = 0, base frame = axle midpoint on the floor, z up)");
  app->add_option("--v", options->v_mps, "Forward speed command, m/s (saturates at 1.2)")
      ->capture_default_str();
  app->add_option("--w", options->w_radps,
                  "Yaw rate command, rad/s, left positive (saturates at "
                  "300 deg/s)")
      ->capture_default_str();
  app->add_option("--seconds", options->seconds, "Simulated duration, s (0..3600)")->required();
  app->add_option("--out", options->out, "Ground-truth trajectory file (TUM)")
      ->check(not_an_option());
  app->add_option("--dt", options->dt_s, "Physics step, s (<= 1/240)")->capture_default_str();
  app->add_option("--encoder-noise", options->encoder_noise,
                  "Std of a multiplicative noise on each step's wheel rotation (0 = off)")
      ->capture_default_str();
  app->add_option("--seed", options->seed, "Seed of the run's RNG (used by --encoder-noise)")
      ->check(seed_value())
      ->capture_default_str();
  return Command{app, [options] { return run_drive(*options); }};
}

}  // namespace minav::cli
