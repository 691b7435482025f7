#include <gtest/gtest.h>

#include "endurance_sim/world_mesh.h"
#include "test_helpers.h"

namespace endurance_sim {
namespace {

using test::lake;

TEST(WorldMesh, BottomIsBrownAndFollowsTheBathymetry) {
  const ColouredMesh m = lakeBottomMesh(*lake(), 50.0);
  ASSERT_GT(m.triangles(), 500u);
  ASSERT_EQ(m.vertices.size(), m.colours.size());
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d& v = m.vertices[i];
    EXPECT_NEAR(v.z(), -lake()->depthAt(v.x(), v.y()), 1e-9);
    const Eigen::Vector4f& c = m.colours[i];
    EXPECT_GT(c[0], c[1]);  // red > green > blue: brown
    EXPECT_GT(c[1], c[2]);
  }
}

TEST(WorldMesh, IceUndersideAvoidsTheHoleAndIsTranslucent) {
  const ColouredMesh ice = iceUndersideMesh(*lake(), 50.0, 0.6, 60.0);
  ASSERT_GT(ice.triangles(), 500u);
  for (std::size_t i = 0; i < ice.vertices.size(); ++i) {
    EXPECT_LT(ice.vertices[i].z(), -2.5);
    EXPECT_GT(ice.vertices[i].z(), -4.0);
    EXPECT_FLOAT_EQ(ice.colours[i][3], 0.6f);
  }
  // No cell (two triangles, six vertices) lies entirely within the keep-out disk of the hole.
  for (std::size_t q = 0; q + 6 <= ice.vertices.size(); q += 6) {
    double farthest = 0.0;
    for (std::size_t k = 0; k < 6; ++k) {
      farthest = std::max(farthest, ice.vertices[q + k].head<2>().norm());
    }
    EXPECT_GE(farthest, 60.0);
  }
  const ColouredMesh ring = iceNearHoleMesh(*lake(), 30.0, 10, 36, 0.8);
  EXPECT_EQ(ring.triangles(), 2u * 10u * 36u);
  for (const Eigen::Vector3d& v : ring.vertices) {
    EXPECT_GE(v.head<2>().norm(), lake()->holeRadius() - 1e-9);
  }
}

TEST(WorldMesh, GlacierWallStandsOnTheBottom) {
  const ColouredMesh g = glacierFaceMesh(*lake(), 20.0);
  ASSERT_GT(g.triangles(), 100u);
  double lowest = 0.0, highest = -100.0;
  for (const Eigen::Vector3d& v : g.vertices) {
    EXPECT_NEAR(v.x(), -1255.0, 20.0);
    lowest = std::min(lowest, v.z());
    highest = std::max(highest, v.z());
  }
  EXPECT_LT(lowest, -15.0);
  EXPECT_NEAR(highest, lake()->glacierTop(), 1e-9);
}

}  // namespace
}  // namespace endurance_sim
