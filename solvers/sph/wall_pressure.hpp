#pragma once
// Dummy-wall pressure extrapolated from the fluid (Adami, Hu, Adams 2012, eq. 27):
//   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf) / sum_f W_wf,  r_wf = x_w - x_f,
// with the wall's own acceleration a_w (the paddle's), rho_w from the equation of state, and the
// velocity the fluid sees in the viscous terms (no slip: their eq. 22; free slip: mirrored).
// The same extrapolation at a point gives the pressure probes (probes.hpp).
#include <algorithm>
#include <cmath>

#include "core/scene/scene.hpp"
#include "sph/cell_grid.hpp"
#include "sph/particles.hpp"
#include "sph/rate_parameters.hpp"
#include "sph/sph_terms.hpp"

namespace tf::sph {

// Sums of the extrapolation at a point (x, y).
struct WallSums {
  double w = 0, p = 0, rx = 0, ry = 0, vx = 0, vy = 0;
};

template <class Kernel>
WallSums extrapolation_sums(double x, double y, const FluidParticles& f, const CellGrid& grid,
                            const Kernel& K) {
  WallSums s;
  const double s2 = K.support() * K.support();
  const int cx = grid.cell_x(x), cy = grid.cell_y(y);
  for (int row = -grid.reach(); row <= grid.reach(); ++row) {
    const IndexRange range = grid.row(cx, cy, row);
    for (std::uint32_t b = range.begin; b < range.end; ++b) {
      const double rx = x - f.x[b], ry = y - f.y[b], r2 = rx * rx + ry * ry;
      if (r2 >= s2) continue;
      const double W = K.W(std::sqrt(r2));
      s.w += W;
      s.p += f.p[b] * W;
      s.rx += f.rho[b] * rx * W;
      s.ry += f.rho[b] * ry * W;
      s.vx += f.vx[b] * W;
      s.vy += f.vy[b] * W;
    }
  }
  return s;
}

// Adami's extrapolated pressure from the sums; 0 where no fluid is near.
inline double extrapolated_pressure(const WallSums& s, double gx, double gy, double awx, double awy) {
  if (s.w <= 0.0) return 0.0;
  return (s.p + (gx - awx) * s.rx + (gy - awy) * s.ry) / s.w;
}

// The velocity a dummy particle shows the viscous terms, from the fluid's smoothed velocity
// v~ = sum_f v_f W_wf / sum_f W_wf at it and the wall's own u_w:
//   no slip (Adami et al. 2012, eq. 22):  v_w = 2 u_w - v~;
//   free slip, v~ mirrored in the wall: v_w = v~ - 2 ((v~ - u_w) . n) n, n the unit normal
//   along sum_f rho_f r_wf W_wf (from the fluid towards the wall). The tangential velocity of
//   the fluid is kept and its normal velocity relative to the wall reversed, so that the
//   artificial viscosity still damps fluid driven at the wall but puts no shear on fluid
//   sliding along it: with u_w, a fluid moving at U along the bed lost its momentum to the bed
//   as through a laminar boundary layer of viscosity alpha h c0 / 8 (a regular wave's height
//   fell by 0.5 % per metre of flume).
inline Vec2 no_slip_velocity(const WallSums& s, const Vec2& u_w) { return 2.0 * u_w - Vec2(s.vx, s.vy) / s.w; }

inline Vec2 free_slip_velocity(const WallSums& s, const Vec2& u_w) {
  const Vec2 v(s.vx / s.w, s.vy / s.w);
  const Vec2 r(s.rx, s.ry);
  const double norm = r.norm();
  if (!(norm > 0.0)) return v;
  const Vec2 n = r / norm;
  return v - 2.0 * (v - u_w).dot(n) * n;
}

// Sets p, rho and the viscous velocity of every wall particle (V stays dx^2). paddle_a: the paddle's
// acceleration along x.
template <class Kernel>
void update_wall_pressure(WallParticles& w, const FluidParticles& f, const CellGrid& fluid_grid,
                          const Kernel& K, const RateParameters& rp, double paddle_a, bool no_slip) {
  const std::size_t n = w.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const WallSums s = extrapolation_sums(w.x[i], w.y[i], f, fluid_grid, K);
    const double awx = w.motion[i] == WallMotion::paddle ? paddle_a : 0.0;
    // Suction is not extrapolated into walls: a negative p_w would pull separating fluid
    // onto the wall (water clinging to the end wall after a dam break).
    w.p[i] = extrapolated_pressure(s, 0.0, -rp.gravity, awx, 0.0);
    // rho_w (for the viscous terms) from the equation of state; the volume stays the lattice
    // volume dx^2 the dummy particle stands for: the solid does not compress, and a volume
    // m / rho_w, smaller than the fluid's dx^2 by p_w / (rho0 c0^2), left the wall pushing too
    // little, so that fluid at rest against a wall or in the steps of a sloping bed drifted.
    w.rho[i] = terms::density(w.p[i], rp.rho0, rp.c0_sq);
    const Vec2 u_w(w.ux[i], w.uy[i]);
    const Vec2 v_w = s.w > 0.0 ? (no_slip ? no_slip_velocity(s, u_w) : free_slip_velocity(s, u_w)) : u_w;
    w.vx[i] = v_w.x();
    w.vy[i] = v_w.y();
  }
}

}  // namespace tf::sph
