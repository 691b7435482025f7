#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "endurance_dock/tracker_evaluation.h"

using endurance_dock::evaluateTracker;
using endurance_dock::FrameAnswer;
using endurance_dock::LabelRow;
using endurance_dock::parseLabels;
using endurance_dock::parseStamp;
using endurance_dock::TableOne;

TEST(TrackerEvaluation, Stamps) {
  int64_t ns = 0;
  ASSERT_TRUE(parseStamp("1000.000000001", &ns));
  EXPECT_EQ(ns, 1000000000001LL);
  ASSERT_TRUE(parseStamp("12.5", &ns));
  EXPECT_EQ(ns, 12500000000LL);
  ASSERT_TRUE(parseStamp("7", &ns));
  EXPECT_EQ(ns, 7000000000LL);
  EXPECT_FALSE(parseStamp("12.5e3", &ns));
  EXPECT_FALSE(parseStamp("-1.0", &ns));
  EXPECT_FALSE(parseStamp("1.0000000001", &ns));  // finer than ns
  EXPECT_EQ(endurance_dock::formatStamp(1000000000001LL), "1000.000000001");
}

TEST(TrackerEvaluation, LabelsCsv) {
  std::istringstream in("stamp,u,v\n1.0,10.5,20\n1.1,,\n");
  std::vector<LabelRow> rows;
  std::string error;
  ASSERT_TRUE(parseLabels(in, &rows, &error)) << error;
  ASSERT_EQ(rows.size(), 2U);
  EXPECT_TRUE(rows[0].has_target);
  EXPECT_DOUBLE_EQ(rows[0].u, 10.5);
  EXPECT_FALSE(rows[1].has_target);
  std::istringstream bad("stamp,u,v\n1.0,10.5,\n");
  EXPECT_FALSE(parseLabels(bad, &rows, &error));
  EXPECT_NE(error.find("line 2"), std::string::npos) << error;
  std::istringstream junk("stamp,u,v\nabc,1,2\n");
  EXPECT_FALSE(parseLabels(junk, &rows, &error));
}

TEST(TrackerEvaluation, TableOneCountsRunsAndTimes) {
  // 10 frames at 10 Hz, target labelled at (100, 100) in frames 1..9.
  std::vector<LabelRow> labels;
  std::vector<FrameAnswer> answers;
  for (int i = 0; i < 10; ++i) {
    LabelRow l;
    l.stamp_ns = 1000000000LL + i * 100000000LL;
    l.has_target = i >= 1;
    l.u = l.v = 100.0;
    labels.push_back(l);
    FrameAnswer a;
    a.stamp_ns = l.stamp_ns;
    a.found = i >= 3 && i != 5 && i != 6;  // acquired at frame 3, drop over frames 5-6
    a.u = i == 8 ? 150.0 : 101.0;          // misclassified at frame 8
    a.v = 100.0;
    answers.push_back(a);
  }
  int matched = 0;
  const TableOne t = evaluateTracker(answers, labels, 10.0, &matched);
  EXPECT_EQ(matched, 10);
  EXPECT_EQ(t.total_frames, 10);
  EXPECT_EQ(t.labelled_frames, 9);
  EXPECT_EQ(t.acquisition_frames, 2);  // frames 1 and 2
  EXPECT_NEAR(t.acquisition_time, 0.2, 1e-9);
  EXPECT_EQ(t.drops, 1);
  EXPECT_NEAR(t.drop_time, 0.2, 1e-9);
  EXPECT_EQ(t.misclassifications, 1);
  EXPECT_EQ(t.misclassified_frames, 1);
  EXPECT_NEAR(t.misclassified_time, 0.1, 1e-9);
  EXPECT_NEAR(t.mean_px_correct, 1.0, 1e-9);
  EXPECT_NEAR(t.mean_px_all, (4.0 * 1.0 + 50.0) / 5.0, 1e-9);
  const std::string json = endurance_dock::tableJson(t);
  EXPECT_NE(json.find("\"drops\": 1"), std::string::npos) << json;
  EXPECT_NE(endurance_dock::tableText(t).find("misclassifications"), std::string::npos);
}

