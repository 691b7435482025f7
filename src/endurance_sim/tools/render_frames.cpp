// render_frames: writes scripted ascents under the melt hole as seen by the upward camera.
//
//   render_frames --out DIR [--ascents N] [--frames N | --duration S] [--rate HZ (0 = 6 and 30
//                 Hz alternately)] [--blink-min HZ] [--blink-max HZ] [--width W --height H]
//                 [--seed S] [--format png|pgm] [--scene FILE] [--path centre|wander]
//
// For each ascent DIR/ascent_NNN/ holds frame_NNNNNN.png, labels.csv (`stamp,u,v,lit`: the lamp
// while it is in the image, lit or dark; empty where no lamp is in the image), truth.csv
// (`stamp,u,v,in_view,lit`) and camera.csv (`width,height,fx,fy,cx,cy`). The frames can reach
// the stack through the camera driver: cv::VideoCapture opens DIR/ascent_NNN/frame_%06d.png as
// an image sequence (with a camera_info YAML holding camera.csv's intrinsics).

#include <opencv2/imgcodecs.hpp>

#include <sys/stat.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include "endurance_common/command_line.h"

#include "endurance_sim/camera/upward_camera_renderer.h"

namespace po = boost::program_options;

namespace {

using endurance_sim::camera::CameraPose;
using endurance_sim::camera::CameraSpec;
using endurance_sim::camera::Frame;
using endurance_sim::camera::SceneSpec;
using endurance_sim::camera::UpwardCameraRenderer;

struct Options {
  std::string out;
  int ascents = 1;
  int frames = 0;          // 0 = from duration
  double duration = 8.0;   // [s]
  double rate = 30.0;      // [Hz], 0 = 6 and 30 alternately
  double blink_min = 0.8;  // [Hz]
  double blink_max = 2.0;  // [Hz]
  int width = 640;
  int height = 480;
  long seed = 1;  // signed: "-1" is refused, not wrapped
  std::string format = "png";
  std::string scene;            // YAML of scene fields (e.g. config/sim_camera_hard.yaml)
  std::string path = "centre";  // centre | wander
};

po::options_description optionsOf(Options* o) {
  po::options_description options("usage: render_frames --out DIR [options]");
  options.add_options()                                                              //
      ("out", po::value(&o->out)->value_name("DIR"), "output directory (required)")  //
      ("ascents", po::value(&o->ascents)->value_name("N"), "ascents, [1, 1000]")     //
      ("frames", po::value(&o->frames)->value_name("N"),
       "frames per ascent, [0, 100000] (0: from --duration)")                          //
      ("duration", po::value(&o->duration)->value_name("S"), "ascent [s], (0, 3600]")  //
      ("rate", po::value(&o->rate)->value_name("HZ"),
       "camera rate [Hz], [0, 500] (0 = 6 and 30 Hz alternately)")                     //
      ("blink-min", po::value(&o->blink_min)->value_name("HZ"), "slowest blink [Hz]")  //
      ("blink-max", po::value(&o->blink_max)->value_name("HZ"), "fastest blink [Hz]")  //
      ("width", po::value(&o->width)->value_name("W"), "[px], [16, 8192]")             //
      ("height", po::value(&o->height)->value_name("H"), "[px], [16, 8192]")           //
      ("seed", po::value(&o->seed)->value_name("S"), "random seed, >= 0")              //
      ("format", po::value(&o->format)->value_name("png|pgm"), "image format")  //
      ("scene", po::value(&o->scene)->value_name("FILE"),
       "YAML of scene fields (sun patches, glints, auto exposure, rim occlusion, ...)")  //
      ("path", po::value(&o->path)->value_name("centre|wander"),
       "centre: close in on the axis while rising; wander: start with the lamp hidden by the "
       "rim, come in, swing out of view and back, rise fast with the heading swinging");
  return options;
}

bool parse(int argc, char** argv, Options* o, std::string* error) {
  po::variables_map vm;
  *error = endurance_common::parseCommandLine(argc, argv, optionsOf(o), &vm);
  if (!error->empty()) return false;
  if (o->out.empty()) {
    *error = "--out DIR is required";
  } else if (o->ascents < 1 || o->ascents > 1000) {
    *error = "--ascents must be in [1, 1000]";
  } else if (o->frames < 0 || o->frames > 100000) {
    *error = "--frames must be in [0, 100000]";
  } else if (!(o->duration > 0.0) || !(o->duration <= 3600.0)) {
    *error = "--duration must be in (0, 3600] s";
  } else if (!(o->rate >= 0.0) || !(o->rate <= 500.0)) {
    *error = "--rate must be in [0, 500] Hz (0 = 6 and 30 Hz alternately)";
  } else if (!(o->blink_min > 0.0) || !(o->blink_max >= o->blink_min) || o->blink_max > 20.0) {
    *error = "--blink-min/--blink-max must satisfy 0 < min <= max <= 20 Hz";
  } else if (o->width < 16 || o->width > 8192 || o->height < 16 || o->height > 8192) {
    *error = "--width/--height must be in [16, 8192]";
  } else if (o->seed < 0 || o->seed > static_cast<long>(UINT32_MAX)) {
    *error = "--seed must be in [0, 4294967295]";
  } else if (o->format != "png" && o->format != "pgm") {
    *error = "--format must be png or pgm";
  } else if (o->path != "centre" && o->path != "wander") {
    *error = "--path must be centre or wander";
  }
  return error->empty();
}

bool makeDir(const std::string& d) { return mkdir(d.c_str(), 0755) == 0 || errno == EEXIST; }

}  // namespace

