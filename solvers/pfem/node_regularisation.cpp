#include "pfem/node_regularisation.hpp"

#include <algorithm>
#include <cmath>

#include "pfem/p1_triangle.hpp"

namespace tf::pfem {
namespace {

struct LongEdge {
  double length;
  std::int32_t a, b;
};

}  // namespace

std::vector<std::uint8_t> nodes_to_remove(const NodeSet& nodes, const FluidMesh& mesh, double h,
                                          const RegularisationRules& rules,
                                          const std::function<bool(const Vec2&)>& outside) {
  const std::size_t n = nodes.size();
  std::vector<std::uint8_t> remove(n, 0);
  const auto fluid = [&](std::int32_t i) { return !nodes.is_wall(static_cast<std::size_t>(i)); };
  for (std::size_t i = 0; i < n; ++i)
    if (fluid(static_cast<std::int32_t>(i)) && outside(nodes.x[i])) remove[i] = 1;
  for (const Triangle& t : mesh.triangles) {
    int walls = 0;
    for (const auto i : t) walls += !fluid(i);
    for (int e = 0; e < 3; ++e) {
      const std::int32_t a = t[e], b = t[(e + 1) % 3];
      if (remove[a] || remove[b] || (!fluid(a) && !fluid(b))) continue;
      const bool surface = mesh.free_surface[a] || mesh.free_surface[b];
      if ((nodes.x[a] - nodes.x[b]).norm() < (surface ? rules.remove_surface : rules.remove_interior) * h)
        remove[fluid(b) ? b : a] = 1;
    }
    if (walls != 2) continue;
    int k = 0;
    while (!fluid(t[k])) ++k;
    const Vec2& w1 = nodes.x[t[(k + 1) % 3]];
    const Vec2& w2 = nodes.x[t[(k + 2) % 3]];
    const double base = (w2 - w1).norm();
    const double height = 2.0 * signed_area(nodes.x[t[k]], w1, w2) / base;  // > 0 on the water side
    if (height < rules.squeeze * base) remove[t[k]] = 1;
  }
  return remove;
}

RegularisationCount regularise_nodes(NodeSet& nodes, const FluidMesh& mesh, double h,
                                     const RegularisationRules& rules,
                                     const std::function<bool(const Vec2&)>& outside) {
  const std::size_t n = nodes.size();
  std::vector<std::uint8_t> remove = nodes_to_remove(nodes, mesh, h, rules, outside);
  const auto fluid = [&](std::int32_t i) { return !nodes.is_wall(static_cast<std::size_t>(i)); };
  std::vector<LongEdge> long_edges;
  for (const Triangle& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const std::int32_t a = t[e], b = t[(e + 1) % 3];
      const double len = (nodes.x[a] - nodes.x[b]).norm();
      if (a < b && len > rules.insert_length * h && (fluid(a) || fluid(b))) long_edges.push_back({len, a, b});
    }
  RegularisationCount count;
  count.removed = static_cast<int>(std::count(remove.begin(), remove.end(), 1));
  std::sort(long_edges.begin(), long_edges.end(), [](const LongEdge& l, const LongEdge& r) { return l.length > r.length; });
  std::vector<std::uint8_t> used(n, 0);
  for (const LongEdge& e : long_edges) {
    if (count.inserted >= count.removed) break;
    if (used[e.a] || used[e.b] || remove[e.a] || remove[e.b]) continue;
    used[e.a] = used[e.b] = 1;
    nodes.push(0.5 * (nodes.x[e.a] + nodes.x[e.b]), 0.5 * (nodes.v[e.a] + nodes.v[e.b]),
               0.5 * (nodes.p[e.a] + nodes.p[e.b]), NodeKind::fluid, 0.5 * (nodes.a[e.a] + nodes.a[e.b]));
    ++count.inserted;
  }
  remove.resize(nodes.size(), 0);
  if (count.removed > 0) nodes.erase_if(remove);
  return count;
}

}  // namespace tf::pfem
