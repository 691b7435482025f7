// bench_dock: speed and accuracy of the light detector + tracker, and success of the docking
// state machine. Prints `BENCH <name> <value> <unit>` lines.
//
// Frames: from the directory in ENDURANCE_DOCK_FRAMES, as written by endurance_sim's
// render_frames (one sub-directory per ascent with frame_*.png, labels.csv `stamp,u,v`,
// truth.csv `stamp,u,v,in_view,lit` and camera.csv `width,height,fx,fy,cx,cy`). Without it the
// bench draws its own simple synthetic ascents and says so on stderr.

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <dirent.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "endurance_dock/candidate_extractor.h"
#include "endurance_dock/docking_state_machine.h"
#include "endurance_dock/light_tracker.h"
#include "endurance_dock/tracker_evaluation.h"
#include "kinematic_world.h"
#include "synthetic_scene.h"

namespace {

using endurance_dock::Candidate;
using endurance_dock::CandidateExtractor;
using endurance_dock::LightTracker;
using endurance_dock::Target;

struct TruthRow {
  double stamp = 0.0;
  bool labelled = false;  // the light is lit and visible (a hand label exists)
  bool in_view = false;   // the light is inside the image, lit or not
  double u = 0.0, v = 0.0;
};

struct Ascent {
  std::string name;
  double rate = 0.0;  // [Hz]
  endurance_dock::CameraIntrinsics camera;
  std::vector<cv::Mat> frames;
  std::vector<TruthRow> truth;
  std::vector<endurance_dock::CameraMotion> motion;  // per frame when motion.csv exists
};

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = opendir(dir.c_str());
  if (d == nullptr) {
    return names;
  }
  while (dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != "..") {
      names.push_back(n);
    }
  }
  closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') {
    out.emplace_back();
  }
  return out;
}

bool loadAscent(const std::string& dir, Ascent* a) {
  a->name = dir;
  std::ifstream cam(dir + "/camera.csv");
  std::string line;
  if (cam && std::getline(cam, line) && std::getline(cam, line)) {
    const auto c = splitCsv(line);
    if (c.size() >= 6) {
      a->camera.width = std::stoi(c[0]);
      a->camera.height = std::stoi(c[1]);
      a->camera.fx = std::stod(c[2]);
      a->camera.fy = std::stod(c[3]);
      a->camera.cx = std::stod(c[4]);
      a->camera.cy = std::stod(c[5]);
    }
  }
  std::ifstream truth(dir + "/truth.csv");
  const bool have_truth = static_cast<bool>(truth);
  std::ifstream labels(dir + "/labels.csv");
  std::istream& in = have_truth ? static_cast<std::istream&>(truth) : labels;
  if (!in || !std::getline(in, line)) {
    return false;
  }
  int index = 0;
  while (std::getline(in, line)) {
    const auto c = splitCsv(line);
    if (c.empty()) {
      continue;
    }
    TruthRow r;
    r.stamp = std::stod(c[0]);
    if (c.size() >= 3 && !c[1].empty() && !c[2].empty()) {
      r.u = std::stod(c[1]);
      r.v = std::stod(c[2]);
      r.in_view = true;
      r.labelled = true;
    }
    if (have_truth && c.size() >= 5) {
      r.in_view = c[3] == "1";
      r.labelled = r.in_view && c[4] == "1";
    }
    char name[64];
    std::snprintf(name, sizeof(name), "/frame_%06d.png", index++);
    cv::Mat img = cv::imread(dir + name, cv::IMREAD_GRAYSCALE);
    if (img.empty()) {
      std::cerr << "bench_dock: cannot read " << dir << name << "\n";
      return false;
    }
    a->frames.push_back(img);
    a->truth.push_back(r);
  }
  std::ifstream motion(dir + "/motion.csv");
  if (motion && std::getline(motion, line)) {
    while (std::getline(motion, line)) {
      const auto c = splitCsv(line);
      if (c.size() < 8) {
        continue;
      }
      endurance_dock::CameraMotion m;
      m.valid = true;
      m.vx = std::stod(c[1]);
      m.vy = std::stod(c[2]);
      m.vz = std::stod(c[3]);
      m.wx = std::stod(c[4]);
      m.wy = std::stod(c[5]);
      m.wz = std::stod(c[6]);
      m.range = std::stod(c[7]);
      m.ice_range = c.size() >= 9 ? std::stod(c[8]) : 0.0;
      a->motion.push_back(m);
    }
    if (a->motion.size() != a->truth.size()) {
      std::cerr << "bench_dock: " << dir << "/motion.csv has " << a->motion.size()
                << " rows for " << a->truth.size() << " frames: ignored\n";
      a->motion.clear();
    }
  }
  if (a->truth.size() >= 2) {
    a->rate = (a->truth.size() - 1) / (a->truth.back().stamp - a->truth.front().stamp);
  }
  return !a->frames.empty();
}

