#include <arpa/inet.h>
#include <endurance_driver/protocol/mip.h>
#include <endurance_driver/protocol/pa500.h>
#include <endurance_driver/protocol/paroscientific.h>
#include <endurance_driver/protocol/pd0.h>
#include <endurance_driver/protocol/psimssb.h>
#include <endurance_driver/protocol/sonde.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "endurance_sim/config_error.h"
#include "endurance_sim/emulators/device_models.h"
#include "endurance_sim/emulators/sample_clock.h"
#include "endurance_sim/emulators/socket_server.h"
#include "test_helpers.h"

namespace endurance_sim {
namespace emulators {
namespace {

namespace proto = endurance_driver::protocol;
using test::lake;

EmulatorConfig config() { return EmulatorConfig::load(test::configDir() + "/sim_sensors.yaml"); }

Truth truthAt(double x, double y, double z, double yaw, double u = 0.0) {
  Truth t;
  t.time = 1234.5;
  t.state.position = Eigen::Vector3d(x, y, z);
  t.state.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  t.state.linear_velocity = Eigen::Vector3d(u, 0.0, 0.0);
  t.specific_force = Eigen::Vector3d(0, 0, 9.81);
  return t;
}

double meanOf(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double stdOf(const std::vector<double>& v) {
  const double m = meanOf(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// Loads a copy of sim_sensors.yaml with `from` replaced by `to`: refused with a ConfigError whose
// message holds every one of `expected`.
void expectRefused(const std::string& from, const std::string& to,
                   const std::vector<std::string>& expected) {
  const std::string bad = "/tmp/endurance_sim_bad_sensors.yaml";
  std::ifstream in(test::configDir() + "/sim_sensors.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  std::ofstream(bad) << text;
  try {
    EmulatorConfig::load(bad);
    ADD_FAILURE() << "expected ConfigError for " << to;
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    for (const std::string& x : expected) {
      EXPECT_NE(m.find(x), std::string::npos) << m;
    }
  }
  std::remove(bad.c_str());
}

TEST(EmulatorConfig, LoadsAndValidates) {
  const EmulatorConfig c = config();
  EXPECT_EQ(c.depth.sensors.size(), 2u);
  EXPECT_DOUBLE_EQ(c.ahrs.rate, 100.0);
  EXPECT_DOUBLE_EQ(c.depth.resolution, 0.006);
  EXPECT_DOUBLE_EQ(c.usbl.horizontal_sigma_base, 0.9);
  EXPECT_DOUBLE_EQ(c.usbl.horizontal_sigma_factor, 0.019);
  // A broken copy: the DVL port is a word.
  expectRefused("port: 5102", "port: five", {"'dvl.port'", "got 'five'"});
  // A fixed DVL sound speed outside the instrument's setting range.
  expectRefused("  sound_speed: 0.0", "  sound_speed: 1300", {"'dvl.sound_speed'", "1400..1600"});
}

TEST(Ahrs, HeadingDeviationFollowsTheTrueHeadingInOneAndTwoCycles) {
  AhrsConfig c = config().ahrs;
  ASSERT_GT(c.heading_deviation_one_cycle, 0.0);
  ASSERT_GT(c.heading_deviation_two_cycle, 0.0);
  c.heading_wander = 0.0;
  AhrsModel model(c, 21);
  // Fourier coefficients of the error over one turn of the true heading.
  const int n = 3600;
  double mean = 0.0, a1 = 0.0, b1 = 0.0, a2 = 0.0, b2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double yaw = 2.0 * M_PI * i / n;
    const double e = model.systematicHeadingError(i * 0.01, yaw);
    mean += e / n;
    a1 += 2.0 * e * std::cos(yaw) / n;
    b1 += 2.0 * e * std::sin(yaw) / n;
    a2 += 2.0 * e * std::cos(2.0 * yaw) / n;
    b2 += 2.0 * e * std::sin(2.0 * yaw) / n;
  }
  const double level = c.heading_error_level;
  EXPECT_NEAR(mean, c.heading_bias, 1e-9);
  EXPECT_NEAR(std::hypot(a1, b1), level * c.heading_deviation_one_cycle, 1e-9);
  EXPECT_NEAR(std::hypot(a2, b2), level * c.heading_deviation_two_cycle, 1e-9);
  // Out and back on reciprocal headings the one-cycle terms add instead of cancelling.
  AhrsModel again(c, 21);
  const double out = again.systematicHeadingError(0.0, 0.4);
  const double back = again.systematicHeadingError(1.0, 0.4 + M_PI);
  EXPECT_NEAR(out - back, 2.0 * level * c.heading_deviation_one_cycle *
                              std::sin(0.4 + std::atan2(a1, b1)), 1e-9);
}

TEST(Ahrs, HeadingWanderIsGaussMarkovOfTheConfiguredSigmaAndTimeConstant) {
  AhrsConfig c = config().ahrs;
  c.heading_deviation_one_cycle = c.heading_deviation_two_cycle = 0.0;
  c.heading_bias = 0.0;
  c.heading_error_level = 1.0;
  c.heading_wander = 0.01;
  c.heading_wander_tau = 50.0;
  AhrsModel model(c, 5);
  std::vector<double> e;
  for (int i = 0; i < 200000; ++i) {
    e.push_back(model.systematicHeadingError(i * 1.0, 0.0));
  }
  EXPECT_NEAR(stdOf(e), 0.01, 0.001);
  // Autocorrelation one time constant apart: exp(-1).
  const double m = meanOf(e), var = stdOf(e) * stdOf(e);
  double r = 0.0;
  for (std::size_t i = 0; i + 50 < e.size(); ++i) r += (e[i] - m) * (e[i + 50] - m);
  r /= static_cast<double>(e.size() - 50) * var;
  EXPECT_NEAR(r, std::exp(-1.0), 0.05);
  // The gyro bias wanders by its instability too.
  EXPECT_GT(model.gyroBiasWander().norm(), 0.0);
  EXPECT_LT(model.gyroBiasWander().norm(), 6.0 * c.gyro_bias_instability);
}

TEST(Dvl, VelocityIsScaledByTheAssumedOverTheTrueSoundSpeed) {
  DvlConfig c = config().dvl;
  c.misalignment.setZero();
  FaultSet faults;
  for (double fixed : {0.0, 1500.0}) {
    c.sound_speed = fixed;
    for (double z : {-5.0, -20.0}) {
      DvlModel model(c, 13);
      const Truth t = truthAt(300.0, -100.0, z, 0.3, 0.5);
      const Eigen::Vector3d dvl = t.state.position + t.state.orientation * c.mount;
      const WaterProperties water = lake()->waterAt(-dvl.z());
      const double assumed = model.assumedSoundSpeed(water.temperature, -dvl.z());
      if (fixed > 0.0) {
        EXPECT_DOUBLE_EQ(assumed, fixed);
      } else {
        EXPECT_DOUBLE_EQ(assumed,
                         WaterColumn::soundSpeed(water.temperature, c.salinity, -dvl.z()));
      }
      std::vector<double> vx;
      proto::pd0::Pd0Parser parser;
      for (int i = 0; i < 200; ++i) {
        const std::vector<std::uint8_t> bytes = model.encode(t, *lake(), faults);
        std::vector<proto::pd0::Ensemble> out;
        parser.feed(bytes.data(), bytes.size(), out);
        ASSERT_EQ(out.size(), 1u);
        ASSERT_TRUE(out[0].bottomLock());
        EXPECT_NEAR(out[0].variable.speed_of_sound, assumed, 0.51);  // PD0: 1 m/s resolution
        EXPECT_NEAR(out[0].variable.salinity, c.salinity, 1e-9);
        vx.push_back(-out[0].bottom_track.velocity[1]);
      }
      const double expected = 0.5 * (1.0 + c.scale_factor_bias) * assumed / water.sound_speed;
      EXPECT_NEAR(meanOf(vx), expected, 4.0 * c.velocity_noise / 14.0) << "z " << z;
      if (fixed > 0.0 && z > -10.0) {
        EXPECT_GT(meanOf(vx), 0.5 * 1.05);  // 1500 m/s in the ~1406 m/s fresh lens: 6 % fast
      }
      if (fixed == 0.0 && z < -10.0) {
        EXPECT_LT(meanOf(vx), 0.5 * 0.95);  // the fresh-water setting in the brine: 6 % slow
      }
    }
  }
}

TEST(Faults, NamedFaultsSwitchAndUnknownNamesAreListed) {
  FaultSet f;
  std::string msg;
  EXPECT_TRUE(f.set("dvl_bubbles", true, &msg));
  EXPECT_TRUE(f.active(Fault::kDvlBubbles));
  EXPECT_TRUE(f.set("dvl_bubbles", false, &msg));
  EXPECT_FALSE(f.active(Fault::kDvlBubbles));
  EXPECT_FALSE(f.set("kraken", true, &msg));
  for (const char* name : FaultSet::names()) {
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
  }
}

TEST(Ahrs, MipAttitudeDecodesBackToTheTruthPlusHeadingBias) {
  AhrsConfig c = config().ahrs;
  c.heading_noise = c.attitude_noise = c.gyro_noise = c.accel_noise = c.gyro_bias = 0.0;
  c.heading_deviation_one_cycle = c.heading_deviation_two_cycle = c.heading_wander = 0.0;
  c.gyro_bias_instability = 0.0;
  AhrsModel model(c, 7);
  Truth t = truthAt(10.0, 20.0, -5.0, 0.7);
  t.state.orientation = t.state.orientation * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY());
  t.state.angular_velocity = Eigen::Vector3d(0.01, -0.02, 0.05);
  const std::vector<std::uint8_t> bytes = model.encode(t);
  proto::mip::MipParser parser;
  proto::mip::MipParser::Output out;
  parser.feed(bytes.data(), bytes.size(), out);
  ASSERT_EQ(out.ahrs.size(), 1u);
  const auto& s = out.ahrs[0];
  ASSERT_TRUE(s.has_quaternion && s.has_gyro && s.has_accel && s.has_internal_time);
  // Back to ENU/FLU the way a REP-103 driver does it.
  Eigen::Matrix3d ned_from_enu;
  ned_from_enu << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  const Eigen::Matrix3d frd = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Quaterniond q_ned(s.quaternion[0], s.quaternion[1], s.quaternion[2],
                                 s.quaternion[3]);
  const Eigen::Quaterniond q_enu(ned_from_enu.transpose() * q_ned.toRotationMatrix() * frd);
  const Eigen::Quaterniond expected =
      Eigen::AngleAxisd(c.heading_bias, Eigen::Vector3d::UnitZ()) * t.state.orientation;
  EXPECT_LT(q_enu.angularDistance(expected), 1e-6);
  EXPECT_NEAR(s.gyro[0], 0.01, 1e-6);
  EXPECT_NEAR(s.gyro[1], 0.02, 1e-6);  // FRD: y and z flip
  EXPECT_NEAR(s.gyro[2], -0.05, 1e-6);
  EXPECT_NEAR(s.accel[2], -9.81, 1e-4);  // at rest the accelerometer reads 1 g up
  EXPECT_NEAR(s.internal_time, 1234.5, 1e-4);
}

TEST(Dvl, BottomTrackVelocityAndRangesFromTheBathymetry) {
  DvlConfig c = config().dvl;
  c.misalignment.setZero();
  DvlModel model(c, 11);
  FaultSet faults;
  const Truth t = truthAt(300.0, -100.0, -20.0, 0.3, 0.5);
  const Eigen::Vector3d head = t.state.position + t.state.orientation * c.mount;
  const WaterProperties water = lake()->waterAt(-head.z());
  const double sound_scale = model.assumedSoundSpeed(water.temperature, -head.z()) /
                             water.sound_speed;
  std::vector<double> vx;
  proto::pd0::Pd0Parser parser;
  for (int i = 0; i < 200; ++i) {
    const std::vector<std::uint8_t> bytes = model.encode(t, *lake(), faults);
    std::vector<proto::pd0::Ensemble> out;
    parser.feed(bytes.data(), bytes.size(), out);
    ASSERT_EQ(out.size(), 1u);
    const auto& e = out[0];
    ASSERT_TRUE(e.bottomLock());
    EXPECT_EQ(e.fixed.frame(), proto::pd0::CoordinateFrame::kShip);
    vx.push_back(-e.bottom_track.velocity[1]);  // RDI: bottom relative to the DVL
    if (i == 0) {
      // Vertical range per beam ~ altitude of the transducer over the (gently sloping) bottom.
      const Eigen::Vector3d dvl = t.state.position + t.state.orientation * c.mount;
      const double altitude = dvl.z() - lake()->bottomZ(dvl.x(), dvl.y());
      for (int b = 0; b < 4; ++b) {
        EXPECT_NEAR(e.bottom_track.range[b], altitude, 0.1 * altitude);
      }
      EXPECT_NEAR(e.variable.transducer_depth, 20.86, 0.1);
      EXPECT_NEAR(e.variable.heading, M_PI / 2 - 0.3, 1e-3);
      EXPECT_GT(e.variable.speed_of_sound, 1400.0);
    }
  }
  EXPECT_NEAR(meanOf(vx), 0.5 * (1.0 + c.scale_factor_bias) * sound_scale,
              4.0 * c.velocity_noise / 14.0);
  EXPECT_NEAR(stdOf(vx), c.velocity_noise, 0.3 * c.velocity_noise);
}

TEST(Dvl, LosesLockOutOfRangeTooCloseAndUnderFaults) {
  DvlConfig c = config().dvl;
  FaultSet faults;
  auto lock = [&](const DvlConfig& cfg, const Truth& t, const FaultSet& f) {
    DvlModel m(cfg, 3);
    return m.ping(t, *lake(), f).bottomLock();
  };
  const double depth = lake()->depthAt(300.0, -100.0);
  EXPECT_TRUE(lock(c, truthAt(300.0, -100.0, -20.0, 0.0), faults));
  // Minimum range: sitting 0.3 m above the bottom (transducer 0.86 m below base_link).
  EXPECT_FALSE(lock(c, truthAt(300.0, -100.0, -depth + 1.16, 0.0), faults));
  DvlConfig short_range = c;
  short_range.max_range = 10.0;
  EXPECT_FALSE(lock(short_range, truthAt(300.0, -100.0, -5.0, 0.0), faults));
  faults.set("dvl_min_range", true, nullptr);
  EXPECT_FALSE(lock(c, truthAt(300.0, -100.0, -20.0, 0.0), faults));
  faults.set("dvl_min_range", false, nullptr);
  faults.set("dvl_bubbles", true, nullptr);
  DvlModel m(c, 5);
  int locked = 0;
  for (int i = 0; i < 400; ++i) {
    locked += m.ping(truthAt(300.0, -100.0, -20.0, 0.0), *lake(), faults).bottomLock() ? 1 : 0;
  }
  EXPECT_NEAR(locked / 400.0, 1.0 - c.bubbles_dropout, 0.08);
}

TEST(Depth, DigiquartzPressureHasSixMillimetreResolution) {
  const EmulatorConfig c = config();
  DepthConfig d = c.depth;
  d.noise = 0.0;
  DepthModel model(d, 0, 1);
  proto::paro::ParoParser parser(*proto::paro::unitFromName(d.unit), d.sensors[0].address);
  std::vector<double> pressures;
  for (int i = 0; i < 60; ++i) {
    const Truth t = truthAt(5.0, 0.0, -5.0 - 0.001 * i, 0.0);  // 1 mm steps
    const std::string line = model.encode(t, *lake());
    std::vector<proto::paro::PressureSample> out;
    parser.feed(reinterpret_cast<const std::uint8_t*>(line.data()), line.size(), out);
    ASSERT_EQ(out.size(), 1u) << line;
    pressures.push_back(out[0].pressure);
  }
  const WaterProperties w = lake()->waterAt(5.3);
  const double step = 1000.0 * lake()->gravity() * d.resolution;
  int changes = 0;
  for (std::size_t i = 1; i < pressures.size(); ++i) {
    const double dp = pressures[i] - pressures[i - 1];
    if (std::abs(dp) > 1.0) {  // [Pa]; the printed 1e-6 psi is 0.007 Pa
      ++changes;
      EXPECT_NEAR(dp, step, 0.02 * step);  // one resolution step at a time
    }
  }
  EXPECT_NEAR(changes, 10, 1);  // 59 mm of descent in 6 mm steps
  // Absolute: the sensor 0.3 m below base_link at 5.3 m.
  EXPECT_NEAR(pressures[0], w.pressure, step);
}

TEST(Usbl, HorizontalErrorGrowsWithRangeAsTheSeedReports) {
  UsblConfig c = config().usbl;
  c.dropout = 0.0;
  UsblModel model(c, 99);
  FaultSet faults;
  const Truth t = truthAt(400.0, 250.0, -5.0, 1.0);  // deep water, far from the glacier
  const LakeWorld one = lake()->withTransponders({lake()->transponders().front()});
  std::vector<double> ex, ey;
  double range = 0.0;
  for (int i = 0; i < 3000; ++i) {
    proto::psimssb::UsblFix fix;
    Eigen::Vector3d truth_rel;
    ASSERT_TRUE(model.fix(t, one, faults, &fix, &truth_rel));
    ex.push_back(fix.x - truth_rel.x());
    ey.push_back(fix.y - truth_rel.y());
    range = truth_rel.norm();
    if (i == 0) {
      // The sentence parses back with a good checksum.
      const std::string s = proto::psimssb::encode(fix);
      bool checksum_bad = true;
      const auto parsed =
          proto::psimssb::PsimssbParser::parseSentence(s.substr(0, s.size() - 2), &checksum_bad);
      ASSERT_TRUE(parsed.has_value()) << s;
      EXPECT_FALSE(checksum_bad);
      EXPECT_NEAR(parsed->x, fix.x, 0.01);
      EXPECT_EQ(parsed->orientation, 'H');
    }
  }
  const double sigma = c.horizontal_sigma_base + c.horizontal_sigma_factor * range;
  EXPECT_GT(range, 400.0);
  EXPECT_NEAR(stdOf(ex), sigma, 0.05 * sigma);
  EXPECT_NEAR(stdOf(ey), sigma, 0.05 * sigma);
  EXPECT_NEAR(meanOf(ex), 0.0, 0.1 * sigma);
  // Silence: no fix at all; dropouts at the configured rate; fixes every 2-5 s.
  faults.set("usbl_silence", true, nullptr);
  proto::psimssb::UsblFix fix;
  EXPECT_FALSE(model.fix(t, one, faults, &fix));
  UsblModel timing(config().usbl, 5);
  std::vector<double> times;
  for (double time = 0.0; time < 600.0; time += 0.1) {
    if (timing.due(time)) times.push_back(time);
  }
  for (std::size_t i = 1; i < times.size(); ++i) {
    EXPECT_GE(times[i] - times[i - 1], 2.0 - 0.11);
    EXPECT_LE(times[i] - times[i - 1], 5.0 + 0.11);
  }
}

TEST(Usbl, FixLeavesAfterItsProcessingDelayCarryingItsTimeOfValidity) {
  UsblConfig c = config().usbl;
  c.dropout = 0.0;
  ASSERT_GT(c.delay_max, c.delay_min);
  UsblModel model(c, 11);
  FaultSet faults;
  const Truth t = truthAt(400.0, 250.0, -5.0, 1.0);
  double lo = 1e9, hi = -1e9, sum = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double d = model.deliveryDelay();
    lo = std::min(lo, d);
    hi = std::max(hi, d);
    sum += d;
  }
  EXPECT_GE(lo, c.delay_min);
  EXPECT_LE(hi, c.delay_max);
  EXPECT_NEAR(sum / n, 0.5 * (c.delay_min + c.delay_max), 0.02);
  EXPECT_LT(lo, c.delay_min + 0.02);  // uniform over the whole span
  EXPECT_GT(hi, c.delay_max - 0.02);
  // The sentence carries the time it was made (the instrument epoch is a UTC midnight).
  proto::psimssb::UsblFix fix;
  ASSERT_TRUE(model.fix(t, *lake(), faults, &fix));
  ASSERT_TRUE(fix.has_time);
  EXPECT_NEAR(proto::psimssb::resolveTimeOfDay(fix.utc_time_of_day, t.time + 0.5), t.time, 1e-6);
  // The delays have their own generator: the fixes' errors are those of the seed whatever the
  // delays drawn.
  UsblModel a(c, 21), b(c, 21);
  for (int i = 0; i < 5; ++i) b.deliveryDelay();
  proto::psimssb::UsblFix fa, fb;
  ASSERT_TRUE(a.fix(t, *lake(), faults, &fa));
  ASSERT_TRUE(b.fix(t, *lake(), faults, &fb));
  EXPECT_DOUBLE_EQ(fa.x, fb.x);
  EXPECT_DOUBLE_EQ(fa.y, fb.y);
  // The output queue: nothing leaves before delay_min, everything by delay_max, in order.
  UsblModel q(c, 31);
  q.queue(10.0, "first");
  q.queue(12.5, "second");
  EXPECT_TRUE(q.sentencesDue(10.0 + c.delay_min - 0.01).empty());
  EXPECT_EQ(q.sentencesDue(10.0 + c.delay_max), std::vector<std::string>{"first"});
  EXPECT_TRUE(q.sentencesDue(12.5 + c.delay_min - 0.01).empty());
  EXPECT_EQ(q.sentencesDue(12.5 + c.delay_max), std::vector<std::string>{"second"});
  EXPECT_TRUE(q.sentencesDue(100.0).empty());
}

TEST(Usbl, InterrogatesEachTransponderInTurn) {
  UsblConfig c = config().usbl;
  c.dropout = 0.0;
  c.horizontal_sigma_base = 1e-6;
  c.horizontal_sigma_factor = 1e-6;
  UsblModel model(c, 7);
  FaultSet faults;
  const Truth t = truthAt(-300.0, 50.0, -5.0, 0.4);
  const auto& transponders = lake()->transponders();
  ASSERT_GE(transponders.size(), 2u);
  for (std::size_t i = 0; i < 2 * transponders.size(); ++i) {
    const UsblTransponder& expected = transponders[i % transponders.size()];
    proto::psimssb::UsblFix fix;
    ASSERT_TRUE(model.fix(t, *lake(), faults, &fix));
    EXPECT_EQ(fix.transponder, expected.id);
    // Heading-up: the horizontal distance is that to this transponder.
    const Eigen::Vector3d head = t.state.position + t.state.orientation * c.mount;
    EXPECT_NEAR(std::hypot(fix.x, fix.y), (expected.position - head).head<2>().norm(), 1e-3);
  }
}

TEST(Usbl, MultipathNearTheGlacierFaceOffsetsTheFix) {
  UsblConfig c = config().usbl;
  c.dropout = 0.0;
  UsblModel model(c, 3);
  FaultSet faults;
  const Truth far = truthAt(400.0, 250.0, -5.0, 0.0);
  const Truth near = truthAt(-1200.0, 0.0, -5.0, M_PI);  // facing the face, 40 m off
  const LakeWorld one = lake()->withTransponders({lake()->transponders().front()});
  auto meanError = [&](const Truth& t) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int i = 0; i < 400; ++i) {
      proto::psimssb::UsblFix fix;
      Eigen::Vector3d rel;
      model.fix(t, one, faults, &fix, &rel);
      sum += Eigen::Vector2d(fix.x - rel.x(), fix.y - rel.y());
    }
    return Eigen::Vector2d(sum / 400.0);  // evaluate before `sum` goes out of scope
  };
  EXPECT_LT(meanError(far).norm(), 1.5);
  // Facing west, the wall is ahead: the fix is pulled forward (+Y) by ~multipath_offset.
  const Eigen::Vector2d e = meanError(near);
  EXPECT_NEAR(e.y(), c.multipath_offset, 3.0);
}

TEST(Altimeter, RangeToTheBottomAndDropouts) {
  const EmulatorConfig c = config();
  AltimeterModel model(c.altimeter, 2);
  FaultSet faults;
  const Eigen::Vector3d sonde(300.0, -100.0, -20.0);
  // The range is from the transducer face, offset_below_sonde under the sonde's pressure port.
  const double expected =
      sonde.z() - c.altimeter.offset_below_sonde - lake()->bottomZ(sonde.x(), sonde.y());
  const double depth = lake()->depthAt(sonde.x(), sonde.y());
  int echoes = 0;
  for (int i = 0; i < 500; ++i) {
    const double r = model.range(sonde, *lake(), faults);
    if (std::isfinite(r)) {
      ++echoes;
      EXPECT_NEAR(r, expected, 5.0 * c.altimeter.noise);
      // PA500 round trip.
      const std::string line = proto::pa500::encode(r);
      proto::pa500::Pa500Parser parser;
      std::vector<proto::pa500::RangeSample> out;
      parser.feed(reinterpret_cast<const std::uint8_t*>(line.data()), line.size(), out);
      ASSERT_EQ(out.size(), 1u);
      EXPECT_NEAR(out[0].range, r, 1e-3);
    }
  }
  const double p_drop =
      depth > c.altimeter.soft_bottom_depth ? c.altimeter.soft_bottom_dropout : 0.0;
  EXPECT_NEAR(echoes / 500.0, 1.0 - p_drop, 0.07);
  faults.set("altimeter_dropout", true, nullptr);
  EXPECT_TRUE(std::isnan(model.range(sonde, *lake(), faults)));
}

TEST(Sonde, RecordsTheWaterColumnAtTheSondeDepth) {
  const EmulatorConfig c = config();
  SondeModel model(c.sonde, 4);
  const VehicleState vehicle = truthAt(5.0, 0.0, -11.0, 0.0).state;
  const Eigen::Vector3d at = sondePosition(vehicle, 1.6, c.sonde.offset_below_hull);
  EXPECT_NEAR(at.z(), -12.3, 1e-9);
  const std::string line = model.encode(100.0, at, *lake());
  proto::sonde::SondeParser parser(model.format());
  std::vector<proto::sonde::SondeSample> out;
  parser.feed(reinterpret_cast<const std::uint8_t*>(line.data()), line.size(), out);
  ASSERT_EQ(out.size(), 1u) << line;
  const WaterProperties w = lake()->waterAt(12.3);
  EXPECT_NEAR(out[0].depth, 12.3, 1e-3);
  EXPECT_NEAR(out[0].temperature, w.temperature, 5.0 * c.sonde.temperature_noise + 1e-3);
  EXPECT_NEAR(out[0].conductivity, w.conductivity, 5.0 * c.sonde.conductivity_noise + 1e-3);
  EXPECT_NEAR(out[0].ph, w.ph, 5.0 * c.sonde.ph_noise + 1e-3);
  EXPECT_GT(out[0].time, 1.7e9);
}

std::string feed(SpoolerModel& m, const std::string& commands) {
  return m.handle(reinterpret_cast<const std::uint8_t*>(commands.data()), commands.size());
}

TEST(Spooler, CopleyDriveAnswersAndMovesTheCable) {
  const EmulatorConfig c = config();
  SpoolerModel m(c.spooler);
  // Velocity mode: 5000 counts/s = 0.05 m/s for 10 s.
  EXPECT_EQ(feed(m, "s r0x24 11\rs r0x2f 50000\r"), "ok\rok\r");
  for (int i = 0; i < 1000; ++i) {
    m.step(0.01);
  }
  EXPECT_NEAR(m.payout(), 0.5, 1e-6);
  EXPECT_EQ(feed(m, "g r0x32\r"), "v 50000\r");
  // The reply parses with the driver's parser, paired with its command.
  proto::copley::CopleyParser parser;
  parser.expect(proto::copley::getCommand(proto::copley::kRegActualCurrent));
  const std::string current = feed(
      m, proto::copley::encodeCommand(proto::copley::getCommand(proto::copley::kRegActualCurrent)));
  std::vector<proto::copley::Reply> replies;
  parser.feed(reinterpret_cast<const std::uint8_t*>(current.data()), current.size(), replies);
  ASSERT_EQ(replies.size(), 1u);
  proto::copley::DriveState state;
  EXPECT_TRUE(state.apply(replies[0]));
  EXPECT_NEAR(state.current, c.spooler.idle_current + c.spooler.current_per_speed * 0.05, 0.011);
  // Position mode: a trapezoidal move to 2 m at 0.1 m/s.
  EXPECT_EQ(feed(m, "s r0x24 21\rs r0xca 200000\rs r0xcb 100000\rs r0xcc 1000\rt 1\r"),
            "ok\rok\rok\rok\rok\r");
  for (int i = 0; i < 3000; ++i) {
    m.step(0.01);
  }
  EXPECT_NEAR(m.payout(), 2.0, 1e-9);
  EXPECT_EQ(feed(m, "g r0xa0\r"), "v 0\r");  // move finished
  EXPECT_EQ(feed(m, "bogus\r"), "e 3\r");
  // The sonde hangs at payout below the hull, and rests on the bottom when there is slack.
  VehicleState v = truthAt(300.0, -100.0, -5.0, 0.0).state;
  EXPECT_NEAR(sondePosition(v, 1.6, 0.5, 2.0, lake().get()).z(), -8.3, 1e-9);
  const Eigen::Vector3d on_bottom = sondePosition(v, 1.6, 0.5, 80.0, lake().get());
  EXPECT_NEAR(on_bottom.z(), lake()->bottomZ(300.0, -100.0), 1e-9);
}

TEST(SampleClock, OnTimeTimersGiveOneSampleEachOnTheGrid) {
  SampleClock clock(0.01, 100);
  // Timer callbacks 3 ms after each grid instant (the timer's phase), with some jitter.
  std::vector<double> all;
  for (int i = 0; i < 500; ++i) {
    const double now = 0.01 * i + 0.003 + ((i % 3) ? 0.0015 : 0.0);
    const auto due = clock.due(now);
    ASSERT_EQ(due.size(), 1u) << i;
    all.push_back(due[0]);
  }
  for (std::size_t i = 1; i < all.size(); ++i) EXPECT_NEAR(all[i] - all[i - 1], 0.01, 1e-12);
  EXPECT_EQ(clock.dropped(), 0u);
}

TEST(SampleClock, ALateTimerGetsEverySampleItOwes) {
  SampleClock clock(0.01, 100);
  EXPECT_EQ(clock.due(1.0).size(), 1u);
  // The callback comes 0.8 s late (roscpp then skips the missed periods): 80 samples are owed.
  const auto due = clock.due(1.8005);
  ASSERT_EQ(due.size(), 80u);
  EXPECT_NEAR(due.front(), 1.01, 1e-9);
  EXPECT_NEAR(due.back(), 1.80, 1e-9);
  EXPECT_TRUE(clock.due(1.805).empty());  // nothing new before the next instant
  EXPECT_EQ(clock.due(1.8105).size(), 1u);
  EXPECT_EQ(clock.dropped(), 0u);
}

TEST(SampleClock, ALongPauseIsCappedAndABackwardClockRestarts) {
  SampleClock clock(0.2, 5);
  clock.due(10.0);
  const auto due = clock.due(20.0);  // 50 owed, 5 kept: the newest
  ASSERT_EQ(due.size(), 5u);
  EXPECT_NEAR(due.front(), 19.2, 1e-9);
  EXPECT_NEAR(due.back(), 20.0, 1e-9);
  EXPECT_EQ(clock.dropped(), 45u);
  const auto restarted = clock.due(3.05);  // a bag looped, the sim restarted
  ASSERT_EQ(restarted.size(), 1u);
  EXPECT_NEAR(restarted[0], 3.0, 1e-9);
  EXPECT_THROW(SampleClock(0.0, 5), std::invalid_argument);
  EXPECT_THROW(SampleClock(0.1, 0), std::invalid_argument);
}

TEST(Sockets, TcpServerStreamsToAClientAndDropsItOnClose) {
  TcpServer server(45871);
  std::string error;
  ASSERT_TRUE(server.open(&error)) << error;
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(45871);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
  for (int i = 0; i < 100 && server.clients() == 0; ++i) {
    server.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(server.clients(), 1u);
  server.send(std::string("012.345m\r\n"));
  char buf[32] = {};
  const ssize_t n = ::recv(fd, buf, sizeof(buf), 0);
  ASSERT_EQ(n, 10);
  EXPECT_EQ(std::string(buf, 10), "012.345m\r\n");
  server.close();
  EXPECT_EQ(::recv(fd, buf, sizeof(buf), 0), 0);  // the device went away
  ::close(fd);
}

}  // namespace
}  // namespace emulators
}  // namespace endurance_sim
