#include "endurance_dock/candidate_extractor.h"

#include <opencv2/core/hal/intrin.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace endurance_dock {

namespace {
constexpr float kPi = 3.14159265358979F;
constexpr int kRingSamples = 16;
constexpr float kRingGap = 2.0F;          // [px] beyond the bounding circle, clear of blur and glow
constexpr std::size_t kMaxRejected = 64;  // rejected blobs kept per image
}  // namespace

std::string ExtractorParams::validate() const {
  std::ostringstream os;
  if (threshold < 1 || threshold > 255) {
    os << "threshold = " << threshold << " is outside [1, 255]";
  } else if (adaptive_offset < 0 || adaptive_offset > 255) {
    os << "adaptive_offset = " << adaptive_offset << " is outside [0, 255]";
  } else if (!(min_area >= 1.0) || !(min_area <= 1e7)) {
    os << "min_area = " << min_area << " px^2 is outside [1, 1e7]";
  } else if (!(max_area >= min_area) || !(max_area <= 1e8)) {
    os << "max_area = " << max_area << " px^2 is outside [min_area, 1e8]";
  } else if (!(min_roundness >= 0.0) || !(min_roundness <= 1.0)) {
    os << "min_roundness = " << min_roundness << " is outside [0, 1]";
  } else if (!(min_contrast >= 0.0) || !(min_contrast <= 255.0)) {
    os << "min_contrast = " << min_contrast << " is outside [0, 255]";
  } else if (max_candidates < 1 || max_candidates > 4096) {
    os << "max_candidates = " << max_candidates << " is outside [1, 4096]";
  } else if (max_runs < 16 || max_runs > 10000000) {
    os << "max_runs = " << max_runs << " is outside [16, 1e7]";
  }
  return os.str();
}

CandidateExtractor::CandidateExtractor(const ExtractorParams& params, const CameraModel& camera)
    : camera_(camera) {
  setParams(params);
}

void CandidateExtractor::setParams(const ExtractorParams& params) {
  const std::string error = params.validate();
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
  params_ = params;
  runs_.reserve(static_cast<std::size_t>(params_.max_runs));
  blobs_.reserve(static_cast<std::size_t>(params_.max_runs));
  scratch_.reserve(256);
  rejected_.reserve(kMaxRejected);
}

int CandidateExtractor::findRoot(int i) {
  while (runs_[i].parent != i) {
    runs_[i].parent = runs_[runs_[i].parent].parent;  // path halving
    i = runs_[i].parent;
  }
  return i;
}

void CandidateExtractor::unite(int a, int b) {
  a = findRoot(a);
  b = findRoot(b);
  // The smaller index stays the root, so a root always precedes the runs of its blob.
  if (a < b) {
    runs_[b].parent = a;
  } else if (b < a) {
    runs_[a].parent = b;
  }
}

int CandidateExtractor::chooseThreshold(const cv::Mat& gray) const {
  if (params_.adaptive_offset <= 0) {
    return params_.threshold;
  }
  int64_t sum = 0;
  int64_t n = 0;
  for (int y = 4; y < gray.rows; y += 8) {
    const uint8_t* p = gray.ptr<uint8_t>(y);
    for (int x = 4; x < gray.cols; x += 8) {
      sum += p[x];
      ++n;
    }
  }
  const int mean = n > 0 ? static_cast<int>(sum / n) : 0;
  return std::min(255, std::max(params_.threshold, mean + params_.adaptive_offset));
}

float CandidateExtractor::ringMean(const cv::Mat& gray, float u, float v, float r) const {
  static const float kCos[kRingSamples] = {
      1.0F,  0.92388F,  0.70711F,  0.38268F,  0.0F, -0.38268F, -0.70711F, -0.92388F,
      -1.0F, -0.92388F, -0.70711F, -0.38268F, 0.0F, 0.38268F,  0.70711F,  0.92388F};
  int64_t sum = 0;
  int n = 0;
  for (int k = 0; k < kRingSamples; ++k) {
    const float c = kCos[k];
    const float s = kCos[(k + kRingSamples - 4) % kRingSamples];  // sin = cos shifted by 90 deg
    const int x = static_cast<int>(std::lround(u + r * c));
    const int y = static_cast<int>(std::lround(v + r * s));
    if (x >= 0 && y >= 0 && x < gray.cols && y < gray.rows) {
      sum += gray.ptr<uint8_t>(y)[x];
      ++n;
    }
  }
  return n > 0 ? static_cast<float>(sum) / static_cast<float>(n) : 0.0F;
}

