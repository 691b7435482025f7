#include "endurance_nav/water_density.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace endurance_nav {
namespace {

TEST(WaterDensity, Eos80CheckValues) {
  // Check values of UNESCO technical papers in marine science 44 (1983).
  EXPECT_NEAR(densityUnesco(0.0, 5.0, 0.0), 999.96675, 1e-4);
  EXPECT_NEAR(densityUnesco(35.0, 5.0, 0.0), 1027.67547, 1e-4);
  EXPECT_NEAR(densityUnesco(35.0, 25.0, 0.0), 1023.34306, 1e-4);
  EXPECT_NEAR(densityUnesco(35.0, 25.0, 10000.0), 1062.53817, 1e-4);
}

TEST(WaterDensity, UniformColumnIsLinear) {
  const WaterColumn column(1000.0, 9.80665, 101325.0);
  for (double d : {0.0, 0.5, 5.0, 12.3, 40.0}) {
    const double p = 101325.0 + 1000.0 * 9.80665 * d;
    EXPECT_NEAR(column.depthFromPressure(p), d, 1e-9);
    EXPECT_NEAR(column.pressureAtDepth(d), p, 1e-6);
  }
  // Above the water line (the sensor in air in the melt hole) the depth is negative.
  EXPECT_LT(column.depthFromPressure(101000.0), 0.0);
}

TEST(WaterDensity, StratifiedColumnIntegratesTheProfile) {
  // Fresh lens over a brine, roughly West Lake Bonney.
  const std::vector<DensityPoint> profile{
      {0.0, 1000.0}, {12.0, 1000.5}, {20.0, 1080.0}, {40.0, 1110.0}};
  const auto column = WaterColumn::fromDensityProfile(profile, 9.80665, 101325.0);
  // Analytic integral to 20 m: fresh part 0..12 (mean 1000.25), halocline 12..20 (mean 1040.25).
  const double p20 = 101325.0 + 9.80665 * (12.0 * 1000.25 + 8.0 * 1040.25);
  EXPECT_NEAR(column.pressureAtDepth(20.0), p20, 1e-3);
  for (double d = 0.0; d < 60.0; d += 0.37) {
    EXPECT_NEAR(column.depthFromPressure(column.pressureAtDepth(d)), d, 1e-6) << d;
  }
  // The same pressure is shallower in the dense brine than a fresh-water formula would say.
  const WaterColumn fresh(1000.0);
  const double p30 = column.pressureAtDepth(30.0);
  EXPECT_GT(fresh.depthFromPressure(p30), 31.0);
  EXPECT_NEAR(column.densityAt(16.0), 1040.25, 1e-6);
}

TEST(WaterDensity, TemperatureSalinityProfile) {
  const std::vector<TemperatureSalinityPoint> profile{
      {0.0, 0.5, 0.1}, {10.0, 2.0, 0.5}, {30.0, 4.0, 35.0}};
  const auto column = WaterColumn::fromTemperatureSalinity(profile, 9.80665, 101325.0);
  EXPECT_NEAR(column.densityAt(0.0), densityUnesco(0.1, 0.5, 0.0), 1e-9);
  EXPECT_GT(column.densityAt(30.0), 1027.0);
  EXPECT_NEAR(column.depthFromPressure(column.pressureAtDepth(25.0)), 25.0, 1e-6);
}

TEST(WaterDensity, TemperatureSalinityCsvWithBrine) {
  const std::string path = "/tmp/endurance_nav_ts_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream out(path);
    out << "# fresh lens over a brine\n"
        << "depth_m,temperature_C,salinity_PSU,ph\n"
        << "0.0,0.2,0.4,8.1\n10.0,1.0,0.9,8.1\n15.0,3.0,60.0,7.5\n40.0,4.0,145.0,7.0\n";
  }
  std::vector<TemperatureSalinityPoint> ts;
  std::string error;
  ASSERT_TRUE(readTemperatureSalinityCsv(path, &ts, &error)) << error;
  ASSERT_EQ(ts.size(), 4u);
  EXPECT_DOUBLE_EQ(ts[2].salinity, 60.0);
  // 145 PSU is outside EOS-80: refused unless extrapolation is asked for.
  EXPECT_THROW(WaterColumn::fromTemperatureSalinity(ts, 9.81, 101325.0), std::invalid_argument);
  const auto column = WaterColumn::fromTemperatureSalinity(ts, 9.81, 101325.0, 200.0, true);
  EXPECT_NEAR(column.densityAt(5.0), 1000.0, 1.0);
  EXPECT_GT(column.densityAt(40.0), 1090.0);
  {
    std::ofstream out(path);
    out << "depth,temp\n1,2\n";
  }
  EXPECT_FALSE(readTemperatureSalinityCsv(path, &ts, &error));
  EXPECT_NE(error.find("salinity_PSU"), std::string::npos);
  std::remove(path.c_str());
}

TEST(WaterDensity, SubZeroBrineNeedsExtrapolation) {
  // West Lake Bonney's bottom water: about -4 degC at 145 PSU, liquid because of its salt.
  const std::vector<TemperatureSalinityPoint> ts{
      {0.0, 0.0, 0.3}, {12.0, 1.5, 60.0}, {40.0, -4.1, 145.0}};
  try {
    WaterColumn::fromTemperatureSalinity({{0.0, 0.0, 0.3}, {10.0, 1.0, 20.0}, {40.0, -4.1, 40.0}},
                                         9.81, 101325.0);
    FAIL() << "-4.1 degC accepted without extrapolation";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ts_profile[2].temperature must be in [-3, 40]"),
              std::string::npos)
        << e.what();
  }
  const auto column = WaterColumn::fromTemperatureSalinity(ts, 9.81, 101325.0, 200.0, true);
  EXPECT_GT(column.densityAt(40.0), 1100.0);
  EXPECT_THROW(
      WaterColumn::fromTemperatureSalinity({{0.0, -12.0, 145.0}}, 9.81, 101325.0, 200.0, true),
      std::invalid_argument);
}

TEST(WaterDensity, BadProfilesNameTheField) {
  try {
    WaterColumn::fromDensityProfile({{0.0, 1000.0}, {0.0, 1001.0}}, 9.80665, 101325.0);
    FAIL() << "duplicate depth accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("density_profile[1].depth"), std::string::npos);
  }
  EXPECT_THROW(WaterColumn::fromDensityProfile({{0.0, 2000.0}}, 9.80665, 101325.0),
               std::invalid_argument);
  EXPECT_THROW(WaterColumn::fromTemperatureSalinity({{0.0, 1.0, 150.0}}, 9.80665, 101325.0),
               std::invalid_argument);
  EXPECT_THROW(WaterColumn(1000.0, 3.0, 101325.0), std::invalid_argument);
  EXPECT_THROW(WaterColumn::fromDensityProfile({}, 9.80665, 101325.0), std::invalid_argument);
}

}  // namespace
}  // namespace endurance_nav
