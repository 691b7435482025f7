// evaluate_tracker --bag FILE --image-topic T --labels CSV [--per-frame OUT.csv]
//                  [--camera-info-topic T] [--gate-px PX]
// Prints the seed's Table I for one ascent as text, then as one line of JSON.

#include <iostream>
#include <string>

#include "endurance_dock/bag_evaluation.h"

namespace {
void usage() {
  std::cerr << "usage: evaluate_tracker --bag FILE --image-topic T --labels CSV "
               "[--per-frame OUT.csv] [--camera-info-topic T] [--gate-px PX]\n";
}
}  // namespace

int main(int argc, char** argv) {
  endurance_dock::BagEvaluationOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      usage();
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "evaluate_tracker: missing value after " << a << "\n";
      usage();
      return 2;
    }
    const std::string v = argv[++i];
    if (a == "--bag") {
      o.bag = v;
    } else if (a == "--image-topic") {
      o.image_topic = v;
    } else if (a == "--labels") {
      o.labels = v;
    } else if (a == "--per-frame") {
      o.per_frame = v;
    } else if (a == "--camera-info-topic") {
      o.camera_info_topic = v;
    } else if (a == "--gate-px") {
      try {
        o.gate_px = std::stod(v);
      } catch (const std::exception&) {
        o.gate_px = -1.0;
      }
      if (!(o.gate_px > 0.0) || !(o.gate_px <= 1000.0)) {
        std::cerr << "evaluate_tracker: --gate-px must be in (0, 1000] px\n";
        return 2;
      }
    } else {
      std::cerr << "evaluate_tracker: unknown option " << a << "\n";
      usage();
      return 2;
    }
  }
  if (o.bag.empty() || o.image_topic.empty() || o.labels.empty()) {
    std::cerr << "evaluate_tracker: --bag, --image-topic and --labels are required\n";
    usage();
    return 2;
  }
  endurance_dock::TableOne t;
  const int rc = endurance_dock::evaluateBag(o, &t, std::cerr);
  if (rc != 0) {
    return rc;
  }
  std::cout << endurance_dock::tableText(t) << endurance_dock::tableJson(t) << "\n";
  return 0;
}
