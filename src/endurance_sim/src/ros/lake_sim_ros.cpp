#include "lake_sim_ros.h"

#include <endurance_msgs/ContactState.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_eigen/tf2_eigen.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "endurance_common/ros_params.h"
#include "endurance_sim/config_error.h"
#include "endurance_sim/world_mesh.h"

namespace endurance_sim {

namespace {

void fillMesh(visualization_msgs::Marker& marker, const ColouredMesh& mesh) {
  marker.type = visualization_msgs::Marker::TRIANGLE_LIST;
  marker.scale.x = marker.scale.y = marker.scale.z = 1.0;
  marker.pose.orientation.w = 1.0;
  marker.points.reserve(mesh.vertices.size());
  marker.colors.reserve(mesh.colours.size());
  float alpha = 1.0f;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    marker.points.push_back(tf2::toMsg(mesh.vertices[i]));
    std_msgs::ColorRGBA c;
    c.r = mesh.colours[i][0];
    c.g = mesh.colours[i][1];
    c.b = mesh.colours[i][2];
    c.a = mesh.colours[i][3];
    alpha = std::min(alpha, c.a);
    marker.colors.push_back(c);
  }
  // rviz takes the marker's own colour alpha to decide whether to blend.
  marker.color.r = marker.color.g = marker.color.b = 1.0f;
  marker.color.a = alpha;
}

// Whether a message definition's first field is `Header header` (comments and blank lines skipped).
bool startsWithHeader(const std::string& definition) {
  std::size_t at = 0;
  while (at < definition.size()) {
    const std::size_t end = std::min(definition.find('\n', at), definition.size());
    std::string line = definition.substr(at, end - at);
    at = end + 1;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    line = line.substr(first);
    return line.rfind("Header header", 0) == 0 || line.rfind("std_msgs/Header header", 0) == 0;
  }
  return false;
}

}  // namespace

LakeSimRos::LakeSimRos(const ros::NodeHandle& nh, const ros::NodeHandle& private_nh)
    : nh_(nh), private_nh_(private_nh) {}

void LakeSimRos::readParameters(endurance_common::ParamReader& p, SimConfig& c) {
  using endurance_common::Range;
  c.physics_rate = p.number("physics_rate", c.physics_rate, 100.0, 2000.0, "Hz");
  c.real_time_factor = p.number("real_time_factor", c.real_time_factor, 0.0, 100.0);
  c.ground_truth_rate = p.number("ground_truth_rate", c.ground_truth_rate, 1.0, c.physics_rate,
                                 "Hz (at most physics_rate)");
  c.contacts_rate =
      p.number("contacts_rate", c.contacts_rate, 0.1, c.physics_rate, "Hz (at most physics_rate)");
  c.command_timeout = p.number("command_timeout", c.command_timeout, 0.01, 10.0, "s");
  c.initial_pose.x = p.number("initial_pose/x", c.initial_pose.x, -1.0e5, 1.0e5, "m");
  c.initial_pose.y = p.number("initial_pose/y", c.initial_pose.y, -1.0e5, 1.0e5, "m");
  c.initial_pose.z = p.number("initial_pose/z", c.initial_pose.z, -12000.0, 100.0, "m");
  c.initial_pose.yaw = p.number("initial_pose/yaw", c.initial_pose.yaw, -2 * M_PI, 2 * M_PI, "rad");
  ContactParams& k = c.contact;
  k.stiffness = p.number("contact/stiffness", k.stiffness, 1.0e4, 1.0e7, "N/m");
  k.damping_ratio = p.number("contact/damping_ratio", k.damping_ratio, 0.0, 10.0);
  k.friction = p.number("contact/friction", k.friction, 0.0, 2.0);
  k.slip_velocity = p.number("contact/slip_velocity", k.slip_velocity, 1e-4, 1.0, "m/s");
  k.release_gap = p.number("contact/release_gap", k.release_gap, 0.0, 1.0, "m");
  publish_tf_ = p.flag("publish_tf", false);
  map_frame_ = p.frame("map_frame", "map");
  base_frame_ = p.frame("base_frame", "base_link");
  marker_cell_ = p.number("marker_cell", marker_cell_, 2.0, 500.0, "m");
  near_ice_radius_ = p.number("marker_near_ice_radius", near_ice_radius_, 2.0, 1000.0, "m");
  start_delay_ = p.number("start_delay", start_delay_, 0.0, 60.0, "s (wall clock)");
  readPacing(p);
  c.validate("parameters of " + private_nh_.getNamespace());
}

