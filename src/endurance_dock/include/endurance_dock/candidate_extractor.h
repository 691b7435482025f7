#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "endurance_dock/camera_model.h"

namespace endurance_dock {

/// One bright, round, high-contrast blob of an image, reported as a bounding circle.
struct Candidate {
  float u = 0.0F;          // [px] column of the blob centroid (circle centre)
  float v = 0.0F;          // [px] row of the blob centroid
  float radius = 0.0F;     // [px] radius of the circle about (u, v) that bounds every blob pixel
  float area = 0.0F;       // [px^2] pixels at or above the threshold
  float roundness = 0.0F;  // area / (pi radius^2): 1 for a filled disc, small for streaks
  float mean = 0.0F;       // [grey level] mean intensity inside the blob
  float contrast = 0.0F;   // [grey level] mean inside minus mean of a ring around the circle
  float edge_distance = 1e9F;  // [px] from the circle to the nearest image edge
  double theta_x = 0.0;        // [rad] direction of (u, v), see Angles
  double theta_y = 0.0;        // [rad]
  /// Rejected only for its area (round, inside the image): a lamp blooming up close as much as
  /// sunlit ice. The tracker lets such a blob continue an existing track, never start one.
  bool oversize = false;
};

struct ExtractorParams {
  int threshold = 200;  // [grey level, 1..255] a pixel belongs to a blob at or above it
  /// When > 0, the threshold rises to (mean of a 1/64 subsample + adaptive_offset) on bright
  /// scenes, so a sunlit ice underside does not become one huge blob. [grey level, 0..255]
  int adaptive_offset = 0;
  double min_area = 3.0;       // [px^2] smaller blobs are noise
  double max_area = 5000.0;    // [px^2] larger blobs are sunlit ice, not a lamp
  double min_roundness = 0.5;  // [0..1] area / bounding-circle area
  double min_contrast = 40.0;  // [grey level] blob mean minus the ring around it
  int max_candidates = 32;     // kept by decreasing area when more pass the gates
  /// Blobs touching the image edge are cut by it: their centre and shape are wrong and they
  /// flicker as they leave the view, so they are dropped.
  bool reject_edge_blobs = true;
  int max_runs = 20000;  // bright runs per image; beyond it the image is rejected

  /// Empty when usable, else a message naming the field and its allowed range.
  std::string validate() const;
};

/// Threshold + run-length connected components (8-connected) + gates on size, roundness and
/// local contrast. One pass over the pixels, no allocation once the buffers have grown to the
/// image size. Not thread-safe (reuses its buffers); use one instance per image stream.
class CandidateExtractor {
 public:
  /// Throws std::invalid_argument when params.validate() fails.
  explicit CandidateExtractor(const ExtractorParams& params = ExtractorParams(),
                              const CameraModel& camera = CameraModel());

  void setParams(const ExtractorParams& params);
  const ExtractorParams& params() const { return params_; }
  void setCamera(const CameraModel& camera) { camera_ = camera; }
  const CameraModel& camera() const { return camera_; }

  /// gray: CV_8UC1 image. Fills out (cleared first). Returns false (and leaves out empty) when
  /// the image is not CV_8UC1 or has more bright runs than max_runs.
  bool extract(const cv::Mat& gray, std::vector<Candidate>* out);

  /// Blobs of the last image (at least min_area) that failed the size, roundness, contrast or
  /// edge gates: something bright is there, so a track on it is not "unseen". contrast is 0.
  const std::vector<Candidate>& rejected() const { return rejected_; }

  /// Threshold used on the last image (differs from params().threshold when adaptive). [grey]
  int lastThreshold() const { return last_threshold_; }

 private:
  struct Run {
    int32_t row;
    int32_t x0;  // first column at or above threshold
    int32_t x1;  // last column at or above threshold
    int32_t parent;
  };
  struct Blob {
    int64_t area;
    double sum_x;
    double sum_y;
    double sum_i;
    float max_d2;
    bool on_edge;
  };

  int findRoot(int i);
  void unite(int a, int b);
  int chooseThreshold(const cv::Mat& gray) const;
  float ringMean(const cv::Mat& gray, float u, float v, float r) const;

  ExtractorParams params_;
  CameraModel camera_;
  std::vector<Run> runs_;
  std::vector<Blob> blobs_;  // indexed by root run
  std::vector<Candidate> scratch_;
  std::vector<Candidate> rejected_;
  int last_threshold_ = 0;
};

}  // namespace endurance_dock
