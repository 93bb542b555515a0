// Boundary and free-surface detection on a small square of water on a wall bed.
#include <gtest/gtest.h>

#include "pfem/alpha_filter.hpp"
#include "pfem/mesh_boundary.hpp"

namespace tf::pfem {
namespace {

TEST(MeshBoundary, FreeSurfaceOfASmallSquare) {
  // 5 x 5 nodes at spacing 1; the bottom row is wall (bed), the rest fluid.
  std::vector<Vec2> x;
  std::vector<std::uint8_t> wall;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      x.emplace_back(i + 0.01 * j * (i % 2), j + 0.013 * i * (j % 2));  // off the lattice: no cocircular ties
      wall.push_back(j == 0);
    }
  const std::vector<Vec2> v(x.size(), Vec2::Zero());
  const std::vector<std::uint8_t> surface(x.size(), 1);
  const FluidMesh m = build_fluid_mesh(alpha_filter(delaunay_triangles(x), x, v, NodeFlags{wall, surface, wall}, 1.0, AlphaRules{}), wall);
  EXPECT_EQ(m.triangles.size(), 32u);
  EXPECT_NEAR(mesh_area(m.triangles, x), 16.0, 0.2);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      const std::size_t k = static_cast<std::size_t>(5 * j + i);
      EXPECT_TRUE(m.in_mesh[k]);
      // The fluid nodes of the sides and the top (the bed's nodes are wall nodes).
      const bool expected = j > 0 && (i == 0 || i == 4 || j == 4);
      EXPECT_EQ(m.free_surface[k] != 0, expected) << "node (" << i << ", " << j << ")";
    }
  // 4 + 4 + 4 free-surface edges (sides and top); the bed's edges are wall boundary.
  EXPECT_EQ(m.free_surface_edges.size(), 12u);
  // Each of them marked once, in its triangle, by the bit of the node opposite it.
  ASSERT_EQ(m.surface_edge_mask.size(), m.triangles.size());
  std::vector<std::uint64_t> marked, listed;
  for (std::size_t e = 0; e < m.triangles.size(); ++e)
    for (int k = 0; k < 3; ++k)
      if (m.surface_edge_mask[e] & (1u << k)) marked.push_back(edge_key(m.triangles[e][(k + 1) % 3], m.triangles[e][(k + 2) % 3]));
  for (const Edge& edge : m.free_surface_edges) listed.push_back(edge_key(edge[0], edge[1]));
  std::sort(marked.begin(), marked.end());
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(marked, listed);
}

TEST(MeshBoundary, IsolatedNodeIsInNoTriangle) {
  std::vector<Vec2> x{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {4, 4}};
  const std::vector<std::uint8_t> wall(5, 0), surface(5, 1);
  const std::vector<Vec2> v(5, Vec2::Zero());
  const FluidMesh m = build_fluid_mesh(alpha_filter(delaunay_triangles(x), x, v, NodeFlags{wall, surface, wall}, 1.0, AlphaRules{}), wall);
  EXPECT_EQ(m.triangles.size(), 2u);
  EXPECT_FALSE(m.in_mesh[4]);
  EXPECT_TRUE(m.isolated(4, false));
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(m.free_surface[k]);
}

TEST(MeshBoundary, SortedEdgesRenumberedAndEachOnce) {
  // Two triangles sharing the edge (1, 2); node 3 removed, the others renumbered 0 -> 4, 1 -> 0,
  // 2 -> 2, 4 -> 1.
  const std::vector<Triangle> triangles{{0, 1, 2}, {2, 1, 3}, {2, 4, 1}};
  const std::vector<std::int32_t> index{4, 0, 2, -1, 1};
  const std::vector<std::uint64_t> expected{edge_key(0, 1), edge_key(0, 2), edge_key(0, 4), edge_key(1, 2),
                                            edge_key(2, 4)};
  EXPECT_EQ(sorted_edges(triangles, index), expected);
}

}  // namespace
}  // namespace tf::pfem
