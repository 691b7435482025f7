#include "endurance_dock/light_tracker.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace endurance_dock {

namespace {
constexpr int kMaxCandidates = 256;     // candidates beyond it in one image are ignored
constexpr double kBirthOffset = 1e-6;   // [s] the virtual "unseen" entry before a track's birth
constexpr double kStampEpsilon = 1e-6;  // [s] an entry exactly history_span old has left
}  // namespace

std::string TrackerParams::validate() const {
  std::ostringstream os;
  if (!(history_span >= 0.5) || !(history_span <= 60.0)) {
    os << "history_span = " << history_span << " s is outside [0.5, 60]";
  } else if (history_capacity < 8 || history_capacity > 4096) {
    os << "history_capacity = " << history_capacity << " is outside [8, 4096]";
  } else if (!(match_gate > 0.0) || !(match_gate <= M_PI)) {
    os << "match_gate = " << match_gate << " rad is outside (0, pi]";
  } else if (!(max_size_ratio >= 1.0) || !(max_size_ratio <= 100.0)) {
    os << "max_size_ratio = " << max_size_ratio << " is outside [1, 100]";
  } else if (!(min_run >= 0.0) || !(min_run <= 1.0)) {
    os << "min_run = " << min_run << " s is outside [0, 1]";
  } else if (score_threshold < 1 || score_threshold > 1000) {
    os << "score_threshold = " << score_threshold << " is outside [1, 1000]";
  } else if (!(edge_margin >= 0.0) || !(edge_margin <= 1000.0)) {
    os << "edge_margin = " << edge_margin << " px is outside [0, 1000]";
  } else if (max_tracks < 1 || max_tracks > 1024) {
    os << "max_tracks = " << max_tracks << " is outside [1, 1024]";
  } else if (!(max_age >= 0.05) || !(max_age <= 10.0)) {
    os << "max_age = " << max_age << " s is outside [0.05, 10]";
  } else if (!(motion_gate > 0.0) || !(motion_gate <= M_PI)) {
    os << "motion_gate = " << motion_gate << " rad is outside (0, pi]";
  } else if (!(motion_gate_fraction >= 0.0) || !(motion_gate_fraction <= 5.0)) {
    os << "motion_gate_fraction = " << motion_gate_fraction << " is outside [0, 5]";
  }
  return os.str();
}

LightTracker::LightTracker(const TrackerParams& params) : params_(params) {
  const std::string error = params.validate();
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
  const auto nt = static_cast<std::size_t>(params_.max_tracks);
  const auto cap = static_cast<std::size_t>(params_.history_capacity);
  tracks_.assign(nt, Track());
  hist_stamp_.assign(nt * cap, 0.0);
  hist_seen_.assign(nt * cap, 0);
  edges_.reserve(nt * kMaxCandidates);
  pool_.reserve(kMaxCandidates);
  track_degree_.assign(nt, 0);
  track_match_.assign(nt, -1);
  cand_degree_.assign(kMaxCandidates, 0);
  cand_match_.assign(kMaxCandidates, -1);
}

void LightTracker::reset() {
  for (Track& t : tracks_) {
    t = Track();
  }
  have_stamp_ = false;
  frame_period_ = 0.0;
  current_target_ = 0;
}

void LightTracker::setGates(double match_gate, double max_size_ratio, int score_threshold) {
  TrackerParams p = params_;
  p.match_gate = match_gate;
  p.max_size_ratio = max_size_ratio;
  p.score_threshold = score_threshold;
  const std::string error = p.validate();
  if (!error.empty()) {
    throw std::invalid_argument(error);
  }
  params_ = p;
}

int LightTracker::numTracks() const {
  return static_cast<int>(
      std::count_if(tracks_.begin(), tracks_.end(), [](const Track& t) { return t.active; }));
}

void LightTracker::tracks(std::vector<TrackView>* out) const {
  out->clear();
  for (const Track& t : tracks_) {
    if (t.active) {
      out->push_back(TrackView{t.id, t.u, t.v, t.radius, t.transitions, t.seen_now});
    }
  }
}

