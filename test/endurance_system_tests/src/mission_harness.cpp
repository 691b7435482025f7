#include "endurance_system_tests/mission_harness.h"

#include <endurance_driver/conversions.h>
#include <endurance_driver/protocol/mip.h>
#include <endurance_driver/protocol/paroscientific.h>
#include <endurance_driver/protocol/pd0.h>
#include <endurance_driver/protocol/psimssb.h>
#include <endurance_nav/nav_filter.h>
#include <endurance_nav/params.h>
#include <endurance_nav/ros_interface.h>

#include <Eigen/Geometry>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>
#include <utility>

#include "endurance_mission/thrust_allocator.h"
#include "endurance_mission/vehicle_controller.h"
#include "endurance_sim/config_error.h"
#include "endurance_sim/emulators/specific_force.h"

namespace endurance_system_tests {

namespace drv = endurance_driver;
namespace emu = endurance_sim::emulators;

namespace {

constexpr double kAhrsRate = 100.0;  // [Hz] as the emulator node's timers (sim_sensors.yaml)

// The drivers' settings of config/drivers.yaml that shape the messages the filter sees.
constexpr double kDvlBeamAngle = 30.0 * M_PI / 180.0;  // [rad] fallback only
constexpr double kDvlVelocityVar = 1e-4;               // [(m/s)^2]
constexpr double kPressureVar = 3600.0;                // [Pa^2]

unsigned parseErrors(const drv::protocol::ParserStats& s) {
  return static_cast<unsigned>(s.checksum_failures + s.resyncs);
}

ros::Time stamp(double t) { return ros::Time(t); }

// e^T P^-1 e of the horizontal error under the estimate's reported horizontal covariance.
double horizontalNees(const endurance_nav::NavState& s, const Eigen::Vector2d& truth_xy) {
  const Eigen::Vector2d e = s.position.head<2>() - truth_xy;
  const Eigen::Matrix2d p = s.position_covariance.topLeftCorner<2, 2>();
  return e.dot(p.ldlt().solve(e));
}

}  // namespace

MissionHarness::MissionHarness(const std::string& config_dir, const std::string& nav_filter_yaml) {
  try {
    world_ = std::make_shared<const endurance_sim::LakeWorld>(
        endurance_sim::LakeWorld::load(config_dir + "/lake/west_lake_bonney.yaml"));
    sim_vehicle_ = endurance_sim::VehicleModel::load(config_dir + "/vehicle.yaml");
    sim_config_ = endurance_sim::SimConfig::load(config_dir + "/sim.yaml");
    sensors_ = emu::EmulatorConfig::load(config_dir + "/sim_sensors.yaml");
  } catch (const endurance_sim::ConfigError& e) {
    throw std::runtime_error(e.what());
  }
  sensors_.hull_height = sim_vehicle_.hull_height;
  control_vehicle_ = endurance_mission::loadVehicleModel(config_dir + "/vehicle.yaml");
  // The filter as launch/navigation.launch loads it: the package defaults, the lake's settings,
  // the lake's T/S profile and the deployment point (here the simulator's initial pose).
  try {
    using endurance_common::ParamValue;
    ParamValue params =
        endurance_nav::paramsFromYamlFiles({nav_filter_yaml, config_dir + "/navigation.yaml"});
    endurance_nav::setParam(&params, "water/ts_csv",
                            ParamValue::text(config_dir + "/lake/west_lake_bonney_water.csv"));
    const auto& pose = sim_config_.initial_pose;
    endurance_nav::setParam(&params, "initial_position",
                            ParamValue::list({ParamValue::real(pose.x), ParamValue::real(pose.y),
                                              ParamValue::real(pose.z)}));
    mounting_ = endurance_nav::defaultMounting();
    nav_config_ = endurance_nav::loadConfig(params, &mounting_, &nav_frames_);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("navigation configuration: ") + e.what());
  }
  if (nav_frames_.transponders.empty()) {
    throw std::runtime_error(config_dir +
                             "/navigation.yaml: ~transponders must list the lake's "
                             "transponders by id");
  }
}

