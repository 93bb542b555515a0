#pragma once
// The fluid mesh after the alpha filter and its boundary (pfem.md, "Remeshing"): an edge of a
// single kept triangle is a boundary edge; it is a free-surface edge when one of its nodes is
// not a wall node. Free-surface nodes are the fluid nodes of free-surface edges (a wall node
// where the surface meets the wall keeps its pressure unknown); fluid nodes in no kept
// triangle are isolated (they fly ballistically until they rejoin).
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "pfem/delaunay.hpp"

namespace tf::pfem {

using Edge = std::array<std::int32_t, 2>;

struct FluidMesh {
  std::vector<Triangle> triangles;
  std::vector<std::uint8_t> in_mesh;       // per node: in some kept triangle
  std::vector<std::uint8_t> free_surface;  // per node: fluid node on a free-surface edge
  std::vector<Edge> free_surface_edges;
  std::vector<std::uint8_t> surface_edge_mask;  // per triangle, bit k: its edge opposite its
                                                // node k is a free-surface edge

  bool isolated(std::size_t i, bool wall) const { return !wall && !in_mesh[i]; }
  // Per node: a fluid node in some kept triangle, whose velocity is an unknown of the step.
  std::vector<std::uint8_t> free_velocity(std::span<const std::uint8_t> wall) const;
};

// An undirected edge as one sortable number.
inline std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  return static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint32_t>(std::max(a, b));
}

// The sorted edge keys of the triangles, each node renumbered by index[node] (-1: left out).
std::vector<std::uint64_t> sorted_edges(const std::vector<Triangle>& triangles, std::span<const std::int32_t> index);

FluidMesh build_fluid_mesh(std::vector<Triangle> triangles, std::span<const std::uint8_t> wall);

// Total area of the triangles at positions x (the fluid area per metre of width), m2.
double mesh_area(const std::vector<Triangle>& triangles, std::span<const Vec2> x);

}  // namespace tf::pfem
