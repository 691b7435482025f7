#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <string>

#include "endurance_common/command_line.h"
#include "endurance_common/params.h"
#include "endurance_common/yaml_params.h"

using endurance_common::checkRange;
using endurance_common::ParamError;
using endurance_common::ParamReader;
using endurance_common::ParamValue;
using endurance_common::Range;

namespace {

// A private namespace as a YAML file would load it: a winch config with one typo.
ParamValue winchTree() {
  std::map<std::string, ParamValue> usbl;
  usbl["gate_chi2"] = ParamValue::real(13.8);
  usbl["window_size"] = ParamValue::integer(8);
  std::map<std::string, ParamValue> root;
  root["max_velocity"] = ParamValue::real(0.5);
  root["max_acceleraton"] = ParamValue::real(0.2);  // typo of max_acceleration
  root["rate"] = ParamValue::integer(20);
  root["frame_id"] = ParamValue::text("spooler_link");
  root["enabled"] = ParamValue::boolean(true);
  root["usbl"] = ParamValue::map(usbl);
  root["offset"] =
      ParamValue::list({ParamValue::real(0.3), ParamValue::integer(0), ParamValue::real(-0.86)});
  return ParamValue::map(root);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Range, BoundsOpenAndClosedAndNeverNonFinite) {
  EXPECT_TRUE(Range::closed(0.0, 1.0).contains(0.0));
  EXPECT_TRUE(Range::closed(0.0, 1.0).contains(1.0));
  EXPECT_FALSE(Range::aboveTo(0.0, 1.0).contains(0.0));
  EXPECT_TRUE(Range::aboveTo(0.0, 1.0).contains(1.0));
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::atLeast(0.0).contains(1e9));
  EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(Range::atLeast(0.0).contains(std::numeric_limits<double>::infinity()));
  EXPECT_EQ(Range::aboveTo(0.0, 2.0).str("m/s"), "(0, 2] m/s");
  EXPECT_EQ(Range::atLeast(0.0).str("s"), ">= 0 s");
}

TEST(CheckRange, NamesTheFieldTheValueAndTheRange) {
  EXPECT_DOUBLE_EQ(checkRange("dvl max_speed", 2.0, 0.1, 20.0, "m/s"), 2.0);
  const std::string e = errorOf([] { checkRange("dvl max_speed", 30.0, 0.1, 20.0, "m/s"); });
  EXPECT_EQ(e, "dvl max_speed = 30 m/s outside [0.1, 20] m/s");
  try {
    checkRange("gate", std::nan(""), Range::positive());
    FAIL() << "NaN accepted";
  } catch (const ParamError& err) {
    EXPECT_EQ(err.field(), "gate");
  }
}

TEST(FirstViolation, ReportsTheFirstFieldOutsideItsRange) {
  using endurance_common::firstViolation;
  EXPECT_EQ(firstViolation({{"a", 1.0, 0.0, 2.0}, {"b", 0.5, Range::positive(), "m"}}), "");
  EXPECT_EQ(firstViolation(
                {{"a", 1.0, 0.0, 2.0}, {"b", 0.0, Range::positive(), "m"}, {"c", -1.0, 0.0, 1.0}},
                "estimator parameter "),
            "estimator parameter b = 0 m outside > 0 m");
}

TEST(ParamReader, ReadsTypedValuesAndNestedPaths) {
  ParamReader r(winchTree());
  EXPECT_DOUBLE_EQ(r.number("max_velocity", 1.0, Range::aboveTo(0.0, 2.0), "m/s"), 0.5);
  EXPECT_DOUBLE_EQ(r.number("usbl/gate_chi2", 9.0, 1.0, 1000.0), 13.8);
  EXPECT_EQ(r.integer("usbl/window_size", 4, 1, 100), 8);
  // An integer on the server is a valid number.
  EXPECT_DOUBLE_EQ(r.number("rate", 10.0, 1.0, 200.0, "Hz"), 20.0);
  EXPECT_EQ(r.frame("frame_id", "x"), "spooler_link");
  EXPECT_TRUE(r.flag("enabled", false));
  const std::vector<double> off = r.numbers("offset", {}, 3, Range::closed(-5.0, 5.0), "m");
  ASSERT_EQ(off.size(), 3u);
  EXPECT_DOUBLE_EQ(off[2], -0.86);
  // Absent keys give the fallback, which is range-checked like a given value.
  EXPECT_DOUBLE_EQ(r.number("timeout", 1.5, 0.1, 10.0, "s"), 1.5);
  EXPECT_NE(errorOf([&] { r.number("timeout2", -1.0, 0.1, 10.0, "s"); }).find("~timeout2"),
            std::string::npos);
}

