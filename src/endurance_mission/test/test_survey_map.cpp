// SurveyMap: the distance transform against brute force on synthetic grids, the glacier's signed
// distance, the world file's errors, and the shipped lake (config/lake/west_lake_bonney.yaml).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "endurance_common/esri_grid.h"
#include "endurance_common/params.h"
#include "endurance_mission/survey_map.h"

namespace {

using endurance_common::EsriGrid;
using endurance_common::ParamError;
using endurance_mission::SurveyMap;

// A grid of `rows` strings (north first), '.' = 10 m of water, '#' = land (0), 'n' = NODATA.
std::string gridText(const std::vector<std::string>& rows, double x0 = 0.0, double y0 = 0.0) {
  std::string s = "ncols " + std::to_string(rows[0].size()) + "\nnrows " +
                  std::to_string(rows.size()) + "\nxllcenter " + std::to_string(x0) +
                  "\nyllcenter " + std::to_string(y0) + "\ncellsize 10\nNODATA_value -9999\n";
  for (const std::string& r : rows) {
    for (char ch : r) s += ch == '.' ? "10 " : ch == '#' ? "0 " : "-9999 ";
    s += "\n";
  }
  return s;
}

class SurveyMapFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/endurance_survey_map_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    write("grid.asc", gridText({".....", ".....", ".....", ".....", "....."}, -20.0, -20.0));
    world_ = {
        "name: test_lake",
        "bathymetry: {file: grid.asc}",
        "ice: {freeboard: 0.3, mean_draft: 3.2}",
        "melt_hole: {centre: [0.0, 0.0], radius: 1.0}",
        "glacier_face: {vertices: [[-15.0, -20.0], [-15.0, 20.0]], top: 20.0}",
        "water_column: {file: not_read.csv}",
    };
  }
  void TearDown() override {
    for (const char* f : {"world.yaml", "grid.asc"}) std::remove((dir_ + "/" + f).c_str());
    rmdir(dir_.c_str());
  }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name) << text;
  }
  std::string worldPath() {
    std::string text;
    for (const std::string& l : world_) text += l + "\n";
    write("world.yaml", text);
    return dir_ + "/world.yaml";
  }
  std::string loadError() {
    try {
      SurveyMap::load(worldPath());
    } catch (const ParamError& e) {
      return e.what();
    }
    return "";
  }
  std::string dir_;
  std::vector<std::string> world_;
};

SurveyMap mapOf(const std::vector<std::string>& rows, const std::string& dir) {
  const std::string path = dir + "/grid.asc";
  std::ofstream(path) << gridText(rows);
  return SurveyMap(endurance_common::readEsriGrid(path), Eigen::Vector2d(0, 0), 3.0, {});
}

// [m] distance from node (c, r) to the nearest dry node, the ring outside the grid counting dry.
double bruteForceMargin(const EsriGrid& g, int c, int r) {
  double best = std::numeric_limits<double>::infinity();
  for (int rr = -1; rr <= g.nrows; ++rr) {
    for (int cc = -1; cc <= g.ncols; ++cc) {
      const bool outside = rr < 0 || cc < 0 || rr >= g.nrows || cc >= g.ncols;
      if (outside || !(g.node(cc, rr) > 0.0)) {
        best = std::min(best, std::hypot(cc - c, rr - r) * g.cell);
      }
    }
  }
  return best;
}

TEST_F(SurveyMapFiles, DistanceTransformIsExactAtNodes) {
  const SurveyMap m = mapOf(
      {
          "....................",
          "....#...............",
          "....##..........n...",
          "....................",
          "...........###......",
          "..........#####.....",
          "....................",
          "#...................",
          "....................",
          "....................",
          "..................##",
      },
      dir_);
  const EsriGrid& g = m.grid();
  for (int r = 0; r < g.nrows; ++r) {
    for (int c = 0; c < g.ncols; ++c) {
      ASSERT_NEAR(m.marginAtNode(c, r), bruteForceMargin(g, c, r), 1e-9)
          << "node col " << c << " row " << r;
    }
  }
}

