#pragma once

#include <Eigen/Core>
#include <vector>

#include "endurance_sim/lake_world.h"

namespace endurance_sim {

// A triangle list for display: every three vertices form a triangle, one RGBA colour per vertex
// (components in [0, 1]). Built without ROS; the node converts it into rviz markers.
struct ColouredMesh {
  std::vector<Eigen::Vector3d> vertices;  // [m] map
  std::vector<Eigen::Vector4f> colours;

  std::size_t triangles() const { return vertices.size() / 3; }
};

// Lake bottom on a decimated grid of `cell` [m], brown shaded darker with depth; land (depth 0)
// is left out.
ColouredMesh lakeBottomMesh(const LakeWorld& world, double cell);

// Ice underside where there is water under the ice, on a grid of `cell` [m]; cells entirely
// within `keep_out` [m] of the hole axis are left out (iceNearHoleMesh draws them). `alpha` is
// the opacity.
ColouredMesh iceUndersideMesh(const LakeWorld& world, double cell, double alpha, double keep_out);

// Ice underside around the melt hole at fine resolution: an annulus from the hole wall to
// `outer_radius` [m], `rings` x `segments` quads.
ColouredMesh iceNearHoleMesh(const LakeWorld& world, double outer_radius, int rings, int segments,
                             double alpha);

// Glacier face: a vertical wall along the face polyline, from the bottom to the cliff top,
// sampled every `step` [m] along the face.
ColouredMesh glacierFaceMesh(const LakeWorld& world, double step);

}  // namespace endurance_sim
