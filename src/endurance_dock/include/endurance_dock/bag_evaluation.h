#pragma once

// evaluate_tracker's work, callable from tests: replays the images of a bag through the
// detector and tracker and compares them with hand labels (Table I). The interface is plain C++;
// the implementation (library endurance_dock_bag_evaluation) reads the bag with rosbag.

#include <iosfwd>
#include <string>

#include "endurance_dock/candidate_extractor.h"
#include "endurance_dock/light_tracker.h"
#include "endurance_dock/tracker_evaluation.h"

namespace endurance_dock {

struct BagEvaluationOptions {
  std::string bag;
  std::string image_topic;
  std::string camera_info_topic;  // empty: <image topic namespace>/camera_info when in the bag
  std::string labels;
  std::string per_frame;  // empty: no per-frame CSV
  double gate_px = 10.0;  // [px] misclassification distance
  ExtractorParams extractor;
  TrackerParams tracker;
};

/// Returns 0 and fills table on success; otherwise prints a clear message on err and returns
/// 1 (bad input: missing file or topic, unreadable labels, labels matching no image).
int evaluateBag(const BagEvaluationOptions& options, TableOne* table, std::ostream& err);

}  // namespace endurance_dock
