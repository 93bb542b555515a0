#include "sph/particle_generation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/scene/initial_water.hpp"
#include "core/scene/scene.hpp"
#include "core/scene/segment_distance.hpp"

namespace tf::sph {
namespace {

// Distance to the bed polyline, extended horizontally past both ends.
double bed_distance(const Flume& f, const Vec2& p, double extension) {
  const auto& b = f.bathymetry;
  double d = std::numeric_limits<double>::infinity();
  d = std::min(d, segment_distance(p, Vec2(b.front().x() - extension, b.front().y()), b.front()));
  d = std::min(d, segment_distance(p, b.back(), Vec2(b.back().x() + extension, b.back().y())));
  for (std::size_t k = 0; k + 1 < b.size(); ++k) d = std::min(d, segment_distance(p, b[k], b[k + 1]));
  return d;
}

bool inside_polygon(const std::vector<Vec2>& v, const Vec2& p) {
  bool in = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
      in = !in;
  return in;
}

double polygon_distance(const std::vector<Vec2>& v, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) d = std::min(d, segment_distance(p, v[i], v[(i + 1) % v.size()]));
  return d;
}

void add_wall(WallParticles& w, const Vec2& p, double mass, WallMotion motion, bool holds = false) {
  w.x.push_back(p.x());
  w.y.push_back(p.y());
  w.m.push_back(mass);
  w.motion.push_back(motion);
  w.holds.push_back(holds ? 1 : 0);
}

}  // namespace

InitialParticles generate_particles(const Scene& scene, const SphNumerics& n, bool paddle_moves, double paddle_x0) {
  const Flume& f = scene.flume;
  const double dx = n.dx;
  const double layers = n.wall_layers * dx;
  const double tol = 1e-9 * dx;
  // Lattice rows at y_ref + (j + 1/2) dy, dy = d / round(d / dx) with d the still depth at the
  // paddle: a whole number of rows fills that depth exactly (with dy = dx a depth that is not a
  // multiple of dx would lose up to a row, 8 % of the composite beach's 0.218 m at dx = 0.04).
  const double y_ref = f.bed_y(0.0);
  const double depth = f.still_water_level - y_ref;
  const double dy = depth / std::max(1.0, std::round(depth / dx));
  auto lattice_x = [&](long i) { return paddle_x0 + (static_cast<double>(i) + 0.5) * dx; };
  auto lattice_y = [&](long j) { return y_ref + (static_cast<double>(j) + 0.5) * dy; };
  auto row_index = [&](double y) { return static_cast<long>(std::floor((y - y_ref) / dy)); };
  auto col_index = [&](double x) { return static_cast<long>(std::floor((x - paddle_x0) / dx)); };

  InitialParticles out;
  const double wall_mass = n.rho0 * dx * dy;
  const double x_water = f.water_x_max > 0 ? std::min(f.water_x_max, f.x_end()) : f.x_end();

  // Fluid.
  FluidParticles& fl = out.fluid;
  std::vector<Vec2> fluid_points;
  for (long i = 0; lattice_x(i) < x_water; ++i) {
    const double x = lattice_x(i);
    const double ys = initial_surface_y(scene, x);
    for (long j = row_index(f.bed_y(x)) - 1; lattice_y(j) < ys; ++j) {
      // A lattice point is fluid or solid by the side of the surface it lies on, never dropped
      // for being near a surface: on a slope a clearance rule would leave a row-thick gap
      // between the bed's dummy particles and the fluid over long stretches (25 dx per row on
      // a 1:50 beach), into which still water slumps.
      const Vec2 p(x, lattice_y(j));
      if (p.y() < f.bed_y(x)) continue;
      bool blocked = false;
      for (const auto& o : scene.obstacles) blocked = blocked || inside_polygon(o.vertices, p);
      if (!blocked) fluid_points.push_back(p);
    }
  }
  fl.resize(fluid_points.size());
  for (std::size_t k = 0; k < fluid_points.size(); ++k) {
    const Vec2& p = fluid_points[k];
    const double pressure = n.rho0 * n.gravity * (initial_surface_y(scene, p.x()) - p.y());
    fl.x[k] = p.x();
    fl.y[k] = p.y();
    fl.rho[k] = n.rho0 + pressure / (n.c0 * n.c0);  // linear equation of state inverted
    fl.p[k] = pressure;
    fl.m[k] = fl.rho[k] * dx * dy;
    fl.rhoh[k] = fl.rho[k];
    fl.V[k] = dx * dy;
  }

  // Bed, extended by the layer depth past both ends so the corners are filled.
  WallParticles& w = out.walls;
  for (long i = col_index(f.x_begin() - layers); lattice_x(i) < f.x_end() + layers; ++i) {
    const double x = lattice_x(i);
    const double yb = f.bed_y(x);
    for (long j = row_index(yb - 2.0 * layers); lattice_y(j) < yb; ++j) {
      const Vec2 p(x, lattice_y(j));
      if (bed_distance(f, p, layers) <= layers + tol) add_wall(w, p, wall_mass, WallMotion::fixed);
    }
  }
  // Right end wall, from the bed to the wall top.
  if (f.right_wall)
    for (long i = col_index(f.x_end()); lattice_x(i) < f.x_end() + layers; ++i)
      for (long j = row_index(f.bed_y(f.x_end())); lattice_y(j) <= f.wall_top; ++j) {
        const Vec2 p(lattice_x(i), lattice_y(j));
        if (p.x() > f.x_end() && p.y() > f.bed_y(f.x_end())) add_wall(w, p, wall_mass, WallMotion::fixed);
      }
  // Paddle (or the fixed left wall): layers behind its face at paddle_x0, from the bed to the top.
  const WallMotion paddle_motion = paddle_moves ? WallMotion::paddle : WallMotion::fixed;
  for (long i = -n.wall_layers; i < 0; ++i)
    for (long j = 0; lattice_y(j) <= f.wall_top; ++j)
      add_wall(w, Vec2(lattice_x(i), lattice_y(j)), wall_mass, paddle_motion);
  // Obstacles: lattice points inside each polygon, within the layer depth of its faces.
  for (const auto& o : scene.obstacles) {
    const auto& suction = scene.sph.wall_suction;
    const bool holds = std::find(suction.begin(), suction.end(), o.name) != suction.end();
    double x0 = o.vertices[0].x(), x1 = x0, y0 = o.vertices[0].y(), y1 = y0;
    for (const auto& v : o.vertices) {
      x0 = std::min(x0, v.x()); x1 = std::max(x1, v.x());
      y0 = std::min(y0, v.y()); y1 = std::max(y1, v.y());
    }
    for (long i = col_index(x0); lattice_x(i) <= x1; ++i)
      for (long j = row_index(y0); lattice_y(j) <= y1; ++j) {
        const Vec2 p(lattice_x(i), lattice_y(j));
        if (inside_polygon(o.vertices, p) && polygon_distance(o.vertices, p) <= layers + tol)
          add_wall(w, p, wall_mass, WallMotion::fixed, holds);
      }
  }
  const std::size_t nw = w.x.size();
  w.p.assign(nw, 0.0);
  w.rho.assign(nw, n.rho0);
  w.V.assign(nw, dx * dy);
  w.ux.assign(nw, 0.0);
  w.uy.assign(nw, 0.0);
  w.vx.assign(nw, 0.0);
  w.vy.assign(nw, 0.0);
  return out;
}

}  // namespace tf::sph
