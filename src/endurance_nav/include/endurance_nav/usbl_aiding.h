// USBL aiding: each fix corrects the map -> odom offset, odom stays continuous.
//
// The algorithm, derived step by step, is in src/endurance_nav/docs/usbl_aiding.md;
// the sections cited here are its. In short:
// 1. Geometry: the fix's transponder vector, rotated into map with the attitude at its time of
//    validity, the vertical discarded; sigma = sigma_constant + sigma_per_range * range.
// 2. State x = [c, b, s] (offset, AHRS heading error, DVL scale error): the map -> odom offset at
//    the dead-reckoned displacement d is c + (R(-b) / (1 + s) - I) d, and a fix of a transponder
//    at A from the start measures c + (I - R(b)) A + (1 / (1 + s) - 1) d, kept exact and
//    linearised at the estimate (EKF); fixes are fused at their own time of validity.
// 3. Gate: chi2(2) on cap(H P H^T) + R, the predicted covariance capped at gate_cap_sigma.
// 4. Geometry mask: no-trust polygons and reflector segments (the glacier face).
// 5. Consistency window: a gated fix is held for confirm_count later fixes; a run that agrees
//    with itself but not with dead reckoning is rejected as a bias.
// 6. Bearing-sector distrust after repeated bias rejections.
// 7. Re-acquisition of a genuine drift beyond the cap, confirmed by consistent fixes.
#pragma once

#include "endurance_nav/types.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <string>
#include <vector>

namespace endurance_nav {

struct NoTrustPolygon {
  std::vector<Eigen::Vector2d> vertices;  // [m] map, at least 3, either winding
};

struct Reflector {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();  // [m] map, segment end points
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double clearance = 50.0;  // [m] fixes are not trusted this close to the segment
};

struct Transponder {
  std::string id;                                      // as in the fixes ("B01")
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] map, surveyed
};

struct UsblConfig {
  // With `transponders` empty the fixes are of the one transponder at `transponder_position`
  // (the first id seen; fixes of other ids are rejected as invalid); otherwise a fix is placed at
  // the transponder with its id, and fixes of other ids are rejected as invalid. A transponder away
  // from the hole makes the heading error observable (section 2).
  Eigen::Vector3d transponder_position = Eigen::Vector3d(0.0, 0.0, -8.0);  // [m] map
  std::vector<Transponder> transponders;
  bool require_transponder_id = false;  // reject every fix when `transponders` is empty too
  Eigen::Vector3d lever_arm = Eigen::Vector3d::Zero();  // [m] usbl_link origin in base_link
  Eigen::Quaterniond mounting = Eigen::Quaterniond::Identity();  // usbl_link in base_link
  double sigma_constant = 0.9;                                   // [m]
  double sigma_per_range = 0.019;                                // [-]
  double min_range = 0.5;                                        // [m]
  double max_range = 2000.0;                                     // [m]
  // Systematic dead-reckoning errors estimated as states (section 2); 0 = not estimated.
  double heading_error_sigma = 0.05;  // [rad] prior 1-sigma of the AHRS heading error (~3 deg)
  double heading_error_walk = 1.4e-4;  // [rad/sqrt(s)] its slow change
  // [m] a fix updates the heading error only when its transponder lies at least this far from
  // the estimated start (the lever A = T - c of section 2): nearer, the heading error is not
  // observable (a heading-up fix is rotated as dead reckoning is), and a lever of the start
  // offset's own error would let fix noise rotate the whole estimate further than DR drifted
  double heading_error_min_lever = 100.0;
  double scale_error_sigma = 0.003;   // [-] prior 1-sigma of the DVL velocity scale error
  double scale_error_walk = 1e-6;     // [1/sqrt(s)]
  double gate_chi2 = 13.82;           // 2 dof, 99.9 %
  double gate_cap_sigma = 3.0;        // [m] cap on the DR 1-sigma used in gates
  double bias_chi2 = 13.82;           // 2 dof, 99.9 %
  int window_size = 8;
  double window_time = 60.0;  // [s]
  int confirm_count = 4;
  double hold_timeout = 30.0;  // [s]
  double max_fix_age = 60.0;   // [s] older fixes are rejected
  int sector_count = 12;
  int sector_distrust_count = 2;
  double sector_memory = 300.0;  // [s]
  int reacquire_count = 8;
  std::vector<NoTrustPolygon> no_trust_zones;
  std::vector<Reflector> reflectors;

  void validate() const;  // throws std::invalid_argument naming the field
};

/// The odom filter's state at one time, from the history buffer.
struct OdomSnapshot {
  double stamp = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();       // [m] base_link in odom
  Eigen::Matrix2d covariance_xy = Eigen::Matrix2d::Zero();  // [m^2] odom horizontal covariance
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();
};

/// Result of the fix geometry (step 1).
struct FixGeometry {
  bool valid = false;
  Eigen::Vector2d vehicle_xy = Eigen::Vector2d::Zero();  // [m] map
  double range = 0.0;                                    // [m] slant
  double bearing = 0.0;  // [rad] from the transponder to the vehicle, ENU
  double sigma = 0.0;    // [m]
};

/// The geometry of `fix` of the transponder at `transponder` [m] map (step 1).
FixGeometry computeFixGeometry(const UsblConfig& config, const UsblFix& fix,
                               const Eigen::Quaterniond& attitude, double vehicle_z,
                               const Eigen::Vector3d& transponder);

class UsblAiding {
 public:
  using State = Eigen::Matrix<double, 4, 1>;       // [c_x, c_y [m], heading error [rad], scale]
  using Covariance = Eigen::Matrix<double, 4, 4>;  // of State
  using Jacobian = Eigen::Matrix<double, 2, 4>;    // of an offset with respect to State