void LakeSimRos::readPacing(endurance_common::ParamReader& p) {
  using endurance_common::ParamError;
  using endurance_common::ParamValue;
  std::vector<std::string> topics;
  if (const ParamValue* v = p.raw("pace/topics")) {
    if (v->type() != ParamValue::Type::kList) {
      throw ParamError(p.field("pace/topics"), p.field("pace/topics") +
                                                   " must be a list of topic names, got " +
                                                   ParamValue::typeName(v->type()));
    }
    for (std::size_t i = 0; i < v->items().size(); ++i) {
      const ParamValue& e = v->items()[i];
      if (e.type() != ParamValue::Type::kString || e.asString().empty()) {
        throw ParamError(p.field("pace/topics"), p.field("pace/topics") + "[" +
                                                     std::to_string(i) +
                                                     "] must be a non-empty topic name");
      }
      topics.push_back(e.asString());
    }
  }
  const std::vector<double> lags =
      p.numbers("pace/max_lag", std::vector<double>(topics.size(), 0.25), topics.size(),
                endurance_common::Range::aboveTo(0.0, 60.0), "s (sim time)");
  const double stale = p.number("pace/stale_after", 1.0, 0.05, 60.0, "s (wall clock)");
  std::vector<LagPacer::Consumer> consumers;
  for (std::size_t i = 0; i < topics.size(); ++i) consumers.push_back({topics[i], lags[i]});
  pacer_ = std::make_unique<LagPacer>(consumers, stale);
}