// Ascent directories under root (root itself when it holds one ascent).
std::vector<std::string> ascentDirs(const std::string& root) {
  std::vector<std::string> out;
  for (const std::string& n : listDir(root)) {
    const std::string d = root + "/" + n;
    if (std::ifstream(d + "/labels.csv")) {
      out.push_back(d);
    }
  }
  if (out.empty() && std::ifstream(root + "/labels.csv")) {
    out.push_back(root);
  }
  return out;
}

std::vector<Ascent> synthesise(int count) {
  std::vector<Ascent> out;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> blink(0.8, 2.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    Ascent a;
    a.rate = i % 2 == 0 ? 6.0 : 30.0;
    endurance_dock::synthetic::SceneParams sp;
    sp.blink_hz = blink(rng);
    sp.blink_phase = unit(rng);
    sp.seed = 100 + i;
    sp.start_u = 60 + 200 * unit(rng);
    sp.start_v = 60 + 120 * unit(rng);
    sp.end_u = 300 + 40 * unit(rng);
    sp.end_v = 220 + 40 * unit(rng);
    sp.duration = 6.0;
    endurance_dock::synthetic::Scene scene(sp);
    const int n = static_cast<int>(sp.duration * a.rate);
    for (int k = 0; k < n; ++k) {
      const double t = k / a.rate;
      auto f = scene.render(t);
      a.frames.push_back(f.image);
      TruthRow r;
      r.stamp = t;
      r.in_view = true;
      r.labelled = f.lamp_on;
      r.u = f.u;
      r.v = f.v;
      a.truth.push_back(r);
    }
    a.name = "synthetic_" + std::to_string(i);
    out.push_back(std::move(a));
  }
  return out;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Frames per second of extractor + tracker over frames, repeated for at least min_seconds.
double measureDock(const std::vector<cv::Mat>& frames, const endurance_dock::CameraModel& cam,
                   const endurance_dock::ExtractorParams& ep, double min_seconds) {
  CandidateExtractor ex(ep, cam);
  LightTracker tracker;
  std::vector<Candidate> cs;
  cs.reserve(64);
  long n = 0;
  double stamp = 0.0;
  int found = 0;
  const double t0 = now();
  double t1 = t0;
  while (t1 - t0 < min_seconds) {
    for (const cv::Mat& f : frames) {
      ex.extract(f, &cs);
      found += tracker.update(cs, stamp, &ex.rejected()).found ? 1 : 0;
      stamp += 1.0 / 30.0;
      ++n;
    }
    t1 = now();
  }
  // Keep the tracker's answers observable so the loop is not optimised away.
  std::cerr << "bench_dock: " << found << " of " << n << " frames had a target\n";
  return n / (t1 - t0);
}

double measureSimpleBlob(const std::vector<cv::Mat>& frames,
                         const endurance_dock::ExtractorParams& ep, double min_seconds) {
  cv::SimpleBlobDetector::Params p;  // OpenCV defaults, except:
  p.filterByColor = true;
  p.blobColor = 255;  // bright blobs
  p.filterByArea = true;
  p.minArea = static_cast<float>(ep.min_area);
  p.maxArea = static_cast<float>(ep.max_area);
  p.filterByCircularity = true;
  p.minCircularity = static_cast<float>(ep.min_roundness);
  cv::Ptr<cv::SimpleBlobDetector> det = cv::SimpleBlobDetector::create(p);
  std::vector<cv::KeyPoint> kps;
  long n = 0;
  const double t0 = now();
  double t1 = t0;
  while (t1 - t0 < min_seconds) {
    for (const cv::Mat& f : frames) {
      det->detect(f, kps);
      ++n;
    }
    t1 = now();
  }
  return n / (t1 - t0);
}

struct Table {
  int frames = 0;
  endurance_dock::TableOne one;  // Table I of the ascent (tracker_evaluation.h)
  int judged = 0;                // lit in-view frames with an answer (mean_px_all's count)
  double mean_candidates = 0.0;  // per frame: the distractors the tracker had to reject
};

int64_t toNs(double stamp) { return static_cast<int64_t>(std::llround(stamp * 1e9)); }

// Table I from the truth: the lamp's position while in view (lit or dark), nothing where it is
// out of view or behind the rim; answers while no lamp is in view are misclassifications.
Table evaluate(const Ascent& a, const endurance_dock::ExtractorParams& ep, double gate_px) {
  endurance_dock::CameraModel cam(a.camera);
  CandidateExtractor ex(ep, cam);
  LightTracker tracker;
  tracker.setCamera(a.camera);
  std::vector<Candidate> cs;
  std::vector<endurance_dock::FrameAnswer> answers;
  std::vector<endurance_dock::LabelRow> labels;
  Table t;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    const TruthRow& r = a.truth[i];
    ex.extract(a.frames[i], &cs);
    const bool use_motion = !a.motion.empty() && std::getenv("ENDURANCE_DOCK_NO_MOTION") == nullptr;
    const Target tg =
        tracker.update(cs, r.stamp, &ex.rejected(), use_motion ? &a.motion[i] : nullptr);
    ++t.frames;
    t.mean_candidates += static_cast<double>(cs.size());
    endurance_dock::FrameAnswer fa;
    fa.stamp_ns = toNs(r.stamp);
    fa.found = tg.found;
    fa.u = tg.u;
    fa.v = tg.v;
    fa.score = tg.score;
    fa.age = tg.age;
    answers.push_back(fa);
    endurance_dock::LabelRow l;
    l.stamp_ns = fa.stamp_ns;
    l.has_target = r.in_view;
    l.lit = r.labelled;
    l.u = r.u;
    l.v = r.v;
    labels.push_back(l);
    if (tg.found && r.labelled) {
      ++t.judged;
    }
    if (std::getenv("ENDURANCE_DOCK_TRACE") != nullptr) {  // per-frame trace on stderr
      std::fprintf(stderr, "%3zu view %d lit %d (%6.1f %6.1f) ans %d (%6.1f %6.1f) id %u s %d age %.2f c %zu\n",
                   i, r.in_view ? 1 : 0, r.labelled ? 1 : 0, r.u, r.v, tg.found ? 1 : 0, tg.u, tg.v,
                   tg.track_id, tg.score, tg.age, cs.size());
    }
  }
  t.one = endurance_dock::evaluateTracker(answers, labels, gate_px, nullptr);
  t.mean_candidates /= std::max(1, t.frames);
  // Never locked in view at the end: that time in view counts as acquisition time too.
  t.one.acquisition_time = std::max(t.one.acquisition_time, t.one.pending_time);
  return t;
}

}  // namespace

