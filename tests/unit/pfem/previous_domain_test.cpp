// The previous mesh's water as a predicate: inside, within the gap, beyond it.
#include <gtest/gtest.h>

#include "pfem/alpha_filter.hpp"
#include "pfem/previous_domain.hpp"

namespace tf::pfem {
namespace {

// The unit square as two triangles.
const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
const std::vector<Triangle> halves{{0, 1, 2}, {0, 2, 3}};

TEST(PreviousDomain, CoversItsTrianglesAndTheGapAroundThem) {
  const PreviousDomain d(halves, square, 0.5, 0.1);
  EXPECT_TRUE(d.covers({0.5, 0.5}));
  EXPECT_TRUE(d.covers({0.9, 0.1}));
  EXPECT_TRUE(d.covers({1.09, 0.5}));   // within the gap of the right side
  EXPECT_TRUE(d.covers({-0.05, 1.05}));  // within the gap of a corner
  EXPECT_FALSE(d.covers({1.11, 0.5}));
  EXPECT_FALSE(d.covers({0.5, -0.2}));
  EXPECT_FALSE(d.covers({3.0, 3.0}));  // far from every cell
}

TEST(PreviousDomain, ANewTriangleOutsideThePreviousWaterIsRejected) {
  // Water in the unit square; a new node 0.6 below the middle of its bottom. The triangle
  // (0, n, 1) passes the alpha test (R = 0.51 with h = 1) but fills air below the water: its
  // centroid lies 0.2 below it, beyond the gap of 0.1.
  std::vector<Vec2> x = square;
  x.push_back({0.5, -0.6});
  const std::vector<Vec2> v(x.size(), Vec2::Zero());
  const std::vector<std::uint8_t> wall(x.size(), 0), surface(x.size(), 1), wet(x.size(), 1);
  const Triangle below{0, 4, 1};
  EXPECT_TRUE(keep_triangle(below, x, v, NodeFlags{wall, surface, wet}, 1.0, AlphaRules{}));
  const PreviousDomain d(halves, x, 1.0, 0.1);
  EXPECT_FALSE(keep_triangle(below, x, v, NodeFlags{wall, surface, wet, {}, &d}, 1.0, AlphaRules{}));
  // The node 0.2 below: the centroid lies 0.067 below, within the gap; the water closes it.
  x[4] = {0.5, -0.2};
  EXPECT_TRUE(keep_triangle(below, x, v, NodeFlags{wall, surface, wet, {}, &d}, 1.0, AlphaRules{}));
  EXPECT_TRUE(keep_triangle(halves[0], x, v, NodeFlags{wall, surface, wet, {}, &d}, 1.0, AlphaRules{}));
}

// With gap_at_walls off the check is for triangles of fluid nodes only: the same triangle below
// the water is kept when its new node is a wall node (the water meets the bed freely), and
// rejected when it is a fluid node (the water closes on itself only across the gap).
TEST(PreviousDomain, OffAtWallsOnlyTheWaterClosingOnItselfIsChecked) {
  std::vector<Vec2> x = square;
  x.push_back({0.5, -0.6});
  const std::vector<Vec2> v(x.size(), Vec2::Zero());
  std::vector<std::uint8_t> wall(x.size(), 0), surface(x.size(), 1), wet(x.size(), 1);
  const Triangle below{0, 4, 1};
  const PreviousDomain d(halves, x, 1.0, 0.1);
  EXPECT_FALSE(keep_triangle(below, x, v, NodeFlags{wall, surface, wet, {}, &d, false}, 1.0, AlphaRules{}));
  wall[4] = 1;  // a wet bed node: the triangle passes the wall rules
  EXPECT_FALSE(keep_triangle(below, x, v, NodeFlags{wall, surface, wet, {}, &d, true}, 1.0, AlphaRules{}));
  EXPECT_TRUE(keep_triangle(below, x, v, NodeFlags{wall, surface, wet, {}, &d, false}, 1.0, AlphaRules{}));
}

}  // namespace
}  // namespace tf::pfem
