#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "endurance_dock/candidate_extractor.h"
#include "synthetic_scene.h"

using endurance_dock::Candidate;
using endurance_dock::CandidateExtractor;
using endurance_dock::ExtractorParams;
using endurance_dock::synthetic::drawSpot;
using endurance_dock::synthetic::Spot;

namespace {
const Candidate* nearest(const std::vector<Candidate>& cs, double u, double v) {
  const Candidate* best = nullptr;
  double bd = 1e9;
  for (const Candidate& c : cs) {
    const double d = std::hypot(c.u - u, c.v - v);
    if (d < bd) {
      bd = d;
      best = &c;
    }
  }
  return best;
}
}  // namespace

TEST(CandidateExtractor, FindsDiscsWithSubPixelCentresAndRadius) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(60));
  drawSpot(&img, Spot{100.3, 200.7, 6.0, 255});
  drawSpot(&img, Spot{500.0, 60.25, 3.0, 250});
  CandidateExtractor ex;
  std::vector<Candidate> cs;
  ASSERT_TRUE(ex.extract(img, &cs));
  ASSERT_EQ(cs.size(), 2U);
  const Candidate* a = nearest(cs, 100.3, 200.7);
  ASSERT_NE(a, nullptr);
  EXPECT_NEAR(a->u, 100.3, 0.3);
  EXPECT_NEAR(a->v, 200.7, 0.3);
  EXPECT_NEAR(a->radius, 6.0, 1.0);
  EXPECT_GT(a->roundness, 0.75);
  EXPECT_GT(a->contrast, 150.0);
  const Candidate* b = nearest(cs, 500.0, 60.25);
  EXPECT_NEAR(b->u, 500.0, 0.3);
  EXPECT_NEAR(b->v, 60.25, 0.3);
  // Angles come from the camera model (default f = 500 px, c = (319.5, 239.5)).
  EXPECT_NEAR(a->theta_x, std::atan((a->u - 319.5) / 500.0), 1e-6);
  EXPECT_NEAR(a->theta_y, std::atan((a->v - 239.5) / 500.0), 1e-6);
}

TEST(CandidateExtractor, RejectsStreaksHugeBlobsTinySpecksAndLowContrast) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(60));
  cv::line(img, cv::Point(50, 50), cv::Point(150, 60), cv::Scalar(255), 3);       // streak
  cv::rectangle(img, cv::Rect(300, 300, 120, 120), cv::Scalar(255), cv::FILLED);  // sunlit ice
  img.at<uint8_t>(10, 600) = 255;                                                 // speck
  // A bright spot on an equally bright patch: above threshold but no local contrast.
  cv::rectangle(img, cv::Rect(480, 150, 60, 60), cv::Scalar(205), cv::FILLED);
  drawSpot(&img, Spot{510, 180, 5, 225});
  drawSpot(&img, Spot{200, 400, 5, 255});  // the one real lamp
  ExtractorParams p;
  p.max_area = 2000;
  p.min_contrast = 60;
  CandidateExtractor ex(p);
  std::vector<Candidate> cs;
  ASSERT_TRUE(ex.extract(img, &cs));
  ASSERT_EQ(cs.size(), 1U);
  EXPECT_NEAR(cs[0].u, 200.0, 0.3);
  EXPECT_NEAR(cs[0].v, 400.0, 0.3);
}

TEST(CandidateExtractor, MergesDiagonallyTouchingPixelsAndHandlesBorders) {
  cv::Mat img(64, 70, CV_8UC1, cv::Scalar(0));  // width not a multiple of the vector size
  // 3x3 diamond of 8-connected pixels at the right edge.
  img.at<uint8_t>(10, 68) = 255;
  img.at<uint8_t>(11, 69) = 255;
  img.at<uint8_t>(11, 67) = 255;
  img.at<uint8_t>(12, 68) = 255;
  ExtractorParams p;
  p.min_area = 4;
  p.min_roundness = 0.1;
  p.min_contrast = 0;
  p.reject_edge_blobs = false;
  CandidateExtractor ex(p);
  std::vector<Candidate> cs;
  ASSERT_TRUE(ex.extract(img, &cs));
  ASSERT_EQ(cs.size(), 1U);
  EXPECT_FLOAT_EQ(cs[0].edge_distance, (69.0F - 68.0F) - 1.5F);  // touches the right edge
  EXPECT_FLOAT_EQ(cs[0].area, 4.0F);
  EXPECT_FLOAT_EQ(cs[0].u, 68.0F);
  EXPECT_FLOAT_EQ(cs[0].v, 11.0F);
  EXPECT_FLOAT_EQ(cs[0].radius, 1.5F);
}

