// The ESRI ASCII grid reader: layout (south first), corner/centre origins, NODATA, and an error
// naming the file, the field or value, its line and what is allowed for each kind of bad file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "endurance_common/esri_grid.h"

namespace {

using endurance_common::EsriGrid;
using endurance_common::EsriGridError;
using endurance_common::EsriGridLimits;
using endurance_common::readEsriGrid;

class EsriGridTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/endurance_esri_grid_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
    path_ = dir_ + "/grid.asc";
  }
  void TearDown() override {
    std::remove(path_.c_str());
    rmdir(dir_.c_str());
  }
  const std::string& write(const std::string& text) {
    std::ofstream(path_) << text;
    return path_;
  }
  // The error of reading `text` ("" when it reads).
  std::string errorOf(const std::string& text, const EsriGridLimits& limits = {}) {
    try {
      readEsriGrid(write(text), limits);
    } catch (const EsriGridError& e) {
      EXPECT_EQ(e.file(), path_);
      return e.what();
    }
    return "";
  }
  std::string dir_, path_;
};

TEST_F(EsriGridTest, ReadsSouthFirstWithNodata) {
  const EsriGrid g = readEsriGrid(
      write("NCOLS 3\nnrows 2\nxllcorner -15\nyllcorner 0\ncellsize 10\nNODATA_value -9999\n"
            "1 2 3\n4 -9999 6\n"));
  EXPECT_EQ(g.ncols, 3);
  EXPECT_EQ(g.nrows, 2);
  EXPECT_DOUBLE_EQ(g.x0, -10.0);  // corner + half a cell
  EXPECT_DOUBLE_EQ(g.y0, 5.0);
  EXPECT_DOUBLE_EQ(g.xMax(), 10.0);
  EXPECT_DOUBLE_EQ(g.yMax(), 15.0);
  // Row 0 is the south row: the file's last line.
  EXPECT_DOUBLE_EQ(g.node(0, 0), 4.0);
  EXPECT_DOUBLE_EQ(g.node(1, 0), 0.0);  // NODATA -> nodata_fill
  EXPECT_TRUE(g.is_nodata[1]);
  EXPECT_FALSE(g.is_nodata[0]);
  EXPECT_DOUBLE_EQ(g.node(2, 1), 3.0);
}

TEST_F(EsriGridTest, CentreOriginAndValuesAcrossLines) {
  const EsriGrid g = readEsriGrid(
      write("ncols 2\nnrows 2\nxllcenter 100\nyllcenter -50\ncellsize 2.5\n7 8\n\n9\n10\n"));
  EXPECT_DOUBLE_EQ(g.x0, 100.0);
  EXPECT_DOUBLE_EQ(g.y0, -50.0);
  EXPECT_FALSE(g.has_nodata);
  EXPECT_DOUBLE_EQ(g.node(0, 0), 9.0);
  EXPECT_DOUBLE_EQ(g.node(1, 0), 10.0);
  EXPECT_DOUBLE_EQ(g.node(0, 1), 7.0);
}

TEST_F(EsriGridTest, CannotOpen) {
  try {
    readEsriGrid(dir_ + "/none.asc");
    FAIL() << "expected EsriGridError";
  } catch (const EsriGridError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("none.asc"), std::string::npos) << m;
    EXPECT_NE(m.find("cannot open"), std::string::npos) << m;
  }
}

TEST_F(EsriGridTest, HeaderErrorsNameTheField) {
  std::string m = errorOf("ncols 3\nxllcenter 0\nyllcenter 0\ncellsize 10\n1 2 3\n1 2 3\n");
  EXPECT_NE(m.find("grid.asc"), std::string::npos) << m;
  EXPECT_NE(m.find("header field 'nrows' is missing"), std::string::npos) << m;
  m = errorOf("ncols 2.5\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 10\n1 2\n1 2\n");
  EXPECT_NE(m.find("'ncols' (line 1) = 2.5: expected an integer in [2, 4000]"), std::string::npos)
      << m;
  m = errorOf("ncols 2\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize -1\n1 2\n1 2\n");
  EXPECT_NE(m.find("'cellsize' (line 5) = -1: expected a number in (0, 1000] m"), std::string::npos)
      << m;
  m = errorOf("ncols 2\nnrows 2\nxllcenter west\nyllcenter 0\ncellsize 1\n1 2\n1 2\n");
  EXPECT_NE(m.find("'xllcenter' (line 3): expected a number after the key"), std::string::npos)
      << m;
  m = errorOf("ncols 2\nnrows 2\nyllcenter 0\ncellsize 1\n1 2\n1 2\n");
  EXPECT_NE(m.find("'xllcorner' is missing"), std::string::npos) << m;
}

TEST_F(EsriGridTest, ValueErrorsNameRowColumnAndLine) {
  const std::string head = "ncols 3\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 10\n";
  std::string m = errorOf(head + "1 2 3\n4 -5 6\n");
  EXPECT_NE(m.find("value at row 1, column 1 (line 7, '-5')"), std::string::npos) << m;
  EXPECT_NE(m.find("expected a water depth in [0, 2000] m (positive down)"), std::string::npos)
      << m;
  m = errorOf(head + "1 2 3\n4 abc 6\n");
  EXPECT_NE(m.find("'abc'"), std::string::npos) << m;
  m = errorOf(head + "1 2 3\n4 nan 6\n");
  EXPECT_NE(m.find("row 1, column 1"), std::string::npos) << m;
  m = errorOf(head + "1 2 3\n4 5\n");
  EXPECT_NE(m.find("grid size mismatch"), std::string::npos) << m;
  EXPECT_NE(m.find("= 6 values, the file has 5"), std::string::npos) << m;
  m = errorOf(head + "1 2 3\n4 5 6 7\n");
  EXPECT_NE(m.find("the file has 7"), std::string::npos) << m;
}

TEST_F(EsriGridTest, LimitsAreTheCallers) {
  EsriGridLimits limits;
  limits.min_value = -100.0;
  limits.max_value = 100.0;
  limits.what = "an elevation";
  limits.note = "";
  limits.nodata_fill = -1.0;
  const std::string text =
      "ncols 2\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 1\nnodata_value 9\n-3 9\n1 2\n";
  const EsriGrid g = readEsriGrid(write(text), limits);
  EXPECT_DOUBLE_EQ(g.node(0, 1), -3.0);
  EXPECT_DOUBLE_EQ(g.node(1, 1), -1.0);
  limits.max_value = 1.5;
  const std::string m = errorOf(text, limits);
  EXPECT_NE(m.find("expected an elevation in [-100, 1.5] m or NODATA_value"), std::string::npos)
      << m;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
