// ROS-free sonde profiler: the cast state machine, its safety checks, and manual moves.
//
// Sequence: ice-pick confirmed (the mission's ice-pick state SETTLED for ice_pick_stable_time) ->
// spool down smoothly -> stop at the target height above
// the bottom -> (LED on, pictures while rising `imaging_rise`) -> spool up and stow.
// Safety in every moving phase: a hard payout limit against the estimated bottom (minus a margin
// that grows with the estimate's sigma), the cable reserve and the goal's max payout; a stall /
// tension check from the servo current and the following error; a confidence check that slows
// the descent while dead reckoning and stops it when the estimate is lost; a vehicle that leaves
// the ice-pick, a stale or faulted spooler. Preempt / abort stops and retracts.
//
// All inputs and outputs are plain structs so an actionlib server (or a simulator) can wrap it.
#pragma once

#include <deque>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "endurance_sonde/height_estimator.h"
#include "endurance_sonde/profile_binner.h"
#include "endurance_sonde/s_curve.h"
#include "endurance_sonde/safety_detectors.h"
#include "endurance_sonde/spool_kinematics.h"

namespace endurance_sonde {
// Mirrors endurance_msgs/Profile result outcomes.
enum class Outcome {
  NONE,  // still running or never started
  SUCCEEDED,
  PREEMPTED,
  ABORTED_STALL,
  ABORTED_CONFIDENCE,
  ABORTED_PAYOUT_LIMIT,
  ABORTED_FAULT,
  REJECTED
};
const char* toString(Outcome outcome);

enum class Phase {
  IDLE,
  ICE_PICK_CHECK,
  DESCENDING,
  HOLDING,  // descent stopped: estimate lost, waiting for it to come back
  SETTLING,
  IMAGING,
  ASCENDING,
  STOWING,     // last metre of the ascent, slow
  RETRACTING,  // after preempt / abort
  MANUAL,
  FAULT_HOLD,  // stopped with the sonde out: needs the operator
  DONE
};
const char* toString(Phase phase);

struct ProfileGoal {
  double target_height = 0.0;  // [m] 0 = default (1.0); allowed [0.3, 20]
  double max_payout = 0.0;     // [m] 0 = cable length minus reserve
  double descent_speed = 0.0;  // [m/s] 0 = default
  double ascent_speed = 0.0;   // [m/s] 0 = default
  double bin_size = 0.0;       // [m] 0 = default (0.1); allowed [0.01, 5]
  bool bottom_images = true;
};

struct ProfilerConfig {
  SpoolGeometry spool;
  MotionLimits limits{0.6, 0.15, 0.3};     // winch limits [m/s, m/s^2, m/s^3]
  double max_motor_count_rate = 204800.0;  // [counts/s] 3000 rpm at 4096 counts/rev
  double spooler_depth_offset = 0.3;       // [m] cable exit below the vehicle's depth reference
  double default_target_height = 1.0;      // [m]
  double default_descent_speed = 0.25;     // [m/s]
  double default_ascent_speed = 0.5;       // [m/s]
  double default_bin_size = 0.1;           // [m]
  double cable_reserve = 2.0;              // [m] never pay out the last metres of cable
  double min_clearance = 0.4;              // [m] hard limit above the estimated bottom
  double clearance_sigmas = 3.0;           // [-] plus this many height sigmas
  double dead_reckoning_speed = 0.1;       // [m/s] descent speed without altimeter lock
  double lost_timeout = 10.0;              // [s] estimate lost this long -> abort and retract
  double ice_pick_stable_time = 2.0;       // [s] ice-pick SETTLED this long before the descent
  double ice_pick_timeout = 120.0;         // [s] not confirmed by then: the cast is aborted
  double vehicle_timeout = 2.0;            // [s] an ice-pick state or vehicle depth older than
                                           // this is stale: not ice-picked
  double arrive_tolerance = 0.03;          // [m]
  double settle_time = 1.0;                // [s] hold at the target before turning around
  double imaging_rise = 1.0;               // [m]
  double imaging_speed = 0.05;             // [m/s]
  double image_spacing = 0.1;              // [m] one picture per this much rise
  double led_warmup = 0.2;                 // [s] LED on before the first picture (see yaml)
  double stow_slow_zone = 1.0;             // [m] payout below which the ascent slows
  double stow_speed = 0.1;                 // [m/s]
  double stow_tolerance = 0.02;            // [m]
  double position_gain = 1.0;              // [1/s] reference-following correction
  double max_following_error = 0.15;       // [m]
  double stall_time = 0.5;                 // [s]
  double stall_retry_delay = 2.0;          // [s]
  double motor_torque_constant = 0.1;      // [N m/A]
  double current_sign = 1.0;               // +1 when positive current hauls in
  double sonde_wet_weight = 30.0;          // [N]
  double slack_fraction = 0.3;             // [-] tension below this x weight = slack
  double overload_factor = 4.0;            // [-] tension above this x weight = snag
  double tension_filter_time = 0.3;        // [s]
  double slack_time = 1.0;                 // [s]
  double slack_min_payout = 1.0;           // [m] slack checks start below the cradle
  double max_cast_time = 3600.0;           // [s]
  EstimatorConfig estimator;
};

std::string validateProfilerConfig(const ProfilerConfig& config);

// The spooler driver's latest state. The caller sets valid = false when that state is stale (the
// ROS wrapper applies its spooler_timeout) so the profiler stops the winch.
// `stamp` is the control time; `measured` the time of validity of the reading (the driver's
// header stamp). The stall check and the position correction compare the payout with the
// reference the profiler commanded at `measured`, so the drive line's latency is not mistaken for
// a following error. NaN (or later than `stamp`): the reading is taken as current.
struct SpoolerInput {
  double stamp = 0.0;                                          // [s]
  double measured = std::numeric_limits<double>::quiet_NaN();  // [s]
  bool valid = false;
  bool fault = false;
  double payout = 0.0;           // [m] from the encoder
  double payout_rate = 0.0;      // [m/s]
  double motor_current = 0.0;    // [A]
  double following_error = 0.0;  // [m] drive's own, 0 if not available
};

// The vehicle's depth (the navigation's), the reference of the spooler's depth.
struct VehicleInput {
  double stamp = 0.0;  // [s] when it was measured or received
  bool valid = false;
  double depth = 0.0;  // [m] vehicle depth reference, positive down
};

// The mission's ice-pick decision (endurance_msgs/IcePickState): the one judge of whether the
// vehicle rests against the ice. The profiler only casts while the latest one is SETTLED and no
// older than vehicle_timeout.
struct IcePickInput {
  double stamp = 0.0;    // [s] when it was decided or received
  bool valid = false;    // false: none received yet
  bool settled = false;  // state SETTLED
  std::string state;     // the state's name (IDLE, RISING, CONTACT, SETTLED, FAILED)
  std::string reason;    // the mission's reason for it
};

struct SpoolCommandOut {
  enum class Mode { STOP, VELOCITY };
  Mode mode = Mode::STOP;
  double payout_rate = 0.0;  // [m/s] positive = pay out
  bool led_on = false;
  bool capture_image = false;  // take one bottom picture now
};

struct ProfilerFeedback {
  Phase phase = Phase::IDLE;
  HeightEstimate estimate;
  double payout = 0.0;            // [m]
  double reference_payout = 0.0;  // [m]
  double target_payout = 0.0;     // [m] where the current move ends
  double tension = 0.0;           // [N] estimated from the current
  size_t samples = 0;
  // What the cast waits for before the descent (ICE_PICK_CHECK), "" otherwise; e.g. "waiting for
  // the ice-pick: RISING (vertical thrusters idle: floating up)".
  std::string waiting;
};

struct ProfileResult {
  Outcome outcome = Outcome::NONE;
  std::string message;
  size_t samples = 0;
  double deepest_depth = 0.0;       // [m]
  double final_height = 0.0;        // [m] estimated at the turn-around
  double final_height_sigma = 0.0;  // [m]
  EstimatorState final_estimator_state = EstimatorState::UNINITIALIZED;
  unsigned images_taken = 0;
  double start_depth = 0.0;  // [m] sonde depth when the descent began
  double duration = 0.0;     // [s]
};

struct ManualRequest {
  enum class Mode { RELATIVE, TO_DEPTH, STOW };
  Mode mode = Mode::RELATIVE;
  double distance = 0.0;  // [m] positive = pay out
  double depth = 0.0;     // [m] sonde depth
  double speed = 0.0;     // [m/s] <= 0 = default descent speed
};

class Profiler {
 public:
  // Throws std::invalid_argument with the offending parameter named.
  explicit Profiler(const ProfilerConfig& config = ProfilerConfig());

