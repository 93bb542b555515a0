#pragma once
// The kernel moment matrix of a particle, M_a = sum_b V_b (x_b - x_a) (x) grad_a W_ab
// = -sum_b F_ab V_b r_ab r_ab^T with r_ab = x_a - x_b and grad_a W_ab = F_ab r_ab (Randles &
// Libersky 1996; Bonet & Lok 1999): its inverse corrects the SPH gradient to first order. Shared
// by the kernel gradient correction (kernel_correction.hpp) and Antuono's renormalised density
// gradient (density_diffusion.hpp), in one pass (moment_corrections.hpp).
#include <cmath>
#include <cstdint>

#include "sph/cell_grid.hpp"

namespace tf::sph::detail {

struct NoPairTerm {
  void operator()(std::uint32_t, double, double, double) const {}
};

// Adds the neighbours b in `grid` of (xa, ya) to M (mxx, mxy, myy) and calls
// on_pair(b, F_ab V_b, rx, ry) for each of them; true if there was one.
template <class Kernel, class OnPair = NoPairTerm>
bool add_moment_sums(double xa, double ya, const CellGrid& grid, const double* x, const double* y, const double* V,
                     const Kernel& K, double& mxx, double& mxy, double& myy, OnPair&& on_pair = OnPair{}) {
  const double s2 = K.support() * K.support();
  const int cx = grid.cell_x(xa), cy = grid.cell_y(ya);
  bool any = false;
  for (int row = -grid.reach(); row <= grid.reach(); ++row) {
    const IndexRange range = grid.row(cx, cy, row);
    for (std::uint32_t b = range.begin; b < range.end; ++b) {
      const double rx = xa - x[b], ry = ya - y[b], r2 = rx * rx + ry * ry;
      if (r2 >= s2 || r2 == 0.0) continue;
      const double FV = K.F(std::sqrt(r2)) * V[b];
      mxx -= FV * rx * rx;
      mxy -= FV * rx * ry;
      myy -= FV * ry * ry;
      on_pair(b, FV, rx, ry);
      any = true;
    }
  }
  return any;
}

}  // namespace tf::sph::detail