bool CandidateExtractor::extract(const cv::Mat& gray, std::vector<Candidate>* out) {
  out->clear();
  rejected_.clear();
  if (gray.empty() || gray.type() != CV_8UC1) {
    return false;
  }
  const int t = chooseThreshold(gray);
  last_threshold_ = t;
  const int w = gray.cols;
  const int max_runs = params_.max_runs;
  runs_.clear();

  int prev_begin = 0;
  int prev_end = 0;
  for (int y = 0; y < gray.rows; ++y) {
    const uint8_t* p = gray.ptr<uint8_t>(y);
    const int cur_begin = static_cast<int>(runs_.size());
    bool in_run = false;
    int start = 0;
    bool overflow = false;
    auto close_run = [&](int last) {
      if (static_cast<int>(runs_.size()) >= max_runs) {
        overflow = true;
        return;
      }
      const int idx = static_cast<int>(runs_.size());
      runs_.push_back(Run{y, start, last, idx});
      in_run = false;
    };
    auto step = [&](int x) {
      if (p[x] >= t) {
        if (!in_run) {
          in_run = true;
          start = x;
        }
      } else if (in_run) {
        close_run(x - 1);
      }
    };
    int x = 0;
#if CV_SIMD
    // Skip whole vectors of dark pixels: most of a frame is below the threshold.
    const int lanes = cv::v_uint8::nlanes;
    const cv::v_uint8 vt = cv::vx_setall_u8(static_cast<uint8_t>(t));
    for (; x + lanes <= w; x += lanes) {
      const cv::v_uint8 a = cv::vx_load(p + x);
      if (!cv::v_check_any(a >= vt)) {
        if (in_run) {
          close_run(x - 1);
        }
        continue;
      }
      for (int i = x; i < x + lanes; ++i) {
        step(i);
      }
    }
#endif
    for (; x < w; ++x) {
      step(x);
    }
    if (in_run) {
      close_run(w - 1);
    }
    if (overflow) {
      runs_.clear();
      return false;
    }
    const int cur_end = static_cast<int>(runs_.size());
    // 8-connectivity: runs on consecutive rows touch when their column spans overlap or meet
    // diagonally.
    int i = prev_begin;
    int j = cur_begin;
    while (i < prev_end && j < cur_end) {
      const Run& a = runs_[i];
      const Run& b = runs_[j];
      if (a.x1 + 1 < b.x0) {
        ++i;
      } else if (b.x1 + 1 < a.x0) {
        ++j;
      } else {
        unite(i, j);
        if (a.x1 < b.x1) {
          ++i;
        } else {
          ++j;
        }
      }
    }
    prev_begin = cur_begin;
    prev_end = cur_end;
  }

  // Blob moments, accumulated at the root run (a root precedes its blob's other runs).
  const int n_runs = static_cast<int>(runs_.size());
  blobs_.resize(static_cast<std::size_t>(n_runs));
  for (int i = 0; i < n_runs; ++i) {
    const int r = findRoot(i);
    Run& run = runs_[i];
    run.parent = r;  // flatten for the second pass
    Blob& b = blobs_[r];
    if (r == i) {
      b = Blob{0, 0.0, 0.0, 0.0, 0.0F, false};
    }
    b.on_edge =
        b.on_edge || run.x0 == 0 || run.x1 == w - 1 || run.row == 0 || run.row == gray.rows - 1;
    const int len = run.x1 - run.x0 + 1;
    const uint8_t* p = gray.ptr<uint8_t>(run.row);
    int64_t s = 0;
    for (int x = run.x0; x <= run.x1; ++x) {
      s += p[x];
    }
    b.area += len;
    b.sum_x += 0.5 * (run.x0 + run.x1) * len;
    b.sum_y += static_cast<double>(run.row) * len;
    b.sum_i += static_cast<double>(s);
  }
  const double min_area = params_.min_area;
  const double max_area = params_.max_area;
  // Bounding circle about the centroid: the farthest pixel of a blob is a run end.
  for (int i = 0; i < n_runs; ++i) {
    const Run& run = runs_[i];
    Blob& b = blobs_[run.parent];
    if (b.area < min_area) {
      continue;
    }
    const float cu = static_cast<float>(b.sum_x / b.area);
    const float cv = static_cast<float>(b.sum_y / b.area);
    const float dy = static_cast<float>(run.row) - cv;
    const float dx0 = static_cast<float>(run.x0) - cu;
    const float dx1 = static_cast<float>(run.x1) - cu;
    const float d2 = dy * dy + std::max(dx0 * dx0, dx1 * dx1);
    b.max_d2 = std::max(b.max_d2, d2);
  }

  scratch_.clear();
  rejected_.clear();
  for (int i = 0; i < n_runs; ++i) {
    if (runs_[i].parent != i) {
      continue;
    }
    const Blob& b = blobs_[i];
    if (b.area < min_area) {
      continue;  // noise
    }
    Candidate c;
    c.u = static_cast<float>(b.sum_x / b.area);
    c.v = static_cast<float>(b.sum_y / b.area);
    c.radius = std::sqrt(b.max_d2) + 0.5F;  // pixel centres -> pixel edges
    c.area = static_cast<float>(b.area);
    c.roundness = std::min(1.0F, c.area / (kPi * c.radius * c.radius));
    c.edge_distance = std::min(std::min(c.u, static_cast<float>(w - 1) - c.u),
                               std::min(c.v, static_cast<float>(gray.rows - 1) - c.v)) -
                      c.radius;
    c.mean = static_cast<float>(b.sum_i / b.area);
    bool ok = b.area <= max_area && !(b.on_edge && params_.reject_edge_blobs) &&
              c.roundness >= params_.min_roundness;
    if (ok) {
      c.contrast = c.mean - ringMean(gray, c.u, c.v, c.radius + kRingGap);
      ok = c.contrast >= params_.min_contrast;
    }
    c.oversize = b.area > max_area && !(b.on_edge && params_.reject_edge_blobs) &&
                 c.roundness >= params_.min_roundness;
    const Angles a = camera_.pixelToAngles(c.u, c.v);
    c.theta_x = a.theta_x;
    c.theta_y = a.theta_y;
    if (ok) {
      scratch_.push_back(c);
    } else if (rejected_.size() < kMaxRejected) {
      rejected_.push_back(c);
    }
  }
  const auto max_c = static_cast<std::size_t>(params_.max_candidates);
  if (scratch_.size() > max_c) {
    std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(max_c),
                     scratch_.end(),
                     [](const Candidate& a, const Candidate& b) { return a.area > b.area; });
    scratch_.resize(max_c);
  }
  out->assign(scratch_.begin(), scratch_.end());
  return true;
}

}  // namespace endurance_dock
