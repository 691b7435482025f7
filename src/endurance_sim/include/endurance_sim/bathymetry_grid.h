#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace endurance_sim {

// Regular grid of water depth [m] (positive down from the water line) in the `map` frame, read
// from an ESRI ASCII grid (header: ncols, nrows, xllcenter|xllcorner, yllcenter|yllcorner,
// cellsize, optional NODATA_value; first data row is the northernmost). Values are node values,
// interpolated bilinearly; NODATA and points outside the grid are land (depth 0).
class BathymetryGrid {
 public:
  // Reads the file with endurance_common's ESRI grid reader (endurance_common/esri_grid.h, the
  // one reader of the stack). Throws ConfigError naming the file and the header field or value
  // that is wrong.
  static BathymetryGrid load(const std::string& path);

  BathymetryGrid(int ncols, int nrows, double x0, double y0, double cell,
                 std::vector<double> depth_south_first);

  double depthAt(double x, double y) const;  // [m], >= 0
  // Horizontal gradient of the depth [m/m] (d depth / dx, d depth / dy).
  Eigen::Vector2d depthGradientAt(double x, double y) const;

  int cols() const { return ncols_; }
  int rows() const { return nrows_; }
  double xMin() const { return x0_; }
  double yMin() const { return y0_; }
  double xMax() const { return x0_ + (ncols_ - 1) * cell_; }
  double yMax() const { return y0_ + (nrows_ - 1) * cell_; }
  double cellSize() const { return cell_; }
  double maxDepth() const;
  // Node value, row 0 = southernmost.
  double node(int col, int row) const {
    return depth_[static_cast<std::size_t>(row) * ncols_ + col];
  }

 private:
  int ncols_;
  int nrows_;
  double x0_;  // [m] x of column 0
  double y0_;  // [m] y of row 0 (south)
  double cell_;
  std::vector<double> depth_;
};

}  // namespace endurance_sim
