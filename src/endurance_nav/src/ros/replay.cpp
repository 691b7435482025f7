#include "endurance_nav/replay.h"

#include "endurance_nav/params.h"

#include "endurance_nav/ros_interface.h"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <sys/stat.h>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>
#include <vector>

namespace endurance_nav {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct Track {
  std::unique_ptr<NavFilter> filter;
  std::ofstream csv;
  double next_write = -1e300;
};

void writeRow(Track* t, double rate) {
  // state() assembles the whole estimate; only a row that is written needs it.
  if (!t->csv.is_open() || t->filter->stamp() < t->next_write) return;
  const NavState s = t->filter->state();
  t->next_write = s.stamp + 1.0 / rate;
  t->csv << s.stamp << ',' << s.position.x() << ',' << s.position.y() << ',' << s.position.z()
         << ',' << s.velocity.x() << ',' << s.velocity.y() << ',' << s.velocity.z() << ','
         << largerSigma(s.position_covariance) << ',' << (s.status.dvl_lock ? 1 : 0) << ','
         << (s.status.aided ? 1 : 0) << '\n';
}

struct TruthSample {
  double stamp = 0.0;                                  // [s]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] map
};
using ReplayEvent = std::variant<ImuSample, DvlSample, PressureSample, UsblFix, TruthSample>;
using EventBatch = std::vector<ReplayEvent>;

/// Batches from one reader thread to one filter thread, at most `capacity` in flight.
class BatchQueue {
 public:
  explicit BatchQueue(std::size_t capacity) : capacity_(capacity) {}
  /// Blocks while full; false once the consumer has stopped.
  bool push(EventBatch&& batch) {
    std::unique_lock<std::mutex> lock(mutex_);
    space_.wait(lock, [this] { return stopped_ || batches_.size() < capacity_; });
    if (stopped_) return false;
    batches_.push_back(std::move(batch));
    ready_.notify_one();
    return true;
  }
  /// The reader is done: pop() returns false once the queue is drained.
  void close() {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
    ready_.notify_all();
  }
  /// The consumer gives up: push() returns false from now on.
  void stop() {
    std::lock_guard<std::mutex> lock(mutex_);
    stopped_ = true;
    space_.notify_all();
  }
  bool pop(EventBatch* batch) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [this] { return closed_ || !batches_.empty(); });
    if (batches_.empty()) return false;
    *batch = std::move(batches_.front());
    batches_.pop_front();
    space_.notify_one();
    return true;
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<EventBatch> batches_;
  bool closed_ = false, stopped_ = false;
};

struct ReaderOutput {
  std::string error;               // empty unless reading failed
  std::size_t input_messages = 0;  // messages fed to the filter(s)
  double first_imu = -1.0, last_imu = -1.0;
};

/// The reader thread: every message of the bag in order, decoded into the filters' samples.
void readEvents(rosbag::Bag* bag, const ReplayOptions& o, const Mounting& mounting,
                BatchQueue* queue, ReaderOutput* out) {
  constexpr std::size_t kBatch = 2048;
  try {
    EventBatch batch;
    batch.reserve(kBatch);
    // Only the connections of the filter's topics (a mission bag's raw device bytes, images and
    // the rest are most of its messages).
    const std::vector<std::string> wanted = {o.imu_topic,       o.dvl_topic,  o.depth_fwd_topic,
                                             o.depth_aft_topic, o.usbl_topic, o.truth_topic};
    rosbag::View view(*bag, [&wanted](const rosbag::ConnectionInfo* c) {
      for (const std::string& w : wanted) {
        if (!w.empty() && endsWith(c->topic, w)) return true;
      }
      return false;
    });
    for (const auto& m : view) {
      const std::string& topic = m.getTopic();
      if (endsWith(topic, o.imu_topic)) {
        const auto msg = m.instantiate<sensor_msgs::Imu>();
        if (!msg) continue;
        const ImuSample s = toCore(*msg, mounting.imu);
        if (out->first_imu < 0.0) out->first_imu = s.stamp;
        out->last_imu = s.stamp;
        batch.emplace_back(s);
        ++out->input_messages;
      } else if (endsWith(topic, o.dvl_topic)) {
        const auto msg = m.instantiate<endurance_msgs::Dvl>();
        if (!msg) continue;
        batch.emplace_back(toCore(*msg));
        ++out->input_messages;
      } else if (endsWith(topic, o.depth_fwd_topic) || endsWith(topic, o.depth_aft_topic)) {
        const auto msg = m.instantiate<sensor_msgs::FluidPressure>();
        if (!msg) continue;
        batch.emplace_back(toCore(*msg, endsWith(topic, o.depth_fwd_topic) ? 0 : 1));
        ++out->input_messages;
      } else if (endsWith(topic, o.usbl_topic)) {
        const auto msg = m.instantiate<endurance_msgs::UsblFix>();
        if (!msg || !o.use_usbl) continue;
        UsblFix fix;
        if (toCore(*msg, &fix)) batch.emplace_back(std::move(fix));
        ++out->input_messages;
      } else if (endsWith(topic, o.truth_topic)) {
        const auto msg = m.instantiate<nav_msgs::Odometry>();
        if (!msg) continue;
        TruthSample t;
        t.stamp = msg->header.stamp.toSec();
        t.position = Eigen::Vector3d(msg->pose.pose.position.x, msg->pose.pose.position.y,
                                     msg->pose.pose.position.z);
        batch.emplace_back(t);
      }
      if (batch.size() >= kBatch) {
        if (!queue->push(std::move(batch))) break;
        batch = EventBatch();
        batch.reserve(kBatch);
      }
    }
    if (!batch.empty()) queue->push(std::move(batch));
  } catch (const std::exception& e) {
    out->error = e.what();
  } catch (...) {
    out->error = "unknown error";
  }
  queue->close();
}

}  // namespace

