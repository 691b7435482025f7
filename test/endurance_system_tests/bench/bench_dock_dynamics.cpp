// bench_dock_dynamics: randomized ascents through the full vehicle dynamics, ROS-free. Prints
// `BENCH <name> <value> <unit>` lines: dock_success_pct, dock_lateral_sigma_cm and detail.
//
// Each ascent runs the same code as the nodes, in one thread on sim time:
//   endurance_sim::Simulator (6-DOF dynamics, thrusters, penalty contacts with the ice, the hole
//   wall and the bottom, the lake of config/lake) at 200 Hz
//   -> endurance_sim::camera::UpwardCameraRenderer (ice texture, distractors, the blinking light
//   above the hole, noise, blur) at the camera rate, from the camera's true pose
//   -> CandidateExtractor + LightTracker (the detector nodelet's core)
//   -> DockingStateMachine (dock_server's core) at 10 Hz
//   -> endurance_mission::VehicleController + ThrustAllocator (the controller nodelet's core) at
//   20 Hz -> thruster commands back into the simulator.
// Navigation is the simulator's state plus a constant dead-reckoning error: the hole the state
// machine is given is off the true hole by a Gaussian error of drift_fraction x distance
// travelled per axis (the same drift model r_max comes from), and the vehicle starts anywhere
// within that r_max of the believed hole. Success = DONE with the hull top within 0.2 m of the
// water line, no hole-wall and no ice contact event. Lateral sigma = RMS ground-truth offset from
// the hole axis while the hull is inside the ice (the part of the rise where clearance matters).
//
//   bench_dock_dynamics [--runs N] [--seed S] [--rate HZ]
// Defaults: 50 ascents, seed 1, the camera at the seed's 6 Hz (the slowest, hardest case for the
// loop; --rate 0 alternates 6 and 30 Hz, about three times the run time). The simulator has no
// water current, unlike the kinematic bench's 2 cm/s.
// Bench only: it links the simulator's and the controller's ROS-free cores (endurance_sim,
// endurance_mission); the docking nodes never do.

#include <opencv2/core.hpp>

#include <Eigen/Geometry>
#include <boost/program_options.hpp>

#include "endurance_common/command_line.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "endurance_dock/candidate_extractor.h"
#include "endurance_dock/docking_state_machine.h"
#include "endurance_dock/light_tracker.h"
#include "endurance_mission/thrust_allocator.h"
#include "endurance_mission/vehicle_config.h"
#include "endurance_mission/vehicle_controller.h"
#include "endurance_sim/camera/upward_camera_renderer.h"
#include "endurance_sim/lake_world.h"
#include "endurance_sim/simulator.h"
#include "endurance_sim/vehicle_model.h"

namespace po = boost::program_options;

