// The two users of the kernel moment matrix (moment_matrix.hpp), in their one pass
// (moment_corrections.hpp), which gives each the same with the other on or off. Kernel gradient correction
// (kernel_correction.hpp): inside a disordered block the corrected gradient of a linear field is
// exact (the plain SPH gradient is not); at the free surface and next to a wall the plain
// gradient is kept. Antuono's renormalised density gradient (density_diffusion.hpp): exact for a
// linear density field inside the same block, and bounded in a film one particle thick on a bed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "sph/cell_grid.hpp"
#include "sph/kernels.hpp"
#include "sph/moment_corrections.hpp"
#include "sph/particles.hpp"

namespace tf::sph {
namespace {

constexpr double dx = 0.01, h = 1.5 * dx, rho0 = 1000.0;
constexpr int n = 30;  // an n by n block of fluid, free on every side

using Vec2 = Eigen::Vector2d;

struct Block {
  FluidParticles fluid;
  WallParticles walls;  // none
  CellGrid grid, wall_grid;
};

// The lattice ((i + 1/2) dx, (j + 1/2) dx), i < n, j < rows, each coordinate moved by up to
// noise dx; with bed, three rows of wall particles continue it below y = 0.
Block disordered_block(double noise, bool bed = false, int rows = n) {
  Block b;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-noise * dx, noise * dx);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < rows; ++j) {
      b.fluid.x.push_back((i + 0.5) * dx + jitter(rng));
      b.fluid.y.push_back((j + 0.5) * dx + jitter(rng));
    }
  b.grid = CellGrid(-5 * dx, -5 * dx, (n + 5) * dx, (n + 5) * dx, 2 * h);
  std::vector<std::uint32_t> order;
  std::vector<double> scratch;
  b.fluid.resize(b.fluid.x.size());  // the other fields, zero
  b.fluid.rho.assign(b.fluid.size(), rho0);
  b.fluid.m.assign(b.fluid.size(), rho0 * dx * dx);
  b.grid.sort(b.fluid.x, b.fluid.y, order);
  b.fluid.permute(order, scratch);
  b.fluid.V.assign(b.fluid.size(), dx * dx);
  if (bed)
    for (int i = -3; i < n + 3; ++i)
      for (int k = 0; k < 3; ++k) {
        b.walls.x.push_back((i + 0.5) * dx);
        b.walls.y.push_back(-(k + 0.5) * dx);
      }
  b.walls.resize(b.walls.x.size());
  b.walls.V.assign(b.walls.size(), dx * dx);
  b.wall_grid = b.grid;
  b.wall_grid.sort(b.walls.x, b.walls.y, order);
  b.walls.permute(order, scratch);
  return b;
}

bool interior(const FluidParticles& f, std::size_t a) {
  const double margin = 2 * h + dx;
  return f.x[a] > margin && f.x[a] < n * dx - margin && f.y[a] > margin && f.y[a] < n * dx - margin;
}

// sum_b (phi_b - phi_a) V_b L grad_a W_ab for phi = 3 x - 2 y, with L = identity when plain.
Vec2 gradient_of_linear_field(const Block& b, const CorrectionMatrices* L, std::size_t a, const WendlandC2& K) {
  const auto& f = b.fluid;
  const auto phi = [&](std::size_t i) { return 3 * f.x[i] - 2 * f.y[i]; };
  double gx = 0, gy = 0;
  for (std::size_t c = 0; c < f.size(); ++c) {
    const double rx = f.x[a] - f.x[c], ry = f.y[a] - f.y[c], r = std::hypot(rx, ry);
    if (c == a || r >= K.support()) continue;
    const double s = (phi(c) - phi(a)) * f.V[c] * K.F(r);
    gx += s * rx;
    gy += s * ry;
  }
  if (!L) return {gx, gy};
  return {L->xx[a] * gx + L->xy[a] * gy, L->xy[a] * gx + L->yy[a] * gy};
}

