#include "endurance_sim/contact_model.h"

#include <algorithm>
#include <cmath>

namespace endurance_sim {

namespace {

constexpr int kRingPoints = 16;      // sample points per ring of the hull side
constexpr int kSideRings = 5;        // rings from the bottom to the top edge
constexpr int kInnerFacePoints = 8;  // points on a ring at half radius of each end face
// Points that carry one end face's load: its rim ring, the inner ring and the centre.
constexpr int kFacePoints = kRingPoints + kInnerFacePoints + 1;

}  // namespace

const char* surfaceName(Surface s) {
  switch (s) {
    case Surface::kIce:
      return "ice";
    case Surface::kBottom:
      return "bottom";
    case Surface::kHoleWall:
      return "hole_wall";
    case Surface::kGlacier:
      return "glacier";
  }
  return "unknown";
}

ContactModel::ContactModel(const VehicleModel& model, const ContactParams& params)
    : params_(params) {
  const double r = model.hull_radius;
  const double h = model.hull_height;
  for (int ring = 0; ring < kSideRings; ++ring) {
    const double z = -0.5 * h + h * ring / (kSideRings - 1);
    for (int i = 0; i < kRingPoints; ++i) {
      const double a = 2.0 * M_PI * i / kRingPoints;
      samples_.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  }
  for (const double z : {-0.5 * h, 0.5 * h}) {  // [m] bottom and top faces
    samples_.emplace_back(0.0, 0.0, z);
    for (int i = 0; i < kInnerFacePoints; ++i) {
      const double a = 2.0 * M_PI * (i + 0.5) / kInnerFacePoints;
      samples_.emplace_back(0.5 * r * std::cos(a), 0.5 * r * std::sin(a), z);
    }
  }
  point_stiffness_ = params.stiffness / kFacePoints;
  // Damping per point: damping_ratio of critical for the heave mass on two points, so a contact
  // of a few points (the side against a wall) does not bounce and a full face is overdamped.
  const double heave_mass = model.mass + model.added_mass[2];
  point_damping_ = 2.0 * params.damping_ratio * std::sqrt(point_stiffness_ * 0.5 * heave_mass);
  reach_ = std::hypot(r, 0.5 * h) + 1.0;
}

double ContactModel::maxStableTimeStep(const VehicleModel& model) const {
  // Explicit penalty forces: the stiffest mode of a full end face in contact (heave, or roll /
  // pitch about the face's points) must stay inside the stability limits of the integrator:
  // omega dt < 0.5 and c dt / m < 1.5.
  const Vector6d m = model.totalMass();
  double arm2 = 0.0;  // sum of the squared roll arms of one face's points [m^2]
  for (const Eigen::Vector3d& s : samples_) {
    if (std::abs(s.z() - samples_.back().z()) < 1e-9) {
      arm2 += s.y() * s.y();
    }
  }
  const double rot_inertia = std::min(m[3], m[4]);
  const double k_lin = kFacePoints * point_stiffness_ / m[2];
  const double k_rot = arm2 * point_stiffness_ / rot_inertia;
  const double c_lin = kFacePoints * point_damping_ / m[2];
  const double c_rot = arm2 * point_damping_ / rot_inertia;
  const double omega = std::sqrt(std::max(k_lin, k_rot));  // [rad/s]
  const double damping = std::max(c_lin, c_rot);           // [1/s]
  return std::min(0.5 / omega, 1.5 / std::max(damping, 1e-9));
}

ContactResult ContactModel::compute(const LakeWorld& world, const VehicleState& state) const {
  ContactResult result;
  // Broad phase: a surface far from the hull centre cannot touch any sample point. The bottom
  // gets twice the margin for its slope under the hull.
  const Eigen::Vector3d& centre = state.position;
  const bool check_bottom = centre.z() - world.bottomZ(centre.x(), centre.y()) < 2.0 * reach_ + 1.0;
  const bool near_hole =
      world.distanceFromHoleAxis(centre.x(), centre.y()) - world.holeRadius() < reach_;
  const bool check_ice =
      near_hole || -world.iceDraftAt(centre.x(), centre.y()) - centre.z() < reach_ + 1.0;
  const bool check_glacier = world.glacierSignedDistance(centre.x(), centre.y()) < reach_ + 1.0;
  if (!check_bottom && !check_ice && !check_glacier) {
    return result;
  }
  const Eigen::Matrix3d rot = state.orientation.toRotationMatrix();
  const Eigen::Vector2d hole = world.holeCentre();
  const double hole_r = world.holeRadius();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // map
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // map, about base_link

  auto apply = [&](Surface s, double clearance, const Eigen::Vector3d& normal,
                   const Eigen::Vector3d& arm, const Eigen::Vector3d& velocity) {
    double& c = result.clearance[static_cast<std::size_t>(s)];
    c = std::min(c, clearance);
    if (clearance >= 0.0) {
      return;
    }
    const double v_n = velocity.dot(normal);
    const double f_n = std::max(0.0, -point_stiffness_ * clearance - point_damping_ * v_n);
    const Eigen::Vector3d v_t = velocity - v_n * normal;
    const double speed_t = v_t.norm();
    Eigen::Vector3d f = f_n * normal;
    if (speed_t > 1e-9) {
      // Regularised Coulomb: viscous below slip_velocity, full mu * N above.
      f -=
          params_.friction * f_n * std::min(speed_t / params_.slip_velocity, 1.0) * (v_t / speed_t);
    }
    force += f;
    torque += arm.cross(f);
  };

  for (const Eigen::Vector3d& sample : samples_) {
    const Eigen::Vector3d arm = rot * sample;  // map, from base_link
    const Eigen::Vector3d p = state.position + arm;
    const Eigen::Vector3d velocity =
        rot * (state.linear_velocity + state.angular_velocity.cross(sample));

    // Bottom: surface z = -depth(x, y); normal up the depth gradient.
    if (check_bottom) {
      const double zb = world.bottomZ(p.x(), p.y());
      const Eigen::Vector2d g = world.depthGradientAt(p.x(), p.y());
      const Eigen::Vector3d n = Eigen::Vector3d(g.x(), g.y(), 1.0).normalized();
      const double clearance = (p.z() - zb) * n.z();
      if (clearance < 1.0) {
        apply(Surface::kBottom, clearance, n, arm, velocity);
      }
    }

    // Ice slab between z = -draft and z = freeboard, pierced by the melt hole.
    if (check_ice && p.z() < world.iceFreeboard()) {
      const double draft = world.iceDraftAt(p.x(), p.y());
      const double r_h = (p.head<2>() - hole).norm();
      const double below_underside = -draft - p.z();  // > 0 under the ice
      if (r_h >= hole_r) {
        const double to_wall = r_h - hole_r;
        if (below_underside < 0.0 && to_wall < -below_underside) {
          // Inside the slab, nearer to the hole wall: push back into the hole.
          const Eigen::Vector2d radial = (p.head<2>() - hole) / std::max(r_h, 1e-9);
          apply(Surface::kHoleWall, -to_wall, Eigen::Vector3d(-radial.x(), -radial.y(), 0.0), arm,
                velocity);
        } else if (below_underside < 1.0) {
          const Eigen::Vector2d g = world.iceDraftGradientAt(p.x(), p.y());
          // Underside z = -D(x, y); unit normal into the water.
          const Eigen::Vector3d n = Eigen::Vector3d(-g.x(), -g.y(), -1.0).normalized();
          apply(Surface::kIce, below_underside * -n.z(), n, arm, velocity);
        }
      } else if (below_underside < 0.0) {
        // In the hole, level with the ice: clearance to the wall.
        const Eigen::Vector2d radial = (p.head<2>() - hole) / std::max(r_h, 1e-9);
        apply(Surface::kHoleWall, hole_r - r_h, Eigen::Vector3d(-radial.x(), -radial.y(), 0.0), arm,
              velocity);
      }
    }

    // Glacier face: vertical wall from the bottom to its top.
    if (check_glacier && p.z() < world.glacierTop()) {
      Eigen::Vector2d n2;
      const double sd = world.glacierSignedDistance(p.x(), p.y(), &n2);
      if (sd < 1.0) {
        apply(Surface::kGlacier, sd, Eigen::Vector3d(n2.x(), n2.y(), 0.0), arm, velocity);
      }
    }
  }
  const Eigen::Matrix3d r_t = rot.transpose();
  result.wrench.head<3>() = r_t * force;
  result.wrench.tail<3>() = r_t * torque;
  return result;
}

void ContactCounter::update(const ContactResult& result) {
  for (std::size_t s = 0; s < kSurfaceCount; ++s) {
    const double c = result.clearance[s];
    if (c < 0.0) {
      max_penetration_ = std::max(max_penetration_, -c);
      if (!touching_[s]) {
        touching_[s] = true;
        ++events_[s];
      }
    } else if (c > release_gap_) {
      touching_[s] = false;
    }
  }
}

}  // namespace endurance_sim