int main() {
  cv::setNumThreads(1);  // one core
  endurance_dock::ExtractorParams ep;
  // Ascents are loaded one at a time (a directory of rendered ascents does not fit in memory).
  std::vector<std::string> dirs;
  const char* dir = std::getenv("ENDURANCE_DOCK_FRAMES");
  if (dir != nullptr && *dir != '\0') {
    dirs = ascentDirs(dir);
    if (dirs.empty()) {
      std::cerr << "bench_dock: no ascents (labels.csv) in ENDURANCE_DOCK_FRAMES=" << dir
                << "; using synthetic frames instead\n";
    } else {
      std::cerr << "bench_dock: " << dirs.size() << " ascents from " << dir << "\n";
    }
  } else {
    std::cerr << "bench_dock: ENDURANCE_DOCK_FRAMES is not set; drawing simple synthetic "
                 "ascents (discs on a textured background) instead of rendered frames\n";
  }
  std::vector<Ascent> synthetic;
  if (dirs.empty()) {
    synthetic = synthesise(30);
  }
  const std::size_t n_ascents = dirs.empty() ? synthetic.size() : dirs.size();
  auto get = [&](std::size_t i, Ascent* a) {
    if (dirs.empty()) {
      *a = synthetic[i];
      return true;
    }
    if (!loadAscent(dirs[i], a)) {
      std::cerr << "bench_dock: skipping unreadable ascent " << dirs[i] << "\n";
      return false;
    }
    return true;
  };
  Ascent first;
  std::size_t first_index = 0;
  while (first_index < n_ascents && !get(first_index, &first)) {
    ++first_index;
  }
  if (first.frames.empty()) {
    std::cerr << "bench_dock: no frames\n";
    return 1;
  }

  // Speed: up to 300 frames of 640x480 from the ascents, and the same upscaled to 1280x960.
  std::vector<cv::Mat> f640;
  std::vector<cv::Mat> f1280;
  for (std::size_t i = first_index; i < n_ascents && f640.size() < 300; ++i) {
    Ascent a;
    if (i == first_index) {
      a = first;
    } else if (!get(i, &a)) {
      continue;
    }
    for (const cv::Mat& f : a.frames) {
      if (f640.size() < 300) {
        cv::Mat g = f;
        if (f.cols != 640) {
          cv::resize(f, g, cv::Size(640, 480), 0, 0, cv::INTER_AREA);
        }
        f640.push_back(g);
      }
    }
  }
  for (const cv::Mat& f : f640) {
    cv::Mat g;
    cv::resize(f, g, cv::Size(1280, 960), 0, 0, cv::INTER_LINEAR);
    f1280.push_back(g);
  }
  endurance_dock::CameraIntrinsics k640 = first.camera;
  k640.width = 640;
  k640.height = 480;
  endurance_dock::CameraIntrinsics k1280 = k640;
  k1280.width = 1280;
  k1280.height = 960;
  k1280.fx *= 2.0;
  k1280.fy *= 2.0;
  k1280.cx = k640.cx * 2.0 + 0.5;
  k1280.cy = k640.cy * 2.0 + 0.5;
  endurance_dock::ExtractorParams ep1280 = ep;
  ep1280.min_area *= 4.0;
  ep1280.max_area *= 4.0;
  const double fps640 = measureDock(f640, endurance_dock::CameraModel(k640), ep, 2.0);
  const double fps1280 = measureDock(f1280, endurance_dock::CameraModel(k1280), ep1280, 2.0);
  const double blob640 = measureSimpleBlob(f640, ep, 2.0);
  std::printf("BENCH dock_fps_640 %.0f frames/s\n", fps640);
  std::printf("BENCH dock_fps_1280 %.0f frames/s\n", fps1280);
  std::printf("BENCH dock_simpleblob_fps_640 %.0f frames/s\n", blob640);
  std::printf("BENCH dock_vs_simpleblob_ratio %.1f x\n", fps640 / blob640);

  // Accuracy, Table I per ascent: misclassification = a run of answers more than gate_px from
  // the lamp, or given while no lamp is in view.
  const double gate_px = 10.0;
  double acq_max = 0.0;
  int mis = 0;
  int drops = 0;
  int stale = 0;
  double sum_px = 0.0;
  int n_px = 0;
  std::size_t evaluated = 0;
  for (std::size_t i = 0; i < n_ascents; ++i) {
    Ascent a;
    if (!get(i, &a)) {
      continue;
    }
    ++evaluated;
    const Table t = evaluate(a, ep, gate_px);
    acq_max = std::max(acq_max, t.one.acquisition_time);
    mis += t.one.misclassifications;
    drops += t.one.drops;
    stale += t.one.stale_answer_frames;
    if (t.judged > 0) {
      sum_px += t.one.mean_px_all * t.judged;
      n_px += t.judged;
    }
    std::cerr << "  " << a.name << ": " << t.frames << " frames at " << a.rate
              << " Hz, acquisition " << t.one.acquisition_time << " s, drops " << t.one.drops
              << ", misclassifications " << t.one.misclassifications << " ("
              << t.one.stale_answer_frames << " answers with no lamp in view), mean "
              << t.one.mean_px_all << " px, " << t.mean_candidates << " candidates per frame\n";
  }
  std::printf("BENCH dock_ascents %zu count\n", evaluated);
  std::printf("BENCH dock_acquisition_s_max %.3f s\n", acq_max);
  std::printf("BENCH dock_misclassifications %d count\n", mis);
  std::printf("BENCH dock_drops %d count\n", drops);
  std::printf("BENCH dock_stale_answer_frames %d count\n", stale);
  std::printf("BENCH dock_mean_px %.2f px\n", n_px ? sum_px / n_px : -1.0);

  // Docking: 50 randomized ascents from anywhere within r_max of the hole, with a water current
  // and angle noise, through the state machine and the kinematic vehicle (dock_kinematic_*; the
  // figures dock_success_pct and dock_lateral_sigma_cm come from bench_dock_dynamics, through the
  // simulator's full dynamics).
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int success = 0;
  double sum_sq = 0.0;
  int n_sq = 0;
  const int runs = 50;
  for (int k = 0; k < runs; ++k) {
    endurance_dock::DockParams params;
    params.spiral.camera_fov = 2.0 * std::atan(240.0 / 500.0);
    endurance_dock::DockingStateMachine sm(params);
    endurance_dock::kinematic::World w;
    w.half_fov = 0.5 * 2.0 * std::atan(320.0 / 500.0);
    w.angle_noise = 0.002;
    w.rng.seed(k + 1);
    endurance_dock::DockGoal goal;
    goal.distance_travelled = 300.0 + 700.0 * unit(rng);
    // Anywhere within the first spiral's r_max of the hole (from the drift model).
    const double r_max =
        endurance_dock::SpiralPlanner(params.spiral).maxRadius(goal.distance_travelled, 0);
    const double r = r_max * std::sqrt(unit(rng));
    const double a = 2.0 * M_PI * unit(rng);
    w.p = Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
    w.depth = 5.0 + 2.0 * unit(rng);
    w.yaw = 2.0 * M_PI * unit(rng);
    const double ca = 2.0 * M_PI * unit(rng);
    w.current = 0.02 * unit(rng) * Eigen::Vector2d(std::cos(ca), std::sin(ca));
    if (!sm.start(goal, w.sense()).empty()) {
      continue;
    }
    while (w.t < 6000.0) {
      const endurance_dock::DockCommand cmd = sm.step(w.sense());
      if (sm.state() == endurance_dock::DockState::kDone ||
          sm.state() == endurance_dock::DockState::kAborted) {
        break;
      }
      w.apply(cmd, 0.1);
    }
    if (sm.state() == endurance_dock::DockState::kDone && w.max_offset_in_hole < 0.1) {
      ++success;
    } else {
      std::cerr << "  docking run " << k << " failed: " << endurance_dock::toString(sm.state())
                << " " << sm.message() << ", max offset in the hole " << w.max_offset_in_hole
                << " m, end " << w.p.transpose() << "\n";
    }
    sum_sq += w.sum_sq_rise;
    n_sq += w.n_rise;
  }
  std::printf("BENCH dock_kinematic_success_pct %.1f %%\n", 100.0 * success / runs);
  std::printf("BENCH dock_kinematic_lateral_sigma_cm %.2f cm\n",
              n_sq ? 100.0 * std::sqrt(sum_sq / n_sq) : -1.0);
  return 0;
}
