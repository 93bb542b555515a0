#include "pfem/alpha_filter.hpp"

#include <algorithm>
#include <cmath>

#include "pfem/p1_triangle.hpp"

namespace tf::pfem {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// dA/dt of the triangle moving with its nodal velocities.
double area_rate(const Triangle& t, std::span<const Vec2> x, std::span<const Vec2> v) {
  const Vec2 e1 = x[t[1]] - x[t[0]], e2 = x[t[2]] - x[t[0]];
  const Vec2 w1 = v[t[1]] - v[t[0]], w2 = v[t[2]] - v[t[0]];
  return 0.5 * (cross(w1, e2) + cross(e1, w2));
}

// A triangle of two wall nodes and a free-surface node under both, on a wall edge steeper
// than 45 degrees: the edge is above the water line (a wet wall node stays wet while it is
// in the mesh, so without this the water would hang on the paddle above its surface).
bool dry_steep_wall(const Triangle& t, std::span<const Vec2> x, const NodeFlags& flags) {
  int k = 0;
  while (flags.wall[t[k]]) ++k;
  const Vec2& f = x[t[k]];
  const Vec2& w1 = x[t[(k + 1) % 3]];
  const Vec2& w2 = x[t[(k + 2) % 3]];
  const bool steep = std::abs(w1.x() - w2.x()) < std::abs(w1.y() - w2.y());
  return steep && f.y() < std::min(w1.y(), w2.y());
}

// A triangle of two fluid nodes and a wall node that is not the water's: the wall node above
// both and beside both (x outside their span), the surface reaching up and sideways to a wall
// node, as to the paddle above the water line; or below both, the bed under or ahead of a
// tongue of surface nodes (the triangle would fill the air between them). Under a box's bottom
// the wall node lies above and between the fluid nodes and may join them.
bool bridges_to_wall(const Triangle& t, std::span<const Vec2> x, const NodeFlags& flags) {
  int k = 0;
  while (!flags.wall[t[k]]) ++k;
  const Vec2& w = x[t[k]];
  const Vec2& a = x[t[(k + 1) % 3]];
  const Vec2& b = x[t[(k + 2) % 3]];
  const bool above = w.y() > std::max(a.y(), b.y());
  const bool below = w.y() < std::min(a.y(), b.y());
  const bool beside = w.x() < std::min(a.x(), b.x()) || w.x() > std::max(a.x(), b.x());
  return (above && beside) || below;
}

// Whether the triangle's three edges are edges of the previous mesh.
bool of_previous_mesh(const Triangle& t, const NodeFlags& flags) {
  const auto& old = flags.previous_edges;
  if (old.empty()) return false;
  for (int k = 0; k < 3; ++k)
    if (!std::binary_search(old.begin(), old.end(), edge_key(t[k], t[(k + 1) % 3]))) return false;
  return true;
}

}  // namespace

std::vector<std::uint8_t> wet_walls(const std::vector<Triangle>& delaunay, std::span<const std::uint8_t> wall,
                                    std::span<const std::uint8_t> surface, std::span<const std::uint8_t> wet) {
  std::vector<std::uint8_t> out(wet.begin(), wet.end());
  for (const Triangle& t : delaunay) {
    const bool interior = std::any_of(t.begin(), t.end(), [&](std::int32_t i) { return !wall[i] && !surface[i]; });
    if (interior)
      for (const auto i : t) out[i] = out[i] || wall[i];
  }
  return out;
}

bool within_alpha(const Triangle& t, std::span<const Vec2> x, const NodeFlags& flags, double h, const AlphaRules& rules) {
  const bool interior = std::none_of(t.begin(), t.end(), [&](std::int32_t i) { return flags.wall[i] || flags.surface[i]; });
  const double factor = interior ? rules.interior_factor : rules.boundary_factor;
  const double r = circumradius(x[t[0]], x[t[1]], x[t[2]]);
  const double limit = rules.alpha * h * factor;
  // Only a triangle between both limits needs the (costlier) look-up in the previous mesh.
  if (r < limit * std::min(1.0, rules.keep_factor)) return true;
  if (r >= limit * std::max(1.0, rules.keep_factor)) return false;
  return r < limit * (of_previous_mesh(t, flags) ? rules.keep_factor : 1.0);
}

bool keep_triangle(const Triangle& t, std::span<const Vec2> x, std::span<const Vec2> v,
                   const NodeFlags& flags, double h, const AlphaRules& rules) {
  int walls = 0, surface = 0, dry = 0;
  for (const auto i : t) {
    walls += flags.wall[i];
    surface += flags.surface[i] && !flags.wall[i];
    dry += flags.wall[i] && !flags.wet[i];
  }
  if (walls == 3 || (walls == 2 && dry > 0)) return false;
  if (walls == 2 && surface == 1 && dry_steep_wall(t, x, flags)) return false;
  if (walls == 1 && dry == 1 && surface == 2 && bridges_to_wall(t, x, flags)) return false;
  if (!within_alpha(t, x, flags, h, rules)) return false;
  if ((flags.gap_at_walls ? walls + surface > 0 : walls == 0 && surface > 0) && flags.previous_domain &&
      !flags.previous_domain->covers((x[t[0]] + x[t[1]] + x[t[2]]) / 3.0))
    return false;
  if (surface == 3) {
    double lo = INFINITY, hi = 0;
    for (const auto i : t) {
      lo = std::min(lo, v[i].norm());
      hi = std::max(hi, v[i].norm());
    }
    if (hi > rules.speed_ratio * lo && area_rate(t, x, v) < 0) return false;
  }
  return true;
}

std::vector<Triangle> alpha_filter(const std::vector<Triangle>& delaunay, std::span<const Vec2> x,
                                   std::span<const Vec2> v, const NodeFlags& flags, double h,
                                   const AlphaRules& rules) {
  std::vector<Triangle> kept;
  kept.reserve(delaunay.size());
  for (const Triangle& t : delaunay)
    if (keep_triangle(t, x, v, flags, h, rules)) kept.push_back(t);
  std::vector<int> fluid_triangles(x.size(), 0);  // kept triangles of each fluid node
  for (const Triangle& t : kept)
    for (const auto i : t) fluid_triangles[i] += !flags.wall[i];
  std::erase_if(kept, [&](const Triangle& t) {  // a lone drop on a wall
    int walls = 0, lone = 0;
    for (const auto i : t) {
      walls += flags.wall[i];
      lone += !flags.wall[i] && fluid_triangles[i] == 1;
    }
    return walls == 2 && lone == 1;
  });
  return kept;
}

}  // namespace tf::pfem
