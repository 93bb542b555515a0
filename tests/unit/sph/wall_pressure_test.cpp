// Adami, Hu, Adams (2012) wall pressure on a hydrostatic column: the dummy particles under the
// bed take p_w = rho0 g (H - y_w), the value the hydrostatic field extends to; with a wall
// acceleration a_w the extrapolation adds rho (g - a_w) . r_wf.
#include <cmath>

#include <gtest/gtest.h>

#include "sph/cell_grid.hpp"
#include "sph/kernels.hpp"
#include "sph/particles.hpp"
#include "sph/sph_terms.hpp"
#include "sph/wall_pressure.hpp"

namespace tf::sph {
namespace {

constexpr double dx = 0.02, H = 0.4, rho0 = 1000.0, g = 9.81, c0 = 40.0;

struct Column {
  FluidParticles fluid;
  WallParticles walls;
  CellGrid grid;
};

// Fluid on the lattice (i + 1/2) dx over 0 < x < 0.4, 0 < y < H; three wall layers below y = 0.
Column hydrostatic_column(double uniform_pressure = -1) {
  Column c;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      const double p = uniform_pressure >= 0 ? uniform_pressure : rho0 * g * (H - y);
      c.fluid.x.push_back(x);
      c.fluid.y.push_back(y);
      c.fluid.p.push_back(p);
      c.fluid.rho.push_back(rho0 + p / (c0 * c0));
      c.fluid.vx.push_back(0);
      c.fluid.vy.push_back(0);
    }
  for (int i = 0; i < 20; ++i)
    for (int k = 0; k < 3; ++k) {
      c.walls.x.push_back((i + 0.5) * dx);
      c.walls.y.push_back(-(k + 0.5) * dx);
    }
  const std::size_t nw = c.walls.x.size();
  c.walls.m.assign(nw, rho0 * dx * dx);
  for (auto* f : {&c.walls.p, &c.walls.rho, &c.walls.V, &c.walls.ux, &c.walls.uy, &c.walls.vx, &c.walls.vy})
    f->assign(nw, 0.0);
  c.walls.motion.assign(nw, WallMotion::fixed);
  c.grid = CellGrid(-0.2, -0.2, 0.6, 0.6, 2 * 1.5 * dx);
  std::vector<std::uint32_t> order;
  std::vector<double> scratch;
  c.grid.sort(c.fluid.x, c.fluid.y, order);
  for (auto* f : {&c.fluid.x, &c.fluid.y, &c.fluid.p, &c.fluid.rho, &c.fluid.vx, &c.fluid.vy}) {
    scratch.resize(f->size());
    for (std::size_t i = 0; i < order.size(); ++i) scratch[i] = (*f)[order[i]];
    f->swap(scratch);
  }
  return c;
}

RateParameters parameters() {
  RateParameters rp;
  rp.rho0 = rho0;
  rp.c0_sq = c0 * c0;
  rp.gravity = g;
  return rp;
}

// A fluid particle dx below a wall particle (r_ab = (0, -dx)), as under focused_impact's box: the
// wall pushes it down under a positive pair pressure and never pulls it up under a negative one
// (the pair pressure is floored at zero), so suction cannot hold water to a wall.
TEST(WallPressureTerm, AWallPushesAndNeverPulls) {
  const WendlandC2 K(1.5 * dx);
  const double F = K.F(dx), ry = -dx, inv_rho = 1.0 / rho0, V = dx * dx;
  EXPECT_LT(terms::wall_pressure_force(300.0, 200.0, inv_rho, V, F, false) * ry, 0.0);
  EXPECT_EQ(terms::wall_pressure_force(-300.0, -200.0, inv_rho, V, F, false), 0.0);
  EXPECT_EQ(terms::wall_pressure_force(300.0, -400.0, inv_rho, V, F, false), 0.0);  // the pair sum is floored
}

// A holding wall ([sph] wall_suction) pulls the particle touching it up under a negative pair
// pressure, by the fluid's own pressure term, and still pushes it under a positive one.
TEST(WallPressureTerm, AHoldingWallPullsUnderSuction) {
  const WendlandC2 K(1.5 * dx);
  const double F = K.F(dx), ry = -dx, inv_rho = 1.0 / rho0, V = dx * dx;
  EXPECT_GT(terms::wall_pressure_force(-300.0, -200.0, inv_rho, V, F, true) * ry, 0.0);
  EXPECT_DOUBLE_EQ(terms::wall_pressure_force(-300.0, -200.0, inv_rho, V, F, true),
                   terms::pressure_force(-300.0, -200.0, inv_rho, V, F));
  EXPECT_LT(terms::wall_pressure_force(300.0, 200.0, inv_rho, V, F, true) * ry, 0.0);
}

TEST(AdamiWallPressure, HydrostaticColumn) {
  Column c = hydrostatic_column();
  const WendlandC2 K(1.5 * dx);
  update_wall_pressure(c.walls, c.fluid, c.grid, K, parameters(), 0.0, false);
  for (std::size_t i = 0; i < c.walls.size(); ++i) {
    if (c.walls.x[i] < 0.1 || c.walls.x[i] > 0.3) continue;  // away from the column sides
    if (c.walls.y[i] < -0.04) continue;  // the third layer is beyond the support of any fluid
    const double expected = rho0 * g * (H - c.walls.y[i]);
    EXPECT_NEAR(c.walls.p[i] / expected, 1.0, 1e-3) << "wall particle at (" << c.walls.x[i] << ", " << c.walls.y[i] << ")";
    EXPECT_NEAR(c.walls.rho[i], rho0 + c.walls.p[i] / (c0 * c0), 1e-9);
  }
}

TEST(AdamiWallPressure, WallAccelerationAddsInertialPressure) {
  // Uniform fluid pressure p0, no gravity, the wall accelerating up into the fluid at a:
  // p_w = p0 + rho a sum_f (y_f - y_w) W / sum_f W.
  Column c = hydrostatic_column(100.0);
  RateParameters rp = parameters();
  rp.gravity = 0.0;
  const WendlandC2 K(1.5 * dx);
  const std::size_t i = 3 * 10;  // x = 0.21, top layer y = -dx/2
  ASSERT_NEAR(c.walls.y[i], -0.5 * dx, 1e-12);
  const WallSums s = extrapolation_sums(c.walls.x[i], c.walls.y[i], c.fluid, c.grid, K);
  const double a = 5.0;
  const double p = extrapolated_pressure(s, 0.0, 0.0, 0.0, a);
  double num = 0, den = 0;
  for (std::size_t f = 0; f < c.fluid.size(); ++f) {
    const double W = K.W(std::hypot(c.walls.x[i] - c.fluid.x[f], c.walls.y[i] - c.fluid.y[f]));
    num += c.fluid.rho[f] * (c.fluid.y[f] - c.walls.y[i]) * W;
    den += W;
  }
  EXPECT_NEAR(p, 100.0 + a * num / den, 1e-9 * p);
  EXPECT_GT(p, 100.0 + a * rho0 * dx);  // at least rho a times the nearest fluid row's distance
}

// Fluid sliding along the bed at U and sinking onto it at V: the bed's dummy particles show the
// viscous terms the fluid mirrored in the bed (free slip: (U, V) seen as (U, -V)) or reversed
// about the wall's velocity (no slip: (-U, -V)).
TEST(AdamiWallVelocity, FreeSlipMirrorsTheFluidNoSlipReversesIt) {
  Column c = hydrostatic_column();
  const double U = 0.7, V = -0.2;
  c.fluid.vx.assign(c.fluid.size(), U);
  c.fluid.vy.assign(c.fluid.size(), V);
  const WendlandC2 K(1.5 * dx);
  for (const bool no_slip : {false, true}) {
    update_wall_pressure(c.walls, c.fluid, c.grid, K, parameters(), 0.0, no_slip);
    for (std::size_t i = 0; i < c.walls.size(); ++i) {
      if (c.walls.x[i] < 0.1 || c.walls.x[i] > 0.3 || c.walls.y[i] < -0.04) continue;
      EXPECT_NEAR(c.walls.vx[i], no_slip ? -U : U, 1e-9) << "no_slip " << no_slip;
      EXPECT_NEAR(c.walls.vy[i], -V, 1e-9) << "no_slip " << no_slip;
    }
  }
}

TEST(AdamiWallVelocity, FreeSlipKeepsTheWallsOwnNormalVelocity) {
  // A wall moving at u_w = (0.3, 0.5) under fluid moving with it along y at 0.5 and sliding at
  // 1.0 along x: relative to the wall the fluid only slides, so v_w = v~.
  WallSums s;
  s.w = 2.0;
  s.vx = 2.0 * 1.0;
  s.vy = 2.0 * 0.5;
  s.rx = 0.0;
  s.ry = -3.0;  // the fluid above the wall
  const Vec2 v = free_slip_velocity(s, Vec2(0.3, 0.5));
  EXPECT_NEAR(v.x(), 1.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.5, 1e-12);
  // Fluid 0.4 faster than the wall along the normal: seen 0.4 slower than the wall.
  s.vy = 2.0 * 0.9;
  EXPECT_NEAR(free_slip_velocity(s, Vec2(0.3, 0.5)).y(), 0.1, 1e-12);
}

}  // namespace
}  // namespace tf::sph
