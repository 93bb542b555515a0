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

// The other free-surface neighbour of node i than j, or -1 unless i has exactly two.
std::int32_t other_surface_neighbour(const std::vector<std::vector<std::int32_t>>& around, std::int32_t i, std::int32_t j) {
  const auto& s = around[static_cast<std::size_t>(i)];
  if (s.size() != 2 || (s[0] != j && s[1] != j)) return -1;
  return s[0] == j ? s[1] : s[0];
}

// Where the merged node of the surface pair (a, b) goes. When a and b are neighbours along the
// surface P - a - b - N, the point m on the normal to PN through the pair's midpoint with
// area(P, m, N) = area(P, a, b, N): the water's area is kept. Otherwise the midpoint.
Vec2 merged_position(const NodeSet& nodes, const std::vector<std::vector<std::int32_t>>& around, std::int32_t a,
                     std::int32_t b) {
  const Vec2 mid = 0.5 * (nodes.x[a] + nodes.x[b]);
  const std::int32_t p = other_surface_neighbour(around, a, b), q = other_surface_neighbour(around, b, a);
  if (p < 0 || q < 0 || p == q) return mid;
  const Vec2 P = nodes.x[p], N = nodes.x[q], d = N - P;
  const double length = d.norm();
  if (length <= 0) return mid;
  const Vec2 u(d.y() / length, -d.x() / length);  // area(P, mid + s u, N) = area(P, mid, N) + s |d| / 2
  const double before = signed_area(P, nodes.x[a], nodes.x[b]) + signed_area(P, nodes.x[b], N);
  const double s = 2.0 * (before - signed_area(P, mid, N)) / length;
  return mid + s * u;
}

}  // namespace

RemovalPlan plan_removal(const NodeSet& nodes, const FluidMesh& mesh, double h, const RegularisationRules& rules,
                         const std::function<bool(const Vec2&)>& outside) {
  const std::size_t n = nodes.size();
  RemovalPlan plan{std::vector<std::uint8_t>(n, 0), {}};
  std::vector<std::uint8_t>& remove = plan.remove;
  std::vector<std::uint8_t> merged(n, 0);
  const auto fluid = [&](std::int32_t i) { return !nodes.is_wall(static_cast<std::size_t>(i)); };
  for (std::size_t i = 0; i < n; ++i)
    if (fluid(static_cast<std::int32_t>(i)) && outside(nodes.x[i])) remove[i] = 1;
  for (const Triangle& t : mesh.triangles) {
    int walls = 0;
    for (const auto i : t) walls += !fluid(i);
    for (int e = 0; e < 3; ++e) {
      std::int32_t a = t[e], b = t[(e + 1) % 3];
      if (remove[a] || remove[b] || (!fluid(a) && !fluid(b))) continue;
      const bool surface = mesh.free_surface[a] || mesh.free_surface[b];
      if ((nodes.x[a] - nodes.x[b]).norm() >= (surface ? rules.remove_surface : rules.remove_interior) * h) continue;
      // b goes: the fluid one of the pair, the interior one when a is on the surface.
      if (!fluid(b) || (fluid(a) && mesh.free_surface[b] && !mesh.free_surface[a])) std::swap(a, b);
      remove[b] = 1;
      if (fluid(a) && mesh.free_surface[a] && mesh.free_surface[b] && !merged[a]) {
        merged[a] = 1;
        plan.merges.push_back({a, b});
      }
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
  std::erase_if(plan.merges, [&](const auto& m) { return remove[m[0]] != 0; });
  return plan;
}

RegularisationCount regularise_nodes(NodeSet& nodes, const FluidMesh& mesh, double h,
                                     const RegularisationRules& rules,
                                     const std::function<bool(const Vec2&)>& outside) {
  const std::size_t n = nodes.size();
  RemovalPlan plan = plan_removal(nodes, mesh, h, rules, outside);
  std::vector<std::uint8_t>& remove = plan.remove;
  std::vector<std::vector<std::int32_t>> surface_neighbours(n);
  for (const Edge& e : mesh.free_surface_edges) {
    surface_neighbours[static_cast<std::size_t>(e[0])].push_back(e[1]);
    surface_neighbours[static_cast<std::size_t>(e[1])].push_back(e[0]);
  }
  for (const auto& [kept, gone] : plan.merges) {
    nodes.x[kept] = merged_position(nodes, surface_neighbours, kept, gone);
    nodes.v[kept] = 0.5 * (nodes.v[kept] + nodes.v[gone]);
    nodes.a[kept] = 0.5 * (nodes.a[kept] + nodes.a[gone]);
    nodes.p[kept] = 0.5 * (nodes.p[kept] + nodes.p[gone]);
  }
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
  const auto longest_first = [](const LongEdge& l, const LongEdge& r) { return l.length > r.length; };
  std::sort(long_edges.begin(), long_edges.end(), longest_first);
  std::vector<std::uint8_t> used(n, 0);
  const auto split = [&](const LongEdge& e) {
    used[e.a] = used[e.b] = 1;
    nodes.push(0.5 * (nodes.x[e.a] + nodes.x[e.b]), 0.5 * (nodes.v[e.a] + nodes.v[e.b]),
               0.5 * (nodes.p[e.a] + nodes.p[e.b]), NodeKind::fluid, 0.5 * (nodes.a[e.a] + nodes.a[e.b]));
    nodes.surface.back() = mesh.free_surface[e.a] && mesh.free_surface[e.b];
    ++count.inserted;
  };
  const auto available = [&](const LongEdge& e) { return !used[e.a] && !used[e.b] && !remove[e.a] && !remove[e.b]; };
  std::vector<LongEdge> long_surface_edges;
  for (const Edge& e : mesh.free_surface_edges) {
    const double len = (nodes.x[e[0]] - nodes.x[e[1]]).norm();
    if (fluid(e[0]) && fluid(e[1]) && len > rules.insert_length * h) long_surface_edges.push_back({len, e[0], e[1]});
  }
  std::sort(long_surface_edges.begin(), long_surface_edges.end(), longest_first);
  for (const LongEdge& e : long_surface_edges)
    if (available(e)) split(e);
  for (const LongEdge& e : long_edges) {
    if (count.inserted >= count.removed) break;
    if (available(e)) split(e);
  }
  count.new_index.assign(n, -1);
  std::int32_t next = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!remove[i]) count.new_index[i] = next++;  // erase_if keeps the order of the rest
  remove.resize(nodes.size(), 0);
  if (count.removed > 0) nodes.erase_if(remove);
  return count;
}

}  // namespace tf::pfem
