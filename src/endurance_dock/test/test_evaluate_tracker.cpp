#include <gtest/gtest.h>

#include <cv_bridge/cv_bridge.h>
#include <rosbag/bag.h>
#include <sensor_msgs/image_encodings.h>
#include <std_msgs/String.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "endurance_dock/bag_evaluation.h"
#include "synthetic_scene.h"

using endurance_dock::BagEvaluationOptions;
using endurance_dock::evaluateBag;
using endurance_dock::TableOne;

namespace {

// A recorded ascent: 8 s at 6 Hz of the synthetic scene (blinking lamp, steady distractors,
// glare), written to a bag with labels: the lamp's position in every frame (it stays in view),
// lit or dark.
struct Recording {
  std::string bag = "/tmp/endurance_dock_test_ascent_" + std::to_string(::getpid()) + ".bag";
  std::string labels = bag + ".labels.csv";
  std::string per_frame = bag + ".per_frame.csv";
  int frames = 0;
  int labelled = 0;

  Recording() {
    endurance_dock::synthetic::SceneParams sp;
    sp.blink_hz = 1.1;
    sp.blink_phase = 0.2;
    endurance_dock::synthetic::Scene scene(sp);
    rosbag::Bag b(bag, rosbag::bagmode::Write);
    std::ofstream csv(labels);
    csv << "stamp,u,v,lit\n";
    for (int i = 0; i < 48; ++i) {
      const double t = i / 6.0;
      const auto f = scene.render(t);
      cv_bridge::CvImage img;
      img.header.stamp = ros::Time(1500, 0) + ros::Duration(t);
      img.header.frame_id = "camera_up_optical_frame";
      img.encoding = sensor_msgs::image_encodings::MONO8;
      img.image = f.image;
      b.write("/camera_up/image_raw", img.header.stamp, img.toImageMsg());
      char stamp[32];
      std::snprintf(stamp, sizeof(stamp), "%u.%09u", img.header.stamp.sec, img.header.stamp.nsec);
      csv << stamp << "," << f.u << "," << f.v << "," << (f.lamp_on ? 1 : 0) << "\n";
      ++labelled;
      ++frames;
    }
    std_msgs::String s;
    s.data = "unrelated";
    b.write("/chatter", ros::Time(1500, 0), s);
  }
  ~Recording() {
    std::remove(bag.c_str());
    std::remove(labels.c_str());
    std::remove(per_frame.c_str());
  }
};

BagEvaluationOptions options(const Recording& r) {
  BagEvaluationOptions o;
  o.bag = r.bag;
  o.image_topic = "/camera_up/image_raw";
  o.labels = r.labels;
  return o;
}

}  // namespace

TEST(EvaluateTracker, RecordedAscentGivesKnownTable) {
  Recording r;
  BagEvaluationOptions o = options(r);
  o.per_frame = r.per_frame;
  TableOne t;
  std::ostringstream err;
  ASSERT_EQ(evaluateBag(o, &t, err), 0) << err.str();
  EXPECT_EQ(t.total_frames, r.frames);
  EXPECT_EQ(t.labelled_frames, r.labelled);
  EXPECT_GE(t.acquisition_frames, 0);
  EXPECT_LE(t.acquisition_time, 2.0 + 1e-9);
  EXPECT_EQ(t.drops, 0);
  EXPECT_EQ(t.misclassifications, 0);
  EXPECT_EQ(t.stale_answer_frames, 0);
  EXPECT_LT(t.mean_px_correct, 2.0);
  // Per-frame answers: a header and one row per image, u, v, score empty when none.
  std::ifstream pf(r.per_frame);
  std::string line;
  int rows = 0;
  int empty = 0;
  std::getline(pf, line);
  EXPECT_EQ(line, "stamp,u,v,score,age");
  while (std::getline(pf, line)) {
    ++rows;
    empty += line.find(",,,,") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(rows, r.frames);
  EXPECT_GT(empty, 0);  // before acquisition
  EXPECT_LT(empty, r.frames);
}

TEST(EvaluateTracker, BadInputIsReportedClearly) {
  Recording r;
  TableOne t;
  {
    BagEvaluationOptions o = options(r);
    o.image_topic = "/camera_up/image_rect";
    std::ostringstream err;
    EXPECT_EQ(evaluateBag(o, &t, err), 1);
    EXPECT_NE(err.str().find("'/camera_up/image_rect' is not in"), std::string::npos) << err.str();
    EXPECT_NE(err.str().find("/camera_up/image_raw"), std::string::npos) << err.str();
  }
  {
    BagEvaluationOptions o = options(r);
    o.image_topic = "/chatter";
    std::ostringstream err;
    EXPECT_EQ(evaluateBag(o, &t, err), 1);
    EXPECT_NE(err.str().find("expected sensor_msgs/Image"), std::string::npos) << err.str();
  }
  {
    // Labels of another recording: no stamp matches.
    const std::string other = r.bag + ".other.csv";
    std::ofstream(other) << "stamp,u,v\n99.000000000,1,2\n99.166666667,,\n";
    BagEvaluationOptions o = options(r);
    o.labels = other;
    std::ostringstream err;
    EXPECT_EQ(evaluateBag(o, &t, err), 1);
    EXPECT_NE(err.str().find("matches an image header stamp"), std::string::npos) << err.str();
    std::remove(other.c_str());
  }
  {
    BagEvaluationOptions o = options(r);
    o.labels = "/nonexistent/labels.csv";
    std::ostringstream err;
    EXPECT_EQ(evaluateBag(o, &t, err), 1);
    EXPECT_NE(err.str().find("cannot open labels"), std::string::npos) << err.str();
  }
  {
    BagEvaluationOptions o = options(r);
    o.bag = "/nonexistent/ascent.bag";
    std::ostringstream err;
    EXPECT_EQ(evaluateBag(o, &t, err), 1);
    EXPECT_NE(err.str().find("cannot open bag"), std::string::npos) << err.str();
  }
}
