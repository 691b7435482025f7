// Physical plant of one sonde cast, for the Monte-Carlo bench and the cast tests (no ROS).
//
// Winch: a Copley-style servo velocity loop (PI on the encoder-derived drum speed, current
// limit) driving motor + gearbox + drum inertia against the cable torque and friction; the
// encoder is an integer motor count. Cable: elastic (EA / length), slack-capable, at an angle set
// by the current. Sonde: mass + added mass, wet weight, quadratic drag, resting in its cradle at
// zero payout. Lake: a bottom plane with a slope under the vehicle. Sensors: a PA500-style
// altimeter with dropout bursts, random misses and spurious echoes; the sonde's pressure depth
// with a bias; the vehicle's depth; the DVL altitude under the vehicle.
// The plant knows nothing about the profiler: it is driven only by the winch command.
#pragma once

#include <array>
#include <random>

#include "endurance_sonde/profile_binner.h"
#include "endurance_sonde/spool_kinematics.h"

namespace endurance_sonde {
struct CastPlantConfig {
  SpoolGeometry spool;                 // the real drum (may differ from the controller's model)
  double motor_inertia = 2e-4;         // [kg m^2] rotor
  double drum_inertia = 0.05;          // [kg m^2] drum + wound cable
  double torque_constant = 0.1;        // [N m/A]
  double current_limit = 8.0;          // [A]
  double servo_bandwidth = 40.0;       // [rad/s] velocity loop
  double viscous_friction = 0.02;      // [N m s/rad] at the drum
  double coulomb_friction = 0.3;       // [N m] at the drum
  double cable_ea = 1e5;               // [N] axial stiffness EA
  double cable_angle = 0.05;           // [rad] from the vertical (current)
  double sonde_mass = 12.0;            // [kg]
  double sonde_added_mass = 3.0;       // [kg]
  double sonde_wet_weight = 30.0;      // [N]
  double sonde_drag_area = 0.012;      // [m^2] Cd * A
  double altimeter_below_port = 0.3;   // [m] altimeter face below the pressure port
  double ice_draft = 4.0;              // [m] vehicle depth reference when ice-picked
  double spooler_offset = 0.3;         // [m] cable exit below the vehicle depth reference
  double ice_pick_time = 1.0;          // [s] the vehicle settles against the ice after this
  double bottom_under_vehicle = 30.0;  // [m] bottom depth right under the spooler
  double bottom_slope = 0.05;          // [rad] along the cable's drift direction
  double dvl_offset = 1.0;             // [m] DVL horizontally behind the spooler
  // Sensors
  double altimeter_noise = 0.005;         // [m] + 0.1 % of range
  double altimeter_max_range = 50.0;      // [m]
  double altimeter_burst_max = 5.0;       // [s] longest dropout burst
  double altimeter_burst_rate = 0.0064;   // [-] per reading: a burst starts
  double altimeter_miss = 0.176;          // [-] random misses outside bursts
  double altimeter_spurious = 0.02;       // [-] spurious echo (suspended matter, the cable)
  double altimeter_clutter_rate = 0.003;  // [-] per reading: 0.5-2 s of steady near-field echo
  bool altimeter_dead = false;            // never an echo (fault injection)
  double soft_bottom_range = 0.0;         // [m] > 0: 95 % of echoes lost beyond this range
  double pressure_bias = 0.0;             // [m]
  double pressure_noise = 0.005;          // [m]
  double sample_loss = 0.01;              // [-] sonde lines lost on the cable
  double vehicle_depth_noise = 0.005;     // [m]
  double dvl_altitude_noise = 0.05;       // [m]
};

struct PlantTruth {
  double time = 0.0;         // [s]
  double payout = 0.0;       // [m] true cable off the drum
  double sonde_depth = 0.0;  // [m] pressure port
  double sonde_velocity = 0.0;
  double height = 0.0;   // [m] altimeter face above the bottom under the sonde
  double tension = 0.0;  // [N]
  double current = 0.0;  // [A]
  bool bottom_contact = false;
  long long encoder_counts = 0;
  double vehicle_depth = 0.0;  // [m]
};

class CastPlant {
 public:
  CastPlant(const CastPlantConfig& config, unsigned seed);

  // Winch velocity command as the spooler driver sends it to the drive [counts/s].
  void setMotorRateCommand(double counts_per_s) { rate_cmd_ = counts_per_s; }
  void stop() { rate_cmd_ = 0.0; }
  void advance(double dt);

  const PlantTruth& truth() const { return truth_; }
  bool everTouchedBottom() const { return ever_contact_; }
  double minHeight() const { return min_height_; }

  // Sensors (each call draws one reading).
  long long encoderCounts() const { return truth_.encoder_counts; }
  double motorCurrentReading();
  // false when the altimeter gives no echo.
  bool altimeterReading(double* range);
  // false when the sample line was lost.
  bool sondeSample(SondeSampleData* sample);
  double vehicleDepthReading();
  bool icePicked() const { return truth_.time >= config_.ice_pick_time; }
  double dvlAltitudeReading();
  double altimeterMissFraction() const;

  // True water column (for reference and the tests).
  static void waterColumn(double depth, double ice_draft, std::array<double, kInstrumentCount>* v);

 private:
  double bottomUnderSonde() const;

  CastPlantConfig config_;
  SpoolKinematics true_spool_;
  std::mt19937 rng_;
  std::normal_distribution<double> n01_{0.0, 1.0};
  std::uniform_real_distribution<double> u01_{0.0, 1.0};
  PlantTruth truth_;
  double drum_angle_ = 0.0;  // [rad] payout direction, 0 = stowed
  double drum_rate_ = 0.0;   // [rad/s]
  double rate_cmd_ = 0.0;    // [counts/s]
  double integral_ = 0.0;    // [A] velocity loop integrator
  double rate_est_ = 0.0;    // [rad/s] encoder-derived drum speed
  long long last_counts_ = 0;
  double sonde_v_ = 0.0;
  bool seated_ = true;
  bool ever_contact_ = false;
  double min_height_ = 1e9;
  double burst_until_ = -1.0;
  double clutter_until_ = -1.0;
  double clutter_range_ = 0.0;
  long altimeter_reads_ = 0;
  long altimeter_misses_ = 0;
  unsigned sequence_ = 0;
};

}  // namespace endurance_sonde