bool LakeSimRos::init() {
  try {
    // Errors name the resolved parameter (/lake_sim/real_time_factor): several simulators may run.
    endurance_common::ParamReader params(endurance_common::paramTree(private_nh_),
                                         private_nh_.getNamespace() + "/");
    readParameters(params, config_);
    const std::string world_file =
        params.requiredText("world_file", "a path to the lake world YAML");
    const std::string vehicle_file = params.requiredText("vehicle_file", "a path to vehicle.yaml");
    world_ = std::make_shared<const LakeWorld>(LakeWorld::load(world_file));
    const VehicleModel model = VehicleModel::load(vehicle_file);
    const InitialPose& pose = config_.initial_pose;
    const double depth = world_->depthAt(pose.x, pose.y);
    if (pose.z > -world_->iceDraftAt(pose.x, pose.y) && !world_->insideHole(pose.x, pose.y)) {
      throw ConfigError("parameter '" + private_nh_.resolveName("initial_pose/z") +
                        "': expected below the ice underside (z < " +
                        std::to_string(-world_->iceDraftAt(pose.x, pose.y)) + " m at that x, y)");
    }
    if (pose.z < -depth) {
      throw ConfigError("parameter '" + private_nh_.resolveName("initial_pose/z") +
                        "': expected above the lake bottom (z > " + std::to_string(-depth) +
                        " m at that x, y)");
    }
    sim_ = std::make_unique<Simulator>(world_, model, config_);
    endurance_common::warnUnread(params, "lake_sim");
  } catch (const std::exception& e) {
    try {
      endurance_common::failStartup(ros::this_node::getName(), "lake simulator", e);
    } catch (const std::exception&) {
      return false;  // logged and on /diagnostics
    }
  }
  const double dt = 1.0 / config_.physics_rate;
  ground_truth_every_ = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::lround(1.0 / (config_.ground_truth_rate * dt))));
  contacts_every_ = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::lround(1.0 / (config_.contacts_rate * dt))));

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  ground_truth_pub_ = nh_.advertise<nav_msgs::Odometry>("sim/ground_truth", 10);
  contacts_pub_ = nh_.advertise<endurance_msgs::ContactState>("sim/contacts", 10);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("sim/world_markers", 1, true);
  command_sub_ = nh_.subscribe("thrusters/command", 10, &LakeSimRos::onThrusterCommand, this,
                               ros::TransportHints().tcpNoDelay());
  for (std::size_t i = 0; i < pacer_->size(); ++i) {
    const std::string topic = pacer_->consumer(i).name;
    const boost::function<void(const topic_tools::ShapeShifter::ConstPtr&)> callback =
        [this, i](const topic_tools::ShapeShifter::ConstPtr& m) { onPacedMessage(i, *m); };
    pace_subs_.push_back(nh_.subscribe<topic_tools::ShapeShifter>(
        topic, 10, callback, ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    ROS_INFO("lake_sim: paced by %s: at most %.3f s of sim time ahead of its stamps (released "
             "after %.1f s of wall clock without a message)",
             nh_.resolveName(topic).c_str(), pacer_->consumer(i).max_lag, pacer_->staleAfter());
  }
  if (publish_tf_) {
    tf_broadcaster_ = std::make_unique<tf2_ros::TransformBroadcaster>();
  }
  publishWorldMarkers();
  ROS_INFO("lake_sim: world '%s', %zu thrusters, %.0f Hz physics, real-time factor %.2f%s",
           world_->name().c_str(), sim_->model().thrusters.size(), config_.physics_rate,
           config_.real_time_factor,
           config_.real_time_factor == 0.0 ? " (as fast as possible)" : "");
  return true;
}

void LakeSimRos::onThrusterCommand(const endurance_msgs::ThrusterCommand::ConstPtr& msg) {
  for (const double t : msg->thrust) {
    if (!std::isfinite(t)) {
      ROS_WARN_THROTTLE(5.0, "lake_sim: ignoring a thruster command with a non-finite thrust");
      return;
    }
  }
  if (!sim_->setThrustCommand(msg->thrust)) {
    ROS_WARN_THROTTLE(5.0,
                      "lake_sim: ignoring a thruster command of %zu thrusts (expected %zu, "
                      "the order of vehicle.yaml)",
                      msg->thrust.size(), sim_->model().thrusters.size());
  }
}

double LakeSimRos::wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void LakeSimRos::onPacedMessage(std::size_t i, const topic_tools::ShapeShifter& m) {
  // Every paced message starts with a std_msgs/Header: seq (uint32), stamp (uint32 sec, nsec).
  if (!startsWithHeader(m.getMessageDefinition()) || m.size() < 12) {
    ROS_WARN_THROTTLE(10.0, "lake_sim: %s (%s) has no header stamp: it cannot pace the lake",
                      pacer_->consumer(i).name.c_str(), m.getDataType().c_str());
    return;
  }
  std::vector<std::uint8_t> buffer(m.size());
  ros::serialization::OStream out(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
  m.write(out);
  std::uint32_t sec = 0, nsec = 0;
  std::memcpy(&sec, buffer.data() + 4, 4);
  std::memcpy(&nsec, buffer.data() + 8, 4);
  pacer_->observe(i, sec + 1e-9 * nsec, sim_->time(), wallSeconds());
}

void LakeSimRos::waitForConsumers() {
  const double next = sim_->time() + 1.0 / config_.physics_rate;
  int who = pacer_->blocking(next, wallSeconds());
  if (who < 0) return;
  const double start = wallSeconds();
  while (ros::ok() && who >= 0) {
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    ros::spinOnce();
    const double now = wallSeconds();
    const int still = pacer_->blocking(next, now);
    if (still != who) {
      pacer_->charge(static_cast<std::size_t>(who), now - start);
    }
    who = still;
  }
  held_wall_ += wallSeconds() - start;
}

void LakeSimRos::logPacing(double wall_elapsed, double sim_elapsed) const {
  std::string s;
  char line[256];
  for (std::size_t i = 0; i < pacer_->size(); ++i) {
    const LagPacer::Stats& st = pacer_->stats(i);
    std::snprintf(line, sizeof line, "%s%s held %.1f s (largest lag %.3f s)", s.empty() ? "" : "; ",
                  pacer_->consumer(i).name.c_str(), st.held_wall, st.max_lag);
    s += line;
  }
  ROS_INFO("lake_sim: %.0f s of sim time in %.0f s of wall clock (%.2f x); waiting for: %s",
           sim_elapsed, wall_elapsed, wall_elapsed > 0.0 ? sim_elapsed / wall_elapsed : 0.0,
           s.c_str());
}

void LakeSimRos::run() {
  using Clock = std::chrono::steady_clock;
  rosgraph_msgs::Clock clock;
  clock.clock = ros::Time(sim_->time());
  clock_pub_.publish(clock);
  // Hold the initial time so that the nodes of the same launch connect before the physics runs
  // (as fast as possible, the vehicle would otherwise be at the ice before anyone listens).
  const auto hold_until = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(start_delay_));
  while (ros::ok() && Clock::now() < hold_until) {
    ros::spinOnce();
    clock_pub_.publish(clock);
    publishGroundTruth(clock.clock);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  auto wall_start = Clock::now();
  double sim_start = sim_->time();
  const double run_wall_start = wallSeconds();
  const double run_sim_start = sim_->time();
  double next_log = run_wall_start + 60.0;
  while (ros::ok()) {
    ros::spinOnce();
    if (pacer_->size() > 0) {
      const double held_before = held_wall_;
      waitForConsumers();
      // Pacing resumes from the end of a wait rather than bursting to catch up with the wall.
      wall_start += std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(held_wall_ - held_before));
      if (wallSeconds() >= next_log) {
        logPacing(wallSeconds() - run_wall_start, sim_->time() - run_sim_start);
        next_log += 60.0;
      }
    }
    try {
      sim_->step();
    } catch (const std::exception& e) {
      ROS_FATAL("lake_sim: %s", e.what());
      ros::shutdown();
      return;
    }
    const ros::Time stamp(sim_->time());
    clock.clock = stamp;
    clock_pub_.publish(clock);
    if (sim_->steps() % ground_truth_every_ == 0) {
      publishGroundTruth(stamp);
    }
    if (sim_->steps() % contacts_every_ == 0) {
      publishContacts(stamp);
    }
    if (config_.real_time_factor > 0.0) {
      const double wall_elapsed = (sim_->time() - sim_start) / config_.real_time_factor;
      const auto target = wall_start + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(wall_elapsed));
      const auto now = Clock::now();
      if (now > target + std::chrono::seconds(1)) {
        // Far behind (CPU busy): restart the pacing instead of running a catch-up burst.
        wall_start = now;
        sim_start = sim_->time();
      } else if (target > now) {
        std::this_thread::sleep_until(target);
      }
    }
  }
}

