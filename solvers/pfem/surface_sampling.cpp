// Gauges, probes and the integral diagnostics of PfemSimulation, read off the fluid mesh.
#include <algorithm>
#include <cmath>

#include "pfem/p1_triangle.hpp"
#include "pfem/pfem_simulation.hpp"

namespace tf::pfem {

double PfemSimulation::surface_elevation(double x) const {
  double y_top = -INFINITY;
  for (const Edge& e : mesh_.free_surface_edges) {
    const Vec2& a = nodes_.x[e[0]];
    const Vec2& b = nodes_.x[e[1]];
    if ((a.x() - x) * (b.x() - x) > 0 || a.x() == b.x()) continue;
    const double s = (x - a.x()) / (b.x() - a.x());
    y_top = std::max(y_top, a.y() + s * (b.y() - a.y()));
  }
  if (!std::isfinite(y_top)) y_top = scene_.flume.bed_y(x);
  return y_top - scene_.flume.still_water_level;
}

double PfemSimulation::runup_elevation() const {
  const Flume& f = scene_.flume;
  double top = -INFINITY;
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (!wall_[i] && mesh_.in_mesh[i] && f.x_end() - nodes_.x[i].x() < kRunupBandSpacings * h_) top = std::max(top, nodes_.x[i].y());
  if (!std::isfinite(top)) top = f.bed_y(f.x_end());
  return top - f.still_water_level;
}

double PfemSimulation::probe_pressure(const PressureProbe& probe) const {
  // Barycentric coordinates of the probe point; the triangle whose smallest one is largest
  // holds the point (a point on a wall face may sit a rounding error outside).
  double best = -INFINITY;
  std::array<double, 3> weights{};
  const Triangle* holder = nullptr;
  const Vec2& q = probe.point;
  for (const Triangle& t : mesh_.triangles) {
    const Vec2& x0 = nodes_.x[t[0]];
    const Vec2& x1 = nodes_.x[t[1]];
    const Vec2& x2 = nodes_.x[t[2]];
    if ((x0 - q).norm() > 3 * h_) continue;
    const double area = signed_area(x0, x1, x2);
    const std::array<double, 3> l{signed_area(q, x1, x2) / area, signed_area(x0, q, x2) / area,
                                  signed_area(x0, x1, q) / area};
    const double lowest = std::min({l[0], l[1], l[2]});
    if (lowest > best) {
      best = lowest;
      weights = l;
      holder = &t;
    }
  }
  if (!holder || best < -0.5) return 0.0;  // dry: no fluid triangle at the probe
  double p = 0, wsum = 0;
  for (int k = 0; k < 3; ++k) {
    const double w = std::clamp(weights[k], 0.0, 1.0);
    p += w * nodes_.p[(*holder)[k]];
    wsum += w;
  }
  return p / wsum;
}

Diagnostics PfemSimulation::diagnostics() const {
  Diagnostics d;
  std::vector<double> mass(nodes_.size(), 0.0);
  for (const Triangle& t : mesh_.triangles) {
    const double a = signed_area(nodes_.x[t[0]], nodes_.x[t[1]], nodes_.x[t[2]]);
    d.fluid_area += a;
    for (const auto i : t) mass[i] += fluid_.rho * a / 3.0;
  }
  d.front_x = -INFINITY;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (wall_[i]) continue;
    const double speed = nodes_.v[i].norm();
    d.max_speed = std::max(d.max_speed, speed);
    d.kinetic += 0.5 * mass[i] * speed * speed;
    d.potential += mass[i] * scene_.fluid.gravity * nodes_.x[i].y();
    if (mesh_.in_mesh[i]) d.front_x = std::max(d.front_x, nodes_.x[i].x());
  }
  return d;
}

}  // namespace tf::pfem
