#include "endurance_sim/world_mesh.h"

#include <algorithm>
#include <cmath>

namespace endurance_sim {

namespace {

void addQuad(ColouredMesh& m, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             const Eigen::Vector3d& c, const Eigen::Vector3d& d, const Eigen::Vector4f& ca,
             const Eigen::Vector4f& cb, const Eigen::Vector4f& cc, const Eigen::Vector4f& cd) {
  // Two triangles, counter-clockwise seen from the side the quad's vertices are listed on.
  m.vertices.insert(m.vertices.end(), {a, b, c, a, c, d});
  m.colours.insert(m.colours.end(), {ca, cb, cc, ca, cc, cd});
}

Eigen::Vector4f bottomColour(double depth, double max_depth) {
  // Sediment brown, darker with depth so the basin's shape reads in rviz.
  const float t =
      static_cast<float>(std::min(std::max(depth / std::max(max_depth, 1.0), 0.0), 1.0));
  return Eigen::Vector4f(0.66f - 0.22f * t, 0.44f - 0.16f * t, 0.20f - 0.10f * t, 1.0f);
}

}  // namespace

ColouredMesh lakeBottomMesh(const LakeWorld& world, double cell) {
  ColouredMesh m;
  const BathymetryGrid& g = world.bathymetry();
  const double max_depth = g.maxDepth();
  const int nx = std::max(1, static_cast<int>((g.xMax() - g.xMin()) / cell));
  const int ny = std::max(1, static_cast<int>((g.yMax() - g.yMin()) / cell));
  const double dx = (g.xMax() - g.xMin()) / nx;
  const double dy = (g.yMax() - g.yMin()) / ny;
  auto vertex = [&](int i, int j) {
    const double x = g.xMin() + i * dx;
    const double y = g.yMin() + j * dy;
    return Eigen::Vector3d(x, y, -world.depthAt(x, y));
  };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const Eigen::Vector3d a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                            d = vertex(i, j + 1);
      if (a.z() >= 0.0 && b.z() >= 0.0 && c.z() >= 0.0 && d.z() >= 0.0) {
        continue;  // land
      }
      addQuad(m, a, b, c, d, bottomColour(-a.z(), max_depth), bottomColour(-b.z(), max_depth),
              bottomColour(-c.z(), max_depth), bottomColour(-d.z(), max_depth));
    }
  }
  return m;
}

ColouredMesh iceUndersideMesh(const LakeWorld& world, double cell, double alpha, double keep_out) {
  ColouredMesh m;
  const BathymetryGrid& g = world.bathymetry();
  const int nx = std::max(1, static_cast<int>((g.xMax() - g.xMin()) / cell));
  const int ny = std::max(1, static_cast<int>((g.yMax() - g.yMin()) / cell));
  const double dx = (g.xMax() - g.xMin()) / nx;
  const double dy = (g.yMax() - g.yMin()) / ny;
  const Eigen::Vector4f colour(0.86f, 0.93f, 1.0f, static_cast<float>(alpha));
  auto vertex = [&](int i, int j) {
    const double x = g.xMin() + i * dx;
    const double y = g.yMin() + j * dy;
    return Eigen::Vector3d(x, y, -world.iceDraftAt(x, y));
  };
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const Eigen::Vector3d a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                            d = vertex(i, j + 1);
      const Eigen::Vector3d centre = 0.25 * (a + b + c + d);
      double farthest = 0.0;  // [m] from the hole axis, of the cell's corners
      for (const Eigen::Vector3d* v : {&a, &b, &c, &d}) {
        farthest = std::max(farthest, world.distanceFromHoleAxis(v->x(), v->y()));
      }
      if (world.depthAt(centre.x(), centre.y()) <= world.iceDraftAt(centre.x(), centre.y()) ||
          world.glacierSignedDistance(centre.x(), centre.y()) < 0.0 || farthest < keep_out) {
        continue;  // grounded ice, glacier, or inside the mesh around the hole
      }
      addQuad(m, a, b, c, d, colour, colour, colour, colour);
    }
  }
  return m;
}

ColouredMesh iceNearHoleMesh(const LakeWorld& world, double outer_radius, int rings, int segments,
                             double alpha) {
  ColouredMesh m;
  const Eigen::Vector4f colour(0.86f, 0.93f, 1.0f, static_cast<float>(alpha));
  const Eigen::Vector2d c = world.holeCentre();
  const double r0 = world.holeRadius();
  auto vertex = [&](int ring, int seg) {
    const double r = r0 + (outer_radius - r0) * ring / rings;
    const double a = 2.0 * M_PI * seg / segments;
    const double x = c.x() + r * std::cos(a);
    const double y = c.y() + r * std::sin(a);
    return Eigen::Vector3d(x, y, -world.iceDraftAt(x, y));
  };
  for (int ring = 0; ring < rings; ++ring) {
    for (int seg = 0; seg < segments; ++seg) {
      addQuad(m, vertex(ring, seg), vertex(ring + 1, seg), vertex(ring + 1, seg + 1),
              vertex(ring, seg + 1), colour, colour, colour, colour);
    }
  }
  return m;
}

ColouredMesh glacierFaceMesh(const LakeWorld& world, double step) {
  ColouredMesh m;
  const std::vector<Eigen::Vector2d>& v = world.glacierVertices();
  const Eigen::Vector4f top(0.75f, 0.9f, 1.0f, 1.0f);
  const Eigen::Vector4f foot(0.55f, 0.75f, 0.92f, 1.0f);
  for (std::size_t i = 0; i + 1 < v.size(); ++i) {
    const double len = (v[i + 1] - v[i]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d p = v[i] + (v[i + 1] - v[i]) * (static_cast<double>(k) / n);
      const Eigen::Vector2d q = v[i] + (v[i + 1] - v[i]) * (static_cast<double>(k + 1) / n);
      // Foot slightly below the bottom so the wall meets the bottom mesh without a gap.
      const double zp = -world.depthAt(p.x(), p.y()) - 1.0;
      const double zq = -world.depthAt(q.x(), q.y()) - 1.0;
      addQuad(m, Eigen::Vector3d(p.x(), p.y(), zp), Eigen::Vector3d(q.x(), q.y(), zq),
              Eigen::Vector3d(q.x(), q.y(), world.glacierTop()),
              Eigen::Vector3d(p.x(), p.y(), world.glacierTop()), foot, foot, top, top);
    }
  }
  return m;
}

}  // namespace endurance_sim
