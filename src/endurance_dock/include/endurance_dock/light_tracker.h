#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "endurance_dock/camera_model.h"
#include "endurance_dock/candidate_extractor.h"

namespace endurance_dock {

/// The camera's motion at an image, from the vehicle's angular rates (imu/data) and velocity
/// (nav/odom), in the camera's optical frame (x right, y down, z along the view, i.e. up), and
/// the range to the lamp along the optical axis. With it the tracker predicts where each track's
/// image moves (the point-feature interaction matrix at that range) and gates tightly around the
/// prediction; without it (valid = false) it gates match_gate around the last position.
struct CameraMotion {
  bool valid = false;
  double vx = 0.0, vy = 0.0, vz = 0.0;  // [m/s] camera velocity, optical frame (vz > 0: rising)
  double wx = 0.0, wy = 0.0, wz = 0.0;  // [rad/s] camera angular rate, optical frame
  double range = 0.0;                   // [m] to the lamp along the optical axis (> 0)
  /// [m] to the ice underside along the axis (0: unknown or above it). Distractors on the ice
  /// move faster in the image than the lamp beyond it; a track's gate spans the predictions at
  /// both ranges, so neither a lamp nor a sun patch is lost to the prediction.
  double ice_range = 0.0;
};

struct TrackerParams {
  /// Time span of each track's seen/unseen history: the seed kept 24 frames at ~6 Hz. The span,
  /// not the frame count, is kept at other frame rates. [s, 0.5..60]
  double history_span = 4.0;
  /// Ring capacity per track; frames beyond span * rate are dropped oldest first, so at most
  /// history_capacity / history_span Hz keep the whole span. [frames, 8..4096]
  int history_capacity = 256;
  double match_gate = 0.17453292519943295;  // [rad] 10 deg: longer edges are culled (0..pi)
  /// Edges joining a track and a candidate whose (radius + 0.5 px) differ by more than this
  /// factor are culled: a lamp's specular glare is much smaller than the lit lamp. [1..100]
  double max_size_ratio = 2.0;
  /// Seen or unseen runs shorter than this are flicker of a marginal blob, not blinks, and are
  /// merged into their neighbours before counting. At the seed's 6 Hz every run lasts at least
  /// one frame (0.17 s), so the default changes nothing there. 0 = count every change. [s, 0..1]
  double min_run = 0.1;
  int score_threshold = 4;  // [transitions, 1..1000] a track at or above it is a blinking light
  /// An unmatched track whose circle was within this of the image edge may have left the view:
  /// it records nothing rather than "unseen" (a light counts only while in view). [px, 0..1000]
  double edge_margin = 12.0;
  int max_tracks = 64;  // [1..4096] the track pool; the longest-unseen track is recycled
  /// A track unobserved for longer than this is never reported: it is a light that has left the
  /// view or is hidden, not one between blinks. Longer than the dark phase of the slowest blink
  /// (0.625 s at 0.8 Hz and 50 % duty) plus one frame at 6 Hz (0.17 s). Within it, a track is
  /// also not reported once unobserved for longer than the longest interval between two of its
  /// observations so far (+ half a frame), nor while it was last seen within edge_margin of the
  /// image edge (it may have left the view), nor when it vanished while its lit phase was still
  /// due to last (its seen run shorter than its shortest complete one by more than 1.5 frames:
  /// hidden by the rim, not dark). [s, 0.05..10]
  double max_age = 1.0;
  /// With camera motion: the gate around each track's predicted direction is
  /// motion_gate + motion_gate_fraction x the predicted displacement since its last update.
  double motion_gate = 0.035;        // [rad, (0, pi]] 2 deg
  double motion_gate_fraction = 0.3; // [-, 0..5]

  std::string validate() const;
};

/// The tracker's answer for one image.
struct Target {
  bool found = false;
  uint32_t track_id = 0;
  float u = 0.0F;         // [px] last position where the track was seen
  float v = 0.0F;         // [px]
  float radius = 0.0F;    // [px] last bounding-circle radius
  double theta_x = 0.0;   // [rad]
  double theta_y = 0.0;   // [rad]
  int score = 0;          // seen/unseen transitions within the history span
  bool seen_now = false;  // the track matched a candidate in this image
  double age = 0.0;       // [s] image stamp minus the stamp of the track's last observation
};

/// The seed's blinking-light tracker. Every image: a complete bipartite graph between tracks and
/// candidates; edges longer than match_gate and edges joining very different sizes are culled;
/// the remaining edges are removed from the longest down unless removing one would orphan both
/// of its ends (leaving a matching); matched tracks record "seen", the others "unseen"; orphan
/// candidates start new tracks (their birth counts as an unseen -> seen transition). A track
/// that is not matched but lies inside the circle of a much larger candidate (beyond the size
/// gate) is hidden, not unseen, and records nothing: the glare on the lamp's glass is inside the
/// lit lamp's disc, and would otherwise blink in anti-phase with it; it moves with that
/// candidate while hidden. A track's
/// score is the number of seen/unseen transitions within history_span; the best track at or
/// above score_threshold (highest score, ties to the larger light, the current target kept while
/// within one transition of the best) is returned, unless it is stale (see max_age): a stale
/// track keeps its history but is not reported.
/// No allocation after construction. Not thread-safe.
class LightTracker {
 public:
  /// Throws std::invalid_argument when params.validate() fails.
  explicit LightTracker(const TrackerParams& params = TrackerParams());