TEST(KernelCorrection, MakesTheGradientOfALinearFieldExactInsideADisorderedBlock) {
  const Block b = disordered_block(0.2);
  const WendlandC2 K(h);
  CorrectionMatrices L;
  compute_moment_corrections(b.fluid, b.grid, b.walls, b.wall_grid, K, &L, nullptr, nullptr);
  double worst_plain = 0, worst_corrected = 0;
  int checked = 0;
  for (std::size_t a = 0; a < b.fluid.size(); ++a) {
    if (!interior(b.fluid, a)) continue;
    ++checked;
    const Vec2 exact(3, -2);
    worst_plain = std::max(worst_plain, (gradient_of_linear_field(b, nullptr, a, K) - exact).norm() / exact.norm());
    worst_corrected = std::max(worst_corrected, (gradient_of_linear_field(b, &L, a, K) - exact).norm() / exact.norm());
  }
  ASSERT_GT(checked, 100);
  EXPECT_GT(worst_plain, 0.02);  // the disorder is felt without the correction
  EXPECT_LT(worst_corrected, 1e-9);
}

TEST(KernelCorrection, IsBlendedOutAtTheFreeSurface) {
  const Block b = disordered_block(0.0);
  const WendlandC2 K(h);
  CorrectionMatrices L;
  compute_moment_corrections(b.fluid, b.grid, b.walls, b.wall_grid, K, &L, nullptr, nullptr);
  for (std::size_t a = 0; a < b.fluid.size(); ++a) {
    const bool top_row = b.fluid.y[a] > (n - 1) * dx, side = b.fluid.x[a] < 4 * h || b.fluid.x[a] > n * dx - 4 * h;
    if (!top_row || side) continue;
    // Half the support is empty: the plain inverse would triple the vertical gradient.
    EXPECT_DOUBLE_EQ(L.yy[a], 1.0) << "particle at y = " << b.fluid.y[a];
    EXPECT_DOUBLE_EQ(L.xx[a], 1.0);
    EXPECT_DOUBLE_EQ(L.xy[a], 0.0);
  }
}

TEST(KernelCorrection, KeepsThePlainGradientNextToAWall) {
  const Block b = disordered_block(0.2, true);
  const WendlandC2 K(h);
  CorrectionMatrices L;
  compute_moment_corrections(b.fluid, b.grid, b.walls, b.wall_grid, K, &L, nullptr, nullptr);
  int near_bed = 0, corrected_above = 0;
  for (std::size_t a = 0; a < b.fluid.size(); ++a) {
    const bool side = b.fluid.x[a] < 4 * h || b.fluid.x[a] > n * dx - 4 * h;
    if (side || b.fluid.y[a] > n * dx / 2) continue;
    bool wall_in_support = false;
    for (std::size_t k = 0; k < b.walls.size(); ++k)
      wall_in_support |= std::hypot(b.fluid.x[a] - b.walls.x[k], b.fluid.y[a] - b.walls.y[k]) < K.support();
    if (wall_in_support) {
      ++near_bed;
      EXPECT_EQ(L.xx[a], 1.0);
      EXPECT_EQ(L.xy[a], 0.0);
      EXPECT_EQ(L.yy[a], 1.0);
    } else if (b.fluid.y[a] > 2 * h + dx && (L.xx[a] != 1.0 || L.yy[a] != 1.0)) {
      ++corrected_above;
    }
  }
  EXPECT_GT(near_bed, 20);
  EXPECT_GT(corrected_above, 20);
}

TEST(RenormalisedDensityGradient, IsExactForALinearDensityInsideADisorderedBlock) {
  Block b = disordered_block(0.2);
  const Vec2 exact(3.0, -2.0);  // kg/m4
  for (std::size_t a = 0; a < b.fluid.size(); ++a) b.fluid.rho[a] = rho0 + exact.x() * b.fluid.x[a] + exact.y() * b.fluid.y[a];
  std::vector<double> gx, gy;
  compute_moment_corrections(b.fluid, b.grid, b.walls, b.wall_grid, WendlandC2(h), nullptr, &gx, &gy);
  int checked = 0;
  for (std::size_t a = 0; a < b.fluid.size(); ++a) {
    if (!interior(b.fluid, a)) continue;
    ++checked;
    EXPECT_LT((Vec2(gx[a], gy[a]) - exact).norm() / exact.norm(), 1e-9) << "particle " << a;
  }
  ASSERT_GT(checked, 100);
}