bool MissionHarness::legInWater(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                double min_depth, double min_glacier_distance) const {
  const double length = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(length / 10.0)));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
    if (world_->depthAt(p.x(), p.y()) < min_depth ||
        world_->glacierSignedDistance(p.x(), p.y()) < min_glacier_distance) {
      return false;
    }
  }
  return true;
}

MissionResult MissionHarness::run(const MissionSpec& spec) const {
  MissionResult result;
  // The deployment: the world's first spec.transponders transponders (0 = all).
  std::shared_ptr<const endurance_sim::LakeWorld> world = world_;
  if (spec.transponders > 0 && spec.transponders < world_->transponders().size()) {
    const auto& all = world_->transponders();
    world = std::make_shared<const endurance_sim::LakeWorld>(world_->withTransponders(
        {all.begin(), all.begin() + static_cast<std::ptrdiff_t>(spec.transponders)}));
  }
  endurance_sim::Simulator sim(world, sim_vehicle_, sim_config_);
  const double g = world->gravity();

  // Instruments, seeded per mission as the emulator node seeds them.
  const std::uint32_t seed = spec.seed;
  emu::AhrsModel ahrs(sensors_.ahrs, seed + 1);
  emu::DvlModel dvl(sensors_.dvl, seed + 2);
  emu::UsblConfig usbl_config = sensors_.usbl;
  if (!spec.usbl_multipath) {
    usbl_config.multipath_offset = 0.0;
  }
  emu::UsblModel usbl(usbl_config, seed + 3);
  const drv::protocol::psimssb::FixTiming usbl_timing;      // config/drivers.yaml's usbl timing
  std::vector<emu::DepthModel> depth;
  for (std::size_t i = 0; i < sensors_.depth.sensors.size() && i < 2; ++i) {
    depth.emplace_back(sensors_.depth, i, seed + 10 + static_cast<std::uint32_t>(i));
  }
  emu::FaultSet faults;
  if (spec.multipath_fault) {
    faults.set("usbl_multipath", true, nullptr);
  }
  emu::IntervalSpecificForce accelerometers;

  // Drivers' parsers.
  drv::protocol::mip::MipParser mip;
  drv::protocol::pd0::Pd0Parser pd0;
  std::vector<drv::protocol::paro::ParoParser> paro(depth.size());
  drv::protocol::psimssb::PsimssbParser psimssb;

  // Navigation: aided and DR-only twins, configured as launch/navigation.launch configures the
  // nodelet (its YAML files, see the constructor); the transponders of this deployment by id.
  endurance_nav::NavFilterConfig nav_config = nav_config_;
  endurance_nav::Mounting mounting = mounting_;
  mounting.transponders.clear();
  for (const auto& [id, frame] : nav_frames_.transponders) {
    for (const auto& t : world->transponders()) {
      if (t.id == id) mounting.transponders.push_back({t.id, t.position});
    }
  }
  endurance_nav::applyMounting(mounting, &nav_config);
  endurance_nav::NavFilter aided(nav_config);
  endurance_nav::NavFilter dr(nav_config);

  // Guidance and control on the aided estimate, as on the vehicle.
  endurance_mission::WaypointFollower follower(spec.plan, endurance_mission::FollowerConfig());
  endurance_mission::ControllerConfig control;
  control.net_buoyancy = control_vehicle_.net_buoyancy;
  control.quadratic_drag = control_vehicle_.quadratic_drag;
  control.linear_drag = control_vehicle_.linear_drag;
  endurance_mission::VehicleController controller(
      control,
      endurance_mission::ThrustAllocator(control_vehicle_.thrusters, control_vehicle_.max_thrust));
  const double control_dt = 0.05;  // [s] the controller nodelet's 20 Hz

  double next_ahrs = 0.0, next_dvl = 0.0, next_depth = 0.0, next_usbl = 0.0, next_control = 0.0;
  double done_time = -1.0, next_trace = 0.0;
  double rest_until = -1.0, rest_heading = 0.0;  // a rest under the ice at a waypoint
  Eigen::Vector2d last_xy = sim.state().position.head<2>();
  bool nav_started = false;

  while (sim.time() < spec.max_time) {
    const double t = sim.time();
    emu::Truth truth;
    truth.time = t;
    truth.state = sim.state();
    if (t + 1e-9 >= next_ahrs) {
      next_ahrs += 1.0 / kAhrsRate;
      const auto bytes = ahrs.encode(accelerometers.sample(truth, t, g));
      drv::protocol::mip::MipParser::Output out;
      mip.feed(bytes.data(), bytes.size(), out);
      for (const auto& s : out.ahrs) {
        sensor_msgs::Imu msg = drv::conversions::toImu(s, "imu_link", {});
        msg.header.stamp = stamp(t);
        const auto core = endurance_nav::toCore(msg, mounting.imu);
        aided.addImu(core);
        dr.addImu(core);
        ++result.imu_frames;
        nav_started = true;
      }
    }
    if (t + 1e-9 >= next_dvl) {
      next_dvl += 1.0 / sensors_.dvl.rate;
      const auto bytes = dvl.encode(truth, *world, faults);
      std::vector<drv::protocol::pd0::Ensemble> out;
      pd0.feed(bytes.data(), bytes.size(), out);
      for (const auto& e : out) {
        endurance_msgs::Dvl msg =
            drv::conversions::toDvl(e, "dvl_link", kDvlBeamAngle, kDvlVelocityVar, nullptr);
        msg.header.stamp = stamp(t);
        const auto core = endurance_nav::toCore(msg);
        aided.addDvl(core);
        dr.addDvl(core);
        ++result.dvl_frames;
      }
    }
    if (t + 1e-9 >= next_depth) {
      next_depth += 1.0 / sensors_.depth.rate;
      for (std::size_t i = 0; i < depth.size(); ++i) {
        const std::string line = depth[i].encode(truth, *world);
        std::vector<drv::protocol::paro::PressureSample> out;
        paro[i].feed(reinterpret_cast<const std::uint8_t*>(line.data()), line.size(), out);
        for (const auto& s : out) {
          sensor_msgs::FluidPressure msg = drv::conversions::toFluidPressure(
              s, i == 0 ? "depth_fwd_link" : "depth_aft_link", kPressureVar);
          msg.header.stamp = stamp(t);
          const auto core = endurance_nav::toCore(msg, static_cast<int>(i));
          aided.addPressure(core);
          dr.addPressure(core);
          ++result.depth_frames;
        }
      }
    }
    if (t + 1e-9 >= next_usbl) {
      next_usbl += 0.1;  // the emulator node checks every 0.1 s whether a fix is due
      // As the emulator node: sent after its processing delay; stamped as the USBL driver does.
      for (const std::string& sentence : usbl.sentencesDue(t)) {
        std::vector<drv::protocol::psimssb::UsblFix> out;
        psimssb.feed(reinterpret_cast<const std::uint8_t*>(sentence.data()), sentence.size(), out);
        for (const auto& f : out) {
          endurance_msgs::UsblFix msg = drv::conversions::toUsblFix(f, "usbl_link", {}, nullptr);
          msg.header.stamp = stamp(drv::protocol::psimssb::fixTimeOfValidity(f, t, usbl_timing));
          endurance_nav::UsblFix core;
          if (endurance_nav::toCore(msg, &core)) {
            aided.addUsbl(core);
          }
          ++result.usbl_frames;
        }
      }
      drv::protocol::psimssb::UsblFix fix;
      Eigen::Vector3d fix_truth;
      if (usbl.due(t) && usbl.fix(truth, *world, faults, &fix, &fix_truth)) {
        // The fix against the truth at its time of validity (heading-up X, Y; slant range).
        result.usbl_errors.push_back({fix_truth.norm(), fix.x - fix_truth.x(), fix.y - fix_truth.y()});
        usbl.queue(t, drv::protocol::psimssb::encode(fix));
      }
    }
    if (t + 1e-9 >= next_control) {
      next_control += control_dt;
      if (nav_started && aided.initialized()) {
        const endurance_nav::NavState s = aided.state();
        endurance_mission::VehicleState est;
        est.position = s.position;
        est.orientation = s.orientation;
        est.linear_velocity = s.orientation.inverse() * s.velocity;
        est.angular_velocity = s.angular_velocity;
        const double yaw = std::atan2(
            2.0 * (s.orientation.w() * s.orientation.z() + s.orientation.x() * s.orientation.y()),
            1.0 - 2.0 * (s.orientation.y() * s.orientation.y() +
                         s.orientation.z() * s.orientation.z()));
        const std::size_t reached = follower.index();
        endurance_mission::Setpoint sp = follower.update(s.position.head<2>(), yaw);
        if (follower.index() > reached && !follower.done() && spec.rest_time > 0.0) {
          rest_until = t + spec.rest_time;
          rest_heading = yaw;
        }
        if (t < rest_until) {
          sp = endurance_mission::Setpoint();  // idle depth: floats up to the ice
          sp.heading_mode = endurance_mission::Setpoint::HeadingMode::kHold;
          sp.heading = rest_heading;
        }
        const Eigen::VectorXd u = controller.update(sp, est, control_dt);
        sim.setThrustCommand(std::vector<double>(u.data(), u.data() + u.size()));
        const Eigen::Vector2d err = s.position.head<2>() - sim.state().position.head<2>();
        result.max_error_aided = std::max(result.max_error_aided, err.norm());
        if (dr.initialized()) {
          result.max_error_dr = std::max(
              result.max_error_dr,
              (dr.state().position.head<2>() - sim.state().position.head<2>()).norm());
        }
        if (t + 1e-9 >= next_trace) {
          next_trace += 10.0;
          const Eigen::Vector2d xy = sim.state().position.head<2>();
          result.trace.push_back(
              {t, xy.x(), xy.y(), err.norm(), (dr.state().position.head<2>() - xy).norm()});
        }
        if (follower.done() && done_time < 0.0) {
          done_time = t;
        }
      }
    }
    if (done_time >= 0.0 && t >= done_time + spec.settle_time) {
      result.completed = true;
      break;
    }
    sim.step();
    const Eigen::Vector2d xy = sim.state().position.head<2>();
    if (follower.index() > 0) {
      result.min_depth_below_ice = std::min(
          result.min_depth_below_ice, -sim.state().position.z() - world->iceDraftAt(xy.x(), xy.y()));
    }
    result.distance += (xy - last_xy).norm();
    last_xy = xy;
  }

  result.duration = sim.time();
  const Eigen::Vector2d truth_xy = sim.state().position.head<2>();
  if (aided.initialized()) {
    const endurance_nav::NavState final_aided = aided.state();
    result.return_error_aided = (final_aided.position.head<2>() - truth_xy).norm();
    result.return_error_dr = (dr.state().position.head<2>() - truth_xy).norm();
    result.return_nees_aided = horizontalNees(final_aided, truth_xy);
    result.fixes_accepted = final_aided.status.fixes_accepted;
    result.fixes_rejected = final_aided.status.fixes_rejected;
    result.heading_error = final_aided.status.heading_error;
    result.scale_error = final_aided.status.scale_error;
  }
  result.final_hole_distance = world->distanceFromHoleAxis(truth_xy.x(), truth_xy.y());
  result.parse_errors =
      parseErrors(mip.stats()) + parseErrors(pd0.stats()) + parseErrors(psimssb.stats());
  for (const auto& p : paro) {
    result.parse_errors += parseErrors(p.stats());
  }
  result.bottom_contacts = sim.contacts().events(endurance_sim::Surface::kBottom);
  result.wall_contacts = sim.contacts().events(endurance_sim::Surface::kGlacier) +
                         sim.contacts().events(endurance_sim::Surface::kHoleWall);
  return result;
}

}  // namespace endurance_system_tests
