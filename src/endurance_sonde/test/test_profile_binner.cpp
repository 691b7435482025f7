#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "endurance_sonde/profile_binner.h"

namespace endurance_sonde {
namespace {
SondeSampleData sample(double stamp, double depth, double base) {
  SondeSampleData s;
  s.stamp = stamp;
  s.depth = depth;
  for (size_t k = 0; k < kInstrumentCount; ++k) s.values[k] = base + static_cast<double>(k);
  return s;
}
}  // namespace

TEST(ProfileBinner, MeanStdCountPerInstrument) {
  ProfileBinner b(0.1);
  b.add(sample(0.0, 5.01, 1.0));
  b.add(sample(0.1, 5.05, 2.0));
  b.add(sample(0.2, 5.09, 3.0));
  SondeSampleData partial = sample(0.3, 5.15, 10.0);
  partial.values[TURBIDITY] = std::nan("");  // that instrument gave nothing in this line
  b.add(partial);
  const auto bins = b.bins();
  ASSERT_EQ(bins.size(), 2u);
  EXPECT_NEAR(bins[0].depth_min, 5.0, 1e-12);
  EXPECT_NEAR(bins[0].depth_max, 5.1, 1e-12);
  EXPECT_EQ(bins[0].samples, 3u);
  for (size_t k = 0; k < kInstrumentCount; ++k) {
    EXPECT_EQ(bins[0].count[k], 3u);
    EXPECT_NEAR(bins[0].mean[k], 2.0 + k, 1e-12);
    EXPECT_NEAR(bins[0].stddev[k], 1.0, 1e-12);  // sample std of {1, 2, 3}
  }
  EXPECT_EQ(bins[1].samples, 1u);
  EXPECT_EQ(bins[1].count[TURBIDITY], 0u);
  EXPECT_TRUE(std::isnan(bins[1].mean[TURBIDITY]));
  EXPECT_EQ(bins[1].count[TEMPERATURE], 1u);
  EXPECT_DOUBLE_EQ(bins[1].stddev[TEMPERATURE], 0.0);
  EXPECT_EQ(b.samples().size(), 4u);  // every sample is kept
}

TEST(ProfileBinner, EmptyBinsInsideTheRangeAreReported) {
  ProfileBinner b(0.1);
  b.add(sample(0.0, 3.02, 0.0));
  b.add(sample(1.0, 3.55, 0.0));
  const auto bins = b.bins();
  ASSERT_EQ(bins.size(), 6u);
  EXPECT_EQ(bins[2].samples, 0u);
  EXPECT_NEAR(b.filledFraction(3.0, 3.59), 2.0 / 6.0, 1e-12);
}

TEST(ProfileBinner, ExactBinBoundariesAndOtherSizes) {
  ProfileBinner b(0.25);
  b.add(sample(0.0, 0.75, 0.0));  // exactly on a boundary: belongs to the bin below it
  const auto bins = b.bins();
  ASSERT_EQ(bins.size(), 1u);
  EXPECT_NEAR(bins[0].depth_min, 0.75, 1e-12);
}

TEST(ProfileBinner, RejectsBadInput) {
  EXPECT_THROW(ProfileBinner(0.0), std::invalid_argument);
  EXPECT_THROW(ProfileBinner(std::nan("")), std::invalid_argument);
  ProfileBinner b(0.1);
  EXPECT_FALSE(b.add(sample(0.0, std::nan(""), 0.0)));
  EXPECT_TRUE(b.samples().empty());
  EXPECT_TRUE(b.bins().empty());
}

TEST(ProfileBinner, InstrumentNamesAndUnits) {
  EXPECT_STREQ(instrumentName(CONDUCTIVITY), "conductivity");
  EXPECT_STREQ(instrumentName(AMBIENT_LIGHT), "ambient_light");
  EXPECT_STREQ(instrumentUnits(TEMPERATURE), "degree_Celsius");
  EXPECT_STREQ(instrumentName(99), "unknown");
}

}  // namespace endurance_sonde