  /// stamp: image time [s]. A stamp earlier than the previous one (a replay restarting) resets.
  /// rejected: the extractor's rejected blobs (optional): an unmatched track on one of similar
  /// or larger size is obscured, not unseen (a sun patch crossing the area or roundness gate
  /// as it grows does not blink).
  /// motion (optional): the camera's motion at this image (see CameraMotion).
  Target update(const std::vector<Candidate>& candidates, double stamp,
                const std::vector<Candidate>* rejected = nullptr,
                const CameraMotion* motion = nullptr);
  /// The pinhole (distortion ignored) used to turn predicted directions into pixels and to tell
  /// a prediction out of the image. Default: CameraIntrinsics().
  void setCamera(const CameraIntrinsics& k) { camera_ = k; }
  void reset();
  /// Changes the gates and threshold while running (the rest of the parameters size the
  /// buffers). Throws std::invalid_argument, leaving the parameters unchanged, when invalid.
  void setGates(double match_gate, double max_size_ratio, int score_threshold);

  const TrackerParams& params() const { return params_; }
  int numTracks() const;

  /// Read-only view of a track for tests and the debug image.
  struct TrackView {
    uint32_t id;
    float u, v, radius;
    int score;
    bool seen_now;
  };
  void tracks(std::vector<TrackView>* out) const;

 private:
  struct Track {
    bool active = false;
    uint32_t id = 0;
    float u = 0.0F, v = 0.0F, radius = 0.0F;
    float edge_distance = 1e9F;  // [px] when last seen
    double theta_x = 0.0, theta_y = 0.0;
    double last_seen = 0.0;  // [s]
    double max_gap = 0.0;    // [s] longest interval between two observations so far
    float gate = 0.0F;       // [rad] match gate this image (motion prediction)
    double alt_x = 0.0, alt_y = 0.0;  // [rad] predicted direction at the ice range
    double last_covered = -1e9;       // [s] last image it rode along a larger or rejected blob
    double run_start = 0.0;           // [s] first observation of the current (or last) seen run
    double min_lit = 0.0;             // [s] shortest complete seen run so far (0: none yet)
    int seen_runs = 0;                // seen runs begun (the first one may be cut short)
    int seen_frames = 0;              // images it was matched in, birth included
    bool seen_now = false;
    // Ring buffer of (stamp, state): 0 unseen, 1 seen, 2 the virtual unseen entry before birth.
    int head = 0;  // index of the oldest entry
    int count = 0;
    int transitions = 0;  // score, recomputed every image
    int seen_in_window = 0;
  };
  struct Edge {
    float length;  // [rad]
    int16_t track;
    int16_t cand;
  };

  void push(int ti, double stamp, uint8_t state);
  int score(int ti) const;
  /// Index of a much larger candidate whose circle holds the track, or -1.
  int covered(int ti, const std::vector<Candidate>& candidates, int nc) const;
  int obscured(int ti, const std::vector<Candidate>& rejected) const;
  /// The track may be reported now: observed recently enough and not possibly out of view.
  bool fresh(const Track& t, double stamp) const;
  void expire(int ti, double now);
  int allocateTrack(double stamp);

  TrackerParams params_;
  std::vector<Track> tracks_;
  std::vector<double> hist_stamp_;  // [max_tracks * capacity]
  std::vector<uint8_t> hist_seen_;
  std::vector<Candidate> pool_;  // the candidates, then oversize rejected blobs
  std::vector<Edge> edges_;
  std::vector<int> track_degree_;
  std::vector<int> cand_degree_;
  std::vector<int> cand_match_;
  std::vector<int> track_match_;
  void predict(const CameraMotion& m, double dt);
  CameraIntrinsics camera_;
  uint32_t next_id_ = 1;
  uint32_t current_target_ = 0;
  bool have_stamp_ = false;
  double last_stamp_ = 0.0;
  double frame_period_ = 0.0;  // [s] smoothed image interval
};

}  // namespace endurance_dock
