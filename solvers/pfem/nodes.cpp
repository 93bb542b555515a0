#include "pfem/nodes.hpp"

#include <algorithm>
#include <cmath>

#include "core/scene/initial_water.hpp"
#include "core/scene/segment_distance.hpp"

namespace tf::pfem {
namespace {

// Points at spacing <= dx from a to b; `first` and `last` say whether the ends are included.
void add_segment(NodeSet& n, Vec2 a, Vec2 b, double dx, NodeKind k, bool first, bool last) {
  const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / dx - 1e-9)));
  for (int i = first ? 0 : 1; i <= (last ? pieces : pieces - 1); ++i)
    n.push(a + (b - a) * (static_cast<double>(i) / pieces), Vec2::Zero(), 0.0, k);
}

void add_vertical_wall(NodeSet& n, const Flume& f, double x, double dx, NodeKind k) {
  const double y0 = f.bed_y(x);
  for (int j = 1; y0 + j * dx <= f.wall_top + 1e-9; ++j) n.push({x, y0 + j * dx}, Vec2::Zero(), 0.0, k);
}

}  // namespace

std::size_t NodeSet::fluid_count() const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), NodeKind::fluid));
}

void NodeSet::push(Vec2 pos, Vec2 vel, double pressure, NodeKind k, Vec2 acc) {
  x.push_back(pos);
  v.push_back(vel);
  a.push_back(acc);
  p.push_back(pressure);
  kind.push_back(k);
  surface.push_back(1);
  wet.push_back(0);
}

void NodeSet::erase_if(const std::vector<std::uint8_t>& remove) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (remove[i]) continue;
    x[w] = x[i];
    v[w] = v[i];
    a[w] = a[i];
    p[w] = p[i];
    kind[w] = kind[i];
    surface[w] = surface[i];
    wet[w] = wet[i];
    ++w;
  }
  x.resize(w);
  v.resize(w);
  a.resize(w);
  p.resize(w);
  kind.resize(w);
  surface.resize(w);
  wet.resize(w);
}

bool inside_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double distance_to_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  double d = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i)
    d = std::min(d, segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  return d;
}

NodeSet generate_nodes(const Scene& scene, double paddle_x) {
  const Flume& f = scene.flume;
  const double dx = scene.dx;
  const double g = scene.fluid.gravity, rho = scene.fluid.rho;
  NodeSet n;
  const int columns = static_cast<int>(std::floor((f.water_x_max - paddle_x) / dx + 1e-9));
  const double bed0 = f.bed_y(paddle_x);
  for (int i = 1; i <= columns; ++i) {
    const double x = paddle_x + i * dx;
    if (f.right_wall && x > f.x_end() - 0.5 * dx) break;  // the right wall's nodes close the end
    const double bed = f.bed_y(x), top = initial_surface_y(scene, x);
    const int rows = std::max(1, static_cast<int>(std::lround((top - bed0) / dx)));
    const double dy = (top - bed0) / rows;
    for (int j = static_cast<int>(std::ceil((bed - bed0) / dy + 0.5)); j <= rows; ++j) {
      const Vec2 pos{x, bed0 + (top - bed0) * j / rows};
      const bool blocked = std::any_of(scene.obstacles.begin(), scene.obstacles.end(), [&](const Obstacle& o) {
        return inside_polygon(o.vertices, pos) || distance_to_polygon(o.vertices, pos) < 0.5 * dx;
      });
      if (!blocked) n.push(pos, Vec2::Zero(), rho * g * (top - pos.y()), NodeKind::fluid);
    }
  }
  for (std::size_t s = 0; s + 1 < f.bathymetry.size(); ++s)
    add_segment(n, f.bathymetry[s], f.bathymetry[s + 1], dx, NodeKind::bed, s == 0, true);
  add_vertical_wall(n, f, paddle_x, dx, NodeKind::paddle);
  if (f.right_wall) add_vertical_wall(n, f, f.x_end(), dx, NodeKind::right_wall);
  for (const Obstacle& o : scene.obstacles)
    for (std::size_t s = 0; s < o.vertices.size(); ++s)
      add_segment(n, o.vertices[s], o.vertices[(s + 1) % o.vertices.size()], dx, NodeKind::obstacle, true, false);
  // Wall nodes under water start with the hydrostatic pressure of the water column above them.
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n.is_wall(i)) {
      const double xc = std::clamp(n.x[i].x(), f.x_begin(), f.x_end());
      const bool wet = xc >= paddle_x - 0.01 * dx && xc <= f.water_x_max + 0.5 * dx;
      const double depth = initial_surface_y(scene, xc) - n.x[i].y();
      n.wet[i] = wet && depth > -0.01 * dx;
      n.p[i] = n.wet[i] ? rho * g * std::max(0.0, depth) : 0.0;
    }
  return n;
}

}  // namespace tf::pfem
