#include "endurance_nav/depth_fusion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace endurance_nav {
namespace {

class DepthFusionTest : public ::testing::Test {
 protected:
  DepthFusionTest() : column_(1000.0), fusion_(config_, column_) {}

  /// Pressure sensor `i` would read with the base_link origin at depth `base_depth` and pitch.
  double pressureFor(int i, double base_depth, double pitch) const {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
    const double z = -base_depth + (q * config_.lever_arm[static_cast<std::size_t>(i)]).z();
    return column_.pressureAtDepth(-z);
  }

  std::optional<DepthMeasurement> feed(int sensor, double t, double pressure, double pitch,
                                       double predicted_z) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
    return fusion_.addSample(PressureSample{t, sensor, pressure}, q, predicted_z);
  }

  DepthFusionConfig config_;
  WaterColumn column_;
  DepthFusion fusion_;
};

TEST_F(DepthFusionTest, HealthySensorsGiveBaseLinkDepthThroughTheLeverArm) {
  const double pitch = 0.1;  // [rad] nose down: the forward sensor is deeper
  for (int k = 0; k < 20; ++k) {
    const double t = 0.1 * k;
    for (int i = 0; i < 2; ++i) {
      const auto m = feed(i, t + 0.01 * i, pressureFor(i, 6.0, pitch), pitch, -6.0);
      ASSERT_TRUE(m.has_value());
      EXPECT_NEAR(m->z, -6.0, 1e-6);
      EXPECT_GT(m->variance, 0.0);
    }
  }
  EXPECT_EQ(fusion_.fault(0), DepthFault::kNone);
  EXPECT_EQ(fusion_.fault(1), DepthFault::kNone);
}

TEST_F(DepthFusionTest, StuckSensorIsFlaggedAndNotUsed) {
  int used_stuck = 0;
  const double stuck_pressure = pressureFor(1, 5.0, 0.0);
  for (int k = 0; k < 200; ++k) {
    const double t = 0.1 * k;
    const double depth = 5.0 + 0.1 * t;  // diving at 0.1 m/s
    feed(0, t, pressureFor(0, depth, 0.0), 0.0, -depth);
    if (feed(1, t + 0.05, stuck_pressure, 0.0, -depth) && t > 8.0) ++used_stuck;
  }
  EXPECT_EQ(fusion_.fault(1), DepthFault::kStuck);
  EXPECT_EQ(fusion_.fault(0), DepthFault::kNone);
  EXPECT_EQ(used_stuck, 0);
}

TEST_F(DepthFusionTest, JumpIsFlagged) {
  for (int k = 0; k < 50; ++k) {
    const double t = 0.1 * k;
    const double offset = k >= 30 ? 2.0 : 0.0;  // [m] sensor 0 jumps by 2 m
    const auto m0 = feed(0, t, pressureFor(0, 5.0 + offset, 0.0), 0.0, -5.0);
    feed(1, t + 0.05, pressureFor(1, 5.0, 0.0), 0.0, -5.0);
    if (k == 30) {
      EXPECT_FALSE(m0.has_value());
      EXPECT_EQ(fusion_.fault(0), DepthFault::kJump);
    }
    if (k > 30) {
      EXPECT_FALSE(m0.has_value()) << k;
    }
  }
  EXPECT_NE(fusion_.fault(0), DepthFault::kNone);
  EXPECT_EQ(fusion_.fault(1), DepthFault::kNone);
}

TEST_F(DepthFusionTest, SlowDisagreementFlagsTheSensorAwayFromThePrediction) {
  for (int k = 0; k < 400; ++k) {
    const double t = 0.1 * k;
    const double drift = 0.02 * t;  // [m] sensor 1 creeps away: no jump
    feed(0, t, pressureFor(0, 5.0, 0.0), 0.0, -5.0);
    const auto m1 = feed(1, t + 0.05, pressureFor(1, 5.0 + drift, 0.0), 0.0, -5.0);
    if (drift > config_.disagreement_bound + 0.05) {
      EXPECT_FALSE(m1.has_value()) << t;
    }
  }
  EXPECT_EQ(fusion_.fault(1), DepthFault::kDisagree);
  EXPECT_EQ(fusion_.fault(0), DepthFault::kNone);
}

TEST_F(DepthFusionTest, OutOfRangeAndRecovery) {
  EXPECT_FALSE(feed(0, 0.0, std::nan(""), 0.0, -5.0).has_value());
  EXPECT_EQ(fusion_.fault(0), DepthFault::kRange);
  EXPECT_FALSE(feed(0, 0.1, 0.0, 0.0, -5.0).has_value());
  EXPECT_EQ(fusion_.fault(0), DepthFault::kRange);
  // Good readings again: back in use only after recovery_time of agreement.
  bool used_early = false, used_late = false;
  for (int k = 0; k < 150; ++k) {
    const double t = 1.0 + 0.1 * k;
    feed(1, t + 0.05, pressureFor(1, 5.0, 0.0), 0.0, -5.0);
    const bool used = feed(0, t, pressureFor(0, 5.0, 0.0), 0.0, -5.0).has_value();
    if (t < 1.0 + config_.recovery_time - 0.5) used_early |= used;
    if (t > 1.0 + config_.recovery_time + 0.5) used_late |= used;
  }
  EXPECT_FALSE(used_early);
  EXPECT_TRUE(used_late);
  EXPECT_EQ(fusion_.fault(0), DepthFault::kNone);
}

TEST(DepthFusionConfig, RejectsBadValues) {
  DepthFusionConfig c;
  c.sigma = -1.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = DepthFusionConfig();
  c.max_pressure = c.min_pressure;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace endurance_nav
