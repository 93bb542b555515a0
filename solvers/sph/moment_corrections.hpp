#pragma once
// The two users of the kernel moment matrix M_a (moment_matrix.hpp) in one neighbour pass: the
// kernel gradient correction's L'_a ([sph] kernel_correction; kernel_correction.hpp) and
// Antuono's renormalised density gradient ([sph] diffusion = "antuono"; density_diffusion.hpp)
// sum the same M_a over the fluid and the wall neighbours, so with both options on it is summed
// once.
#include <vector>

#include "sph/cell_grid.hpp"
#include "sph/density_diffusion.hpp"
#include "sph/kernel_correction.hpp"
#include "sph/moment_matrix.hpp"
#include "sph/particles.hpp"

namespace tf::sph {

// L (if not null): L'_a of every fluid particle. gx, gy (both or neither): <grad rho>^L_a, the
// walls with their densities as wall_pressure.hpp extrapolates them, and the fluid's V = m / rho.
template <class Kernel>
void compute_moment_corrections(const FluidParticles& f, const CellGrid& fluid_grid, const WallParticles& w,
                                const CellGrid& wall_grid, const Kernel& K, CorrectionMatrices* L,
                                std::vector<double>* gx, std::vector<double>* gy) {
  const std::size_t n = f.size();
  if (L) {
    L->xx.assign(n, 1.0);
    L->xy.assign(n, 0.0);
    L->yy.assign(n, 1.0);
  }
  const bool gradient = gx && gy;
  if (gradient) {
    gx->assign(n, 0.0);
    gy->assign(n, 0.0);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    const double rhoa = f.rho[a];
    double mxx = 0, mxy = 0, myy = 0, bx = 0, by = 0;
    const auto add_neighbours = [&](const CellGrid& g, const double* x, const double* y, const double* V,
                                    const double* rho) {
      return detail::add_moment_sums(f.x[a], f.y[a], g, x, y, V, K, mxx, mxy, myy,
                                     [&](std::uint32_t b, double FV, double rx, double ry) {
                                       if (!gradient) return;
                                       bx += (rho[b] - rhoa) * FV * rx;
                                       by += (rho[b] - rhoa) * FV * ry;
                                     });
    };
    add_neighbours(fluid_grid, f.x.data(), f.y.data(), f.V.data(), f.rho.data());
    const bool wall_near = add_neighbours(wall_grid, w.x.data(), w.y.data(), w.V.data(), w.rho.data());
    if (L) set_correction(*L, a, mxx, mxy, myy, wall_near);
    if (gradient) set_renormalised_gradient(mxx, mxy, myy, bx, by, (*gx)[a], (*gy)[a]);
  }
}

}  // namespace tf::sph
