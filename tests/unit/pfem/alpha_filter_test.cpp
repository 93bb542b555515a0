// Alpha-shape filter on hand-made triangles (h = 1, alpha = 1.25: boundary triangles need
// R < 1.3125, interior ones R < 2.1875).
#include <gtest/gtest.h>

#include <algorithm>

#include "pfem/alpha_filter.hpp"

namespace tf::pfem {
namespace {

struct Case {
  std::vector<Vec2> x;
  std::vector<Vec2> v;
  std::vector<std::uint8_t> wall, surface, wet{1, 1, 1};
  bool keep(const AlphaRules& rules = {}) const {
    return keep_triangle({0, 1, 2}, x, v, NodeFlags{wall, surface, wet}, 1.0, rules);
  }
};

Case triangle(Vec2 a, Vec2 b, Vec2 c) {
  return {{a, b, c}, {Vec2::Zero(), Vec2::Zero(), Vec2::Zero()}, {0, 0, 0}, {0, 0, 0}};
}

TEST(AlphaFilter, KeepsAWellShapedTriangle) {
  Case c = triangle({0, 0}, {1, 0}, {0, 1});  // R = 0.707
  EXPECT_TRUE(c.keep());
  c.surface = {1, 1, 0};
  EXPECT_TRUE(c.keep());
}

TEST(AlphaFilter, InteriorTrianglesGetTheLargerFactor) {
  // Equilateral, side 3: R = sqrt(3) = 1.732, between the boundary and interior limits.
  Case c = triangle({0, 0}, {3, 0}, {1.5, 1.5 * std::sqrt(3.0)});
  EXPECT_TRUE(c.keep());
  c.surface = {0, 0, 1};
  EXPECT_FALSE(c.keep());
  c.surface = {0, 0, 0};
  c.wall = {1, 0, 0};
  EXPECT_FALSE(c.keep());
}

TEST(AlphaFilter, RejectsSlivers) {
  Case c = triangle({0, 0}, {1, 0}, {0.5, 0.05});  // R = 2.525
  EXPECT_FALSE(c.keep());
}

TEST(AlphaFilter, RejectsWallOnlyTriangles) {
  Case c = triangle({0, 0}, {1, 0}, {0, 1});
  c.wall = {1, 1, 1};
  EXPECT_FALSE(c.keep());
  c.wall = {1, 1, 0};
  EXPECT_TRUE(c.keep());
}

TEST(AlphaFilter, RejectsTwoWallNodesOfWhichOneIsDry) {
  // The dry wall node (0, 1) just above a free surface must not join the contact node (1, 0).
  Case c = triangle({0, 0}, {1, 0}, {0, 1});
  c.wall = {1, 0, 1};
  c.surface = {0, 1, 0};
  c.wet = {1, 0, 0};
  EXPECT_FALSE(c.keep());
  c.wet = {1, 0, 1};
  EXPECT_TRUE(c.keep());
  // One dry wall node with two fluid nodes: the water reaching it wets it.
  c.wall = {0, 0, 1};
  c.wet = {0, 0, 0};
  EXPECT_TRUE(c.keep());
}

TEST(AlphaFilter, TwoSurfaceNodesDoNotReachADryWallNode) {
  // Surface nodes (0.2, 0) and (1, 0), the paddle's dry node (0, 1) above and beside them:
  // rejected (the water would climb to it); once the wall node is wet, or with an interior
  // node, kept; a dry node above and between them (a box's bottom) may join them.
  Case c = triangle({0.2, 0}, {1, 0}, {0, 1});
  c.wall = {0, 0, 1};
  c.surface = {1, 1, 0};
  c.wet = {0, 0, 0};
  EXPECT_FALSE(c.keep());
  c.wet = {0, 0, 1};
  EXPECT_TRUE(c.keep());
  c.wet = {0, 0, 0};
  c.surface = {0, 1, 0};
  EXPECT_TRUE(c.keep());
  c.surface = {1, 1, 0};
  c.x = {{0, 0}, {1, 0}, {0.5, 0.8}};
  EXPECT_TRUE(c.keep());
}

TEST(AlphaFilter, TwoSurfaceNodesMakeNoTriangleWithADryBedNodeBelowBoth) {
  // Surface nodes (0, 0.5) and (1, 0.6) of a tongue, a dry bed node (0.5, 0) under them: the
  // triangle would fill the air under the tongue; so would one with a bed node ahead of it
  // (1.2, 0). Kept once the bed node is wet, or with an interior fluid node.
  Case c = triangle({0, 0.5}, {1, 0.6}, {0.5, 0});
  c.wall = {0, 0, 1};
  c.surface = {1, 1, 0};
  for (const Vec2 bed : {Vec2(0.5, 0), Vec2(1.2, 0)}) {
    c.x[2] = bed;
    c.surface = {1, 1, 0};
    c.wet = {0, 0, 0};
    EXPECT_FALSE(c.keep()) << bed.x();
    c.wet = {0, 0, 1};
    EXPECT_TRUE(c.keep()) << bed.x();
    c.wet = {0, 0, 0};
    c.surface = {0, 1, 0};
    EXPECT_TRUE(c.keep()) << bed.x();
  }
}

TEST(AlphaFilter, RejectsFreeSurfaceTrianglesOfApproachingSurfaces) {
  // Two free-surface nodes at rest, a third falling onto them: speeds differ, area shrinks.
  Case c = triangle({0, 0}, {1, 0}, {0.5, 0.8});
  c.surface = {1, 1, 1};
  c.v = {Vec2(0, 0.1), Vec2(0, 0.1), Vec2(0, -1.0)};
  EXPECT_FALSE(c.keep());
  // The same triangle moving apart (a jet leaving) is kept, as is one moving rigidly.
  c.v = {Vec2(0, 0.1), Vec2(0, 0.1), Vec2(0, 1.0)};
  EXPECT_TRUE(c.keep());
  c.v = {Vec2(0.7, -1.0), Vec2(0.7, -1.0), Vec2(0.7, -1.0)};
  EXPECT_TRUE(c.keep());
  // With an interior node it is not a bridge.
  c.v = {Vec2(0, 0.1), Vec2(0, 0.1), Vec2(0, -1.0)};
  c.surface = {1, 0, 1};
  EXPECT_TRUE(c.keep());
}

TEST(AlphaFilter, FilterKeepsTheAcceptedSubset) {
  const std::vector<Vec2> x{{0, 0}, {1, 0}, {0, 1}, {5, 0}};
  const std::vector<Vec2> v(4, Vec2::Zero());
  const std::vector<std::uint8_t> wall{0, 0, 0, 0}, surface{1, 1, 1, 1}, wet{0, 0, 0, 0};
  const std::vector<Triangle> all{{0, 1, 2}, {1, 3, 2}};
  const auto kept = alpha_filter(all, x, v, NodeFlags{wall, surface, wet}, 1.0, AlphaRules{});
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0], (Triangle{0, 1, 2}));
}

