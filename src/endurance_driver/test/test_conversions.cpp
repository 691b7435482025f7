// Decoded records -> ROS messages, as every driver nodelet publishes them.
#include <gtest/gtest.h>

#include <cmath>

#include "endurance_driver/conversions.h"
#include "test_util.h"

namespace endurance_driver {
namespace {

TEST(Conversions, RealPd0EnsemblesBecomeDvlMessages) {
  // A real bottom-tracking recording (ship coordinates) from the package's test data.
  const test::Bytes bytes = test::readFile(test::dataPath("pd0/adcp_auv_51.pd0"));
  protocol::pd0::Pd0Parser parser;
  std::vector<protocol::pd0::Ensemble> out;
  parser.feed(bytes.data(), bytes.size(), out);
  ASSERT_FALSE(out.empty());
  int with_velocity = 0;
  for (const auto& e : out) {
    bool unsupported = true;
    const endurance_msgs::Dvl m =
        conversions::toDvl(e, "dvl_link", 30.0 * M_PI / 180.0, 1e-4, &unsupported);
    EXPECT_EQ(m.header.frame_id, "dvl_link");
    EXPECT_EQ(m.ensemble_number, e.variable.ensemble_number);
    EXPECT_EQ(m.bottom_lock, e.bottomLock());
    std::array<double, 3> v{};
    const bool have = protocol::pd0::vehicleVelocityFlu(e, &v);
    EXPECT_FALSE(unsupported);
    if (have) {
      ++with_velocity;
      EXPECT_DOUBLE_EQ(m.velocity.x, v[0]);
      EXPECT_DOUBLE_EQ(m.velocity.z, v[2]);
      EXPECT_DOUBLE_EQ(m.velocity_covar[4], 1e-4);
      const auto t = conversions::toTwist(m, 1e-4);
      EXPECT_DOUBLE_EQ(t.twist.twist.linear.y, v[1]);
      EXPECT_DOUBLE_EQ(t.twist.covariance[35], 1e6);
    } else {
      EXPECT_TRUE(std::isnan(m.velocity.x));
      EXPECT_DOUBLE_EQ(m.velocity_covar[0], -1.0);
    }
    int good = 0;
    for (int i = 0; i < 4; ++i) good += m.beam_valid[i] ? 1 : 0;
    EXPECT_EQ(m.num_good_beams, good);
  }
  EXPECT_GT(with_velocity, 0);
}

TEST(Conversions, UsblFixCovarianceFollowsTheRangeModel) {
  protocol::psimssb::UsblFix f;
  f.transponder = "B01";
  f.status_ok = true;
  f.x = 30.0;  // starboard
  f.y = 40.0;  // forward
  f.depth = 0.0;
  bool unsupported = true;
  const auto m = conversions::toUsblFix(f, "usbl_link", {0.9, 0.019, 10.0}, &unsupported);
  EXPECT_FALSE(unsupported);
  EXPECT_DOUBLE_EQ(m.range, 50.0);
  EXPECT_DOUBLE_EQ(m.position.x, 40.0);   // forward
  EXPECT_DOUBLE_EQ(m.position.y, -30.0);  // left
  EXPECT_NEAR(m.position_covariance[0], std::pow(0.9 + 0.019 * 50.0, 2), 1e-12);
  EXPECT_DOUBLE_EQ(m.position_covariance[8], 100.0);
  EXPECT_EQ(m.status, endurance_msgs::UsblFix::STATUS_OK);
  f.orientation = 'N';  // north-up: not converted to the body frame
  const auto n = conversions::toUsblFix(f, "usbl_link", {}, &unsupported);
  EXPECT_TRUE(unsupported);
  EXPECT_TRUE(std::isnan(n.position.x));
  EXPECT_DOUBLE_EQ(n.position_covariance[0], -1.0);
}

TEST(Conversions, ImuFieldsMissingFromTheRecordAreMarked) {
  protocol::mip::AhrsSample s;
  s.has_gyro = true;
  s.gyro = {0.1, 0.2, 0.3};
  const auto m = conversions::toImu(s, "imu_link", {});
  EXPECT_EQ(m.header.frame_id, "imu_link");
  EXPECT_DOUBLE_EQ(m.orientation_covariance[0], -1.0);
  EXPECT_DOUBLE_EQ(m.linear_acceleration_covariance[0], -1.0);
  EXPECT_GT(m.angular_velocity_covariance[0], 0.0);
  // MIP's FRD gyro -> FLU: y and z change sign.
  EXPECT_DOUBLE_EQ(m.angular_velocity.x, 0.1);
  EXPECT_DOUBLE_EQ(m.angular_velocity.y, -0.2);
  EXPECT_DOUBLE_EQ(m.angular_velocity.z, -0.3);
}

}  // namespace
}  // namespace endurance_driver
