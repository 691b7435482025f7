#pragma once

// A deliberately simple scene generator for the tests and for bench_dock when no rendered frames
// are given: a textured grey background, sensor noise, a blinking lamp that drifts across the
// image, steady round distractors, and a small specular glare beside the lamp while it is off.
// It knows nothing of the detector; the truth is the lamp centre it drew.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <vector>

namespace endurance_dock {
namespace synthetic {

struct Spot {
  double u;       // [px]
  double v;       // [px]
  double radius;  // [px]
  int level;      // [grey]
};

/// Filled anti-aliased disc with sub-pixel centre.
inline void drawSpot(cv::Mat* img, const Spot& s) {
  constexpr int kShift = 4;
  constexpr double kScale = 1 << kShift;
  cv::circle(*img,
             cv::Point(static_cast<int>(std::lround(s.u * kScale)),
                       static_cast<int>(std::lround(s.v * kScale))),
             static_cast<int>(std::lround(s.radius * kScale)), cv::Scalar(s.level), cv::FILLED,
             cv::LINE_AA, kShift);
}

struct SceneParams {
  int width = 640;
  int height = 480;
  int background = 70;                  // [grey]
  double noise_sigma = 4;               // [grey]
  double blink_hz = 1.0;                // [Hz]
  double blink_phase = 0;               // [cycles]
  double duty = 0.5;                    // lamp on fraction
  double lamp_radius = 7;               // [px]
  double glare_radius = 1.6;            // [px]
  double glare_offset = 3.0;            // [px] from the lamp centre
  double start_u = 120, start_v = 100;  // [px] lamp track, linear in time
  double end_u = 330, end_v = 250;      // [px]
  double duration = 8.0;                // [s]
  int n_distractors = 5;
  unsigned seed = 1;
};

struct Frame {
  cv::Mat image;
  bool lamp_on = false;
  double u = 0, v = 0;  // [px] true lamp centre
};

class Scene {
 public:
  explicit Scene(const SceneParams& p) : p_(p), rng_(p.seed) {
    base_.create(p_.height, p_.width, CV_8UC1);
    cv::Mat small(p_.height / 16 + 1, p_.width / 16 + 1, CV_8UC1);
    rng_.fill(small, cv::RNG::UNIFORM, p_.background - 20, p_.background + 20);
    cv::resize(small, base_, base_.size(), 0, 0, cv::INTER_CUBIC);
    // Distractors stay clear of the lamp's path so that they never overlap the lamp.
    const cv::Point2d a(p_.start_u, p_.start_v);
    const cv::Point2d ab(p_.end_u - p_.start_u, p_.end_v - p_.start_v);
    while (static_cast<int>(distractors_.size()) < p_.n_distractors) {
      const Spot d{rng_.uniform(30.0, p_.width - 30.0), rng_.uniform(30.0, p_.height - 30.0),
                   rng_.uniform(2.5, 9.0), rng_.uniform(215, 256)};
      const cv::Point2d ap(d.u - a.x, d.v - a.y);
      const double len2 = ab.dot(ab);
      const double k = len2 > 0 ? std::min(1.0, std::max(0.0, ap.dot(ab) / len2)) : 0.0;
      const cv::Point2d q = ap - k * ab;
      if (std::sqrt(q.dot(q)) > 40.0) {
        distractors_.push_back(d);
      }
    }
    noise_.create(p_.height, p_.width, CV_16SC1);
  }

  Frame render(double t) {
    Frame f;
    const double s = std::min(1.0, std::max(0.0, t / p_.duration));
    f.u = p_.start_u + s * (p_.end_u - p_.start_u);
    f.v = p_.start_v + s * (p_.end_v - p_.start_v);
    const double phase = t * p_.blink_hz + p_.blink_phase;
    f.lamp_on = phase - std::floor(phase) < p_.duty;
    f.image = base_.clone();
    for (const Spot& d : distractors_) {
      drawSpot(&f.image, d);
    }
    if (f.lamp_on) {
      drawSpot(&f.image, Spot{f.u, f.v, p_.lamp_radius * 1.8, 150});  // glow
      drawSpot(&f.image, Spot{f.u, f.v, p_.lamp_radius, 255});
    } else {
      drawSpot(&f.image, Spot{f.u, f.v, p_.lamp_radius, 45});  // dark housing
      drawSpot(&f.image,
               Spot{f.u + p_.glare_offset, f.v - p_.glare_offset * 0.5, p_.glare_radius, 250});
    }
    rng_.fill(noise_, cv::RNG::NORMAL, 0, p_.noise_sigma);
    cv::add(f.image, noise_, f.image, cv::noArray(), CV_8U);
    return f;
  }

  const std::vector<Spot>& distractors() const { return distractors_; }

 private:
  SceneParams p_;
  cv::RNG rng_;
  cv::Mat base_;
  cv::Mat noise_;
  std::vector<Spot> distractors_;
};

}  // namespace synthetic
}  // namespace endurance_dock