  const ProfilerConfig& config() const { return config_; }
  const SpoolKinematics& kinematics() const { return kinematics_; }

  // Fills *normalized (defaults applied) and returns "" when valid; otherwise a message naming the
  // field and its allowed range.
  std::string validateGoal(const ProfileGoal& goal, ProfileGoal* normalized) const;
  bool startCast(const ProfileGoal& goal, double stamp, std::string* error);
  // Manual move under the same safety limits; only while idle or done.
  bool startManual(const ManualRequest& request, double stamp, std::string* error);
  void requestPreempt(double stamp);

  void setBottomPrior(double stamp, double bottom_depth, double sigma, BottomSource source);
  void addAltimeter(double stamp, double range, bool valid);
  void addSample(const SondeSampleData& sample);
  void updateVehicle(const VehicleInput& vehicle);
  void updateIcePick(const IcePickInput& ice_pick);
  // Runs the state machine at the spooler state rate and returns the winch command.
  SpoolCommandOut step(const SpoolerInput& spooler);

  bool active() const;  // a cast or manual move is running
  Phase phase() const { return phase_; }
  ProfilerFeedback feedback() const;
  const ProfileResult& result() const { return result_; }
  const ProfileBinner& binner() const { return *binner_; }
  const HeightEstimator& estimator() const { return estimator_; }

