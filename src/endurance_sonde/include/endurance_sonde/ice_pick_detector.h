// Is the vehicle resting against the ice (ice-picked)? Decided from its motion: the vehicle
// floats up against the ice cover and stays there, so at rest it neither rises/sinks nor drifts.
// The ROS wrapper feeds it the navigation's odometry (depth rate and horizontal speed, the body
// twist of an ice-picked, level vehicle); the profiler only casts while the answer is yes.
#pragma once

#include <string>

namespace endurance_sonde {
struct IcePickConfig {
  double max_vertical_speed = 0.03;    // [m/s] |depth rate| at or below this: not rising/sinking
  double max_horizontal_speed = 0.05;  // [m/s] at or below this: not drifting
  double timeout = 1.0;                // [s] a motion state older than this is stale
};

// "" when valid, else a message naming the field and its allowed range.
std::string validateIcePickConfig(const IcePickConfig& config);

// One motion state of the vehicle.
struct VehicleMotion {
  double stamp = 0.0;             // [s] when it was received
  double depth_rate = 0.0;        // [m/s] positive down
  double horizontal_speed = 0.0;  // [m/s]
};

enum class IcePickReason {
  RESTING,
  NO_STATE,    // no motion state received yet
  STALE,       // the latest is older than the timeout
  INVALID,     // the latest has a non-finite speed
  VERTICAL,    // rising or sinking faster than max_vertical_speed
  HORIZONTAL,  // drifting faster than max_horizontal_speed
};
const char* toString(IcePickReason reason);

struct IcePickDecision {
  bool resting = false;
  IcePickReason reason = IcePickReason::NO_STATE;
  std::string message;  // the reason in words, with the figures
};

class IcePickDetector {
 public:
  // Throws std::invalid_argument naming the field when the config is invalid.
  explicit IcePickDetector(const IcePickConfig& config = IcePickConfig());

  const IcePickConfig& config() const { return config_; }
  void update(const VehicleMotion& motion);
  bool hasState() const { return have_state_; }
  const VehicleMotion& latest() const { return latest_; }
  // The decision at time `now` [s] from the latest motion state.
  IcePickDecision decide(double now) const;
  // The same, given the latest state's age [s] (now - its stamp) measured by the caller: ros::Time
  // differences are exact in nanoseconds, a difference of two stamps in seconds since 1970 is not.
  IcePickDecision decideAtAge(double age) const;

 private:
  IcePickConfig config_;
  bool have_state_ = false;
  VehicleMotion latest_;
};

}  // namespace endurance_sonde
