#include "engine/physics/pioneer_params.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace minav::engine {
namespace {

void require(bool ok, const char* name, double value, const char* expected) {
  if (ok)
    return;
  throw InputError(where_what(std::string("PioneerParams.") + name,
                              "value " + std::to_string(value) + ", expected " + expected));
}

void positive(const char* name, double value) {
  require(std::isfinite(value) && value > 0.0, name, value, "a finite value > 0");
}

void non_negative(const char* name, double value) {
  require(std::isfinite(value) && value >= 0.0, name, value, "a finite value >= 0");
}

}  // namespace

void validate(const PioneerParams& p) {
  require(std::isfinite(p.time_step_s) && p.time_step_s > 0.0 && p.time_step_s <= 1.0 / 240.0,
          "time_step_s", p.time_step_s, "0 < dt <= 1/240 s");
  positive("gravity_mps2", p.gravity_mps2);
  require(p.solver_iterations >= 1, "solver_iterations", p.solver_iterations, ">= 1");

  positive("chassis_mass_kg", p.chassis_mass_kg);
  positive("chassis_length_m", p.chassis_length_m);
  positive("chassis_width_m", p.chassis_width_m);
  positive("chassis_bottom_z_m", p.chassis_bottom_z_m);
  require(std::isfinite(p.chassis_top_z_m) && p.chassis_top_z_m > p.chassis_bottom_z_m,
          "chassis_top_z_m", p.chassis_top_z_m, "above chassis_bottom_z_m");
  non_negative("chassis_friction", p.chassis_friction);
  require(std::isfinite(p.chassis_center_x_m), "chassis_center_x_m", p.chassis_center_x_m,
          "a finite value");

  positive("wheel_radius_m", p.wheel_radius_m);
  positive("wheel_width_m", p.wheel_width_m);
  positive("track_m", p.track_m);
  positive("wheel_mass_kg", p.wheel_mass_kg);
  non_negative("wheel_friction", p.wheel_friction);
  positive("wheel_max_torque_nm", p.wheel_max_torque_nm);
  non_negative("wheel_joint_friction_nm", p.wheel_joint_friction_nm);

  require(std::isfinite(p.caster_swivel_x_m) && p.caster_swivel_x_m < 0.0, "caster_swivel_x_m",
          p.caster_swivel_x_m, "a finite value < 0 (behind the axle)");
  require(std::isfinite(p.caster_swivel_z_m) && p.caster_swivel_z_m > p.caster_wheel_radius_m,
          "caster_swivel_z_m", p.caster_swivel_z_m, "above the caster wheel's centre");
  non_negative("caster_trail_m", p.caster_trail_m);
  positive("caster_wheel_radius_m", p.caster_wheel_radius_m);
  positive("caster_wheel_width_m", p.caster_wheel_width_m);
  positive("caster_swivel_mass_kg", p.caster_swivel_mass_kg);
  positive("caster_wheel_mass_kg", p.caster_wheel_mass_kg);
  non_negative("caster_friction", p.caster_friction);
  non_negative("caster_swivel_friction_nm", p.caster_swivel_friction_nm);
  non_negative("caster_wheel_friction_nm", p.caster_wheel_friction_nm);

  positive("max_speed_mps", p.max_speed_mps);
  positive("max_yaw_rate_radps", p.max_yaw_rate_radps);
  positive("max_accel_mps2", p.max_accel_mps2);
  positive("max_decel_mps2", p.max_decel_mps2);
  positive("max_yaw_accel_radps2", p.max_yaw_accel_radps2);
  positive("max_yaw_decel_radps2", p.max_yaw_decel_radps2);
  positive("max_wheel_rim_speed_mps", p.max_wheel_rim_speed_mps);
  positive("motor_time_constant_s", p.motor_time_constant_s);
  require(std::isfinite(p.wheel_servo_angle_gain) && p.wheel_servo_angle_gain >= 0.0 &&
              p.wheel_servo_angle_gain <= 1.0,
          "wheel_servo_angle_gain", p.wheel_servo_angle_gain, "0 <= gain <= 1");
  non_negative("wheel_servo_window_rad", p.wheel_servo_window_rad);

  require(p.encoder_ticks_per_rev >= 1, "encoder_ticks_per_rev", p.encoder_ticks_per_rev, ">= 1");
  non_negative("encoder_noise_fraction", p.encoder_noise_fraction);
}

}  // namespace minav::engine