void LightTracker::push(int ti, double stamp, uint8_t state) {
  Track& t = tracks_[ti];
  const int cap = params_.history_capacity;
  double* st = &hist_stamp_[static_cast<std::size_t>(ti) * cap];
  uint8_t* se = &hist_seen_[static_cast<std::size_t>(ti) * cap];
  if (t.count == cap) {
    t.seen_in_window -= se[t.head] == 1 ? 1 : 0;
    t.head = (t.head + 1) % cap;
    --t.count;
  }
  const int pos = (t.head + t.count) % cap;
  st[pos] = stamp;
  se[pos] = state;
  t.seen_in_window += state == 1 ? 1 : 0;
  ++t.count;
}

void LightTracker::expire(int ti, double now) {
  Track& t = tracks_[ti];
  const int cap = params_.history_capacity;
  const double* st = &hist_stamp_[static_cast<std::size_t>(ti) * cap];
  const uint8_t* se = &hist_seen_[static_cast<std::size_t>(ti) * cap];
  const double oldest_kept = now - params_.history_span + kStampEpsilon;
  while (t.count > 0 && st[t.head] < oldest_kept) {
    t.seen_in_window -= se[t.head] == 1 ? 1 : 0;
    t.head = (t.head + 1) % cap;
    --t.count;
  }
  if (t.seen_in_window <= 0) {
    t.active = false;
  }
  // A track seen in one image only (a glint) is forgotten once it is stale: a second glint
  // landing on it later would otherwise make it "blink".
  if (t.seen_frames <= 1 && now - std::max(t.last_seen, t.last_covered) > params_.max_age) {
    t.active = false;
  }
}

int LightTracker::covered(int ti, const std::vector<Candidate>& candidates, int nc) const {
  const Track& t = tracks_[ti];
  const float ratio = static_cast<float>(params_.max_size_ratio);
  for (int ci = 0; ci < nc; ++ci) {
    const Candidate& c = candidates[ci];
    if (c.radius + 0.5F > ratio * (t.radius + 0.5F)) {
      const float du = c.u - t.u;
      const float dv = c.v - t.v;
      if (du * du + dv * dv <= c.radius * c.radius) {
        return ci;
      }
    }
  }
  return -1;
}

int LightTracker::obscured(int ti, const std::vector<Candidate>& rejected) const {
  const Track& t = tracks_[ti];
  const float ratio = static_cast<float>(params_.max_size_ratio);
  for (std::size_t k = 0; k < rejected.size(); ++k) {
    const Candidate& c = rejected[k];
    if ((c.radius + 0.5F) * ratio < t.radius + 0.5F) {
      continue;  // much smaller: a glare on a dark lamp does not hide the lamp
    }
    const float du = c.u - t.u;
    const float dv = c.v - t.v;
    const float reach = std::max(c.radius, t.radius) + 1.0F;
    if (du * du + dv * dv <= reach * reach) {
      return static_cast<int>(k);
    }
  }
  return -1;
}

bool LightTracker::fresh(const Track& t, double stamp) const {
  if (t.seen_now) {
    return true;
  }
  if (t.last_covered >= stamp - kStampEpsilon) {
    // Riding along a larger or rejected blob in this image (the lamp blooming up close, or
    // inside a glint): observed, though not as a candidate.
    return t.edge_distance >= params_.edge_margin;
  }
  const double age = stamp - std::max(t.last_seen, t.last_covered);
  if (age > params_.max_age + kStampEpsilon) {
    return false;
  }
  if (t.max_gap > 0.0 && age > t.max_gap + 0.5 * frame_period_ + kStampEpsilon) {
    return false;  // unobserved longer than any blink gap of this light so far
  }
  const double lit = t.last_seen - t.run_start + frame_period_;
  if (t.min_lit > 0.0 && lit < t.min_lit - 1.5 * frame_period_ - kStampEpsilon) {
    return false;  // gone before its lit phase was over: hidden, not dark
  }
  return t.edge_distance >= params_.edge_margin;  // near the edge: it may have left the view
}