void LakeSimRos::publishGroundTruth(const ros::Time& stamp) {
  const VehicleState& s = sim_->state();
  nav_msgs::Odometry odom;
  odom.header.stamp = stamp;
  odom.header.frame_id = map_frame_;
  odom.child_frame_id = base_frame_;
  odom.pose.pose.position = tf2::toMsg(s.position);
  odom.pose.pose.orientation = tf2::toMsg(s.orientation);
  // Twist in the child frame (base_link), as nav_msgs/Odometry specifies.
  tf2::toMsg(s.linear_velocity, odom.twist.twist.linear);
  tf2::toMsg(s.angular_velocity, odom.twist.twist.angular);
  ground_truth_pub_.publish(odom);
  if (tf_broadcaster_) {
    geometry_msgs::TransformStamped t;
    t.header = odom.header;
    t.child_frame_id = base_frame_;
    tf2::toMsg(s.position, t.transform.translation);
    t.transform.rotation = odom.pose.pose.orientation;
    tf_broadcaster_->sendTransform(t);
  }
}

void LakeSimRos::publishContacts(const ros::Time& stamp) {
  const ContactCounter& c = sim_->contacts();
  endurance_msgs::ContactState msg;
  msg.header.stamp = stamp;
  msg.header.frame_id = map_frame_;
  msg.ice_contacts = c.events(Surface::kIce);
  msg.bottom_contacts = c.events(Surface::kBottom);
  msg.hole_wall_contacts = c.events(Surface::kHoleWall);
  msg.glacier_contacts = c.events(Surface::kGlacier);
  msg.touching_ice = c.touching(Surface::kIce);
  msg.touching_bottom = c.touching(Surface::kBottom);
  msg.touching_hole_wall = c.touching(Surface::kHoleWall);
  msg.touching_glacier = c.touching(Surface::kGlacier);
  msg.max_penetration = c.maxPenetration();
  contacts_pub_.publish(msg);
}