namespace {

namespace cam = endurance_sim::camera;
using endurance_dock::DockCommand;
using endurance_dock::DockInput;
using endurance_dock::DockState;

constexpr double kCameraMount = 0.85;     // [m] camera_up_link above base_link (endurance.urdf)
constexpr double kControlRate = 10.0;     // [Hz] dock_server ~control_rate
constexpr double kControllerRate = 20.0;  // [Hz] vehicle_controller ~rate
constexpr double kLightTimeout = 1.0;     // [s] dock_server ~light_timeout
constexpr double kMaxTime = 900.0;        // [s] sim time per ascent

struct Run {
  bool done = false;
  bool success = false;
  std::string message;
  double time = 0.0;  // [s] sim time to the end
  unsigned wall_contacts = 0;
  unsigned ice_contacts = 0;
  double top_z = 0.0;       // [m] hull top at the end, 0 = water line
  double max_offset = 0.0;  // [m] from the axis while inside the ice
  double sum_sq = 0.0;      // [m^2]
  long n = 0;
  int spirals = 0;
  long frames = 0;
  double result_sigma = 0.0;  // [m] what the Dock result reports (the state machine's estimate)
  double old_sum_sq = 0.0;    // [m^2] the former estimate: every ASCEND step, no tilt, no mount
  long old_n = 0;
};

endurance_mission::Setpoint toSetpoint(const DockCommand& c) {
  endurance_mission::Setpoint sp;
  sp.surge = c.surge;
  sp.sway = c.sway;
  sp.heading_mode = endurance_mission::Setpoint::HeadingMode::kRate;
  sp.yaw_rate = 0.0;
  switch (c.vertical) {
    case DockCommand::Vertical::kVelocity:
      sp.depth_mode = endurance_mission::Setpoint::DepthMode::kVelocity;
      sp.heave = c.heave;
      break;
    case DockCommand::Vertical::kHold:
      sp.depth_mode = endurance_mission::Setpoint::DepthMode::kHold;
      sp.depth = c.hold_depth;
      break;
    case DockCommand::Vertical::kIdle:
      sp.depth_mode = endurance_mission::Setpoint::DepthMode::kIdle;
      break;
  }
  return sp;
}

Run ascent(int index, unsigned seed, double rate, const std::string& config_dir,
           const std::string& scene_file,
           const std::shared_ptr<const endurance_sim::LakeWorld>& world,
           const endurance_sim::VehicleModel& sim_model,
           const endurance_mission::VehicleModel& ctl_model) {
  std::mt19937 rng(seed * 7919u + static_cast<unsigned>(index));
  const char* trace_env = std::getenv("ENDURANCE_DOCK_TRACE_RUN");
  const bool trace = trace_env != nullptr && std::atoi(trace_env) == index;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);

  endurance_dock::DockParams params;  // the defaults are config/dock.yaml's values
  params.spiral.camera_fov = 2.0 * std::atan(240.0 / 500.0);
  const Eigen::Vector2d hole = world->holeCentre();
  const double draft = world->iceDraftAt(hole.x(), hole.y());
  params.ice_depth = draft;
  endurance_dock::DockGoal goal;
  goal.distance_travelled = 300.0 + 700.0 * unit(rng);  // [m] since the last fix of the hole
  const double sigma_nav = params.spiral.drift_fraction * goal.distance_travelled;
  goal.hole = hole + sigma_nav * Eigen::Vector2d(gauss(rng), gauss(rng));
  const double r_max =
      endurance_dock::SpiralPlanner(params.spiral).maxRadius(goal.distance_travelled, 0);
  const double r = r_max * std::sqrt(unit(rng));
  const double a = 2.0 * M_PI * unit(rng);

  endurance_sim::SimConfig sc = endurance_sim::SimConfig::load(config_dir + "/sim.yaml");
  sc.initial_pose.x = goal.hole.x() + r * std::cos(a);
  sc.initial_pose.y = goal.hole.y() + r * std::sin(a);
  sc.initial_pose.z = -(5.0 + 2.0 * unit(rng));
  sc.initial_pose.yaw = 2.0 * M_PI * unit(rng) - M_PI;
  endurance_sim::Simulator sim(world, sim_model, sc);

  endurance_mission::ControllerConfig cc;
  cc.net_buoyancy = ctl_model.net_buoyancy;
  cc.quadratic_drag = ctl_model.quadratic_drag;
  cc.linear_drag = ctl_model.linear_drag;
  endurance_mission::VehicleController controller(
      cc, endurance_mission::ThrustAllocator(ctl_model.thrusters, ctl_model.max_thrust));

