#pragma once

// Tracker evaluation against hand labels: the seed's Table I for one ascent. ROS-free.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace endurance_dock {

/// One row of a labels CSV `stamp,u,v`; u and v empty where the target is not in the image.
struct LabelRow {
  int64_t stamp_ns = 0;  // [ns] image header stamp
  bool has_target = false;
  double u = 0.0;  // [px]
  double v = 0.0;  // [px]
};

/// The tracker's answer for one image.
struct FrameAnswer {
  int64_t stamp_ns = 0;  // [ns]
  bool found = false;
  double u = 0.0;  // [px]
  double v = 0.0;  // [px]
  int score = 0;
};

struct TableOne {
  int total_frames = 0;
  int labelled_frames = 0;
  int acquisition_frames = -1;     // images from the first label to the first target
  double acquisition_time = -1.0;  // [s] same, in time (-1 when never acquired)
  int drops = 0;                   // runs of labelled frames after acquisition with no target
  double drop_time = 0.0;          // [s]
  int misclassifications = 0;      // runs of labelled frames whose target is beyond the gate
  int misclassified_frames = 0;
  double misclassified_time = 0.0;  // [s]
  double mean_px_all = -1.0;        // [px] over labelled frames with a target
  double mean_px_correct = -1.0;    // [px] same, without misclassified frames
};

/// "secs.nnnnnnnnn" (fewer decimals allowed) -> ns. False on anything else.
bool parseStamp(const std::string& text, int64_t* ns);
std::string formatStamp(int64_t ns);

/// Reads a labels CSV (header `stamp,u,v`). On failure returns false and says which line.
bool parseLabels(std::istream& in, std::vector<LabelRow>* rows, std::string* error);

/// answers and labels are matched on exact stamps; frames without a label row count as
/// unlabelled. gate_px: a target farther than this from the label is a misclassification.
/// matched: labels that matched an image.
TableOne evaluateTracker(const std::vector<FrameAnswer>& answers,
                         const std::vector<LabelRow>& labels, double gate_px, int* matched);

std::string tableText(const TableOne& t);
std::string tableJson(const TableOne& t);

}  // namespace endurance_dock