TEST_F(SurveyMapFiles, MarginBetweenNodesAndOnLand) {
  // One dry column in the middle of a 9 x 5 grid (x 0..80, y 0..40): x = 40.
  const SurveyMap m =
      mapOf({"....#....", "....#....", "....#....", "....#....", "....#...."}, dir_);
  EXPECT_NEAR(m.marginDistance({20.0, 20.0}), 20.0, 1e-9);  // 2 cells from the dry column
  EXPECT_NEAR(m.marginDistance({25.0, 20.0}), 15.0, 1e-9);  // bilinear between nodes
  EXPECT_NEAR(m.marginDistance({0.0, 20.0}), 10.0, 1e-9);   // grid edge: the ring outside
  EXPECT_DOUBLE_EQ(m.marginDistance({40.0, 20.0}), 0.0);    // on the dry node
  EXPECT_DOUBLE_EQ(m.marginDistance({-5.0, 20.0}), 0.0);    // off the map
  EXPECT_DOUBLE_EQ(m.depthAt({-5.0, 20.0}), 0.0);
  EXPECT_NEAR(m.depthAt({35.0, 20.0}), 5.0, 1e-9);
  EXPECT_EQ(m.glacierDistance({20.0, 20.0}), std::numeric_limits<double>::infinity());
}

TEST_F(SurveyMapFiles, NodataIsDry) {
  const SurveyMap m = mapOf({".....", ".....", "..n..", ".....", "....."}, dir_);
  EXPECT_DOUBLE_EQ(m.depthAt({20.0, 20.0}), 0.0);
  EXPECT_DOUBLE_EQ(m.marginDistance({20.0, 20.0}), 0.0);
  EXPECT_NEAR(m.marginAtNode(1, 2), 10.0, 1e-9);
}