  cam::CameraSpec cs;
  cam::SceneSpec scene;
  scene.hole_x = hole.x();
  scene.hole_y = hole.y();
  scene.hole_radius = world->holeRadius();
  scene.ice_depth = draft;
  scene.light_depth = params.light_depth;
  scene.blink_hz = 0.8 + 1.2 * unit(rng);
  scene.blink_phase = unit(rng);
  scene.seed = seed * 1000u + static_cast<unsigned>(index);
  if (!scene_file.empty()) {
    cam::loadSceneSpec(scene_file, &scene, &cs);  // checked once in main
  }
  cam::UpwardCameraRenderer renderer(cs, scene);
  endurance_dock::CameraIntrinsics k;
  k.width = cs.width;
  k.height = cs.height;
  k.fx = cs.fx;
  k.fy = cs.fy;
  k.cx = cs.cx;
  k.cy = cs.cy;
  const endurance_dock::ExtractorParams extractor_params;
  endurance_dock::CandidateExtractor extractor(extractor_params, endurance_dock::CameraModel(k));
  endurance_dock::LightTracker tracker;
  tracker.setCamera(k);
  std::vector<endurance_dock::Candidate> candidates;
  cam::Frame frame;

  endurance_dock::DockingStateMachine sm(params);
  const double dt = sim.dt();
  const long camera_every = std::max(1L, std::lround(1.0 / (rate * dt)));
  const long control_every = std::lround(1.0 / (kControlRate * dt));
  const long controller_every = std::lround(1.0 / (kControllerRate * dt));
  endurance_dock::Target target;
  double target_time = -1e9;
  DockCommand cmd;
  Run run;

