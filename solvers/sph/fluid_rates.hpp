#pragma once
// The force loop: density rate and acceleration of every fluid particle from its fluid and wall
// neighbours (sph_terms.hpp for the terms), one thread per block of particles, each writing only
// its own rates. Compiled once per (kernel, diffusion policy, laminar on/off, shifting policy):
// the options are out of the pair loop. With ShiftingSums the same pairs also give the sums of
// the particle shifting (particle_shifting.hpp), so shifting costs no extra neighbour pass.
// With L (kernel_correction.hpp) the pressure term takes the corrected kernel gradient.
#include <algorithm>
#include <cmath>

#include "sph/cell_grid.hpp"
#include "sph/kernel_correction.hpp"
#include "sph/neighbour_buffer.hpp"
#include "sph/particle_shifting.hpp"
#include "sph/particles.hpp"
#include "sph/rate_parameters.hpp"
#include "sph/sph_terms.hpp"

namespace tf::sph {

template <class Kernel, class Diffusion, bool Laminar, class Shifting = NoShifting>
RateExtremes compute_fluid_rates(FluidParticles& f, const CellGrid& fluid_grid,
                                 const WallParticles& w, const CellGrid& wall_grid,
                                 const Kernel& K, const Diffusion& D, const RateParameters& rp,
                                 const Shifting& S = Shifting{}, const CorrectionMatrices* L = nullptr) {
  const std::size_t n = f.size();
  const double s2 = K.support() * K.support();
  const double* fx = f.x.data();
  const double* fy = f.y.data();
  const double* fvx = f.vx.data();
  const double* fvy = f.vy.data();
  const double* frho = f.rho.data();
  const double* fp = f.p.data();
  const double* fV = f.V.data();
  const double* fm = f.m.data();
  const double* wx = w.x.data();
  const double* wy = w.y.data();
  const double* Lxx = L ? L->xx.data() : nullptr;
  const double* Lxy = L ? L->xy.data() : nullptr;
  const double* Lyy = L ? L->yy.data() : nullptr;
  double max_v2 = 0, max_a2 = 0;
#pragma omp parallel reduction(max : max_v2, max_a2)
  {
    NeighbourBuffer nb;
#pragma omp for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
      const double xa = fx[a], ya = fy[a], vxa = fvx[a], vya = fvy[a];
      const double rhoa = frho[a], pa = fp[a], inv_rhoa = 1.0 / rhoa;
      const int cx = fluid_grid.cell_x(xa), cy = fluid_grid.cell_y(ya);
      double dax = 0, day = 0, drho = 0;
      const double lxx = Lxx ? Lxx[a] : 1.0, lxy = Lxy ? Lxy[a] : 0.0, lyy = Lyy ? Lyy[a] : 1.0;
      ConcentrationSums cs;

      const std::size_t n_fluid = nb.gather(xa, ya, cx, cy, fluid_grid, fx, fy, s2);
      for (std::size_t k = 0; k < n_fluid; ++k) {
        const std::uint32_t b = nb.index[k];
        const double rx = nb.rx[k], ry = nb.ry[k], r2 = nb.r2[k], r = std::sqrt(r2);
        const double F = K.F(r);
        const double rhob = frho[b], Vb = fV[b];
        if constexpr (Shifting::active) cs.add(rx, ry, Vb, K.W(r), F, S.inv_w_dx);
        const double vx = vxa - fvx[b], vy = vya - fvy[b], vr = vx * rx + vy * ry;
        drho += terms::continuity(rhoa, Vb, vr, F);
        if constexpr (Diffusion::active)
          drho += terms::diffusion(rp.two_delta_h_c0, D.psi(a, b, rhoa, rhob, rx, ry), F, Vb);
        const double fp_ab = terms::pressure_force(pa, fp[b], inv_rhoa, Vb, F);
        const double fr = terms::artificial_viscosity(rp.alpha_c0_h, vr, r2, rp.eta2, 0.5 * (rhoa + rhob), fm[b], F);
        if (Lxx) {  // 1/2 (L_a + L_b) r
          const double cxx = 0.5 * (lxx + Lxx[b]), cxy = 0.5 * (lxy + Lxy[b]), cyy = 0.5 * (lyy + Lyy[b]);
          dax += fp_ab * (cxx * rx + cxy * ry) + fr * rx;
          day += fp_ab * (cxy * rx + cyy * ry) + fr * ry;
        } else {
          dax += (fp_ab + fr) * rx;
          day += (fp_ab + fr) * ry;
        }
        if constexpr (Laminar) {
          const double fv = terms::laminar_viscosity(rp.two_mu, fm[b], rhoa, rhob, r2, rp.eta2, F);
          dax += fv * vx;
          day += fv * vy;
        }
      }

      const std::size_t n_wall = nb.gather(xa, ya, cx, cy, wall_grid, wx, wy, s2);
      // A holding wall within reach pulls a as well as pushes it, unless a closes on it: the sum of
      // (v_a - u_b) . r_ab over the holding wall particles it touches is negative. So the wall
      // resists the water leaving it and never draws water into itself.
      bool holds = false;
      if (rp.holding_sq > 0) {
        bool touches = false;
        double leaving = 0;
        for (std::size_t k = 0; k < n_wall; ++k) {
          const std::uint32_t b = nb.index[k];
          if (!w.holds[b] || nb.r2[k] >= rp.holding_sq) continue;
          touches = true;
          leaving += (vxa - w.ux[b]) * nb.rx[k] + (vya - w.uy[b]) * nb.ry[k];
        }
        holds = touches && leaving >= 0;
      }
      for (std::size_t k = 0; k < n_wall; ++k) {
        const std::uint32_t b = nb.index[k];
        const double rx = nb.rx[k], ry = nb.ry[k], r2 = nb.r2[k], r = std::sqrt(r2);
        const double F = K.F(r);
        const double rhob = w.rho[b], Vb = w.V[b];
        if constexpr (Shifting::active) cs.add(rx, ry, Vb, K.W(r), F, S.inv_w_dx);
        const double ur = (vxa - w.ux[b]) * rx + (vya - w.uy[b]) * ry;
        drho += terms::continuity(rhoa, Vb, ur, F);
        const double vx = vxa - w.vx[b], vy = vya - w.vy[b], vr = vx * rx + vy * ry;
        const double fr = terms::wall_pressure_force(pa, w.p[b], inv_rhoa, Vb, F, holds && w.holds[b]) +
                          terms::artificial_viscosity(rp.alpha_c0_h, vr, r2, rp.eta2,
                                                      0.5 * (rhoa + rhob), w.m[b], F);
        dax += fr * rx;  // L_a = I next to a wall (kernel_correction.hpp)
        day += fr * ry;
        if constexpr (Laminar) {
          const double fv = rp.wall_laminar *
                            terms::laminar_viscosity(rp.two_mu, w.m[b], rhoa, rhob, r2, rp.eta2, F);
          dax += fv * vx;
          day += fv * vy;
        }
      }
      day -= rp.gravity;
      f.ax[a] = dax;
      f.ay[a] = day;
      f.drho[a] = drho;
      if constexpr (Shifting::active) S.store(a, cs);
      max_v2 = std::max(max_v2, vxa * vxa + vya * vya);
      max_a2 = std::max(max_a2, dax * dax + day * day);
    }
  }
  return {std::sqrt(max_v2), std::sqrt(max_a2)};
}

}  // namespace tf::sph