TEST(AlphaFilter, ALoneDropOnAWallFliesFree) {
  // Wet wall nodes 0, 1 on a box top; fluid node 2 half a spacing above them is a drop, node 3
  // beside it at first: with it, 2 is in two triangles and both stay water.
  const std::vector<Vec2> x{{0, 0}, {1, 0}, {0.5, 0.5}, {1.5, 0.5}};
  const std::vector<Vec2> v(4, Vec2::Zero());
  const std::vector<std::uint8_t> wall{1, 1, 0, 0}, surface{0, 0, 1, 1}, wet{1, 1, 0, 0};
  const NodeFlags flags{wall, surface, wet};
  const std::vector<Triangle> pair{{0, 1, 2}, {1, 3, 2}};
  EXPECT_EQ(alpha_filter(pair, x, v, flags, 1.0, AlphaRules{}).size(), 2u);
  const std::vector<Triangle> drop{{0, 1, 2}};
  EXPECT_TRUE(keep_triangle(drop[0], x, v, flags, 1.0, AlphaRules{})) << "the triangle passes every rule alone";
  EXPECT_TRUE(alpha_filter(drop, x, v, flags, 1.0, AlphaRules{}).empty());
}

TEST(AlphaFilter, ASteepWallAboveTheSurfaceStaysDry) {
  // The paddle's wall nodes one spacing apart (both wet) and a free-surface node at the water
  // line 1.5 h off the paddle: hanging under the edge it is rejected; at the edge's height or
  // above it (a surface reaching up the paddle) it is kept, and so is an interior node under it.
  Case c = triangle({0, 5.0}, {0, 6.0}, {1.5, 4.9});
  c.wall = {1, 1, 0};
  c.surface = {0, 0, 1};
  EXPECT_FALSE(c.keep());
  c.x[2] = Vec2(1.5, 5.5);
  EXPECT_TRUE(c.keep());
  c.x[2] = Vec2(1.5, 4.9);
  c.surface = {0, 0, 0};
  EXPECT_TRUE(c.keep());
  // A level edge (a box's underside) with a surface node under it is not a steep wall.
  Case box = triangle({0, 1}, {1, 1}, {0.5, 0.3});
  box.wall = {1, 1, 0};
  box.surface = {0, 0, 1};
  EXPECT_TRUE(box.keep());
}

TEST(AlphaFilter, ATriangleOfThePreviousMeshGetsTheKeepFactor) {
  // Boundary triangle, R = 1.4: over the limit 1.3125, under keep_factor times it (1.64).
  const double R = 1.4;
  Case c = triangle({-R, 0}, {R, 0}, {0, R});
  c.surface = {1, 1, 1};
  EXPECT_FALSE(c.keep());
  const std::vector<std::uint64_t> two_edges{edge_key(0, 1), edge_key(1, 2)};
  std::vector<std::uint64_t> all_edges{edge_key(0, 1), edge_key(1, 2), edge_key(0, 2)};
  std::sort(all_edges.begin(), all_edges.end());
  const auto keep_with = [&](const std::vector<std::uint64_t>& edges) {
    return keep_triangle({0, 1, 2}, c.x, c.v, NodeFlags{c.wall, c.surface, c.wet, edges}, 1.0, AlphaRules{});
  };
  EXPECT_FALSE(keep_with(two_edges));  // a new triangle over an old edge pair
  EXPECT_TRUE(keep_with(all_edges));
  c.x = {{-2.0, 0}, {2.0, 0}, {0, 2.0}};  // R = 2: over the keep limit too
  EXPECT_FALSE(keep_with(all_edges));
}

}  // namespace
}  // namespace tf::pfem
