#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "endurance_sim/lake_world.h"
#include "endurance_sim/vehicle_dynamics.h"
#include "endurance_sim/vehicle_model.h"

namespace endurance_sim {

enum class Surface : std::size_t { kIce = 0, kBottom = 1, kHoleWall = 2, kGlacier = 3 };
constexpr std::size_t kSurfaceCount = 4;
const char* surfaceName(Surface s);

struct ContactParams {
  double stiffness = 5.0e5;     // [N/m] penalty stiffness of one full hull face
  double damping_ratio = 1.0;   // [-] against the vehicle's heave mass
  double friction = 0.3;        // [-] Coulomb coefficient
  double slip_velocity = 0.01;  // [m/s] friction is viscous below this speed
  double release_gap = 0.01;    // [m] hysteresis for counting contact events
};

struct ContactResult {
  Vector6d wrench = Vector6d::Zero();  // body force [N] and torque [N m] about base_link
  // Smallest signed distance [m] of a hull sample point from each surface (negative = the hull
  // penetrates it); +infinity when no sample point is near that surface.
  std::array<double, kSurfaceCount> clearance;
  ContactResult() { clearance.fill(std::numeric_limits<double>::infinity()); }
};

// Penalty contact between the hull (a vertical cylinder of hull_radius x hull_height around
// base_link, sampled on five rings of its side and on both end faces) and the lake: the bottom,
// the ice cover as a solid slab from its underside to its top pierced by the melt hole (a point
// inside the slab is pushed out through the nearer of the underside and the hole wall), and the
// glacier face. Each penetrating sample point gets a spring-damper normal force (never pulling)
// and regularised Coulomb friction, so the vehicle comes to rest against the ice without jitter.
class ContactModel {
 public:
  ContactModel(const VehicleModel& model, const ContactParams& params);

  ContactResult compute(const LakeWorld& world, const VehicleState& state) const;

  const std::vector<Eigen::Vector3d>& samplePoints() const { return samples_; }  // base_link
  // Largest physics dt [s] for which the explicit penalty forces stay stable on this vehicle.
  double maxStableTimeStep(const VehicleModel& model) const;
  const ContactParams& params() const { return params_; }

 private:
  ContactParams params_;
  std::vector<Eigen::Vector3d> samples_;
  double point_stiffness_;  // [N/m]
  double point_damping_;    // [N s/m]
  double reach_;            // [m] from base_link to the farthest sample point, plus a margin
};

// Counts contact events per surface: an event is the hull entering contact (clearance < 0) after
// having been at least release_gap away from that surface.
class ContactCounter {
 public:
  explicit ContactCounter(double release_gap) : release_gap_(release_gap) {}
  void update(const ContactResult& result);

  unsigned events(Surface s) const { return events_[static_cast<std::size_t>(s)]; }
  bool touching(Surface s) const { return touching_[static_cast<std::size_t>(s)]; }
  double maxPenetration() const { return max_penetration_; }  // [m] since start

 private:
  double release_gap_;
  std::array<unsigned, kSurfaceCount> events_{};
  std::array<bool, kSurfaceCount> touching_{};
  double max_penetration_ = 0.0;
};

}  // namespace endurance_sim
