// Node removal keeps the water's outline (solvers/pfem/node_regularisation.hpp): of a close pair
// the interior node goes before a free-surface one, and two close free-surface nodes merge at
// a point that keeps the area instead of one being cut off with the triangle it tips; a free-
// surface edge longer than insert_length h is split whatever was removed.
#include <gtest/gtest.h>

#include "pfem/alpha_filter.hpp"
#include "pfem/mesh_boundary.hpp"
#include "pfem/node_regularisation.hpp"

namespace tf::pfem {
namespace {

// A flat-topped water block on a bed, lattice spacing h = 1: bed nodes at y = 0, fluid rows at
// y = 1, 2, 3 for x = 0..6; the top row is the free surface.
struct Block {
  NodeSet nodes;
  FluidMesh mesh;
};

// The alpha-shape mesh of the nodes, every fluid node taken as a surface node and the bed wet.
FluidMesh mesh_of(const NodeSet& n) {
  std::vector<std::uint8_t> wall(n.size()), surface(n.size()), wet(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    wall[i] = wet[i] = n.is_wall(i);
    surface[i] = !wall[i];
  }
  return build_fluid_mesh(alpha_filter(delaunay_triangles(n.x), n.x, n.v, NodeFlags{wall, surface, wet}, 1.0, AlphaRules{}),
                          wall);
}

Block block() {
  Block b;
  for (int i = 0; i <= 6; ++i) b.nodes.push(Vec2(i, 0), Vec2::Zero(), 0, NodeKind::bed);
  for (int j = 1; j <= 3; ++j)
    for (int i = 0; i <= 6; ++i) b.nodes.push(Vec2(i + 0.01 * j, j), Vec2::Zero(), 1000.0 * (3 - j), NodeKind::fluid);
  return b;
}

std::size_t at(const NodeSet& n, double x, double y) {
  for (std::size_t i = 0; i < n.size(); ++i)
    if ((n.x[i] - Vec2(x, y)).norm() < 1e-9) return i;
  ADD_FAILURE() << "no node at (" << x << ", " << y << ")";
  return 0;
}

const auto nowhere = [](const Vec2&) { return false; };

TEST(PlanRemoval, TwoCloseSurfaceNodesMergeOnTheSurfaceLine) {
  Block b = block();
  const std::size_t top = at(b.nodes, 3.03, 3);
  b.nodes.x[top] = Vec2(3.63, 3.05);  // 0.40 h from its right neighbour (remove_surface 0.5 h)
  b.mesh = mesh_of(b.nodes);
  b.nodes.v[top] = Vec2(1, 0);
  ASSERT_TRUE(b.mesh.free_surface[top]);
  const RemovalPlan plan = plan_removal(b.nodes, b.mesh, 1.0, RegularisationRules{}, nowhere);
  ASSERT_EQ(std::count(plan.remove.begin(), plan.remove.end(), 1), 1);
  ASSERT_EQ(plan.merges.size(), 1u);
  const auto [kept, gone] = plan.merges[0];
  EXPECT_TRUE(plan.remove[gone]);
  EXPECT_TRUE((kept == static_cast<std::int32_t>(top)) != (gone == static_cast<std::int32_t>(top)));

  NodeSet merged = b.nodes;
  regularise_nodes(merged, b.mesh, 1.0, RegularisationRules{}, nowhere);
  EXPECT_EQ(merged.size(), b.nodes.size());  // one removed, one inserted
  // A flat surface: the area-keeping point is the pair's midpoint moved onto the surface line.
  const Vec2 mid = 0.5 * (b.nodes.x[kept] + b.nodes.x[gone]);
  bool found = false;
  for (std::size_t i = 0; i < merged.size(); ++i)
    if (std::abs(merged.x[i].x() - mid.x()) < 0.05 && std::abs(merged.x[i].y() - 3.0) < 0.1) {
      found = true;
      EXPECT_NEAR(merged.v[i].x(), 0.5, 1e-12);  // the pair's mean velocity
      EXPECT_NEAR(merged.p[i], 0.0, 1e-12);
    }
  EXPECT_TRUE(found) << "no node near the pair's midpoint on the surface";
}

TEST(PlanRemoval, OfAnInteriorAndASurfaceNodeTheInteriorOneGoes) {
  Block b = block();
  const std::size_t below = at(b.nodes, 3.02, 2);
  b.nodes.x[below] = Vec2(3.03, 2.6);  // 0.4 h under the surface node above it
  b.mesh = mesh_of(b.nodes);
  const std::size_t top = at(b.nodes, 3.03, 3);
  ASSERT_TRUE(b.mesh.free_surface[top]);
  ASSERT_FALSE(b.mesh.free_surface[below]);
  const RemovalPlan plan = plan_removal(b.nodes, b.mesh, 1.0, RegularisationRules{}, nowhere);
  EXPECT_TRUE(plan.remove[below]);
  EXPECT_FALSE(plan.remove[top]);
  EXPECT_TRUE(plan.merges.empty());

  // One node goes, one comes at the midpoint of a longest edge, inside the water: not a
  // free-surface node (it would take the alpha filter's boundary factor).
  NodeSet after = b.nodes;
  const RegularisationCount count = regularise_nodes(after, b.mesh, 1.0, RegularisationRules{}, nowhere);
  ASSERT_EQ(count.inserted, 1);
  ASSERT_EQ(count.new_index.size(), b.nodes.size());
  EXPECT_EQ(count.new_index[below], -1);
  for (std::size_t i = 0; i < b.nodes.size(); ++i)  // the kept nodes keep their place and order
    if (i != below) EXPECT_EQ(after.x[static_cast<std::size_t>(count.new_index[i])], b.nodes.x[i]);
  const std::size_t added = after.size() - 1;  // inserted nodes follow the kept ones
  ASSERT_LT(after.x[added].y(), 2.9);  // here: in the stretched interior under the removed node
  EXPECT_EQ(after.surface[added], 0)
      << "inserted at (" << after.x[added].x() << ", " << after.x[added].y() << ")";
}

TEST(PlanRemoval, MergingKeepsTheArea) {
  // A crest: the surface node at x = 3 raised by h/2 and its right neighbour moved 0.4 h from
  // it. Removing either outright changes the area by 0.05 to 0.125 h2, merging them at their
  // midpoint by 0.09 h2; the merged node placed on the normal keeps it.
  Block b = block();
  const std::size_t crest = at(b.nodes, 3.03, 3);
  b.nodes.x[crest] = Vec2(3.03, 3.5);
  const std::size_t right = at(b.nodes, 4.03, 3);
  b.nodes.x[right] = Vec2(3.43, 3.45);
  b.mesh = mesh_of(b.nodes);
  ASSERT_EQ(plan_removal(b.nodes, b.mesh, 1.0, RegularisationRules{}, nowhere).merges.size(), 1u);
  const double before = mesh_area(b.mesh.triangles, b.nodes.x);
  NodeSet after = b.nodes;
  regularise_nodes(after, b.mesh, 1.0, RegularisationRules{}, nowhere);
  const double area = mesh_area(mesh_of(after).triangles, after.x);
  EXPECT_NEAR(area, before, 1e-3) << "before " << before << " m2, after " << area << " m2";
}

TEST(InsertNodes, ALongSurfaceEdgeIsSplitThoughNothingWasRemoved) {
  // The surface node at x = 3 gone: the surface edge from x = 2 to 4 is 2 h long. No pair is
  // close, so nothing is removed; the edge is split all the same, on the surface line.
  Block b = block();
  const std::size_t gap = at(b.nodes, 3.03, 3);
  std::vector<std::uint8_t> drop(b.nodes.size(), 0);
  drop[gap] = 1;
  b.nodes.erase_if(drop);
  b.mesh = mesh_of(b.nodes);
  const std::size_t left = at(b.nodes, 2.03, 3), right = at(b.nodes, 4.03, 3);
  ASSERT_TRUE(b.mesh.free_surface[left] && b.mesh.free_surface[right]);
  NodeSet after = b.nodes;
  const RegularisationCount count = regularise_nodes(after, b.mesh, 1.0, RegularisationRules{}, nowhere);
  EXPECT_EQ(count.removed, 0);
  ASSERT_EQ(count.inserted, 1);
  const std::size_t added = after.size() - 1;
  EXPECT_NEAR(after.x[added].x(), 3.03, 1e-12);
  EXPECT_NEAR(after.x[added].y(), 3.0, 1e-12);
  EXPECT_EQ(after.surface[added], 1);
  EXPECT_NEAR(mesh_area(mesh_of(after).triangles, after.x), mesh_area(b.mesh.triangles, b.nodes.x), 1e-12);
}

TEST(InsertNodes, AnInteriorLongEdgeWaitsForARemoval) {
  // The interior node at (3, 2) gone: its neighbours' edges across the hole are long, but with
  // nothing removed the node count stays as it is.
  Block b = block();
  std::vector<std::uint8_t> drop(b.nodes.size(), 0);
  drop[at(b.nodes, 3.02, 2)] = 1;
  b.nodes.erase_if(drop);
  b.mesh = mesh_of(b.nodes);
  NodeSet after = b.nodes;
  const RegularisationCount count = regularise_nodes(after, b.mesh, 1.0, RegularisationRules{}, nowhere);
  EXPECT_EQ(count.removed, 0);
  EXPECT_EQ(count.inserted, 0);
  EXPECT_EQ(after.size(), b.nodes.size());
}

}  // namespace
}  // namespace tf::pfem
