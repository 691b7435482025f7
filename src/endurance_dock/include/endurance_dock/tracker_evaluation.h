#pragma once

// Tracker evaluation against hand labels: the seed's Table I for one ascent. ROS-free.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace endurance_dock {

/// One row of a labels CSV `stamp,u,v[,lit]`: u, v where the lamp is in the image (lit or dark:
/// the dark lamp's housing is where the lit one was); u and v empty where no lamp is in the
/// image (out of the view, or hidden by the rim of the hole). lit: 1 (the default when the
/// column is absent) or 0 for a lamp in the image in its dark phase.
struct LabelRow {
  int64_t stamp_ns = 0;     // [ns] image header stamp
  bool has_target = false;  // the lamp is in the image
  bool lit = true;          // and lit (meaningful with has_target)
  double u = 0.0;           // [px]
  double v = 0.0;           // [px]
};

/// The tracker's answer for one image.
struct FrameAnswer {
  int64_t stamp_ns = 0;  // [ns]
  bool found = false;
  double u = 0.0;  // [px]
  double v = 0.0;  // [px]
  int score = 0;
  double age = 0.0;  // [s] of the answer's last observation
};

struct TableOne {
  int total_frames = 0;
  int labelled_frames = 0;  // frames with the lamp in the image (lit or dark)
  int lit_frames = 0;       // of those, lit: where the distance of an answer is judged
  /// Acquisition: in-view images from the first lit in-view image to the first answer given in
  /// view; each time the lamp comes back into view after being out of it, the tracker has to
  /// lock again. The worst (longest) of them, and their number.
  int acquisition_frames = -1;
  double acquisition_time = -1.0;  // [s] the same as time in view (-1 when never acquired)
  int acquisitions = 0;
  /// [s] time in view without a lock at the end of the ascent when longer than every acquisition
  /// (0 otherwise): the lamp was seen lit and the tracker never answered.
  double pending_time = 0.0;
  int drops = 0;                   // runs of lit in-view frames after acquisition with no answer
  double drop_time = 0.0;          // [s]
  /// Runs of answered frames that are wrong: beyond the gate from the lamp, or given while no
  /// lamp is in the image (the paper's Table I: an answer that is not the light).
  int misclassifications = 0;
  int misclassified_frames = 0;
  double misclassified_time = 0.0;  // [s]
  int stale_answer_frames = 0;      // answers given while no lamp is in the image
  double mean_px_all = -1.0;        // [px] over lit in-view frames with an answer
  double mean_px_correct = -1.0;    // [px] same, without misclassified frames
};

/// "secs.nnnnnnnnn" (fewer decimals allowed) -> ns. False on anything else.
bool parseStamp(const std::string& text, int64_t* ns);
std::string formatStamp(int64_t ns);

/// Reads a labels CSV (header `stamp,u,v` or `stamp,u,v,lit`). On failure returns false and says
/// which line.
bool parseLabels(std::istream& in, std::vector<LabelRow>* rows, std::string* error);

/// answers and labels are matched on exact stamps; frames without a label row are not judged.
/// gate_px: an answer farther than this from the lamp is a misclassification; so is an answer
/// on a frame whose row says no lamp is in the image.
/// matched: labels that matched an image.
TableOne evaluateTracker(const std::vector<FrameAnswer>& answers,
                         const std::vector<LabelRow>& labels, double gate_px, int* matched);

std::string tableText(const TableOne& t);
std::string tableJson(const TableOne& t);

}  // namespace endurance_dock