TEST(ParamReader, ErrorsNameTheFieldAndWhatIsAllowed) {
  ParamReader r(winchTree());
  EXPECT_EQ(errorOf([&] { r.number("max_velocity", 1.0, Range::aboveTo(0.0, 0.4), "m/s"); }),
            "~max_velocity = 0.5 m/s outside (0, 0.4] m/s");
  EXPECT_EQ(errorOf([&] { r.number("frame_id", 1.0, 0.0, 1.0); }),
            "~frame_id must be a number, got a string");
  EXPECT_EQ(errorOf([&] { r.integer("max_velocity", 1, 0, 10); }),
            "~max_velocity must be an integer, got a number");
  EXPECT_EQ(errorOf([&] { r.integer("usbl/window_size", 1, 10, 20); }),
            "~usbl/window_size = 8 outside [10, 20]");
  EXPECT_EQ(errorOf([&] { r.requiredText("uri", "a device address"); }),
            "~uri is required (a device address)");
  EXPECT_EQ(errorOf([&] { r.numbers("offset", {}, 2, Range::any()); }),
            "~offset must list 2 numbers, got 3");
  EXPECT_EQ(errorOf([&] { r.numbers("offset", {}, 3, Range::closed(0.0, 1.0), "m"); }),
            "~offset[2] = -0.86 m outside [0, 1] m");
  EXPECT_NE(errorOf([&] {
              r.choice("frame_id", "", {"a", "b"});
            }).find("not one of: a, b"),
            std::string::npos);
  ParamReader slash(ParamValue::map({{"frame", ParamValue::text("/map")}}));
  EXPECT_NE(errorOf([&] { slash.frame("frame", "map"); }).find("leading '/'"), std::string::npos);
}

TEST(ParamReader, ListsTheKeysNobodyRead) {
  ParamReader r(winchTree(), "/spooler/");
  r.number("max_velocity", 1.0, 0.0, 2.0);
  r.number("max_acceleration", 0.1, 0.0, 1.0);  // the intended key: absent, so the default
  r.integer("rate", 10, 1, 200);
  r.raw("usbl");  // a subtree read as a whole
  r.markRead("enabled");
  const std::vector<std::string> unread = r.unread();
  ASSERT_EQ(unread.size(), 3u);
  EXPECT_EQ(unread[0], "frame_id");
  EXPECT_EQ(unread[1], "max_acceleraton");
  EXPECT_EQ(unread[2], "offset");
  const std::string msg = r.unreadMessage();
  EXPECT_NE(msg.find("/spooler/max_acceleraton"), std::string::npos) << msg;
  // A key read inside a subtree covers only itself.
  ParamReader partial(winchTree());
  partial.number("usbl/gate_chi2", 1.0, 0.0, 100.0);
  const std::vector<std::string> left = partial.unread();
  EXPECT_NE(std::find(left.begin(), left.end(), "usbl/window_size"), left.end());
  EXPECT_EQ(std::find(left.begin(), left.end(), "usbl/gate_chi2"), left.end());
}

TEST(YamlParams, AFileReadsLikeTheParameterServer) {
  const ParamValue tree =
      endurance_common::fromYaml(YAML::Load("name: grid_east\n"
                                            "transit: {depth: 5, speed: 0.5}\n"
                                            "points:\n"
                                            "  - {x: 100.0, y: -20, images: true, label: '7'}\n"
                                            "spacing: 1e2\n"));
  ParamReader r(tree, "mission.yaml: ");
  EXPECT_EQ(r.text("name", ""), "grid_east");
  EXPECT_DOUBLE_EQ(r.number("transit/depth", 0.0, 3.0, 12.0, "m"), 5.0);
  EXPECT_DOUBLE_EQ(r.number("spacing", 0.0, 10.0, 500.0, "m"), 100.0);
  const ParamValue* points = r.raw("points");
  ASSERT_NE(points, nullptr);
  ASSERT_EQ(points->items().size(), 1u);
  const ParamValue& p = points->items()[0];
  EXPECT_EQ(p.find("y")->type(), ParamValue::Type::kInt);
  EXPECT_EQ(p.find("x")->type(), ParamValue::Type::kDouble);
  EXPECT_TRUE(p.find("images")->asBool());
  EXPECT_EQ(p.find("label")->type(), ParamValue::Type::kString);  // quoted: stays a string
  EXPECT_EQ(r.unreadMessage().find("transit/speed") != std::string::npos, true);
}

TEST(YamlParams, MalformedYamlNamesTheFile) {
  const std::string path = testing::TempDir() + "/bad_mission.yaml";
  {
    std::ofstream f(path);
    f << "points: [ {x: 1, y: 2\n";
  }
  try {
    endurance_common::loadYamlFile(path);
    FAIL() << "malformed YAML accepted";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_mission.yaml: not valid YAML"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(endurance_common::loadYamlFile(path + ".missing"), ParamError);
}

TEST(CommandLine, FullNamesTypedValuesNoStrayWords) {
  namespace po = boost::program_options;
  int runs = 0;
  po::options_description options("t");
  options.add_options()("runs", po::value(&runs), "n")("rate", po::value<double>(), "hz");
  auto parse = [&](std::vector<std::string> words) {
    std::vector<char*> argv;
    static std::string name = "tool";
    argv.push_back(&name[0]);
    for (std::string& w : words) argv.push_back(&w[0]);
    po::variables_map vm;
    return endurance_common::parseCommandLine(static_cast<int>(argv.size()), argv.data(), options,
                                              &vm);
  };
  EXPECT_EQ(parse({"--runs", "5"}), "");
  EXPECT_EQ(runs, 5);
  EXPECT_NE(parse({"--runs", "3x"}).find("--runs"), std::string::npos);  // never atoi's 3
  EXPECT_NE(parse({"--ru", "3"}), "");                                   // no abbreviations
  EXPECT_NE(parse({"stray"}), "");
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