int main(int argc, char** argv) {
  Options o;
  std::string error;
  if (!parse(argc, argv, &o, &error)) {
    std::cerr << "render_frames: " << error << "\n" << optionsOf(&o);
    return 2;
  }
  if (!makeDir(o.out)) {
    std::cerr << "render_frames: cannot create " << o.out << ": " << std::strerror(errno) << "\n";
    return 1;
  }
  std::mt19937 rng(static_cast<unsigned>(o.seed));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int a = 0; a < o.ascents; ++a) {
    const double rate = o.rate > 0.0 ? o.rate : (a % 2 == 0 ? 6.0 : 30.0);
    const int n = o.frames > 0 ? o.frames : static_cast<int>(std::lround(o.duration * rate));
    const double duration = n / rate;
    CameraSpec cam;
    cam.width = o.width;
    cam.height = o.height;
    cam.fx = cam.fy = 500.0 * o.width / 640.0;
    cam.cx = 0.5 * o.width - 0.5;
    cam.cy = 0.5 * o.height - 0.5;
    SceneSpec scene;
    scene.blink_hz = o.blink_min + (o.blink_max - o.blink_min) * unit(rng);
    scene.blink_phase = unit(rng);  // the lamp's clock is not the camera's
    scene.seed = static_cast<unsigned>(o.seed) * 1000u + static_cast<unsigned>(a);
    if (!o.scene.empty()) {
      try {
        endurance_sim::camera::loadSceneSpec(o.scene, &scene, &cam);
      } catch (const std::exception& e) {
        std::cerr << "render_frames: --scene " << e.what() << "\n";
        return 2;
      }
    }
    UpwardCameraRenderer renderer(cam, scene);

    char dir[4096];
    std::snprintf(dir, sizeof(dir), "%s/ascent_%03d", o.out.c_str(), a);
    if (!makeDir(dir)) {
      std::cerr << "render_frames: cannot create " << dir << ": " << std::strerror(errno) << "\n";
      return 1;
    }
    const std::string d = dir;
    FILE* labels = std::fopen((d + "/labels.csv").c_str(), "w");
    FILE* truth = std::fopen((d + "/truth.csv").c_str(), "w");
    FILE* camf = std::fopen((d + "/camera.csv").c_str(), "w");
    FILE* motion = std::fopen((d + "/motion.csv").c_str(), "w");
    if (labels == nullptr || truth == nullptr || camf == nullptr || motion == nullptr) {
      std::cerr << "render_frames: cannot write in " << d << "\n";
      return 1;
    }
    std::fprintf(camf, "width,height,fx,fy,cx,cy\n%d,%d,%.6f,%.6f,%.6f,%.6f\n", cam.width,
                 cam.height, cam.fx, cam.fy, cam.cx, cam.cy);
    std::fclose(camf);
    std::fprintf(labels, "stamp,u,v,lit\n");
    std::fprintf(truth, "stamp,u,v,in_view,lit\n");
    // The camera's motion as the vehicle's IMU and odometry give it, in the optical frame (x
    // right = base +y, y down = base -x, z up), and the range to the lamp along the axis.
    std::fprintf(motion, "stamp,vx,vy,vz,wx,wy,wz,range,ice_range\n");

    // centre: start up to 1 m off the axis, close in on it while rising from 6.5 m to 1.5 m with
    // a slow sway, heading drifting.
    // wander: start 1.9-2.6 m off the axis at 6.5 m (the lamp hidden by the rim), close in,
    // swing 1.5-2.2 m out at 30-40 % of the ascent (the lamp goes behind the rim or out of the
    // image) and back, then rise to 1.5 m over the last 55 %, the heading swinging by +-0.3 rad
    // at 0.3 Hz (the lamp's image moves tens of pixels per frame at 6 Hz near the top).
    const bool wander = o.path == "wander";
    const double r0 = wander ? 1.9 + 0.7 * unit(rng) : 1.0 * std::sqrt(unit(rng));
    const double bearing = 2.0 * M_PI * unit(rng);
    const double yaw0 = 2.0 * M_PI * unit(rng);
    const double sway_phase = 2.0 * M_PI * unit(rng);
    const double swing = 1.5 + 0.7 * unit(rng);                    // [m]
    const double swing_at = (0.3 + 0.1 * unit(rng)) * duration;   // [s]
    const double swing_dir = 2.0 * M_PI * unit(rng);
    auto pose_at = [&](double t) {
      CameraPose p;
      if (wander) {
        const double r = r0 * std::exp(-t / 2.5);
        const double g = swing * std::exp(-std::pow((t - swing_at) / 0.6, 2.0));
        p.x = r * std::cos(bearing) + g * std::cos(swing_dir);
        p.y = r * std::sin(bearing) + g * std::sin(swing_dir);
        const double rise = std::clamp((t - 0.45 * duration) / (0.55 * duration), 0.0, 1.0);
        p.depth = 6.5 - 5.0 * rise;
        p.yaw = yaw0 + 0.3 * std::sin(2.0 * M_PI * 0.3 * t + sway_phase);
        return p;
      }
      const double r = r0 * std::exp(-t / 3.0);
      const double sway = 0.03 * std::sin(2.0 * M_PI * 0.2 * t + sway_phase);  // [m]
      p.x = r * std::cos(bearing) + sway;
      p.y = r * std::sin(bearing) + 0.5 * sway;
      p.depth = 6.5 - 5.0 * t / std::max(duration, 1e-9);
      p.yaw = yaw0 + 0.05 * t;
      return p;
    };
    const double stamp0 = 1000.0 + 100.0 * a;  // [s]
    Frame f;
    for (int k = 0; k < n; ++k) {
      const double t = k / rate;
      CameraPose p = pose_at(t);
      const CameraPose q = pose_at(t + 0.01);
      p.vx = (q.x - p.x) / 0.01;
      p.vy = (q.y - p.y) / 0.01;
      {
        const double c = std::cos(p.yaw), sn = std::sin(p.yaw);
        const double bvx = c * p.vx + sn * p.vy;  // base_link velocity
        const double bvy = -sn * p.vx + c * p.vy;
        std::fprintf(motion, "%.9f,%.6f,%.6f,%.6f,0,0,%.6f,%.6f,%.6f\n", stamp0 + t, bvy, -bvx,
                     -(q.depth - p.depth) / 0.01, (q.yaw - p.yaw) / 0.01,
                     p.depth - scene.light_depth, std::max(0.0, p.depth - scene.ice_depth));
      }
      renderer.render(p, t, &f);
      char name[64];
      std::snprintf(name, sizeof(name), "/frame_%06d.%s", k, o.format.c_str());
      if (!cv::imwrite(d + name, f.image, {cv::IMWRITE_PNG_COMPRESSION, 1})) {
        std::cerr << "render_frames: cannot write " << d << name << "\n";
        return 1;
      }
      const double stamp = stamp0 + t;
      if (f.in_view) {
        std::fprintf(labels, "%.9f,%.3f,%.3f,%d\n", stamp, f.u, f.v, f.lit ? 1 : 0);
      } else {
        std::fprintf(labels, "%.9f,,,\n", stamp);
      }
      if (f.in_view) {
        std::fprintf(truth, "%.9f,%.3f,%.3f,1,%d\n", stamp, f.u, f.v, f.lit ? 1 : 0);
      } else {
        std::fprintf(truth, "%.9f,,,0,%d\n", stamp, f.lit ? 1 : 0);
      }
    }
    std::fclose(labels);
    std::fclose(truth);
    std::fclose(motion);
    std::cerr << "render_frames: " << d << ": " << n << " frames at " << rate << " Hz, blink "
              << scene.blink_hz << " Hz\n";
  }
  return 0;
}