  explicit UsblAiding(const UsblConfig& config);

  /// Starts the offset at `offset` [m] with covariance [m^2], referenced to `at` (whose odom
  /// position becomes the start of the dead-reckoned track); heading and scale errors start at 0
  /// with their configured priors.
  void reset(const Eigen::Vector2d& offset, const Eigen::Matrix2d& covariance,
             const OdomSnapshot& at);

  /// Processes one fix. `at_fix` is the odom state at the fix's time of validity, `now` the
  /// newest. Returns every fix decided by this call (this one if rejected at once, and earlier
  /// pending ones whose window is now complete).
  std::vector<FixReport> addFix(const UsblFix& fix, const OdomSnapshot& at_fix,
                                const OdomSnapshot& now);
  /// Decides pending fixes whose hold timed out.
  std::vector<FixReport> flush(const OdomSnapshot& now);

  /// [m] map - odom offset at the odom position `odom_xy` (section 2).
  Eigen::Vector2d offset(const Eigen::Vector2d& odom_xy) const;
  /// [m^2] covariance of the map position at `now` (its odom position and time).
  Eigen::Matrix2d covariance(const OdomSnapshot& now) const;
  const State& state() const { return x_; }
  /// [rad] estimated AHRS heading error and its 1-sigma.
  double headingError() const { return x_(2); }
  double headingErrorSigma() const { return std::sqrt(std::max(0.0, p_(2, 2))); }
  /// [-] estimated DVL scale error and its 1-sigma.
  double scaleError() const { return x_(3); }
  double scaleErrorSigma() const { return std::sqrt(std::max(0.0, p_(3, 3))); }
  double lastAcceptedStamp() const { return last_accepted_stamp_; }
  std::size_t pendingCount() const;

  /// Offset filter state for checkpoints.
  struct Persisted {
    State state;
    Covariance covariance;
    double ref_stamp;
    Eigen::Matrix2d ref_odom_covariance;
    Eigen::Vector2d odom_origin;  // [m] odom position of the track's start
    double last_accepted_stamp;
  };
  Persisted persisted() const;
  void restorePersisted(const Persisted& persisted);

 private:
  struct Candidate {
    FixReport report;
    Eigen::Vector2d offset_measurement;  // z = predictFix(x, d, transponder_xy) + noise
    Eigen::Vector2d d;                   // [m] odom displacement from the track's start
    Eigen::Vector2d transponder_xy;      // [m] map xy of the transponder - the track's odom start
    Eigen::Matrix2d noise;
    Eigen::Matrix2d odom_covariance;  // odom xy covariance at the fix's time
    State prior_state;                // estimate when the fix arrived
    Covariance prior_covariance;      // propagated to the fix's time
    double arrival = 0.0;
    int transponder = 0;  // index into transponders_
    bool decided = false;
  };

  /// The offset at odom displacement d from the start, for state x (section 2), and its Jacobian.
  static Eigen::Vector2d offsetAt(const State& x, const Eigen::Vector2d& d);
  static Jacobian offsetJacobian(const State& x, const Eigen::Vector2d& d);
  /// What a fix measures (z) at odom displacement d of a transponder at `transponder` (map xy
  /// minus the track's odom start), for state x, and its Jacobian. A transponder nearer the
  /// estimated start than `min_lever` gives the heading error no column (its lever is too short
  /// to observe it: the gate, the fusion and the re-acquisition all see the same rule).
  static Eigen::Vector2d predictFix(const State& x, const Eigen::Vector2d& d,
                                    const Eigen::Vector2d& transponder);
  static Jacobian fixJacobian(const State& x, const Eigen::Vector2d& d,
                              const Eigen::Vector2d& transponder, double min_lever);
  Covariance propagatedCovariance(const Eigen::Matrix2d& odom_cov_at, double stamp) const;
  bool inMask(const Eigen::Vector2d& xy) const;
  int sectorOf(double bearing, int transponder) const;
  /// Index into transponders_ of the fix's transponder id, -1 when it is not one of them.
  int transponderOf(const std::string& id);
  bool sectorDistrusted(int sector, double stamp) const;
  void fuse(const Candidate& fix);
  void decide(std::size_t index, std::vector<FixReport>* out);
  std::vector<FixReport> decideReady(const OdomSnapshot& now);
  void tryReacquire(std::vector<FixReport>* out);

  UsblConfig config_;
  State x_ = State::Zero();
  Covariance p_ = Covariance::Identity();  // at ref_stamp_
  Eigen::Vector2d odom_origin_ = Eigen::Vector2d::Zero();
  double ref_stamp_ = 0.0;
  Eigen::Matrix2d ref_odom_covariance_ = Eigen::Matrix2d::Zero();
  double last_accepted_stamp_ = -1.0;
  // The transponders fixes are placed at: config.transponders, or the one at
  // transponder_position (its id taken from the first fix), or none.
  std::vector<Transponder> transponders_;
  std::deque<Candidate> candidates_;         // gated fixes, recent, in stamp order
  std::deque<Candidate> recent_rejections_;  // consecutive gate/bias rejections
  std::vector<std::deque<double>> sector_bias_stamps_;
  std::vector<double> sector_distrust_until_;
  double reacquire_scatter_chi2_ = 0.0;  // chi-square 99.9 % quantile, 2 (reacquire_count - 1) dof
};

/// Largest-eigenvalue cap of a 2x2 covariance (shape kept).
Eigen::Matrix2d capCovariance(const Eigen::Matrix2d& covariance, double max_sigma);
/// Projection of a symmetric 2x2 matrix onto the positive semi-definite cone.
Eigen::Matrix2d clampPsd(const Eigen::Matrix2d& m);

}  // namespace endurance_nav