int LightTracker::score(int ti) const {
  const Track& t = tracks_[ti];
  const int cap = params_.history_capacity;
  const double* st = &hist_stamp_[static_cast<std::size_t>(ti) * cap];
  const uint8_t* se = &hist_seen_[static_cast<std::size_t>(ti) * cap];
  int transitions = 0;
  int prev_state = -1;  // state of the last run long enough to count
  bool after_birth = false;
  int k = 0;
  while (k < t.count) {
    // One run: consecutive entries of the same seen/unseen state.
    const int first = (t.head + k) % cap;
    const bool seen = se[first] == 1;
    const bool virtual_birth = se[first] == 2;
    int last = first;
    ++k;
    while (k < t.count && (se[(t.head + k) % cap] == 1) == seen) {
      last = (t.head + k) % cap;
      ++k;
    }
    const double duration = st[last] - st[first] + frame_period_;
    // The first seen run of a new track counts whatever its length: a light that comes into
    // view near the end of its lit phase would otherwise lose a whole blink period.
    const bool first_seen = after_birth;
    after_birth = virtual_birth;
    if (!virtual_birth && !first_seen && duration < params_.min_run - kStampEpsilon) {
      continue;  // flicker: merged into its neighbours
    }
    const int state = seen ? 1 : 0;
    if (prev_state >= 0 && state != prev_state) {
      ++transitions;
    }
    prev_state = state;
  }
  return transitions;
}

int LightTracker::allocateTrack(double stamp) {
  int slot = -1;
  double oldest = stamp;
  for (int i = 0; i < params_.max_tracks; ++i) {
    if (!tracks_[i].active) {
      slot = i;
      break;
    }
    if (tracks_[i].last_seen <= oldest) {
      oldest = tracks_[i].last_seen;
      slot = i;
    }
  }
  if (slot >= 0) {
    tracks_[slot] = Track();
    tracks_[slot].active = true;
    tracks_[slot].id = next_id_++;
    if (next_id_ == 0) {
      next_id_ = 1;
    }
  }
  return slot;
}

namespace {
// One image interval of the point-feature flow at range z (sub-stepped: at 6 Hz up close the
// flow is far from linear over a frame). x, y: normalised image coordinates.
void flow(const CameraMotion& m, double z, double dt, double* x, double* y) {
  constexpr int kSteps = 4;
  const double h = dt / kSteps;
  for (int k = 0; k < kSteps; ++k) {
    const double iz = 1.0 / std::max(0.05, z);
    const double a = *x, b = *y;
    const double dx = (-m.vx + a * m.vz) * iz + a * b * m.wx - (1.0 + a * a) * m.wy + b * m.wz;
    const double dy = (-m.vy + b * m.vz) * iz + (1.0 + b * b) * m.wx - a * b * m.wy - a * m.wz;
    *x += h * dx;
    *y += h * dy;
    z -= h * m.vz;
  }
}
}  // namespace

void LightTracker::predict(const CameraMotion& m, double dt) {
  for (Track& t : tracks_) {
    if (!t.active) {
      continue;
    }
    const double x0 = std::tan(t.theta_x), y0 = std::tan(t.theta_y);
    double x = x0, y = y0;
    flow(m, m.range, dt, &x, &y);
    double xi = x, yi = y;
    if (m.ice_range > 0.0 && m.ice_range < m.range) {
      xi = x0;
      yi = y0;
      flow(m, m.ice_range, dt, &xi, &yi);
    }
    t.theta_x = std::atan(x);
    t.theta_y = std::atan(y);
    t.alt_x = std::atan(xi);
    t.alt_y = std::atan(yi);
    t.u = static_cast<float>(camera_.fx * x + camera_.cx);
    t.v = static_cast<float>(camera_.fy * y + camera_.cy);
    const double moved = std::max(std::hypot(t.theta_x - std::atan(x0), t.theta_y - std::atan(y0)),
                                  std::hypot(t.alt_x - std::atan(x0), t.alt_y - std::atan(y0)));
    t.gate = static_cast<float>(params_.motion_gate + params_.motion_gate_fraction * moved);
    // The edge distance of the prediction: a track predicted out of the image has left it.
    t.edge_distance = std::min(std::min(t.u, static_cast<float>(camera_.width - 1) - t.u),
                               std::min(t.v, static_cast<float>(camera_.height - 1) - t.v)) -
                      t.radius;
  }
}

