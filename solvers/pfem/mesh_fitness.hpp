#pragma once
// Remeshing on a quality test (pfem.remesh = "on_quality"; pfem.md, "Remeshing"): the mesh of
// the last remesh serves the next step as long as it is still the mesh a remesh would build
// closely enough, that is
// - no node has moved more than max_move h since that remesh (so no new contact, no surface
//   approaching a wall or another surface, no isolated node rejoining goes unseen: they need a
//   spacing or more of travel), and
// - every triangle keeps its orientation and passes the alpha-shape circumradius test at the
//   nodes' current positions.
// Node regularisation (a node too close to another or squeezed against a wall) is tested apart
// (plan_removal in node_regularisation.hpp).
#include <span>
#include <vector>

#include "pfem/alpha_filter.hpp"

namespace tf::pfem {

bool mesh_still_fit(const std::vector<Triangle>& triangles, std::span<const Vec2> x, std::span<const Vec2> x_remeshed,
                    const NodeFlags& flags, double h, const AlphaRules& rules, double max_move);

}  // namespace tf::pfem
