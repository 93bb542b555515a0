#include "pfem/mesh_boundary.hpp"

#include <algorithm>

#include "pfem/p1_triangle.hpp"

namespace tf::pfem {

FluidMesh build_fluid_mesh(std::vector<Triangle> triangles, std::span<const std::uint8_t> wall) {
  const std::size_t n = wall.size();
  FluidMesh m;
  m.in_mesh.assign(n, 0);
  m.free_surface.assign(n, 0);
  m.surface_edge_mask.assign(triangles.size(), 0);
  // Edges grouped by their lower node (counting sort), each with its triangle and the local
  // node opposite it (4 e + k), then counted within each group.
  struct HalfEdge {
    std::int32_t upper, owner;
    bool operator<(const HalfEdge& o) const { return upper < o.upper; }
  };
  std::vector<std::int32_t> start(n + 1, 0);
  for (const Triangle& t : triangles)
    for (int e = 0; e < 3; ++e) ++start[std::min(t[e], t[(e + 1) % 3]) + 1];
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  std::vector<HalfEdge> other(start[n]);
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const Triangle& t = triangles[f];
    for (int e = 0; e < 3; ++e) {
      const std::int32_t a = t[e], b = t[(e + 1) % 3];
      other[fill[std::min(a, b)]++] = {std::max(a, b), static_cast<std::int32_t>(4 * f + (e + 2) % 3)};
      m.in_mesh[a] = 1;
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    auto first = other.begin() + start[a], last = other.begin() + start[a + 1];
    std::sort(first, last);
    for (auto it = first; it != last;) {
      auto next = std::find_if(it, last, [&](const HalfEdge& h) { return h.upper != it->upper; });
      const std::int32_t b = it->upper;
      if (next - it == 1 && !(wall[a] && wall[b])) {
        m.free_surface_edges.push_back({static_cast<std::int32_t>(a), b});
        m.surface_edge_mask[it->owner / 4] |= static_cast<std::uint8_t>(1u << (it->owner % 4));
        if (!wall[a]) m.free_surface[a] = 1;
        if (!wall[b]) m.free_surface[b] = 1;
      }
      it = next;
    }
  }
  m.triangles = std::move(triangles);
  return m;
}

std::vector<std::uint64_t> sorted_edges(const std::vector<Triangle>& triangles, std::span<const std::int32_t> index) {
  // Bucketed by the lower node (a counting sort), each bucket of a few upper nodes sorted alone:
  // linear in the edges, where one sort of every key was a tenth of a 1e5-node remesh.
  const std::int32_t top = index.empty() ? -1 : *std::max_element(index.begin(), index.end());
  std::vector<int> start(static_cast<std::size_t>(top) + 2, 0);
  const auto each_edge = [&](const auto& visit) {
    for (const Triangle& t : triangles)
      for (int k = 0; k < 3; ++k) {
        const std::int32_t a = index[t[k]], b = index[t[(k + 1) % 3]];
        if (a >= 0 && b >= 0) visit(std::min(a, b), std::max(a, b));
      }
  };
  each_edge([&](std::int32_t lo, std::int32_t) { ++start[lo + 1]; });
  for (std::size_t i = 0; i + 1 < start.size(); ++i) start[i + 1] += start[i];
  std::vector<std::int32_t> upper(static_cast<std::size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  each_edge([&](std::int32_t lo, std::int32_t hi) { upper[fill[lo]++] = hi; });
  std::vector<std::uint64_t> keys;
  keys.reserve(upper.size() / 2 + 1);
  for (std::size_t a = 0; a + 1 < start.size(); ++a) {
    const auto first = upper.begin() + start[a], last = upper.begin() + start[a + 1];
    std::sort(first, last);
    for (auto it = first; it != last; ++it)
      if (it == first || *it != *(it - 1)) keys.push_back(edge_key(static_cast<std::int32_t>(a), *it));
  }
  return keys;
}

std::vector<std::uint8_t> FluidMesh::free_velocity(std::span<const std::uint8_t> wall) const {
  std::vector<std::uint8_t> free(in_mesh.size());
  for (std::size_t i = 0; i < free.size(); ++i) free[i] = !wall[i] && in_mesh[i];
  return free;
}

double mesh_area(const std::vector<Triangle>& triangles, std::span<const Vec2> x) {
  double a = 0;
  for (const Triangle& t : triangles) a += signed_area(x[t[0]], x[t[1]], x[t[2]]);
  return a;
}

}  // namespace tf::pfem
