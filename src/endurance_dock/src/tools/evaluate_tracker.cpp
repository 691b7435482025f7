// evaluate_tracker --bag FILE --image-topic T --labels CSV [--per-frame OUT.csv]
//                  [--camera-info-topic T] [--gate-px PX]
// Prints the seed's Table I for one ascent as text, then as one line of JSON.

#include <boost/program_options.hpp>

#include <iostream>
#include <string>
#include "endurance_common/command_line.h"

#include "endurance_dock/bag_evaluation.h"

namespace po = boost::program_options;

int main(int argc, char** argv) {
  endurance_dock::BagEvaluationOptions o;
  po::options_description options(
      "usage: evaluate_tracker --bag FILE --image-topic T --labels CSV [options]");
  options.add_options()                                                                //
      ("help,h", "this help")                                                          //
      ("bag", po::value(&o.bag)->value_name("FILE"), "the bag of the ascent")          //
      ("image-topic", po::value(&o.image_topic)->value_name("T"), "its image topic")   //
      ("labels", po::value(&o.labels)->value_name("CSV"), "labels `stamp,u,v[,lit]`")   //
      ("per-frame", po::value(&o.per_frame)->value_name("OUT.csv"), "per-frame rows")  //
      ("camera-info-topic", po::value(&o.camera_info_topic)->value_name("T"),
       "camera_info topic (default: next to the image topic)")  //
      ("gate-px", po::value(&o.gate_px)->value_name("PX"),
       "misclassification distance [px], (0, 1000]");
  po::variables_map vm;
  const std::string error = endurance_common::parseCommandLine(argc, argv, options, &vm);
  if (!error.empty()) {
    std::cerr << "evaluate_tracker: " << error << "\n" << options;
    return 2;
  }
  if (vm.count("help")) {
    std::cerr << options;
    return 0;
  }
  if (!(o.gate_px > 0.0) || !(o.gate_px <= 1000.0)) {
    std::cerr << "evaluate_tracker: --gate-px must be in (0, 1000] px\n";
    return 2;
  }
  if (o.bag.empty() || o.image_topic.empty() || o.labels.empty()) {
    std::cerr << "evaluate_tracker: --bag, --image-topic and --labels are required\n" << options;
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