// A film of water one particle thick on a bed (the shoreline's edge), its densities a linear field
// plus noise of +-eps: over the fluid alone the moment matrix of a particle sees neighbours on one
// wavy line, nearly singular across it, and its inverse amplifies the noise; with the bed's wall
// particles (carrying the linear field, as wall_pressure.hpp extrapolates it) the support is filled
// and the error stays of the order eps / dx.
TEST(RenormalisedDensityGradient, StaysBoundedInAFilmOnABed) {
  const double eps = 0.01;  // kg/m3
  const Vec2 exact(3.0, -2.0);
  const auto linear = [&](double x, double y) { return rho0 + exact.x() * x + exact.y() * y; };
  // One row, off the lattice by up to 0.1 dx, with or without the bed; the same film either way.
  const auto film = [&](bool bed) {
    Block b = disordered_block(0.1, bed, 1);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> noise(-1.0, 1.0);
    for (std::size_t a = 0; a < b.fluid.size(); ++a)
      b.fluid.rho[a] = linear(b.fluid.x[a], b.fluid.y[a]) + eps * noise(rng);
    b.walls.rho.resize(b.walls.size());
    for (std::size_t k = 0; k < b.walls.size(); ++k) b.walls.rho[k] = linear(b.walls.x[k], b.walls.y[k]);
    return b;
  };
  const auto worst_error = [&](const Block& b) {
    std::vector<double> gx, gy;
    compute_moment_corrections(b.fluid, b.grid, b.walls, b.wall_grid, WendlandC2(h), nullptr, &gx, &gy);
    double worst = 0;
    for (std::size_t a = 0; a < b.fluid.size(); ++a) {
      if (b.fluid.x[a] < 2 * h + dx || b.fluid.x[a] > n * dx - 2 * h - dx) continue;
      worst = std::max(worst, (Vec2(gx[a], gy[a]) - exact).norm() * dx / eps);
    }
    return worst;
  };
  const double with_bed = worst_error(film(true)), fluid_only = worst_error(film(false));
  std::printf("worst error x dx / eps: with the bed %.3g, over the fluid alone %.3g\n", with_bed, fluid_only);
  EXPECT_LT(with_bed, 1.0);
  EXPECT_GT(fluid_only, 3 * with_bed);
}

TEST(MomentCorrections, BothInOnePassGiveWhatEachGivesAlone) {
  Block b = disordered_block(0.2, true);
  const auto linear = [](double x, double y) { return rho0 + 3.0 * x - 2.0 * y; };
  for (std::size_t a = 0; a < b.fluid.size(); ++a) b.fluid.rho[a] = linear(b.fluid.x[a], b.fluid.y[a]);
  b.walls.rho.resize(b.walls.size());
  for (std::size_t k = 0; k < b.walls.size(); ++k) b.walls.rho[k] = linear(b.walls.x[k], b.walls.y[k]);
  const WendlandC2 K(h);
  CorrectionMatrices both_L, alone_L;
  std::vector<double> both_gx, both_gy, alone_gx, alone_gy;
  compute_moment_corrections(b.fluid, b.grid, b.walls, b.wall_grid, K, &both_L, &both_gx, &both_gy);
  compute_moment_corrections(b.fluid, b.grid, b.walls, b.wall_grid, K, &alone_L, nullptr, nullptr);
  compute_moment_corrections(b.fluid, b.grid, b.walls, b.wall_grid, K, nullptr, &alone_gx, &alone_gy);
  EXPECT_EQ(both_L.xx, alone_L.xx);
  EXPECT_EQ(both_L.xy, alone_L.xy);
  EXPECT_EQ(both_L.yy, alone_L.yy);
  EXPECT_EQ(both_gx, alone_gx);
  EXPECT_EQ(both_gy, alone_gy);
  EXPECT_NE(std::count(alone_L.xx.begin(), alone_L.xx.end(), 1.0), static_cast<long>(alone_L.xx.size()));
  EXPECT_NE(std::count(alone_gx.begin(), alone_gx.end(), 0.0), static_cast<long>(alone_gx.size()));
}

}  // namespace
}  // namespace tf::sph