TEST(CandidateExtractor, AdaptiveThresholdRisesOnBrightScenes) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(190));
  drawSpot(&img, Spot{320, 240, 6, 255});
  ExtractorParams p;
  p.threshold = 150;  // alone, the whole frame would be one blob
  p.adaptive_offset = 40;
  p.min_contrast = 30;
  CandidateExtractor ex(p);
  std::vector<Candidate> cs;
  ASSERT_TRUE(ex.extract(img, &cs));
  EXPECT_GE(ex.lastThreshold(), 229);
  ASSERT_EQ(cs.size(), 1U);
  EXPECT_NEAR(cs[0].u, 320.0, 0.3);
}

TEST(CandidateExtractor, BadInputAndParameters) {
  CandidateExtractor ex;
  std::vector<Candidate> cs(3);
  EXPECT_FALSE(ex.extract(cv::Mat(), &cs));
  EXPECT_TRUE(cs.empty());
  EXPECT_FALSE(ex.extract(cv::Mat(10, 10, CV_8UC3), &cs));
  ExtractorParams p;
  p.threshold = 300;
  EXPECT_THROW(CandidateExtractor{p}, std::invalid_argument);
  p = ExtractorParams();
  p.max_area = 1.0;
  EXPECT_NE(p.validate().find("max_area"), std::string::npos);
  // Too many runs (salt noise above threshold everywhere): rejected, not slow or crashing.
  cv::Mat salt(480, 640, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < salt.rows; ++y) {
    for (int x = y % 2; x < salt.cols; x += 2) {
      salt.at<uint8_t>(y, x) = 255;
    }
  }
  EXPECT_FALSE(ex.extract(salt, &cs));
}

TEST(CandidateExtractor, KeepsTheLargestWhenTooMany) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(30));
  for (int i = 0; i < 10; ++i) {
    drawSpot(&img, Spot{40.0 + 55.0 * i, 240.0, 2.0 + 0.5 * i, 255});
  }
  ExtractorParams p;
  p.max_candidates = 3;
  CandidateExtractor ex(p);
  std::vector<Candidate> cs;
  ASSERT_TRUE(ex.extract(img, &cs));
  ASSERT_EQ(cs.size(), 3U);
  for (const Candidate& c : cs) {
    EXPECT_GT(c.u, 40.0 + 55.0 * 6.5);
  }
}

TEST(CandidateExtractor, DropsBlobsCutByTheImageEdge) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(40));
  drawSpot(&img, Spot{3.0, 200.0, 6.0, 255});    // cut by the left edge
  drawSpot(&img, Spot{300.0, 477.0, 5.0, 255});  // cut by the bottom edge
  drawSpot(&img, Spot{30.0, 30.0, 5.0, 255});    // whole, 30 px in
  CandidateExtractor ex;
  std::vector<Candidate> cs;
  ASSERT_TRUE(ex.extract(img, &cs));
  ASSERT_EQ(cs.size(), 1U);
  EXPECT_NEAR(cs[0].u, 30.0, 0.3);
  EXPECT_NEAR(cs[0].edge_distance, 30.0 - cs[0].radius, 0.5);
}

TEST(CandidateExtractor, ReportsRejectedBlobs) {
  cv::Mat img(480, 640, CV_8UC1, cv::Scalar(40));
  cv::rectangle(img, cv::Rect(300, 300, 100, 100), cv::Scalar(255), cv::FILLED);  // too large
  cv::line(img, cv::Point(50, 50), cv::Point(150, 60), cv::Scalar(255), 3);       // streak
  drawSpot(&img, Spot{200, 200, 5, 255});                                         // accepted
  ExtractorParams p;
  p.max_area = 2000;
  CandidateExtractor ex(p);
  std::vector<Candidate> cs;
  ASSERT_TRUE(ex.extract(img, &cs));
  ASSERT_EQ(cs.size(), 1U);
  ASSERT_EQ(ex.rejected().size(), 2U);
  bool square = false, streak = false;
  for (const Candidate& r : ex.rejected()) {
    square = square || (std::fabs(r.u - 349.5) < 0.5 && r.area > 9000);
    streak = streak || (r.roundness < 0.3 && std::fabs(r.u - 100.0) < 2.0);
  }
  EXPECT_TRUE(square);
  EXPECT_TRUE(streak);
}
