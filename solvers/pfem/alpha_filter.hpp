#pragma once
// The alpha-shape filter of PFEM (pfem.md, "Remeshing"): of the Delaunay triangles, keep those
// that are fluid. A triangle is kept when its circumradius R < alpha h f, h the nodal spacing
// and f a per-triangle factor, and none of the rejection rules applies:
// - f = interior_factor when its three nodes are interior fluid nodes (of the previous mesh),
//   boundary_factor otherwise (a wall node, a free-surface or isolated node);
// - a triangle made only of wall nodes is rejected, and so is one of two wall nodes and a
//   fluid node unless both wall nodes are wet (wet_walls below): otherwise the wall nodes just
//   above a free surface would join it by a dry triangle (the water would climb the wall and
//   the contact node would carry the weight of that triangle without its pressure), and the
//   front of a flow would add dry triangles over the bed ahead of it; and one of two wall
//   nodes on a wall edge steeper than 45 degrees and a free-surface node below both is
//   rejected: that edge is above the water line (without it the water of U15 climbed the
//   paddle by a triangle once a splash had wetted a node there, and stayed on it); so is one
//   of two free-surface nodes and a dry wall node above and beside both: the surface would
//   climb the paddle or an end wall (focused_impact at dx 0.1 m gained 4.9 % of its area in
//   17.6 s that way once long surface edges were split, and stopped on the guard; with the
//   rule it runs its 20 s, +1.27 %); and one of two free-surface nodes and a dry wall node
//   below both: the bed under or ahead of a tongue of surface nodes, whose triangle would fill
//   the air between them (the dam break at dx 0.04 m gained up to 1.19 % of its area by
//   T = 2.6 and led Martin and Moyce by 16-21 % at T = 1-1.22; with the rule 0.42 % and
//   12-13 %). A dry wall node above and between them (a box's bottom) may join them: water
//   within a spacing of the box touches it (air_gap_test);
// - with [pfem] contact_gap > 0, a triangle with a wall or free-surface node whose centroid lies
//   outside the previous mesh (at the nodes' positions before the remesh) by more than
//   contact_gap h is rejected
//   (previous_domain.hpp): it would fill air where the water meets a wall or itself within
//   alpha h, as under the nose of a front each time it passes a bed node and along a sheet
//   running up a wall; water closes a gap once it has come within about three times the gap
//   (the benchmark dam break at dx 0.04 m gained 5 % of its area by t = 1.0 s and stopped on
//   the guard; with the rule it stays within 0.2 % up to the wall impact and runs its 2 s);
//   with contact_gap_walls = false only a triangle of fluid nodes is checked: the water meets
//   a wall freely but closes on itself only across the gap (the broken bore of the composite
//   beach's case C at dx 0.025 m trapped air that the remesh filled, and gained 5 % of its area
//   by t = 280.5 s; with the check on fluid triangles only it runs its 285 s at -0.6 % and
//   runs up the wall 0.220 m, checked at the walls too 0.143 m: the swash climbs the dry bed
//   only once within the gap of it);
// - a triangle of free-surface nodes only (previous mesh) whose nodal speeds differ by more than
//   speed_ratio and whose area is shrinking is rejected: it would bridge two approaching free
//   surfaces (a jet reaching a pool) before they touch.
// Of the kept triangles, alpha_filter then drops one of two wall nodes and a fluid node that is
// in no other kept triangle: that node is a lone drop on the wall, one triangle's continuity
// row for three pressures with only its velocity free, and the iteration converged on it only
// at microsecond steps (the focused impact at dx 0.014 m stalled at t = 19.77 s on a drop at
// the box's top front corner, 7 mm above the top; without the triangle it ran on at 1 ms). The
// drop flies ballistically until it meets water again.
// A triangle whose three edges were edges of the previous mesh was water a step ago: its limit
// is keep_factor times larger (hysteresis: a crest or a thinning film stretched a little past
// the limit stays water, a new triangle must pass the limit itself; U24 at dx 0.2 m lost
// 1.5 % of its area at the crests along the flat within 38 s without it).
// The boundary factor keeps the water from bridging to a structure across an air gap: a gap
// of width d needs R >= d/2, rejected for d > 2 alpha h boundary_factor (2.6 h by default).
#include <cstdint>
#include <span>
#include <vector>

#include "pfem/delaunay.hpp"
#include "pfem/mesh_boundary.hpp"
#include "pfem/previous_domain.hpp"

namespace tf::pfem {

struct AlphaRules {
  double alpha = 1.25;
  double interior_factor = 1.75;
  double boundary_factor = 1.05;
  double speed_ratio = 1.5;
  double keep_factor = 1.25;
};

struct NodeFlags {
  std::span<const std::uint8_t> wall;     // 1 for a wall node
  std::span<const std::uint8_t> surface;  // 1 for a free-surface or isolated node (previous mesh)
  std::span<const std::uint8_t> wet;      // 1 for a wall node of the previous mesh
  std::span<const std::uint64_t> previous_edges = {};  // sorted edge_key()s of the previous mesh
  const PreviousDomain* previous_domain = nullptr;     // the previous mesh's water (none: no check)
  bool gap_at_walls = true;  // the check also for a triangle with a wall node ([pfem] contact_gap_walls)
};

// Wet wall nodes: those of the previous mesh (wet) and those sharing a Delaunay triangle with an
// interior fluid node (surface == 0), which is under water on every side.
std::vector<std::uint8_t> wet_walls(const std::vector<Triangle>& delaunay, std::span<const std::uint8_t> wall,
                                    std::span<const std::uint8_t> surface, std::span<const std::uint8_t> wet);

// The circumradius test alone: R < alpha h f (times keep_factor for a triangle of the previous mesh).
bool within_alpha(const Triangle& t, std::span<const Vec2> x, const NodeFlags& flags, double h, const AlphaRules& rules);

bool keep_triangle(const Triangle& t, std::span<const Vec2> x, std::span<const Vec2> v,
                   const NodeFlags& flags, double h, const AlphaRules& rules);

std::vector<Triangle> alpha_filter(const std::vector<Triangle>& delaunay, std::span<const Vec2> x,
                                   std::span<const Vec2> v, const NodeFlags& flags, double h,
                                   const AlphaRules& rules);

}  // namespace tf::pfem
