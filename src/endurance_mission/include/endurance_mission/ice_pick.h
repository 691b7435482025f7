// Ice-pick: the vehicle stops, holds its lateral position with the vertical thrusters idle, floats
// up on its positive buoyancy and rests against the underside of the ice (the seed vehicle's way
// of holding still for a cast). This detector decides, from what the vehicle measures only (depth
// and its rate, horizontal speed from the DVL / navigation, vertical acceleration from the IMU),
// when it has touched the ice and when it has settled there. ROS-free; the one source of truth
// for the profiler and the executive.
#pragma once

#include <limits>
#include <string>

namespace endurance_mission {

enum class IcePickState { IDLE, RISING, CONTACT, SETTLED, FAILED };
const char* toString(IcePickState s);

struct IcePickConfig {
  double contact_depth = 4.0;      // [m] depth of the vehicle's reference point resting against
                                   // the ice: mean draft + the reference's distance to the top
  double contact_tolerance = 0.6;  // [m] the ice underside's undulations and the draft's error
  double min_rise = 0.3;           // [m] risen at least this far from the start before a stop
                                   // counts as the touch (a vehicle that was holding depth is
                                   // also "stopped" when its thrusters go idle)
  double stop_rate = 0.02;         // [m/s] |depth rate| below which the rise has stopped
  double contact_time = 2.0;       // [s] stopped this long near contact_depth: touching
  double settle_speed = 0.05;      // [m/s] horizontal speed below which the vehicle is still
  double settle_time = 5.0;        // [s] touching and still this long: settled
  double leave_rate = 0.05;        // [m/s] sinking faster than this: left the ice
  double bump_accel = 0.5;         // [m/s^2] |vertical acceleration| of the touch (IMU), optional
  double timeout = 180.0;          // [s] from the start to settled, else FAILED
};
void validate(const IcePickConfig& c);  // throws endurance_common::ParamError naming the field

struct IcePickInput {
  double t = 0.0;           // [s]
  double depth = 0.0;       // [m] positive down
  double depth_rate = 0.0;  // [m/s] positive down (sinking)
  double horizontal_speed = std::numeric_limits<double>::quiet_NaN();  // [m/s]; NaN unknown
  double vertical_accel = std::numeric_limits<double>::quiet_NaN();    // [m/s^2]; NaN unknown
};

class IcePickDetector {
 public:
  explicit IcePickDetector(const IcePickConfig& config);
  void start(double t);
  void stop();  // back to IDLE
  IcePickState update(const IcePickInput& in);
  IcePickState state() const { return state_; }
  const std::string& reason() const { return reason_; }
  /// [s] since the state was entered, at the last update.
  double timeInState() const { return last_t_ - entered_; }
  bool bumpSeen() const { return bump_; }

 private:
  void enter(IcePickState s, double t, std::string reason);

  IcePickConfig c_;
  IcePickState state_ = IcePickState::IDLE;
  std::string reason_ = "not started";
  double started_ = 0.0;
  double entered_ = 0.0;
  double last_t_ = 0.0;
  double stopped_since_ = -1.0;  // [s] start of the current run of |depth rate| < stop_rate
  double still_since_ = -1.0;    // [s] start of the current run of slow horizontal speed
  bool bump_ = false;
  double start_depth_ = 0.0;  // [m] at the first update after start
  bool have_start_depth_ = false;
};

}  // namespace endurance_mission
