#include "endurance_dock/bag_evaluation.h"

#include <cv_bridge/cv_bridge.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <fstream>
#include <ostream>
#include <set>
#include <vector>

#include "endurance_dock/ros/camera_info.h"

namespace endurance_dock {

namespace {

bool cameraFromInfo(const sensor_msgs::CameraInfo& info, CameraModel* cam) {
  const CameraIntrinsics k = intrinsicsFromCameraInfo(info);
  if (!CameraModel::validate(k).empty()) {
    return false;
  }
  *cam = CameraModel(k);
  return true;
}

}  // namespace

int evaluateBag(const BagEvaluationOptions& o, TableOne* table, std::ostream& err) {
  std::ifstream labels_file(o.labels);
  if (!labels_file) {
    err << "evaluate_tracker: cannot open labels file '" << o.labels << "'\n";
    return 1;
  }
  std::vector<LabelRow> labels;
  std::string error;
  if (!parseLabels(labels_file, &labels, &error)) {
    err << "evaluate_tracker: " << o.labels << ": " << error << "\n";
    return 1;
  }
  if (labels.empty()) {
    err << "evaluate_tracker: " << o.labels << " holds no label rows\n";
    return 1;
  }
  rosbag::Bag bag;
  try {
    bag.open(o.bag, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    err << "evaluate_tracker: cannot open bag '" << o.bag << "': " << e.what() << "\n";
    return 1;
  }
  std::set<std::string> topics;
  std::string image_type;
  {
    rosbag::View all(bag);
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      topics.insert(c->topic);
      if (c->topic == o.image_topic) {
        image_type = c->datatype;
      }
    }
  }
  if (topics.count(o.image_topic) == 0) {
    err << "evaluate_tracker: topic '" << o.image_topic << "' is not in " << o.bag
        << "; the bag holds:";
    for (const std::string& t : topics) {
      err << " " << t;
    }
    err << "\n";
    return 1;
  }
  if (image_type != "sensor_msgs/Image") {
    err << "evaluate_tracker: topic '" << o.image_topic << "' is " << image_type
        << ", expected sensor_msgs/Image\n";
    return 1;
  }
  std::string info_topic = o.camera_info_topic;
  if (info_topic.empty()) {
    const std::size_t slash = o.image_topic.rfind('/');
    info_topic = (slash == std::string::npos ? std::string() : o.image_topic.substr(0, slash + 1)) +
                 "camera_info";
  }
  const bool have_info_topic = topics.count(info_topic) > 0;
  if (!o.camera_info_topic.empty() && !have_info_topic) {
    err << "evaluate_tracker: camera info topic '" << o.camera_info_topic << "' is not in " << o.bag
        << "\n";
    return 1;
  }

  CandidateExtractor extractor(o.extractor);
  LightTracker tracker(o.tracker);
  bool have_camera = false;
  std::vector<Candidate> candidates;
  std::vector<FrameAnswer> answers;
  std::vector<std::string> queried = {o.image_topic};
  if (have_info_topic) {
    queried.push_back(info_topic);
  }
  rosbag::View view(bag, rosbag::TopicQuery(queried));
  int bad_images = 0;
  for (const rosbag::MessageInstance& m : view) {
    if (m.getTopic() == info_topic) {
      const auto info = m.instantiate<sensor_msgs::CameraInfo>();
      CameraModel cam;
      if (info && cameraFromInfo(*info, &cam)) {
        extractor.setCamera(cam);
        have_camera = true;
      }
      continue;
    }
    const auto img = m.instantiate<sensor_msgs::Image>();
    if (!img) {
      continue;
    }
    if (!have_camera) {
      // No calibration yet: a pinhole with a 65 deg horizontal field of view, centred.
      CameraIntrinsics k;
      k.width = static_cast<int>(img->width);
      k.height = static_cast<int>(img->height);
      k.fx = k.fy = 500.0 * img->width / 640.0;
      k.cx = 0.5 * img->width - 0.5;
      k.cy = 0.5 * img->height - 0.5;
      if (CameraModel::validate(k).empty()) {
        extractor.setCamera(CameraModel(k));
        err << "evaluate_tracker: no camera_info on '" << info_topic
            << "'; assuming fx = fy = " << k.fx << " px\n";
      }
      have_camera = true;
    }
    FrameAnswer a;
    a.stamp_ns =
        static_cast<int64_t>(img->header.stamp.sec) * 1000000000LL + img->header.stamp.nsec;
    try {
      const cv_bridge::CvImageConstPtr gray =
          cv_bridge::toCvShare(img, sensor_msgs::image_encodings::MONO8);
      extractor.extract(gray->image, &candidates);
    } catch (const cv_bridge::Exception& e) {
      ++bad_images;
      candidates.clear();
    }
    const Target t =
        tracker.update(candidates, 1e-9 * static_cast<double>(a.stamp_ns), &extractor.rejected());
    a.found = t.found;
    a.u = t.u;
    a.v = t.v;
    a.score = t.score;
    a.age = t.age;
    answers.push_back(a);
  }
  bag.close();
  if (bad_images > 0) {
    err << "evaluate_tracker: " << bad_images << " images could not be converted to mono8\n";
  }
  if (answers.empty()) {
    err << "evaluate_tracker: no images on '" << o.image_topic << "'\n";
    return 1;
  }
  int matched = 0;
  *table = evaluateTracker(answers, labels, o.gate_px, &matched);
  if (matched == 0) {
    err << "evaluate_tracker: none of the " << labels.size() << " label stamps in " << o.labels
        << " matches an image header stamp on '" << o.image_topic << "' (first image "
        << formatStamp(answers.front().stamp_ns) << ", first label "
        << formatStamp(labels.front().stamp_ns) << ")\n";
    return 1;
  }
  if (matched < static_cast<int>(labels.size())) {
    err << "evaluate_tracker: " << labels.size() - matched << " of " << labels.size()
        << " labels match no image and are ignored\n";
  }
  if (!o.per_frame.empty()) {
    std::ofstream out(o.per_frame);
    if (!out) {
      err << "evaluate_tracker: cannot write '" << o.per_frame << "'\n";
      return 1;
    }
    out << "stamp,u,v,score,age\n";
    out.setf(std::ios::fixed);
    out.precision(3);
    for (const FrameAnswer& a : answers) {
      out << formatStamp(a.stamp_ns);
      if (a.found) {
        out << "," << a.u << "," << a.v << "," << a.score << "," << a.age << "\n";
      } else {
        out << ",,,,\n";
      }
    }
  }
  return 0;
}

}  // namespace endurance_dock
