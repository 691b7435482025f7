// The survey map the vehicle carries: the lake's bathymetry grid, the melt hole, the ice draft and
// the glacier face, read from the world file the simulator also reads
// (config/lake/west_lake_bonney.yaml and its ESRI ASCII grid, through endurance_common's one grid
// reader). ROS-free.
//
// - depthAt: bilinear between the grid's nodes; 0 (land) at NODATA nodes and off the grid.
// - marginDistance: the horizontal distance to the nearest dry node (water depth <= 0; the nodes
//   just outside the grid count as dry), an exact Euclidean distance transform over the nodes
//   computed once at load, bilinear between nodes (within a fraction of a cell of the true
//   distance to the nearest dry node); 0 where depthAt is 0.
// - glacierDistance: the distance to the glacier face's polyline on the lake side (the glacier is
//   west, left, of the south-to-north polyline; its end segments extend as rays, as in the
//   simulator's world), 0 on the glacier side.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

#include "endurance_common/esri_grid.h"
#include "endurance_mission/lake_map.h"

namespace endurance_mission {

class SurveyMap : public LakeMap {
 public:
  /// Reads a world file (endurance_sim's format; keys it does not need are ignored):
  /// `bathymetry.file` (an ESRI ASCII grid of water depth [m], relative to the YAML),
  /// `ice.mean_draft` [0.1, 20] m, `melt_hole.centre` [x, y] (inside the grid, in water deeper
  /// than the ice draft), `glacier_face.vertices` [[x, y], ...] (2 to 1000, south to north).
  /// Throws endurance_common::ParamError naming the file, the field and what is allowed.
  static SurveyMap load(const std::string& world_file);

  /// `glacier` may be empty (a lake without a glacier face: glacierDistance is +infinity).
  SurveyMap(endurance_common::EsriGrid grid, const Eigen::Vector2d& hole, double ice_draft,
            std::vector<Eigen::Vector2d> glacier);

  double depthAt(const Eigen::Vector2d& p) const override;
  double marginDistance(const Eigen::Vector2d& p) const override;
  double glacierDistance(const Eigen::Vector2d& p) const override;
  Eigen::Vector2d hole() const override { return hole_; }
  double iceDraft() const override { return ice_draft_; }

  /// [m] signed distance to the glacier face: positive on the lake side (east of the polyline),
  /// negative on the glacier side; +infinity without a glacier face.
  double glacierSignedDistance(const Eigen::Vector2d& p) const;
  /// [m] the distance transform at a node (row 0 = south), for tests and views.
  double marginAtNode(int col, int row) const;

  const endurance_common::EsriGrid& grid() const { return grid_; }
  const std::vector<Eigen::Vector2d>& glacierFace() const { return glacier_; }

 private:
  // Bilinear value of a node field at p; `outside` off the grid.
  double interpolate(const std::vector<double>& field, const Eigen::Vector2d& p,
                     double outside) const;

  endurance_common::EsriGrid grid_;
  std::vector<double> margin_;  // [m] per node, south first
  Eigen::Vector2d hole_;
  double ice_draft_;
  std::vector<Eigen::Vector2d> glacier_;
};

}  // namespace endurance_mission
