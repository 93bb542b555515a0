#pragma once
// The PFEM node cloud: one array per field. Fluid nodes carry the unknowns; wall nodes sit on
// the solid boundaries (bed, paddle, right wall, obstacles) and move only with the paddle.
#include <cstdint>
#include <vector>

#include "core/scene/scene.hpp"

namespace tf::pfem {

enum class NodeKind : std::uint8_t { fluid, bed, paddle, right_wall, obstacle };

struct NodeSet {
  std::vector<Vec2> x;  // position, m
  std::vector<Vec2> v;  // velocity, m/s
  std::vector<Vec2> a;  // acceleration of the last step, m/s2 (the trapezoidal rule's a_n)
  std::vector<double> p;  // pressure, Pa
  std::vector<NodeKind> kind;
  std::vector<std::uint8_t> surface;  // fluid node: free-surface or isolated in the last mesh (push: 1)
  std::vector<std::uint8_t> wet;      // wall node: in the last mesh (initially: under the water)

  std::size_t size() const { return x.size(); }
  bool is_wall(std::size_t i) const { return kind[i] != NodeKind::fluid; }
  std::size_t fluid_count() const;
  void push(Vec2 pos, Vec2 vel, double pressure, NodeKind k, Vec2 acc = Vec2::Zero());
  void erase_if(const std::vector<std::uint8_t>& remove);  // keeps the order of the rest
};

// Initial nodes (issue 4, "Mesh"):
// - fluid: a lattice of spacing dx from the paddle (x = i dx, i >= 1) to water_x_max, each
//   column in rows y_j = b0 + (y_s - b0) j / n, n = round((y_s - b0) / dx), from the bed at the
//   paddle b0 up to the initial surface y_s(x) (still level plus the sloshing mode), keeping
//   the rows more than half a row above the local bed: the top row lies on the surface, the
//   flat bed is a whole number of rows down, and over a slope the rows run on unbroken
//   (columns stretched to their own depth jump by a row wherever round(depth / dx) steps, and
//   a 1:50 beach at rest then lost 5 % of its area within 3 s);
//   lattice points within dx/2 of an obstacle or inside it are left out. Hydrostatic pressure
//   rho g (y_s(x) - y), at rest (wall nodes under the water too, and these are wet).
// - walls at spacing <= dx: the bed polyline (both ends), the paddle at x = paddle_x and the
//   right wall (from one dx above the bed up to wall_top), every obstacle face.
NodeSet generate_nodes(const Scene& scene, double paddle_x);

// Whether p lies inside the counter-clockwise polygon (even-odd rule).
bool inside_polygon(const std::vector<Vec2>& polygon, const Vec2& p);
// Distance from p to the polygon's boundary.
double distance_to_polygon(const std::vector<Vec2>& polygon, const Vec2& p);

}  // namespace tf::pfem