ReplayResult replayBag(const ReplayOptions& o) {
  ReplayResult result;
  if (!(o.trajectory_rate > 0.0 && o.trajectory_rate <= 1000.0)) {
    result.error = "trajectory_rate must be in (0, 1000] Hz";
    return result;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  rosbag::Bag bag;
  try {
    bag.open(o.bag, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    result.error = "cannot open bag '" + o.bag + "': " + e.what();
    return result;
  }
  try {
    // Mounting: URDF defaults, overridden by /tf_static recorded in the bag.
    Mounting mounting = defaultMounting();
    RosFrames frames;
    NavFilterConfig config;
    if (!o.config_files.empty()) {
      config = loadConfig(paramsFromYamlFiles(o.config_files), &mounting, &frames);
    }
    {
      tf2::BufferCore buffer(ros::Duration(1e6));
      bool any = false;
      rosbag::View tf_view(bag,
                           rosbag::TopicQuery(std::vector<std::string>{"/tf_static", "tf_static"}));
      for (const auto& m : tf_view) {
        const auto tf = m.instantiate<tf2_msgs::TFMessage>();
        if (!tf) continue;
        for (const auto& t : tf->transforms) buffer.setTransform(t, "bag", true);
        any = true;
      }
      // Where no tf_static gives a mounting, the --config files' mounting keys did (URDF
      // defaults where they give none).
      const std::string fallback = o.config_files.empty()
                                       ? std::string("URDF defaults")
                                       : std::string("the config files (URDF defaults where "
                                                     "they give none)");
      const std::string missing = any ? lookupMounting(buffer, frames, &mounting) : "";
      if (!any) {
        result.mounting_source = fallback + " (no tf_static in the bag)";
      } else if (missing.empty()) {
        result.mounting_source = "tf_static in the bag";
      } else {
        result.mounting_source = "tf_static in the bag; " + fallback + " for: " + missing;
      }
    }
    applyMounting(mounting, &config);
    if (o.initial_position) config.initial_position = *o.initial_position;
    config.validate();

    if (!o.out_dir.empty()) ::mkdir(o.out_dir.c_str(), 0755);
    auto open = [&](const std::string& name, const char* header) {
      std::ofstream f;
      if (o.out_dir.empty()) return f;
      f.open(o.out_dir + "/" + name);
      f.precision(12);
      f << header << '\n';
      return f;
    };
    const char* header = "stamp,x,y,z,vx,vy,vz,sigma_xy,dvl_lock,aided";
    Track dr, aided;
    dr.filter = std::make_unique<NavFilter>(config);
    dr.csv = open("trajectory_dr.csv", header);
    if (o.use_usbl) {
      aided.filter = std::make_unique<NavFilter>(config);
      aided.csv = open("trajectory_aided.csv", header);
    }
    std::ofstream truth_csv = open("ground_truth.csv", "stamp,x,y,z");
    std::ofstream error_csv = open("error_over_time.csv", "stamp,error_dr,error_aided");
    std::ofstream fixes_csv =
        open("fixes.csv", "stamp,x,y,sigma,range,bearing,gate_statistic,verdict");
    if (!o.out_dir.empty() && !dr.csv.is_open()) {
      result.error = "cannot write into output directory '" + o.out_dir + "'";
      return result;
    }

    // Reading and deserialising run on one core, the filters on the other: the reader thread
    // hands the decoded messages over in bag order, in batches.
    ReaderOutput read;
    BatchQueue queue(4);
    std::thread reader([&] { readEvents(&bag, o, mounting, &queue, &read); });
    std::optional<Eigen::Vector3d> truth;
    double next_truth_write = -1e300, next_error_write = -1e300;
    try {
      EventBatch batch;
      while (queue.pop(&batch)) {
        for (const ReplayEvent& e : batch) {
          if (const auto* imu = std::get_if<ImuSample>(&e)) {
            dr.filter->addImu(*imu);
            writeRow(&dr, o.trajectory_rate);
            if (aided.filter) {
              aided.filter->addImu(*imu);
              writeRow(&aided, o.trajectory_rate);
            }
          } else if (const auto* dvl = std::get_if<DvlSample>(&e)) {
            dr.filter->addDvl(*dvl);
            if (aided.filter) aided.filter->addDvl(*dvl);
          } else if (const auto* pressure = std::get_if<PressureSample>(&e)) {
            dr.filter->addPressure(*pressure);
            if (aided.filter) aided.filter->addPressure(*pressure);
          } else if (const auto* fix = std::get_if<UsblFix>(&e)) {
            if (!aided.filter) continue;
            aided.filter->addUsbl(*fix);
            for (const auto& r : aided.filter->takeFixReports()) {
              if (fixes_csv.is_open()) {
                fixes_csv << r.stamp << ',' << r.position.x() << ',' << r.position.y() << ','
                          << r.sigma << ',' << r.range << ',' << r.bearing << ','
                          << r.gate_statistic << ',' << verdictName(r.verdict) << '\n';
              }
            }
          } else if (const auto* t = std::get_if<TruthSample>(&e)) {
            truth = t->position;
            if (truth_csv.is_open() && t->stamp >= next_truth_write) {
              next_truth_write = t->stamp + 1.0 / o.trajectory_rate;
              truth_csv << t->stamp << ',' << truth->x() << ',' << truth->y() << ',' << truth->z()
                        << '\n';
            }
            if (error_csv.is_open() && t->stamp >= next_error_write && dr.filter->initialized()) {
              next_error_write = t->stamp + 1.0;
              const double e_dr = (dr.filter->state().position - *truth).head<2>().norm();
              const double e_aided =
                  aided.filter ? (aided.filter->state().position - *truth).head<2>().norm() : -1.0;
              error_csv << t->stamp << ',' << e_dr << ',' << e_aided << '\n';
            }
          }
        }
      }
    } catch (...) {
      queue.stop();
      reader.join();
      throw;
    }
    reader.join();
    if (!read.error.empty()) throw std::runtime_error(read.error);
    result.input_messages = read.input_messages;
    const double first = read.first_imu, last = read.last_imu;
    if (first < 0.0) {
      result.error = "no IMU messages on a topic ending in '" + o.imu_topic + "'";
      return result;
    }
    result.bag_duration = last - first;
    const NavState s_dr = dr.filter->state();
    result.distance = s_dr.status.distance_travelled;
    result.final_hole_distance_dr = s_dr.position.head<2>().norm();
    if (aided.filter) {
      // Decide fixes still held for their consistency window.
      const NavState s_aided = aided.filter->state();
      result.final_hole_distance_aided = s_aided.position.head<2>().norm();
      result.fixes_accepted = s_aided.status.fixes_accepted;
      result.fixes_rejected = s_aided.status.fixes_rejected;
    }
    if (truth) {
      result.have_truth = true;
      result.return_error_dr = (s_dr.position - *truth).head<2>().norm();
      if (aided.filter) {
        result.return_error_aided = (aided.filter->state().position - *truth).head<2>().norm();
      }
    }
  } catch (const std::exception& e) {
    result.error = std::string("while reading '") + o.bag + "': " + e.what();
    return result;
  }
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.ok = true;
  if (!o.out_dir.empty()) {
    std::ofstream j(o.out_dir + "/summary.json");
    j.precision(10);
    j << "{\n"
      << "  \"bag\": \"" << o.bag << "\",\n"
      << "  \"usbl\": " << (o.use_usbl ? "true" : "false") << ",\n"
      << "  \"mounting\": \"" << result.mounting_source << "\",\n"
      << "  \"duration_s\": " << result.bag_duration << ",\n"
      << "  \"wall_time_s\": " << result.wall_time << ",\n"
      << "  \"x_realtime\": "
      << (result.wall_time > 0.0 ? result.bag_duration / result.wall_time : 0.0) << ",\n"
      << "  \"input_messages\": " << result.input_messages << ",\n"
      << "  \"distance_travelled_m\": " << result.distance << ",\n"
      << "  \"have_ground_truth\": " << (result.have_truth ? "true" : "false") << ",\n"
      << "  \"return_error_dr_m\": " << result.return_error_dr << ",\n"
      << "  \"return_error_aided_m\": " << result.return_error_aided << ",\n"
      << "  \"final_distance_from_hole_dr_m\": " << result.final_hole_distance_dr << ",\n"
      << "  \"final_distance_from_hole_aided_m\": " << result.final_hole_distance_aided << ",\n"
      << "  \"fixes_accepted\": " << result.fixes_accepted << ",\n"
      << "  \"fixes_rejected\": " << result.fixes_rejected << ",\n"
      << "  \"error_over_time_csv\": " << (result.have_truth ? "\"error_over_time.csv\"" : "null")
      << "\n"
      << "}\n";
  }
  return result;
}

}  // namespace endurance_nav
