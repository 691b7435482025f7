// ProfilerRos: the private parameters (config/profiler.yaml documents each one), read through
// endurance_common::ParamReader with their units and ranges.
#include <stdexcept>
#include <string>

#include "endurance_sonde/profiler_ros.h"

namespace endurance_sonde {

void ProfilerRos::loadParameters(endurance_common::ParamReader& params, ProfilerConfig* c) {
  using endurance_common::Range;
  spooler_frame_ = params.frame("spooler_frame", spooler_frame_);
  sonde_frame_ = params.frame("sonde_frame", sonde_frame_);
  altimeter_frame_ = params.frame("altimeter_frame", altimeter_frame_);
  camera_frame_ = params.frame("camera_frame", camera_frame_);
  map_frame_ = params.frame("map_frame", map_frame_);
  control_rate_ = params.number("control_rate", control_rate_, 1.0, 200.0, "Hz");
  spooler_timeout_ = params.number("spooler_timeout", spooler_timeout_, 0.05, 10.0, "s");
  odom_timeout_ = params.number("odom_timeout", odom_timeout_, 0.05, 60.0, "s");
  dvl_depth_offset_ = params.number("dvl_depth_offset", dvl_depth_offset_, -5.0, 5.0, "m");
  dvl_timeout_ = params.number("dvl_timeout", dvl_timeout_, 0.1, 600.0, "s");
  prior_sigma_ = params.number("prior_sigma", prior_sigma_, 0.01, 10.0, "m");
  known_bottom_depth_ = params.number("known_bottom_depth", known_bottom_depth_, -1.0, 2000.0, "m");
  known_bottom_sigma_ = params.number("known_bottom_sigma", known_bottom_sigma_, 0.01, 10.0, "m");
  manual_timeout_ = params.number("manual_timeout", manual_timeout_, 1.0, 3600.0, "s");
  // Spool, limits, profiler and estimator parameters carry the names of the config fields; their
  // ranges are the core's (validateProfilerConfig), so the message names the parameter to fix.
  auto d = [&](const char* name, double* value) {
    *value = params.number(name, *value, Range::any());
  };
  d("drum_radius", &c->spool.drum_radius);
  d("cable_diameter", &c->spool.cable_diameter);
  c->spool.layer_pitch = c->spool.cable_diameter;
  d("layer_pitch", &c->spool.layer_pitch);
  d("drum_width", &c->spool.drum_width);
  d("cable_length", &c->spool.cable_length);
  d("counts_per_rev", &c->spool.counts_per_rev);
  d("gear_ratio", &c->spool.gear_ratio);
  d("max_velocity", &c->limits.max_velocity);
  d("max_acceleration", &c->limits.max_acceleration);
  d("max_jerk", &c->limits.max_jerk);
  d("max_motor_count_rate", &c->max_motor_count_rate);
  d("spooler_depth_offset", &c->spooler_depth_offset);
  d("default_target_height", &c->default_target_height);
  d("default_descent_speed", &c->default_descent_speed);
  d("default_ascent_speed", &c->default_ascent_speed);
  d("default_bin_size", &c->default_bin_size);
  d("cable_reserve", &c->cable_reserve);
  d("min_clearance", &c->min_clearance);
  d("clearance_sigmas", &c->clearance_sigmas);
  d("dead_reckoning_speed", &c->dead_reckoning_speed);
  d("lost_timeout", &c->lost_timeout);
  d("ice_pick_stable_time", &c->ice_pick_stable_time);
  d("ice_pick_timeout", &c->ice_pick_timeout);
  d("arrive_tolerance", &c->arrive_tolerance);
  d("settle_time", &c->settle_time);
  d("imaging_rise", &c->imaging_rise);
  d("imaging_speed", &c->imaging_speed);
  d("image_spacing", &c->image_spacing);
  d("led_warmup", &c->led_warmup);
  d("stow_slow_zone", &c->stow_slow_zone);
  d("stow_speed", &c->stow_speed);
  d("max_following_error", &c->max_following_error);
  d("stall_time", &c->stall_time);
  d("motor_torque_constant", &c->motor_torque_constant);
  d("current_sign", &c->current_sign);
  d("sonde_wet_weight", &c->sonde_wet_weight);
  d("slack_fraction", &c->slack_fraction);
  d("overload_factor", &c->overload_factor);
  d("max_cast_time", &c->max_cast_time);
  d("altimeter_offset", &c->estimator.altimeter_offset);
  d("altimeter_min_range", &c->estimator.altimeter_min_range);
  d("altimeter_max_range", &c->estimator.altimeter_max_range);
  d("pressure_sigma", &c->estimator.pressure_sigma);
  d("altimeter_sigma", &c->estimator.altimeter_sigma);
  d("lock_timeout", &c->estimator.lock_timeout);
  d("max_height_sigma", &c->estimator.max_height_sigma);
  c->vehicle_timeout = odom_timeout_;  // for the odometry and the mission's ice-pick state
  const std::string error = validateProfilerConfig(*c);
  if (!error.empty()) throw std::invalid_argument("invalid parameter: " + error);
}

}  // namespace endurance_sonde