TEST(TrackerEvaluation, AcquisitionCountsEveryImageAfterTheFirstLabel) {
  // Lit, dark, dark, lit...: the tracker identifies the light on a dark frame (index 2).
  std::vector<LabelRow> labels;
  std::vector<FrameAnswer> answers;
  for (int i = 0; i < 6; ++i) {
    LabelRow l;
    l.stamp_ns = i * 200000000LL;
    l.has_target = true;  // in view throughout, lit every third frame
    l.lit = i % 3 == 0;
    l.u = l.v = 50.0;
    labels.push_back(l);
    FrameAnswer a;
    a.stamp_ns = l.stamp_ns;
    a.found = i >= 2;
    a.u = a.v = 50.0;
    answers.push_back(a);
  }
  const TableOne t = evaluateTracker(answers, labels, 10.0, nullptr);
  EXPECT_EQ(t.acquisition_frames, 2);
  EXPECT_NEAR(t.acquisition_time, 0.4, 1e-9);
  EXPECT_EQ(t.drops, 0);
  EXPECT_EQ(t.labelled_frames, 6);
  EXPECT_EQ(t.misclassifications, 0);
  EXPECT_NEAR(t.mean_px_correct, 0.0, 1e-12);
}

TEST(TrackerEvaluation, AnswersWithNoLampInViewAreMisclassifications) {
  // 10 frames at 10 Hz: the lamp in view in frames 0-4 and 8-9, out of view in 5-7. The
  // tracker keeps answering with the old position in frames 5 and 6 (a stale answer), then
  // says nothing, then finds it again.
  std::vector<LabelRow> labels;
  std::vector<FrameAnswer> answers;
  for (int i = 0; i < 10; ++i) {
    LabelRow l;
    l.stamp_ns = i * 100000000LL;
    l.has_target = i < 5 || i >= 8;
    l.lit = i % 2 == 0;
    l.u = l.v = 80.0;
    labels.push_back(l);
    FrameAnswer a;
    a.stamp_ns = l.stamp_ns;
    a.found = i != 7;
    a.u = a.v = 80.5;
    answers.push_back(a);
  }
  const TableOne t = evaluateTracker(answers, labels, 15.0, nullptr);
  EXPECT_EQ(t.labelled_frames, 7);
  EXPECT_EQ(t.stale_answer_frames, 2);
  EXPECT_EQ(t.misclassifications, 1);  // one run: frames 5-6
  EXPECT_EQ(t.misclassified_frames, 2);
  EXPECT_NEAR(t.misclassified_time, 0.2, 1e-9);
  EXPECT_EQ(t.drops, 0);
  EXPECT_NEAR(t.mean_px_all, std::hypot(0.5, 0.5), 1e-9);  // lit in-view answers only
  EXPECT_EQ(t.lit_frames, 4);                                // frames 0, 2, 4, 8
  EXPECT_NE(endurance_dock::tableJson(t).find("\"stale_answer_frames\": 2"), std::string::npos);
  // The lit column: 0 marks a dark lamp in view, anything but 0, 1 or empty is refused.
  std::istringstream in("stamp,u,v,lit\n1.0,10,20,0\n1.1,,,\n1.2,10,20,1\n");
  std::vector<LabelRow> rows;
  std::string error;
  ASSERT_TRUE(parseLabels(in, &rows, &error)) << error;
  ASSERT_EQ(rows.size(), 3U);
  EXPECT_TRUE(rows[0].has_target);
  EXPECT_FALSE(rows[0].lit);
  EXPECT_FALSE(rows[1].has_target);
  EXPECT_TRUE(rows[2].lit);
  std::istringstream bad("stamp,u,v,lit\n1.0,10,20,2\n");
  EXPECT_FALSE(parseLabels(bad, &rows, &error));
  EXPECT_NE(error.find("lit"), std::string::npos) << error;
}