  auto sense = [&]() {
    const endurance_sim::VehicleState& s = sim.state();
    const Eigen::Matrix3d rot = s.orientation.toRotationMatrix();
    DockInput in;
    in.stamp = sim.time();
    in.position = s.position.head<2>();
    in.depth = -s.position.z();
    in.yaw = std::atan2(rot(1, 0), rot(0, 0));
    in.pitch = std::asin(std::clamp(-rot(2, 0), -1.0, 1.0));
    in.roll = std::atan2(rot(2, 1), rot(2, 2));
    in.light_found = target.found && sim.time() - target_time <= kLightTimeout;
    in.light_age = target.age + (sim.time() - target_time);
    in.theta_x = in.light_found ? target.theta_x : 0.0;
    in.theta_y = in.light_found ? target.theta_y : 0.0;
    return in;
  };
  if (!sm.start(goal, sense()).empty()) {
    run.message = sm.message();
    return run;
  }
  const double half_height = 0.5 * sim_model.hull_height;
  for (long step = 0; sim.time() < kMaxTime; ++step) {
    const endurance_sim::VehicleState& s = sim.state();
    if (step % camera_every == 0) {
      const cam::CameraPose pose = cam::cameraPoseOfVehicle(
          s.position, s.orientation, s.linear_velocity, Eigen::Vector3d(0.0, 0.0, kCameraMount));
      renderer.render(pose, sim.time(), &frame);
      extractor.extract(frame.image, &candidates);
      // The camera's motion as imu/data and nav/odom give it, in the optical frame (x = base
      // +y, y = base -x, z = base +z). The renderer draws the view without roll and pitch, so
      // only the yaw rate is passed of the angular rates.
      endurance_dock::CameraMotion motion;
      motion.valid = true;
      motion.vx = s.linear_velocity.y();
      motion.vy = -s.linear_velocity.x();
      motion.vz = s.linear_velocity.z();
      motion.wz = s.angular_velocity.z();
      motion.range = pose.depth - scene.light_depth;
      motion.ice_range = std::max(0.0, pose.depth - draft);
      target = tracker.update(candidates, sim.time(), &extractor.rejected(), &motion);
      target_time = sim.time();
      ++run.frames;
    }
    if (step % control_every == 0) {
      const DockInput in = sense();
      cmd = sm.step(in);
      if (trace && step % (control_every * 20) == 0) {  // every 2 s of sim time
        const Eigen::Vector3d& p = sim.state().position;
        std::fprintf(stderr, "  [%d] t %.0f %s depth %.2f off %.2f m: light %d (%.3f %.3f) score %d age %.2f id %u, %zu candidates\n",
                     index, sim.time(), endurance_dock::toString(sm.state()), -p.z(),
                     (p.head<2>() - hole).norm(), in.light_found ? 1 : 0, in.theta_x, in.theta_y,
                     target.score, target.age, target.track_id, candidates.size());
      }
      if (sm.state() == DockState::kAscend && in.light_found) {
        // What the Dock result reported before: the whole rise, range from base_link, no tilt.
        const double off = (in.depth - params.light_depth) *
                           std::hypot(std::tan(in.theta_x), std::tan(in.theta_y));
        run.old_sum_sq += off * off;
        ++run.old_n;
      }
      if (sm.state() == DockState::kDone || sm.state() == DockState::kAborted) {
        run.done = sm.state() == DockState::kDone;
        run.message = sm.message();
        break;
      }
    }
    if (step % controller_every == 0) {
      endurance_mission::VehicleState vs;
      vs.position = s.position;
      vs.orientation = s.orientation;
      vs.linear_velocity = s.linear_velocity;
      vs.angular_velocity = s.angular_velocity;
      const Eigen::VectorXd u = controller.update(toSetpoint(cmd), vs, 1.0 / kControllerRate);
      sim.setThrustCommand(std::vector<double>(u.data(), u.data() + u.size()));
    }
    sim.step();
    const Eigen::Vector3d& p = sim.state().position;
    if (p.z() + half_height > -draft) {  // hull top above the ice underside: in the hole
      const double off = (p.head<2>() - hole).norm();
      run.max_offset = std::max(run.max_offset, off);
      run.sum_sq += off * off;
      ++run.n;
    }
  }
  run.time = sim.time();
  run.spirals = sm.spiralsFlown();
  run.result_sigma = sm.lateralSigma();
  run.wall_contacts = sim.contacts().events(endurance_sim::Surface::kHoleWall);
  run.ice_contacts = sim.contacts().events(endurance_sim::Surface::kIce);
  run.top_z = sim.state().position.z() + half_height;
  run.success =
      run.done && run.wall_contacts == 0 && run.ice_contacts == 0 && std::fabs(run.top_z) < 0.2;
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 50;
  long seed_arg = 1;  // signed: "-1" is refused, not wrapped
  double rate = 6.0;  // [Hz] camera; 0 = 6 and 30 Hz alternately
  std::string scene_file = std::string(LAKE_CONFIG_DIR) + "/sim_camera_hard.yaml";
  po::options_description options("usage: bench_dock_dynamics [options]");
  options.add_options()                                                     //
      ("runs", po::value(&runs)->value_name("N"), "ascents, [1, 10000]")    //
      ("seed", po::value(&seed_arg)->value_name("S"), "random seed, >= 0")  //
      ("rate", po::value(&rate)->value_name("HZ"),
       "camera rate [Hz], [0, 100] (0 = 6 and 30 Hz alternately)")  //
      ("scene", po::value(&scene_file)->value_name("FILE"),
       "camera scene YAML (default config/sim_camera_hard.yaml; \"\" = the renderer's defaults)");
  po::variables_map vm;
  const std::string error = endurance_common::parseCommandLine(argc, argv, options, &vm);
  if (!error.empty()) {
    std::cerr << "bench_dock_dynamics: " << error << "\n" << options;
    return 2;
  }
  if (runs < 1 || runs > 10000 || !(rate >= 0.0 && rate <= 100.0) || seed_arg < 0 ||
      seed_arg > static_cast<long>(UINT32_MAX)) {
    std::cerr << "bench_dock_dynamics: --runs in [1, 10000], --rate in [0, 100] Hz, --seed >= 0\n";
    return 2;
  }
  const auto seed = static_cast<unsigned>(seed_arg);
  cv::setNumThreads(1);  // one core, as the detector figures
  const std::string config_dir = LAKE_CONFIG_DIR;
  std::shared_ptr<const endurance_sim::LakeWorld> world;
  endurance_sim::VehicleModel sim_model;
  endurance_mission::VehicleModel ctl_model;
  try {
    world = std::make_shared<const endurance_sim::LakeWorld>(
        endurance_sim::LakeWorld::load(config_dir + "/lake/west_lake_bonney.yaml"));
    sim_model = endurance_sim::VehicleModel::load(config_dir + "/vehicle.yaml");
    ctl_model = endurance_mission::loadVehicleModel(config_dir + "/vehicle.yaml");
  } catch (const std::exception& e) {
    std::cerr << "bench_dock_dynamics: " << e.what() << "\n";
    return 1;
  }
  if (!scene_file.empty()) {
    try {
      cam::SceneSpec scene;
      cam::CameraSpec cs;
      cam::loadSceneSpec(scene_file, &scene, &cs);
    } catch (const std::exception& e) {
      std::cerr << "bench_dock_dynamics: --scene " << e.what() << "\n";
      return 2;
    }
  }
  std::fprintf(stderr, "bench_dock_dynamics: camera scene %s\n",
               scene_file.empty() ? "(renderer defaults)" : scene_file.c_str());
  const auto t0 = std::chrono::steady_clock::now();
  int success = 0;
  double sum_sq = 0.0, max_offset = 0.0, sim_time = 0.0;
  long n = 0, frames = 0;
  double sum_result_sq = 0.0;  // [m^2] the Dock result's lateral_sigma, squared, per ascent
  double old_sum_sq = 0.0;
  long old_n = 0;
  int n_result = 0;
  unsigned wall = 0, ice = 0;
  for (int i = 0; i < runs; ++i) {
    const double r = rate > 0.0 ? rate : (i % 2 == 0 ? 6.0 : 30.0);
    const Run run = ascent(i, seed, r, config_dir, scene_file, world, sim_model, ctl_model);
    success += run.success ? 1 : 0;
    sum_sq += run.sum_sq;
    n += run.n;
    if (run.done) {
      sum_result_sq += run.result_sigma * run.result_sigma;
      ++n_result;
    }
    old_sum_sq += run.old_sum_sq;
    old_n += run.old_n;
    max_offset = std::max(max_offset, run.max_offset);
    wall += run.wall_contacts;
    ice += run.ice_contacts;
    sim_time += run.time;
    frames += run.frames;
    if (!run.success) {
      std::cerr << "  ascent " << i << " failed: " << (run.done ? "DONE" : "not done") << " '"
                << run.message << "' after " << run.time << " s, hull top " << run.top_z
                << " m, wall contacts " << run.wall_contacts << ", ice contacts "
                << run.ice_contacts << "\n";
    }
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("BENCH dock_success_pct %.1f %%\n", 100.0 * success / runs);
  std::printf("BENCH dock_lateral_sigma_cm %.2f cm\n", n ? 100.0 * std::sqrt(sum_sq / n) : -1.0);
  std::printf("BENCH dock_result_lateral_sigma_cm %.2f cm\n",
              n_result ? 100.0 * std::sqrt(sum_result_sq / n_result) : -1.0);
  std::printf("BENCH dock_former_lateral_sigma_cm %.2f cm\n",
              old_n ? 100.0 * std::sqrt(old_sum_sq / old_n) : -1.0);
  std::printf("BENCH dock_max_offset_in_hole_cm %.2f cm\n", 100.0 * max_offset);
  std::printf("BENCH dock_hole_wall_contacts %u count\n", wall);
  std::printf("BENCH dock_ice_contacts %u count\n", ice);
  std::printf("BENCH dock_dynamics_ascents %d count\n", runs);
  std::printf("BENCH dock_dynamics_mean_ascent_s %.1f s\n", sim_time / runs);
  std::printf("BENCH dock_dynamics_x_realtime %.1f x\n", sim_time / wall_s);
  std::fprintf(stderr, "bench_dock_dynamics: %d ascents, %ld frames, %.1f s wall\n", runs, frames,
               wall_s);
  return 0;
}
