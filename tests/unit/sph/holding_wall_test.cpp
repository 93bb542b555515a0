// A holding wall ([sph] wall_suction): water hanging under a ceiling in hydrostatic equilibrium,
// p = -rho0 g (y + H) from p = 0 at its free lower surface y = -H to -rho0 g H at the ceiling
// y = 0 (the single-phase picture of an upturned glass, the suction under a structure). The
// ceiling's dummy pressures are Adami's extrapolation of that field; with the ceiling holding,
// the water touching it is in balance (a = 0), as in the continuum; with the default wall, which
// never pulls, the same water is pulled down by the water below it, faster than it would fall.
// The hold acts while the water leaves the ceiling or rests on it; water closing on the ceiling
// is only pushed, as by the default wall, so that no particle is drawn into the wall.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sph/cell_grid.hpp"
#include "sph/density_diffusion.hpp"
#include "sph/fluid_rates.hpp"
#include "sph/kernels.hpp"
#include "sph/particles.hpp"
#include "sph/rate_parameters.hpp"
#include "sph/wall_pressure.hpp"

namespace tf::sph {
namespace {

constexpr double dx = 0.02, h = 1.5 * dx, H = 0.2, rho0 = 1000.0, g = 9.81, c0 = 20.0;
constexpr int kColumns = 30, kRows = 10;

struct HangingWater {
  FluidParticles fluid;
  WallParticles walls;
  CellGrid fluid_grid, wall_grid;
};

// Fluid on ((i + 1/2) dx, -(j + 1/2) dx) over 0 < x < 0.6, -H < y < 0 at the hanging pressure;
// three layers of dummy particles above y = 0, holding or not.
HangingWater hanging_water(bool holds, double vy) {
  HangingWater w;
  for (int i = 0; i < kColumns; ++i)
    for (int j = 0; j < kRows; ++j) {
      const double y = -(j + 0.5) * dx, p = -rho0 * g * (y + H);
      w.fluid.x.push_back((i + 0.5) * dx);
      w.fluid.y.push_back(y);
      w.fluid.p.push_back(p);
      w.fluid.rho.push_back(rho0 + p / (c0 * c0));
    }
  const std::size_t n = w.fluid.x.size();
  for (auto* f : {&w.fluid.vx, &w.fluid.vhx, &w.fluid.rhoh, &w.fluid.ax, &w.fluid.ay, &w.fluid.drho})
    f->assign(n, 0.0);
  w.fluid.vy.assign(n, vy);
  w.fluid.vhy.assign(n, vy);
  w.fluid.m.assign(n, rho0 * dx * dx);
  for (int i = -3; i < kColumns + 3; ++i)
    for (int k = 0; k < 3; ++k) {
      w.walls.x.push_back((i + 0.5) * dx);
      w.walls.y.push_back((k + 0.5) * dx);
    }
  const std::size_t nw = w.walls.x.size();
  w.walls.m.assign(nw, rho0 * dx * dx);
  for (auto* f : {&w.walls.p, &w.walls.rho, &w.walls.ux, &w.walls.uy, &w.walls.vx, &w.walls.vy}) f->assign(nw, 0.0);
  w.walls.V.assign(nw, dx * dx);
  w.walls.motion.assign(nw, WallMotion::fixed);
  w.walls.holds.assign(nw, holds ? 1 : 0);
  w.fluid_grid = CellGrid(-0.3, -0.5, 0.9, 0.3, 2 * h);
  w.wall_grid = w.fluid_grid;
  std::vector<std::uint32_t> order;
  std::vector<double> scratch;
  w.fluid_grid.sort(w.fluid.x, w.fluid.y, order);
  w.fluid.permute(order, scratch);
  w.fluid.V.assign(n, dx * dx);
  w.fluid.p.resize(n);
  for (std::size_t a = 0; a < n; ++a) w.fluid.p[a] = c0 * c0 * (w.fluid.rho[a] - rho0);
  w.wall_grid.sort(w.walls.x, w.walls.y, order);
  w.walls.permute(order, scratch);
  return w;
}

// The mean vertical acceleration of the fluid particles in the top row (touching the ceiling),
// away from the water's free sides, after the ceiling's pressures are extrapolated; the water
// moves up at vy (vy > 0 closes on the ceiling).
double top_row_acceleration(bool holds, double vy = 0.0) {
  HangingWater w = hanging_water(holds, vy);
  const WendlandC2 K(h);
  RateParameters rp;
  rp.rho0 = rho0;
  rp.c0_sq = c0 * c0;
  rp.gravity = g;
  rp.eta2 = 0.01 * h * h;
  rp.holding_sq = std::pow(1.25 * dx, 2);
  update_wall_pressure(w.walls, w.fluid, w.fluid_grid, K, rp, 0.0, false);
  compute_fluid_rates<WendlandC2, NoDiffusion, false>(w.fluid, w.fluid_grid, w.walls, w.wall_grid, K,
                                                      NoDiffusion{}, rp);
  double sum = 0;
  int count = 0;
  for (std::size_t a = 0; a < w.fluid.size(); ++a)
    if (w.fluid.y[a] > -dx && w.fluid.x[a] > 0.2 && w.fluid.x[a] < 0.4) {
      sum += w.fluid.ay[a];
      ++count;
    }
  EXPECT_EQ(count, 10);
  return sum / count;
}

TEST(HoldingWall, HangingWaterTouchingItIsInBalance) {
  EXPECT_NEAR(top_row_acceleration(true), 0.0, 0.05 * g);
}

TEST(HoldingWall, AWallThatNeverPullsLetsTheSameWaterFall) {
  EXPECT_LT(top_row_acceleration(false), -g);
}

TEST(HoldingWall, WaterLeavingTheWallIsHeld) {
  EXPECT_NEAR(top_row_acceleration(true, -0.01), 0.0, 0.05 * g);
}

// Water closing on a holding wall is not drawn into it: the wall pushes as the default one does.
TEST(HoldingWall, WaterClosingOnTheWallIsNotPulledIntoIt) {
  EXPECT_DOUBLE_EQ(top_row_acceleration(true, 0.01), top_row_acceleration(false, 0.01));
}

}  // namespace
}  // namespace tf::sph