TEST_F(SurveyMapFiles, LoadsAWorldAndItsGlacier) {
  const SurveyMap m = SurveyMap::load(worldPath());
  EXPECT_DOUBLE_EQ(m.iceDraft(), 3.2);
  EXPECT_EQ(m.hole(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_NEAR(m.depthAt({0.0, 0.0}), 10.0, 1e-9);
  EXPECT_NEAR(m.marginDistance({0.0, 0.0}), 30.0, 1e-9);  // 3 cells to the ring outside
  EXPECT_NEAR(m.glacierDistance({0.0, 5.0}), 15.0, 1e-9);
  EXPECT_NEAR(m.glacierSignedDistance({-18.0, 5.0}), -3.0, 1e-9);  // the glacier side
  EXPECT_DOUBLE_EQ(m.glacierDistance({-18.0, 5.0}), 0.0);
  EXPECT_NEAR(m.glacierDistance({5.0, 100.0}), 20.0, 1e-9);  // the end segment as a ray
}

TEST_F(SurveyMapFiles, MissingOrInvalidFieldsAreNamed) {
  world_[2] = "ice: {freeboard: 0.3}";
  std::string m = loadError();
  EXPECT_NE(m.find("world.yaml: ice/mean_draft is required (a number, [0.1, 20] m)"),
            std::string::npos)
      << m;
  world_[2] = "ice: {mean_draft: 30.0}";
  m = loadError();
  EXPECT_NE(m.find("ice/mean_draft = 30 m outside [0.1, 20] m"), std::string::npos) << m;
  world_[2] = "ice: {mean_draft: 3.2}";
  world_[3] = "melt_hole: {radius: 1.0}";
  m = loadError();
  EXPECT_NE(m.find("melt_hole/centre is required"), std::string::npos) << m;
  world_[3] = "melt_hole: {centre: [0.0]}";
  m = loadError();
  EXPECT_NE(m.find("melt_hole/centre must list 2 numbers"), std::string::npos) << m;
  world_[3] = "melt_hole: {centre: [500.0, 0.0]}";
  m = loadError();
  EXPECT_NE(m.find("melt_hole/centre = [500, 0] must lie inside the bathymetry grid"),
            std::string::npos)
      << m;
  world_[3] = "melt_hole: {centre: [0.0, 0.0]}";
  world_[4] = "glacier_face: {top: 20.0}";
  m = loadError();
  EXPECT_NE(m.find("glacier_face/vertices is required"), std::string::npos) << m;
  world_[4] = "glacier_face: {vertices: [[-15.0, -20.0], [-15.0]]}";
  m = loadError();
  EXPECT_NE(m.find("glacier_face/vertices[1] must be [x, y]"), std::string::npos) << m;
  world_[4] = "glacier_face: {vertices: [[-15.0, -20.0], [-15.0, -20.0]]}";
  m = loadError();
  EXPECT_NE(m.find("glacier_face/vertices[1] must be distinct"), std::string::npos) << m;
  world_[4] = "glacier_face: {vertices: [[-15.0, -20.0], [-15.0, 20.0]]}";
  world_[1] = "bathymetry: {}";
  m = loadError();
  EXPECT_NE(m.find("bathymetry/file is required"), std::string::npos) << m;
  world_[1] = "bathymetry: {file: missing.asc}";
  m = loadError();
  EXPECT_NE(m.find("missing.asc: cannot open"), std::string::npos) << m;
}

TEST_F(SurveyMapFiles, GridErrorsNameTheGridAndTheWorld) {
  write("grid.asc", "ncols 2\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 10\n1 2\n3 -4\n");
  const std::string m = loadError();
  EXPECT_NE(m.find("world.yaml: bathymetry/file"), std::string::npos) << m;
  EXPECT_NE(m.find("grid.asc: value at row 1, column 1 (line 7, '-4')"), std::string::npos) << m;
}

TEST_F(SurveyMapFiles, MissingWorldFile) {
  try {
    SurveyMap::load(dir_ + "/none.yaml");
    FAIL() << "expected ParamError";
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("none.yaml: cannot be read"), std::string::npos)
        << e.what();
  }
}

// The shipped lake.
TEST(ShippedLake, LoadsWithTheSimulatorsGrid) {
  const SurveyMap m = SurveyMap::load(ENDURANCE_WORLD_YAML);
  const EsriGrid& g = m.grid();
  EXPECT_EQ(g.ncols, 301);
  EXPECT_EQ(g.nrows, 151);
  EXPECT_DOUBLE_EQ(g.cell, 10.0);
  EXPECT_EQ(m.hole(), Eigen::Vector2d(0.0, 0.0));
  EXPECT_DOUBLE_EQ(m.iceDraft(), 3.2);
  EXPECT_NEAR(m.depthAt({0.0, 0.0}), 39.23, 1e-9);  // the grid's node at the hole
  // Near y = 0 the face is the segment (-1240, -60) -> (-1246, 300): the perpendicular distance.
  const Eigen::Vector2d a(-1240.0, -60.0), b(-1246.0, 300.0);
  const auto perpendicular = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d ab = b - a, ap = p - a;
    return std::abs(ab.x() * ap.y() - ab.y() * ap.x()) / ab.norm();
  };
  EXPECT_NEAR(m.glacierDistance({0.0, 0.0}), perpendicular({0.0, 0.0}), 1e-9);
  EXPECT_NEAR(m.glacierDistance({-1200.0, 0.0}), perpendicular({-1200.0, 0.0}), 1e-9);
  EXPECT_NEAR(m.glacierDistance({-1200.0, 0.0}), 41.0, 0.1);
  EXPECT_DOUBLE_EQ(m.glacierDistance({-1300.0, 0.0}), 0.0);
  EXPECT_NEAR(m.glacierSignedDistance({-1300.0, 0.0}), -perpendicular({-1300.0, 0.0}), 1e-9);
  // The south shore below the hole: the water ends between y = -650 and -700.
  EXPECT_GT(m.marginDistance({0.0, 0.0}), 500.0);
  EXPECT_LT(m.marginDistance({0.0, -640.0}), 30.0);
  EXPECT_DOUBLE_EQ(m.marginDistance({0.0, -740.0}), 0.0);
}

TEST(ShippedLake, MarginWithinAFractionOfACellOfTheTrueDistance) {
  const SurveyMap m = SurveyMap::load(ENDURANCE_WORLD_YAML);
  const EsriGrid& g = m.grid();
  std::vector<Eigen::Vector2d> dry;
  for (int r = -1; r <= g.nrows; ++r) {
    for (int c = -1; c <= g.ncols; ++c) {
      const bool outside = r < 0 || c < 0 || r >= g.nrows || c >= g.ncols;
      if (outside || !(g.node(c, r) > 0.0)) dry.emplace_back(g.x0 + c * g.cell, g.y0 + r * g.cell);
    }
  }
  int checked = 0;
  for (double x = -1450.0; x < 1450.0; x += 97.3) {
    for (double y = -700.0; y < 700.0; y += 41.7) {
      const Eigen::Vector2d p(x, y);
      if (!(m.depthAt(p) > 0.0)) continue;
      double best = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& d : dry) best = std::min(best, (d - p).norm());
      ASSERT_NEAR(m.marginDistance(p), best, 0.71 * g.cell) << "at " << x << ", " << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

}  // namespace