 private:
  // The command of the approach to the bottom (DESCENDING, HOLDING, SETTLING).
  struct Approach {
    SpoolCommandOut cmd;
    double target = 0.0;   // [m] payout where the approach stops
    bool braking = false;  // beyond the hard payout limit: braking
  };

  void beginRetract(Outcome outcome, const std::string& message);
  void finish(Outcome outcome, const std::string& message);
  void enterPhase(Phase phase, double t);

  // One method per phase; step() dispatches.
  SpoolCommandOut stepIcePickCheck(const SpoolerInput& spooler, const HeightEstimate& est);
  SpoolCommandOut stepDescending(const SpoolerInput& spooler, const HeightEstimate& est, double dt);
  SpoolCommandOut stepHolding(const SpoolerInput& spooler, const HeightEstimate& est, double dt);
  SpoolCommandOut stepSettling(const SpoolerInput& spooler, const HeightEstimate& est, double dt);
  SpoolCommandOut stepImaging(const SpoolerInput& spooler, double dt);
  SpoolCommandOut stepAscending(const SpoolerInput& spooler, double dt);
  SpoolCommandOut stepStowing(const SpoolerInput& spooler, double dt);
  SpoolCommandOut stepRetracting(const SpoolerInput& spooler, double dt);
  SpoolCommandOut stepManual(const SpoolerInput& spooler, const HeightEstimate& est, double dt);

  // Shared by the phases.
  // True (and the braking command in *cmd) while the estimate is lost: HOLDING, or retracting
  // once it has been lost for lost_timeout.
  bool holdWhileLost(const SpoolerInput& spooler, const HeightEstimate& est, double dt,
                     SpoolCommandOut* cmd);
  Approach approachBottom(const SpoolerInput& spooler, const HeightEstimate& est, double dt);
  void turnAround(const SpoolerInput& spooler, const HeightEstimate& est);
  SpoolCommandOut haulIn(const SpoolerInput& spooler, double dt, double speed);
  double castAscentSpeed(double speed) const;          // the speed, or the default when it is <= 0
  bool arrivedAt(double target, double payout) const;  // cable and reference at the stop
  bool stoppedAt(double target, double payout) const;  // a move to target has ended

  // Safety checks of every moving phase, in this order; false: stopped (FAULT_HOLD or done).
  bool safetyChecks(const SpoolerInput& spooler, double dt);
  bool checkSpooler(const SpoolerInput& spooler);
  void checkVehicle(const SpoolerInput& spooler);
  bool checkStall(const SpoolerInput& spooler);
  bool checkSlack(const SpoolerInput& spooler);
  void checkCastTime(double t);

  SpoolCommandOut track(double target, double speed, double dt, const SpoolerInput& spooler);
  SpoolCommandOut brake(double dt, const SpoolerInput& spooler);
  double payoutLimit(const HeightEstimate& estimate, double payout) const;
  double tensionFromCurrent(double current, double payout) const;
  void resetTracker(double position, double velocity = 0.0, double acceleration = 0.0);
  void recordReference();
  // The reference position at time t (interpolated in the recent history; the oldest or the
  // current one outside it).
  double referenceAt(double t) const;
  // Reference minus payout, the reference taken at the payout's time of validity.
  double positionError(const SpoolerInput& spooler) const;

  ProfilerConfig config_;
  SpoolKinematics kinematics_;
  HeightEstimator estimator_;
  std::unique_ptr<ProfileBinner> binner_;
  JerkLimitedTracker tracker_;
  std::deque<std::pair<double, double>> reference_history_;  // ([s], [m]) since the last reset
  ProfileGoal goal_;
  Phase phase_ = Phase::IDLE;
  ProfileResult result_;
  VehicleInput vehicle_;
  IcePickInput ice_pick_;
  SpoolerInput spooler_;
  bool have_prior_ = false;
  double prior_depth_ = 0.0, prior_sigma_ = 0.0;
  BottomSource prior_source_ = BottomSource::NONE;
  double last_stamp_ = 0.0;
  bool have_stamp_ = false;
  double start_stamp_ = 0.0;
  double phase_stamp_ = 0.0;     // when the current phase began
  Persistence ice_pick_stable_;  // ice-picked and the winch ready for ice_pick_stable_time
  std::string waiting_;          // what ICE_PICK_CHECK waits for (feedback)
  LostEstimateDetector lost_estimate_;
  StallDetector stall_;
  SlackDetector slack_;
  TensionFilter tension_;
  double retry_at_ = -1.0;  // [s] the slow retry after a stall while hauling in; < 0: none
  int stall_count_ = 0;
  double target_payout_ = 0.0;
  double turn_payout_ = 0.0;
  double next_image_payout_ = 0.0;
  bool payout_limited_ = false;
  Outcome pending_outcome_ = Outcome::NONE;
  std::string pending_message_;
  std::string turn_note_;  // why the turn-around was above the target height, if it was
  double manual_target_ = 0.0;
  double manual_speed_ = 0.0;
  bool manual_to_depth_ = false;
  double manual_depth_ = 0.0;
};

}  // namespace endurance_sonde
