#include "endurance_sim/bathymetry_grid.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "endurance_common/esri_grid.h"
#include "endurance_sim/config_error.h"

namespace endurance_sim {

BathymetryGrid BathymetryGrid::load(const std::string& path) {
  // endurance_common's reader, shared with the vehicle's survey map; its defaults are the
  // simulator's limits (water depth in [0, 2000] m, at most 4000 nodes a side, NODATA is land).
  try {
    endurance_common::EsriGrid g = endurance_common::readEsriGrid(path);
    return BathymetryGrid(g.ncols, g.nrows, g.x0, g.y0, g.cell, std::move(g.values));
  } catch (const endurance_common::EsriGridError& e) {
    throw ConfigError(e.what());
  }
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
