// Parameter trees from YAML (params.h) and the filter's configuration read from them: the files
// the launch files load give the configuration the nodelet gets from the parameter server; keys
// nobody reads are reported, and range errors name the field.
#include "endurance_nav/params.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "endurance_nav/ros_interface.h"

namespace endurance_nav {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/endurance_nav_params_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Params, YamlFilesMergeLikeRosparamLoad) {
  const std::string a = writeTemp("a.yaml",
                                  "odom: {drift_fraction: 0.002, dvl_sigma: 0.003}\n"
                                  "usbl: {window_size: 8, reflectors: [[[0, 0], [1, 1]]]}\n"
                                  "name: first\nflag: true\n");
  const std::string b = writeTemp("b.yaml",
                                  "odom: {drift_fraction: 0.0005}\n"
                                  "usbl: {window_size: 6}\nname: 'second'\n");
  using endurance_common::ParamValue;
  const ParamValue tree = paramsFromYamlFiles({a, b});
  const ParamValue* drift = tree.find("odom/drift_fraction");
  ASSERT_NE(drift, nullptr);
  EXPECT_EQ(drift->type(), ParamValue::Type::kDouble);
  EXPECT_DOUBLE_EQ(drift->asDouble(), 0.0005);      // overridden
  EXPECT_NE(tree.find("odom/dvl_sigma"), nullptr);  // kept
  const ParamValue* window = tree.find("usbl/window_size");
  ASSERT_NE(window, nullptr);
  EXPECT_EQ(window->type(), ParamValue::Type::kInt);
  EXPECT_EQ(tree.find("usbl/reflectors")->type(), ParamValue::Type::kList);
  EXPECT_EQ(tree.find("flag")->type(), ParamValue::Type::kBool);
  EXPECT_EQ(tree.find("name")->asString(), "second");
  EXPECT_EQ(tree.find("odom/missing"), nullptr);
  EXPECT_EQ(tree.find("name/below_a_scalar"), nullptr);

  ParamValue t = tree;
  setParam(&t, "water/ts_csv", ParamValue::text("/x.csv"));
  setParam(&t, "odom/dvl_sigma", ParamValue::real(0.01));
  ASSERT_NE(t.find("water/ts_csv"), nullptr);
  EXPECT_DOUBLE_EQ(t.find("odom/dvl_sigma")->asDouble(), 0.01);
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(Params, MissingOrMalformedFilesNameTheFile) {
  try {
    paramsFromYamlFiles({"/nonexistent/nav.yaml"});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/nav.yaml"), std::string::npos) << e.what();
  }
  const std::string bad = writeTemp("bad.yaml", "odom: {drift_fraction: [1, 2\n");
  try {
    paramsFromYamlFiles({bad});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  std::remove(bad.c_str());
}

TEST(Params, LoadConfigFromYamlNamesTheBadParameter) {
  const std::string ok = writeTemp("ok.yaml",
                                   "odom: {drift_fraction: 0.001}\n"
                                   "usbl: {heading_error_sigma: 0.04, reflector_clearance: 25.0,\n"
                                   "       reflectors: [[[-10, -10], [-10, 10], [-12, 30]]]}\n"
                                   "transponders: {B01: usbl_transponder, B02: far_transponder}\n"
                                   "initial_position: [1.0, 2.0, -3.0]\n");
  Mounting mounting = defaultMounting();
  RosFrames frames;
  const NavFilterConfig c = loadConfig(paramsFromYamlFiles({ok}), &mounting, &frames);
  EXPECT_DOUBLE_EQ(c.odom.drift_fraction, 0.001);
  EXPECT_DOUBLE_EQ(c.usbl.heading_error_sigma, 0.04);
  ASSERT_EQ(c.usbl.reflectors.size(), 2u);  // a polyline of 3 points: 2 segments
  EXPECT_DOUBLE_EQ(c.usbl.reflectors[1].clearance, 25.0);
  EXPECT_EQ(c.initial_position, Eigen::Vector3d(1.0, 2.0, -3.0));
  ASSERT_EQ(frames.transponders.size(), 2u);
  EXPECT_EQ(frames.transponders[1].second, "far_transponder");

  const std::string bad = writeTemp("range.yaml", "usbl: {heading_error_sigma: 2.0}\n");
  try {
    loadConfig(paramsFromYamlFiles({bad}), &mounting, &frames);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("~usbl/heading_error_sigma"), std::string::npos) << m;
    EXPECT_NE(m.find("[0, 0.5] rad"), std::string::npos) << m;
  }
  const std::string type = writeTemp("type.yaml", "usbl: {window_size: 6.5}\n");
  try {
    loadConfig(paramsFromYamlFiles({type}), &mounting, &frames);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("~usbl/window_size must be an integer"), std::string::npos)
        << e.what();
  }
  for (const auto& f : {ok, bad, type}) std::remove(f.c_str());
}

TEST(Params, UnknownKeysAreReportedAndRangeErrorsNameTheField) {
  // A typo in a YAML file must not silently become the default: the loader marks what it reads,
  // the rest is reported (the nodelet warns with endurance_common::warnUnread).
  const std::string typo = writeTemp("typo.yaml",
                                     "usbl: {gate_chi2: 12.0, gate_chii2: 20.0}\n"
                                     "odom: {drift_fraction: 0.001}\n"
                                     "initial_positon: [1.0, 2.0, -3.0]\n");
  endurance_common::ParamReader params(paramsFromYamlFiles({typo}));
  Mounting mounting = defaultMounting();
  RosFrames frames;
  const NavFilterConfig c = loadConfig(params, &mounting, &frames);
  EXPECT_DOUBLE_EQ(c.usbl.gate_chi2, 12.0);
  EXPECT_EQ(params.unread(), (std::vector<std::string>{"initial_positon", "usbl/gate_chii2"}));
  EXPECT_NE(params.unreadMessage().find("~usbl/gate_chii2"), std::string::npos)
      << params.unreadMessage();

  const std::string range = writeTemp("out_of_range.yaml", "odom: {drift_fraction: 0.9}\n");
  try {
    endurance_common::ParamReader bad(paramsFromYamlFiles({range}));
    loadConfig(bad, &mounting, &frames);
    FAIL() << "no exception";
  } catch (const endurance_common::ParamError& e) {
    EXPECT_EQ(e.field(), "~odom/drift_fraction");
    EXPECT_NE(std::string(e.what()).find("~odom/drift_fraction = 0.9 outside [0, 0.5]"),
              std::string::npos)
        << e.what();
  }
  for (const auto& f : {typo, range}) std::remove(f.c_str());
}

TEST(Params, EveryKeyOfTheShippedFilesIsRead) {
  // The package's documented defaults and the lake's settings, as launch/navigation.launch loads
  // them, leave nothing unread once the filter and the nodelet have read their parameters
  // (diagnostic_period, read by diagnostic_updater, is not in them).
  endurance_common::ParamReader params(
      paramsFromYamlFiles({std::string(NAV_CONFIG_DIR) + "/nav_filter.yaml",
                           std::string(NAV_CONFIG_DIR) + "/../../../config/navigation.yaml"}));
  Mounting mounting = defaultMounting();
  RosFrames frames;
  loadConfig(params, &mounting, &frames);
  const NodeletParams p = loadNodeletParams(params);
  EXPECT_TRUE(p.publish_tf);
  EXPECT_DOUBLE_EQ(p.checkpoint_period, 0.2);  // config/navigation.yaml overrides the 1 s default
  EXPECT_TRUE(params.unread().empty()) << params.unreadMessage();
}

}  // namespace
}  // namespace endurance_nav