void LakeSimRos::publishWorldMarkers() {
  visualization_msgs::MarkerArray array;
  const ros::Time stamp(0);  // latest available: the markers are static in map
  int id = 0;
  auto base = [&](const std::string& ns) {
    visualization_msgs::Marker m;
    m.header.frame_id = map_frame_;
    m.header.stamp = stamp;
    m.ns = ns;
    m.id = id++;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.frame_locked = false;
    return m;
  };
  const LakeWorld& w = *world_;

  visualization_msgs::Marker bottom = base("lake_bottom");
  fillMesh(bottom, lakeBottomMesh(w, marker_cell_));
  array.markers.push_back(bottom);

  // Ice underside: whitish and nearly opaque over the lake, but nearly clear within
  // near_ice_radius of the hole, where the camera usually looks through it at the vehicle and the
  // bottom (rviz blends translucent markers without sorting them against each other).
  visualization_msgs::Marker ice = base("ice_underside");
  fillMesh(ice, iceUndersideMesh(w, marker_cell_, 0.85, near_ice_radius_));
  array.markers.push_back(ice);

  visualization_msgs::Marker ice_near = base("ice_underside");
  fillMesh(ice_near, iceNearHoleMesh(w, near_ice_radius_, 20, 64, 0.2));
  array.markers.push_back(ice_near);

  visualization_msgs::Marker glacier = base("glacier_face");
  fillMesh(glacier, glacierFaceMesh(w, 20.0));
  array.markers.push_back(glacier);

  const Eigen::Vector2d hc = w.holeCentre();
  const double draft = w.iceDraftAt(hc.x(), hc.y());
  visualization_msgs::Marker hole = base("melt_hole");
  hole.type = visualization_msgs::Marker::CYLINDER;
  hole.pose.position.x = hc.x();
  hole.pose.position.y = hc.y();
  hole.pose.position.z = 0.5 * (w.iceFreeboard() - draft);
  hole.scale.x = hole.scale.y = 2.0 * w.holeRadius();
  hole.scale.z = w.iceFreeboard() + draft;
  hole.color.r = 0.05f;
  hole.color.g = 0.08f;
  hole.color.b = 0.15f;
  hole.color.a = 0.6f;
  array.markers.push_back(hole);

  visualization_msgs::Marker ring = base("melt_hole");
  ring.type = visualization_msgs::Marker::LINE_STRIP;
  ring.scale.x = 0.08;
  ring.color.r = ring.color.g = ring.color.b = 0.1f;
  ring.color.a = 1.0f;
  for (int i = 0; i <= 48; ++i) {
    geometry_msgs::Point p;
    p.x = hc.x() + w.holeRadius() * std::cos(2.0 * M_PI * i / 48);
    p.y = hc.y() + w.holeRadius() * std::sin(2.0 * M_PI * i / 48);
    p.z = -draft;
    ring.points.push_back(p);
  }
  array.markers.push_back(ring);

  for (const UsblTransponder& u : w.transponders()) {
    visualization_msgs::Marker transponder = base("usbl_transponder");
    transponder.type = visualization_msgs::Marker::SPHERE;
    transponder.pose.position = tf2::toMsg(u.position);
    // Far from the hole a 0.4 m sphere vanishes in the overview: scale with the distance.
    transponder.scale.x = transponder.scale.y = transponder.scale.z =
        std::max(0.4, 0.01 * (u.position.head<2>() - hc).norm());
    transponder.color.r = 1.0f;
    transponder.color.g = 0.3f;
    transponder.color.b = 0.1f;
    transponder.color.a = 1.0f;
    array.markers.push_back(transponder);
  }

  auto label = [&](const std::string& text, double x, double y, double z, double size) {
    visualization_msgs::Marker t = base("labels");
    t.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    t.text = text;
    t.pose.position.x = x;
    t.pose.position.y = y;
    t.pose.position.z = z;
    t.scale.z = size;
    t.color.r = t.color.g = t.color.b = 1.0f;
    t.color.a = 1.0f;
    array.markers.push_back(t);
  };
  label("melt hole", hc.x(), hc.y(), w.iceFreeboard() + 1.0, 0.6);
  for (const UsblTransponder& u : w.transponders()) {
    const double size = std::max(0.4, 0.02 * (u.position.head<2>() - hc).norm());
    label("USBL transponder " + u.id, u.position.x(), u.position.y(), u.position.z() + 1.5 * size,
          size);
  }
  const Eigen::Vector2d g = w.glacierVertices()[w.glacierVertices().size() / 2];
  label("Taylor Glacier", g.x(), g.y(), w.glacierTop() + 10.0, 40.0);
  label(w.name(), 0.0, 0.0, 60.0, 60.0);
  markers_pub_.publish(array);
}

}  // namespace endurance_sim
