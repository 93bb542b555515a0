#pragma once
// Node removal and insertion after a step (pfem.md, "Remeshing"), on the mesh of the step at the
// nodes' new positions, so the spacing stays near h (the size field: uniform, h = dx) and the
// node count stays about constant (it grows only where the free surface stretches: U15 at
// dx 0.2 m from 2440 to 2498 nodes over 51 s, along the whole flume):
// - removal: of two nodes of an edge closer than remove_interior h (remove_surface h when one
//   is a free-surface node) one fluid node goes: the interior one when the other is on the free
//   surface; of two free-surface nodes the other takes their mean velocity, pressure and
//   acceleration and moves to where the surface line keeps its area (neighbours along the
//   surface P - a - b - N: on the normal to PN through the pair's midpoint, with
//   area(P, m, N) = area(P, a, b, N); else the midpoint). Removing a surface node outright cuts
//   off the triangle it tips: U15 at dx 0.2 m lost 3 % of its area so within 48 s, on the beach
//   and at the paddle; a fluid node squeezed against a wall edge
//   (its height over the edge below squeeze times the edge) or pushed through it (the triangle
//   turned over) goes; so does a fluid node that left the water's domain (behind the paddle,
//   past the right wall, under the bed or inside an obstacle);
// - insertion: at the midpoint of every free-surface edge longer than insert_length h, and
//   of as many more of the longest edges longer than that as the removed nodes outnumber
//   those (no two sharing a node), with the mean velocity, pressure and acceleration of the
//   edge. A surface edge is split whatever was removed: under a surface edge 2.4 h long the
//   alpha filter cut the triangle to the node below, which became a surface node 0.5 h under
//   its neighbours; its pressure fell to the surface's and the water below jetted it up at
//   0.5 m/s (U15 at dx 0.2 m, t = 47.03 s, 1.7 m from the paddle), sending short waves down
//   the flume;
//   the new node is a free-surface node only when both ends of its edge are (flagged as one,
//   the interior node would take the alpha filter's boundary factor and the stretched
//   triangles it was inserted into would be cut out: U24 at dx 0.2 m lost 1.3 % of its
//   area so near the paddle before it stopped on the guard at 33.8 s; now at 39.2 s).
#include <array>
#include <functional>

#include "pfem/mesh_boundary.hpp"
#include "pfem/nodes.hpp"

namespace tf::pfem {

struct RegularisationRules {
  double remove_interior = 0.6;
  double remove_surface = 0.5;
  double squeeze = 0.25;
  double insert_length = 1.4;
};

struct RegularisationCount {
  int removed = 0;
  int inserted = 0;
  std::vector<std::int32_t> new_index;  // per node before: its index after, -1 if removed
};

// The removal part alone: remove[i] is 1 for each node that the rules above remove; each merge
// is a free-surface pair (kept, removed) whose kept node regularise_nodes moves to the point
// that keeps the area.
struct RemovalPlan {
  std::vector<std::uint8_t> remove;
  std::vector<std::array<std::int32_t, 2>> merges;
};

// outside(x): whether a fluid node at x is out of the water's domain.
RemovalPlan plan_removal(const NodeSet& nodes, const FluidMesh& mesh, double h, const RegularisationRules& rules,
                         const std::function<bool(const Vec2&)>& outside);

RegularisationCount regularise_nodes(NodeSet& nodes, const FluidMesh& mesh, double h,
                                     const RegularisationRules& rules,
                                     const std::function<bool(const Vec2&)>& outside);

}  // namespace tf::pfem
