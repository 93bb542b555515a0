// The quality test of remesh = "on_quality" on a hand-made mesh of two triangles (h = 1,
// alpha = 1.25: interior triangles need R < 2.1875, boundary ones R < 1.3125).
#include <gtest/gtest.h>

#include "pfem/mesh_fitness.hpp"

namespace tf::pfem {
namespace {

struct TwoTriangles {
  std::vector<Vec2> remeshed{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<Vec2> x = remeshed;
  std::vector<Triangle> triangles{{0, 1, 2}, {0, 2, 3}};
  std::vector<std::uint8_t> wall{0, 0, 0, 0}, surface{0, 0, 0, 0}, wet{0, 0, 0, 0};
  bool fit(double max_move = 0.25) const {
    return mesh_still_fit(triangles, x, remeshed, NodeFlags{wall, surface, wet}, 1.0, AlphaRules{}, max_move);
  }
};

TEST(MeshFitness, TheMeshOfTheLastRemeshFitsItsOwnNodes) { EXPECT_TRUE(TwoTriangles{}.fit()); }

TEST(MeshFitness, ANodeThatMovedFartherThanTheLimitAsksForARemesh) {
  TwoTriangles m;
  m.x[2] += Vec2(0.2, 0.0);
  EXPECT_TRUE(m.fit(0.25));
  m.x[2] += Vec2(0.1, 0.0);  // 0.3 h from where the remesh left it
  EXPECT_FALSE(m.fit(0.25));
  EXPECT_TRUE(m.fit(0.5));
}

TEST(MeshFitness, AnInvertedTriangleAsksForARemesh) {
  TwoTriangles m;
  m.x[1] = {0.4, 0.6};  // across the diagonal 0-2: triangle 0-1-2 turns clockwise
  EXPECT_FALSE(m.fit(1.0));
}

TEST(MeshFitness, ATriangleFailingTheAlphaTestAsksForARemesh) {
  TwoTriangles m;
  // Node 1 drifts towards the diagonal: triangle 0-1-2 flattens to R = 3.57 > 2.19.
  m.x[1] = {0.55, 0.45};
  EXPECT_FALSE(m.fit(1.0));
  // A milder flattening, R = 1.84, passes as interior but not once a node is on the surface.
  m.x[1] = {0.6, 0.4};
  EXPECT_TRUE(m.fit(1.0));
  m.surface = {0, 1, 0, 0};
  EXPECT_FALSE(m.fit(1.0));
}

}  // namespace
}  // namespace tf::pfem
