// Wave gauges: the free surface on the vertical line at x is the highest point where the
// kernel-interpolated fluid fraction phi(y) = sum_b V_b W(|(x, y) - x_b|) (1 inside the fluid,
// about 1/2 on a free surface) falls below 1/2. phi is sampled every dx/4 from the bed up to
// the highest fluid particle near the line, and the crossing is interpolated linearly.
// Run-up gauges on the right wall take the highest fluid next to the wall instead.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sph/kernels.hpp"
#include "sph/sph_simulation.hpp"

namespace tf::sph {
namespace {

template <class Kernel>
double surface_y(double x, double y_bed, const FluidParticles& f, const CellGrid& grid,
                 const Kernel& K, double dx) {
  const double s = K.support();
  struct Near {
    double dx2, y, V;
  };
  std::vector<Near> near;
  double y_top = y_bed;
  const int cx = grid.cell_x(x);
  for (int c = std::max(cx - grid.reach(), 0); c <= std::min(cx + grid.reach(), grid.nx() - 1); ++c)
    for (int cy = 0; cy < grid.ny(); ++cy) {
      const IndexRange r = grid.cell(c, cy);
      for (std::uint32_t b = r.begin; b < r.end; ++b) {
        const double d = x - f.x[b];
        if (std::abs(d) >= s) continue;
        near.push_back({d * d, f.y[b], f.m[b] / f.rho[b]});
        y_top = std::max(y_top, f.y[b]);
      }
    }
  if (near.empty()) return y_bed;
  const double step = 0.25 * dx;
  const auto samples = static_cast<std::size_t>(std::ceil((y_top + s - y_bed) / step)) + 1;
  std::vector<double> phi(samples, 0.0);
  for (const Near& b : near) {
    const auto k0 = static_cast<long>(std::ceil((b.y - s - y_bed) / step));
    const auto k1 = static_cast<long>(std::floor((b.y + s - y_bed) / step));
    for (long k = std::max(k0, 0L); k <= std::min(k1, static_cast<long>(samples) - 1); ++k) {
      const double dy = y_bed + static_cast<double>(k) * step - b.y;
      phi[static_cast<std::size_t>(k)] += b.V * K.W(std::sqrt(b.dx2 + dy * dy));
    }
  }
  for (std::size_t k = samples - 1; k-- > 0;)
    if (phi[k] >= 0.5) {
      const double frac = (phi[k] - 0.5) / (phi[k] - phi[k + 1]);
      return y_bed + (static_cast<double>(k) + frac) * step;
    }
  return y_bed;
}

}  // namespace

double SphSimulation::surface_elevation(double x) const {
  const double y_bed = scene_.flume.bed_y(x);
  const double ys = with_kernel(scene_.sph.kernel, numerics_.h, [&](const auto& K) {
    return surface_y(x, y_bed, fluid_, fluid_grid_, K, numerics_.dx);
  });
  return ys - scene_.flume.still_water_level;
}

double SphSimulation::runup_elevation() const {
  const Flume& f = scene_.flume;
  const double dx = numerics_.dx;
  double top = -INFINITY;
  for (std::size_t i = 0; i < fluid_.size(); ++i)
    if (f.x_end() - fluid_.x[i] < kRunupBandSpacings * dx) top = std::max(top, fluid_.y[i] + 0.5 * dx);
  if (!std::isfinite(top)) top = f.bed_y(f.x_end());
  return top - f.still_water_level;
}

}  // namespace tf::sph
