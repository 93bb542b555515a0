#pragma once
// Node removal and insertion after a step (pfem.md, "Remeshing"), on the mesh of the step at the
// nodes' new positions, so the spacing stays near h (the size field: uniform, h = dx) and the
// node count stays about constant:
// - removal: of two nodes of an edge closer than remove_interior h (remove_surface h when one
//   is a free-surface node) one fluid node goes; a fluid node squeezed against a wall edge
//   (its height over the edge below squeeze times the edge) or pushed through it (the triangle
//   turned over) goes; so does a fluid node that left the water's domain (behind the paddle,
//   past the right wall, under the bed or inside an obstacle);
// - insertion: as many nodes as were removed, at the midpoints of the longest edges longer than
//   insert_length h (no two sharing a node), with the mean velocity and pressure of the edge.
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
};

// outside(x): whether a fluid node at x is out of the water's domain.
// The removal part alone: 1 for each node that the rules above remove.
std::vector<std::uint8_t> nodes_to_remove(const NodeSet& nodes, const FluidMesh& mesh, double h,
                                          const RegularisationRules& rules,
                                          const std::function<bool(const Vec2&)>& outside);

RegularisationCount regularise_nodes(NodeSet& nodes, const FluidMesh& mesh, double h,
                                     const RegularisationRules& rules,
                                     const std::function<bool(const Vec2&)>& outside);

}  // namespace tf::pfem