Target LightTracker::update(const std::vector<Candidate>& candidates, double stamp,
                            const std::vector<Candidate>* rejected, const CameraMotion* motion) {
  if (!std::isfinite(stamp) || (have_stamp_ && stamp < last_stamp_)) {
    reset();
    if (!std::isfinite(stamp)) {
      return Target();
    }
  }
  if (have_stamp_ && stamp > last_stamp_) {
    const double dt = stamp - last_stamp_;
    frame_period_ = frame_period_ > 0.0 ? 0.9 * frame_period_ + 0.1 * dt : dt;
  }
  const bool moving = motion != nullptr && motion->valid && std::isfinite(motion->range) &&
                      motion->range > 0.0 && std::isfinite(motion->vx + motion->vy + motion->vz +
                                                           motion->wx + motion->wy + motion->wz);
  if (moving && have_stamp_ && stamp > last_stamp_) {
    predict(*motion, stamp - last_stamp_);
  }
  have_stamp_ = true;
  last_stamp_ = stamp;
  // Candidates, then the oversize rejected blobs: those may continue a track (the lamp growing
  // beyond max_area up close stays seen), never start one.
  pool_.assign(candidates.begin(),
               candidates.begin() + std::min(static_cast<int>(candidates.size()), kMaxCandidates));
  const int n_real = static_cast<int>(pool_.size());
  if (rejected != nullptr) {
    for (const Candidate& c : *rejected) {
      if (c.oversize && static_cast<int>(pool_.size()) < kMaxCandidates) {
        pool_.push_back(c);
      }
    }
  }
  const int nc = static_cast<int>(pool_.size());
  const int nt = params_.max_tracks;

  // Complete bipartite graph, culled on angular distance and size disparity.
  edges_.clear();
  std::fill(track_degree_.begin(), track_degree_.end(), 0);
  std::fill(track_match_.begin(), track_match_.end(), -1);
  std::fill(cand_degree_.begin(), cand_degree_.begin() + nc, 0);
  std::fill(cand_match_.begin(), cand_match_.begin() + nc, -1);
  const double gate2 = params_.match_gate * params_.match_gate;
  const float ratio = static_cast<float>(params_.max_size_ratio);
  for (int ti = 0; ti < nt; ++ti) {
    const Track& t = tracks_[ti];
    if (!t.active) {
      continue;
    }
    for (int ci = 0; ci < nc; ++ci) {
      const Candidate& c = pool_[ci];
      double dx = c.theta_x - t.theta_x;
      double dy = c.theta_y - t.theta_y;
      if (moving) {
        // Distance to the segment between the predictions at the lamp's and the ice's range.
        const double sx = t.alt_x - t.theta_x, sy = t.alt_y - t.theta_y;
        const double len2 = sx * sx + sy * sy;
        if (len2 > 1e-12) {
          const double k = std::clamp((dx * sx + dy * sy) / len2, 0.0, 1.0);
          dx -= k * sx;
          dy -= k * sy;
        }
      }
      const double d2 = dx * dx + dy * dy;
      const double g2 = moving ? static_cast<double>(t.gate) * t.gate : gate2;
      if (d2 > g2) {
        continue;
      }
      const float ra = t.radius + 0.5F;
      const float rb = c.radius + 0.5F;
      if (std::max(ra, rb) > ratio * std::min(ra, rb)) {
        continue;
      }
      edges_.push_back(Edge{static_cast<float>(std::sqrt(d2)), static_cast<int16_t>(ti),
                            static_cast<int16_t>(ci)});
      ++track_degree_[ti];
      ++cand_degree_[ci];
    }
  }
  // Longest first: an edge goes unless it is the last link of both of its ends.
  std::sort(edges_.begin(), edges_.end(),
            [](const Edge& a, const Edge& b) { return a.length > b.length; });
  for (const Edge& e : edges_) {
    if (track_degree_[e.track] == 1 && cand_degree_[e.cand] == 1) {
      track_match_[e.track] = e.cand;
      cand_match_[e.cand] = e.track;
    } else {
      --track_degree_[e.track];
      --cand_degree_[e.cand];
    }
  }

  // Histories.
  for (int ti = 0; ti < nt; ++ti) {
    Track& t = tracks_[ti];
    if (!t.active) {
      continue;
    }
    const int ci = track_match_[ti];
    t.seen_now = ci >= 0;
    if (t.seen_now) {
      const Candidate& c = pool_[ci];
      t.u = c.u;
      t.v = c.v;
      t.radius = c.radius;
      t.edge_distance = c.edge_distance;
      t.theta_x = c.theta_x;
      t.theta_y = c.theta_y;
      ++t.seen_frames;
      const double gap = stamp - t.last_seen;
      t.max_gap = std::max(t.max_gap, gap);
      if (gap > 1.5 * frame_period_ + kStampEpsilon) {
        // A new seen run after a dark one: the previous run is complete (the first one after
        // birth may have begun mid-phase, so it does not count).
        const double lit = t.last_seen - t.run_start + frame_period_;
        if (t.seen_runs >= 2 && (t.min_lit <= 0.0 || lit < t.min_lit)) {
          t.min_lit = lit;
        }
        t.run_start = stamp;
        ++t.seen_runs;
      }
      t.last_seen = stamp;
    }
    const int cover = t.seen_now ? -1 : covered(ti, pool_, nc);
    const int obscure =
        t.seen_now || cover >= 0 || rejected == nullptr ? -1 : obscured(ti, *rejected);
    if (cover >= 0 || obscure >= 0) {
      // Hidden inside a larger light, or on a blob that failed a gate: ride along with it and
      // record nothing.
      const Candidate& c = cover >= 0 ? pool_[cover] : (*rejected)[obscure];
      t.last_covered = stamp;  // something bright is there: an observation for its age
      t.u = c.u;
      t.v = c.v;
      t.theta_x = c.theta_x;
      t.theta_y = c.theta_y;
    } else if (t.seen_now || t.edge_distance >= params_.edge_margin) {
      push(ti, stamp, t.seen_now ? 1 : 0);
    }
    expire(ti, stamp);
    if (t.active) {
      t.transitions = score(ti);
    }
  }
  // Orphan candidates start tracks; the birth is an unseen -> seen transition.
  for (int ci = 0; ci < n_real; ++ci) {
    if (cand_match_[ci] >= 0) {
      continue;
    }
    const int ti = allocateTrack(stamp);
    if (ti < 0) {
      break;
    }
    Track& t = tracks_[ti];
    const Candidate& c = pool_[ci];
    t.u = c.u;
    t.v = c.v;
    t.radius = c.radius;
    t.edge_distance = c.edge_distance;
    t.theta_x = c.theta_x;
    t.theta_y = c.theta_y;
    t.last_seen = stamp;
    t.run_start = stamp;
    t.seen_runs = 1;
    t.seen_frames = 1;
    t.seen_now = true;
    push(ti, stamp - kBirthOffset, 2);
    push(ti, stamp, 1);
    t.transitions = score(ti);
  }

  // Best track: the highest score, ties to the larger light; the current target is kept while
  // within one transition of the best, so that two equal blinkers do not alternate.
  const Track* best = nullptr;
  const Track* current = nullptr;
  for (const Track& t : tracks_) {
    if (!t.active || t.transitions < params_.score_threshold || !fresh(t, stamp)) {
      continue;
    }
    if (best == nullptr || t.transitions > best->transitions ||
        (t.transitions == best->transitions && t.radius > best->radius)) {
      best = &t;
    }
    if (t.id == current_target_) {
      current = &t;
    }
  }
  Target target;
  if (best == nullptr) {
    current_target_ = 0;
    return target;
  }
  if (current != nullptr && current->transitions + 1 >= best->transitions) {
    best = current;
  }
  current_target_ = best->id;
  target.found = true;
  target.track_id = best->id;
  target.u = best->u;
  target.v = best->v;
  target.radius = best->radius;
  target.theta_x = best->theta_x;
  target.theta_y = best->theta_y;
  target.score = best->transitions;
  target.seen_now = best->seen_now;
  target.age = stamp - std::max(best->last_seen, best->last_covered);
  return target;
}

}  // namespace endurance_dock
