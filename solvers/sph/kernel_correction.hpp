#pragma once
// Kernel gradient correction of the pressure term ([sph] kernel_correction; Bonet & Lok 1999;
// for water waves, Schulze et al. 2025, arXiv:2511.10064): between fluid particles the pressure
// term takes the corrected gradient 1/2 (L_a + L_b) grad_a W_ab in place of grad_a W_ab, with
//   L_a = M_a^-1,  M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab,
// which makes the gradient of any linear field exact on a disordered particle set; the pair term
// stays antisymmetric, so momentum is still conserved. Plain SPH's zeroth-order error there
// damps waves whatever dx at fixed h/dx (Colagrossi et al. 2013, Phys. Rev. E 87, 023302).
// L'_a = I (the plain gradient) where
//  - a wall particle lies within the support (the dummy layers along a sloping bed made the
//    shoreline's thin wedge of water blow up with the correction), and
//  - the support is truncated: blended by the smallest eigenvalue lambda of M_a (about 1 inside
//    the fluid, 0.83 and more with 0.2 dx of disorder, 0.84 on the second row of a lattice and
//    0.50 on its top row, Wendland C2 with h = 1.5 dx):
//      L'_a = I + w (L_a - I),  w = clamp((lambda - 0.55) / 0.25, 0, 1),
//    so the top row keeps the plain gradient and L' never scales a gradient by more than 1/0.55.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sph/cell_grid.hpp"
#include "sph/moment_matrix.hpp"
#include "sph/particles.hpp"

namespace tf::sph {

// The blended L'_a of every fluid particle, a symmetric 2x2 matrix.
struct CorrectionMatrices {
  std::vector<double> xx, xy, yy;
};

template <class Kernel>
void compute_correction_matrices(const FluidParticles& f, const CellGrid& fluid_grid, const WallParticles& w,
                                 const CellGrid& wall_grid, const Kernel& K, CorrectionMatrices& L) {
  const std::size_t n = f.size();
  L.xx.assign(n, 1.0);
  L.xy.assign(n, 0.0);
  L.yy.assign(n, 1.0);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    double mxx = 0, mxy = 0, myy = 0;
    detail::add_moment_sums(f.x[a], f.y[a], fluid_grid, f.x.data(), f.y.data(), f.V.data(), K, mxx, mxy, myy);
    if (detail::add_moment_sums(f.x[a], f.y[a], wall_grid, w.x.data(), w.y.data(), w.V.data(), K, mxx, mxy, myy))
      continue;  // a wall within the support: plain gradient
    const double lambda = 0.5 * (mxx + myy) - std::hypot(0.5 * (mxx - myy), mxy);
    const double weight = std::clamp((lambda - 0.55) / 0.25, 0.0, 1.0);
    if (weight == 0.0) continue;
    const double det = mxx * myy - mxy * mxy;
    L.xx[a] = 1.0 + weight * (myy / det - 1.0);
    L.xy[a] = weight * (-mxy / det);
    L.yy[a] = 1.0 + weight * (mxx / det - 1.0);
  }
}

}  // namespace tf::sph
