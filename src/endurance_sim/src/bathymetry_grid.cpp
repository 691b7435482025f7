#include "endurance_sim/bathymetry_grid.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "endurance_sim/config_error.h"

namespace endurance_sim {

namespace {

// Largest credible lake depth and grid size: anything beyond is a corrupt file.
constexpr double kMaxDepth = 2000.0;  // [m]
constexpr int kMaxNodes = 4000;       // per side

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

BathymetryGrid BathymetryGrid::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ConfigError(path + ": cannot open bathymetry grid (expected an ESRI ASCII grid file)");
  }
  const std::string expected_header =
      "an ESRI ASCII grid header: ncols, nrows, xllcenter|xllcorner, yllcenter|yllcorner, "
      "cellsize, [NODATA_value]";
  std::map<std::string, double> header;
  std::string line;
  std::streampos data_start = in.tellg();
  int line_no = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key.empty() || !std::isalpha(static_cast<unsigned char>(key[0]))) {
      break;  // first data row
    }
    ++line_no;
    double value = 0.0;
    if (!(ls >> value)) {
      throw ConfigError(path + ": header field '" + key + "' (line " + std::to_string(line_no) +
                        "): expected a number after the key");
    }
    header[lower(key)] = value;
    data_start = in.tellg();
  }
  auto need = [&](const std::string& key) {
    auto it = header.find(key);
    if (it == header.end()) {
      throw ConfigError(path + ": header field '" + key + "' is missing; expected " +
                        expected_header);
    }
    return it->second;
  };
  const double ncols_d = need("ncols");
  const double nrows_d = need("nrows");
  if (ncols_d != std::floor(ncols_d) || ncols_d < 2 || ncols_d > kMaxNodes ||
      nrows_d != std::floor(nrows_d) || nrows_d < 2 || nrows_d > kMaxNodes) {
    throw ConfigError(path + ": header fields 'ncols'/'nrows': expected integers in [2, " +
                      std::to_string(kMaxNodes) + "]");
  }
  const int ncols = static_cast<int>(ncols_d);
  const int nrows = static_cast<int>(nrows_d);
  const double cell = need("cellsize");
  if (!(cell > 0.0) || cell > 1000.0) {
    throw ConfigError(path + ": header field 'cellsize': expected a number in (0, 1000] m");
  }
  double x0 = 0.0;
  double y0 = 0.0;
  if (header.count("xllcenter")) {
    x0 = header["xllcenter"];
  } else {
    x0 = need("xllcorner") + 0.5 * cell;
  }
  if (header.count("yllcenter")) {
    y0 = header["yllcenter"];
  } else {
    y0 = need("yllcorner") + 0.5 * cell;
  }
  const bool has_nodata = header.count("nodata_value") > 0;
  const double nodata = has_nodata ? header["nodata_value"] : 0.0;

  in.clear();
  in.seekg(data_start);
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(ncols) * nrows);
  std::string token;
  while (in >> token) {
    double v = 0.0;
    try {
      std::size_t used = 0;
      v = std::stod(token, &used);
      if (used != token.size()) {
        throw std::invalid_argument(token);
      }
    } catch (const std::exception&) {
      throw ConfigError(path + ": value " + std::to_string(values.size()) + " ('" + token +
                        "'): expected a water depth in [0, " + std::to_string(kMaxDepth) +
                        "] m or NODATA_value");
    }
    if (has_nodata && v == nodata) {
      v = 0.0;
    } else if (!std::isfinite(v) || v < 0.0 || v > kMaxDepth) {
      const std::size_t i = values.size();
      throw ConfigError(path + ": value at row " + std::to_string(i / ncols) + ", column " +
                        std::to_string(i % ncols) + " (" + token +
                        "): expected a water depth in [0, " + std::to_string(kMaxDepth) +
                        "] m (positive down) or NODATA_value");
    }
    values.push_back(v);
  }
  const std::size_t expected_count = static_cast<std::size_t>(ncols) * nrows;
  if (values.size() != expected_count) {
    throw ConfigError(path + ": grid size mismatch: header says ncols " + std::to_string(ncols) +
                      " x nrows " + std::to_string(nrows) + " = " + std::to_string(expected_count) +
                      " values, the file has " + std::to_string(values.size()));
  }
  // ESRI order is north first; store south first so that row index grows with y.
  std::vector<double> south_first(expected_count);
  for (int r = 0; r < nrows; ++r) {
    std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(r) * ncols, ncols,
                south_first.begin() + static_cast<std::ptrdiff_t>(nrows - 1 - r) * ncols);
  }
  return BathymetryGrid(ncols, nrows, x0, y0, cell, std::move(south_first));
}

BathymetryGrid::BathymetryGrid(int ncols, int nrows, double x0, double y0, double cell,
                               std::vector<double> depth_south_first)
    : ncols_(ncols),
      nrows_(nrows),
      x0_(x0),
      y0_(y0),
      cell_(cell),
      depth_(std::move(depth_south_first)) {}

double BathymetryGrid::depthAt(double x, double y) const {
  const double u = (x - x0_) / cell_;
  const double v = (y - y0_) / cell_;
  if (!(u >= 0.0 && v >= 0.0 && u <= ncols_ - 1 && v <= nrows_ - 1)) {
    return 0.0;
  }
  const int c = std::min(static_cast<int>(u), ncols_ - 2);
  const int r = std::min(static_cast<int>(v), nrows_ - 2);
  const double fu = u - c;
  const double fv = v - r;
  return (1 - fu) * (1 - fv) * node(c, r) + fu * (1 - fv) * node(c + 1, r) +
         (1 - fu) * fv * node(c, r + 1) + fu * fv * node(c + 1, r + 1);
}

Eigen::Vector2d BathymetryGrid::depthGradientAt(double x, double y) const {
  const double u = (x - x0_) / cell_;
  const double v = (y - y0_) / cell_;
  if (!(u >= 0.0 && v >= 0.0 && u <= ncols_ - 1 && v <= nrows_ - 1)) {
    return Eigen::Vector2d::Zero();
  }
  const int c = std::min(static_cast<int>(u), ncols_ - 2);
  const int r = std::min(static_cast<int>(v), nrows_ - 2);
  const double fu = u - c;
  const double fv = v - r;
  const double ddu =
      (1 - fv) * (node(c + 1, r) - node(c, r)) + fv * (node(c + 1, r + 1) - node(c, r + 1));
  const double ddv =
      (1 - fu) * (node(c, r + 1) - node(c, r)) + fu * (node(c + 1, r + 1) - node(c + 1, r));
  return Eigen::Vector2d(ddu / cell_, ddv / cell_);
}

double BathymetryGrid::maxDepth() const {
  return depth_.empty() ? 0.0 : *std::max_element(depth_.begin(), depth_.end());
}

}  // namespace endurance_sim
