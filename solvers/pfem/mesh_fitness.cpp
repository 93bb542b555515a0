#include "pfem/mesh_fitness.hpp"

#include <algorithm>

#include "pfem/p1_triangle.hpp"

namespace tf::pfem {

bool mesh_still_fit(const std::vector<Triangle>& triangles, std::span<const Vec2> x, std::span<const Vec2> x_remeshed,
                    const NodeFlags& flags, double h, const AlphaRules& rules, double max_move) {
  if (x.size() != x_remeshed.size()) return false;
  const double max_move2 = max_move * max_move * h * h;
  for (std::size_t i = 0; i < x.size(); ++i)
    if ((x[i] - x_remeshed[i]).squaredNorm() > max_move2) return false;
  return std::all_of(triangles.begin(), triangles.end(), [&](const Triangle& t) {
    return signed_area(x[t[0]], x[t[1]], x[t[2]]) > 0 && within_alpha(t, x, flags, h, rules);
  });
}

}  // namespace tf::pfem
