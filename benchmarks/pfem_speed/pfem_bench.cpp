// PFEM speed (issue 4): the pieces of a step at 1e4 and 1e5 nodes (a tank of still water whose
// dx gives the node count): Delaunay triangulation alone, triangulation + alpha filter +
// boundary detection, assembly of an iteration (momentum terms and diagonal, continuity system),
// the pressure solve (factorisation + solve) with CHOLMOD and with Eigen's preconditioned CG; and whole steps of
// the dam-break benchmark scene (benchmarks/dam_break/dam_break.toml, dx = 0.01 m) against one
// triangulation of the same nodes.
//
//   pfem_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "core/scene/scene_loader.hpp"
#include "core/waves/paddle_law.hpp"
#include "pfem/alpha_filter.hpp"
#include "pfem/delaunay.hpp"
#include "pfem/fic_terms.hpp"
#include "pfem/heap_policy.hpp"
#include "pfem/linear_solver.hpp"
#include "pfem/mesh_boundary.hpp"
#include "pfem/nodes.hpp"
#include "pfem/pfem_simulation.hpp"
#include "pfem/sparse_pattern.hpp"

namespace tf::pfem {
namespace {

// A 2 m x 1 m tank of still water with about `nodes` nodes.
Scene tank(double nodes) {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/validation/pfem/hydrostatic_tank.toml");
  s.flume.bathymetry = {Vec2(-0.05, 0.0), Vec2(2.0, 0.0)};
  s.flume.still_water_level = 1.0;
  s.flume.water_x_max = 2.0;
  s.flume.wall_top = 1.05;
  s.dx = std::sqrt(2.0 / nodes);
  return s;
}

struct Problem {
  NodeSet nodes;
  std::vector<std::uint8_t> wall;
  FluidMesh mesh;
  std::vector<P1Triangle> geo;
  std::vector<double> h_e;
  Cliques around, patches;
  SparsePattern pressure_pattern;
  double h = 0, dt = 1e-3;
  FluidConstants fluid;
};

std::unique_ptr<Problem> make_problem(double n) {
  auto p = std::make_unique<Problem>();
  const Scene s = tank(n);
  p->h = s.dx;
  p->nodes = generate_nodes(s, 0.0);
  p->wall.resize(p->nodes.size());
  for (std::size_t i = 0; i < p->nodes.size(); ++i) p->wall[i] = p->nodes.is_wall(i);
  p->mesh = build_fluid_mesh(alpha_filter(delaunay_triangles(p->nodes.x), p->nodes.x, p->nodes.v,
                                          NodeFlags{p->wall, p->nodes.surface, p->nodes.wet}, p->h, AlphaRules{}),
                             p->wall);
  for (const Triangle& t : p->mesh.triangles) {
    p->geo.emplace_back(p->nodes.x[t[0]], p->nodes.x[t[1]], p->nodes.x[t[2]]);
    p->h_e.push_back(p->h);
  }
  const std::vector<std::uint8_t> free_velocity = p->mesh.free_velocity(p->wall);
  p->around = node_triangles(p->mesh.triangles, p->nodes.size());
  p->patches = node_patches(p->mesh.triangles, p->around, free_velocity);
  p->pressure_pattern = SparsePattern(p->mesh.triangles, p->around, p->patches);
  return p;
}

template <class T>
std::array<T, 3> gather(const std::vector<T>& f, const Triangle& t) {
  return {f[t[0]], f[t[1]], f[t[2]]};
}

// The momentum's part of an iteration: element terms and the diagonal a step divides by.
std::vector<double> momentum_diagonal(const Problem& p) {
  std::vector<LocalMatrix> local(p.geo.size());
  std::array<Vec2, 3> rhs;
  for (std::size_t e = 0; e < p.geo.size(); ++e) {
    const Triangle& t = p.mesh.triangles[e];
    momentum_terms(p.geo[e], {gather(p.nodes.v, t), gather(p.nodes.a, t), p.dt}, gather(p.nodes.p, t), p.fluid, local[e],
                   rhs);
  }
  return assembled_diagonal(p.mesh.triangles, local, p.nodes.size());
}

SparseMatrix pressure_matrix(const Problem& p) {
  std::vector<LocalMatrix> local(p.geo.size());
  std::array<double, 3> R;
  for (std::size_t e = 0; e < p.geo.size(); ++e) {
    const Triangle& t = p.mesh.triangles[e];
    continuity_terms(p.geo[e], p.h_e[e], gather(p.nodes.v, t), gather(p.nodes.a, t), gather(p.nodes.p, t), gather(p.nodes.p, t), p.dt,
                     p.fluid, local[e], R);
  }
  std::vector<double> schur(p.pressure_pattern.extra_offset(p.patches.size()));
  std::vector<Vec2> d;
  for (std::size_t c = 0; c < p.patches.size(); ++c) {
    const auto patch = p.patches[c];
    schur_block(patch, p.around[static_cast<std::size_t>(patch[0])], p.mesh.triangles, p.geo, 0.5 * p.dt, p.fluid,
                std::span<double>(schur).subspan(p.pressure_pattern.extra_offset(c), patch.size() * patch.size()), d);
  }
  SparseMatrix J = p.pressure_pattern.zero_matrix();
  p.pressure_pattern.scatter(local, J);
  p.pressure_pattern.scatter_extra(schur, J);
  // Free-surface nodes and nodes out of the mesh are Dirichlet rows, as in the step.
  std::vector<std::uint8_t> fixed(p.nodes.size());
  for (std::size_t i = 0; i < fixed.size(); ++i) fixed[i] = !p.mesh.in_mesh[i] || p.mesh.free_surface[i];
  Eigen::MatrixXd B = Eigen::MatrixXd::Ones(J.rows(), 1), V = Eigen::MatrixXd::Zero(J.rows(), 1);
  apply_dirichlet(J, B, fixed, V);
  return J;
}

void BM_Triangulation(benchmark::State& state) {
  const auto p = make_problem(static_cast<double>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(delaunay_triangles(p->nodes.x));
  state.counters["nodes"] = static_cast<double>(p->nodes.size());
}

void BM_TriangulationAlphaBoundary(benchmark::State& state) {
  const auto p = make_problem(static_cast<double>(state.range(0)));
  for (auto _ : state) {
    const NodeFlags flags{p->wall, p->nodes.surface, p->nodes.wet};
    benchmark::DoNotOptimize(build_fluid_mesh(
        alpha_filter(delaunay_triangles(p->nodes.x), p->nodes.x, p->nodes.v, flags, p->h, AlphaRules{}), p->wall));
  }
  state.counters["nodes"] = static_cast<double>(p->nodes.size());
}

void BM_Assembly(benchmark::State& state) {
  const auto p = make_problem(static_cast<double>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(momentum_diagonal(*p));
    benchmark::DoNotOptimize(pressure_matrix(*p));
  }
  state.counters["nodes"] = static_cast<double>(p->nodes.size());
}

// The pressure system; range(1): 0 CHOLMOD, 1 Eigen CG (incomplete Cholesky).
void BM_Solve(benchmark::State& state) {
  const auto p = make_problem(static_cast<double>(state.range(0)));
  const SparseMatrix J = pressure_matrix(*p);
  auto solver = state.range(1) == 0 ? make_cholmod_solver() : make_eigen_cg_solver();
  solver->analyze(J);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Ones(J.rows(), 1);
  Eigen::MatrixXd X;
  for (auto _ : state) {
    X.setZero(B.rows(), B.cols());
    solver->factorize(J);
    solver->solve(B, X);
    benchmark::DoNotOptimize(X.data());
  }
  state.counters["nodes"] = static_cast<double>(p->nodes.size());
  state.counters["nonzeros"] = static_cast<double>(J.nonZeros());
  state.SetLabel(state.range(1) == 0 ? "cholmod" : "eigen_cg");
}

// What a remesh costs the pressure system before any value: the node patches of the Schur
// complement, the sparsity pattern with its assembly slots, and CHOLMOD's symbolic analysis.
void BM_PressurePattern(benchmark::State& state) {
  const auto p = make_problem(static_cast<double>(state.range(0)));
  const std::vector<std::uint8_t> free_velocity = p->mesh.free_velocity(p->wall);
  auto solver = make_cholmod_solver();
  double pattern_s = 0, analysis_s = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const Cliques patches = node_patches(p->mesh.triangles, p->around, free_velocity);
    const SparsePattern pattern(p->mesh.triangles, p->around, patches);
    const auto built = std::chrono::steady_clock::now();
    solver->analyze(pattern.zero_matrix());
    pattern_s += std::chrono::duration<double>(built - start).count();
    analysis_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - built).count();
  }
  state.counters["nodes"] = static_cast<double>(p->nodes.size());
  state.counters["pattern_s"] = pattern_s / static_cast<double>(state.iterations());
  state.counters["analysis_s"] = analysis_s / static_cast<double>(state.iterations());
}

// Whole steps of the dam-break benchmark scene (range(1): dx in 0.1 mm; 100 is the scene's
// 0.01 m, 2e4 nodes; 45 gives 1e5 nodes; range(2): [pfem] factorisation_reuse, 4 (the solver's
// default) or 0 (a factorisation every step, as the scene keeps); range(3): the scene time in ms
// the timed steps start after, 0 from rest or 100 in the collapse, where the nodes or the set
// of them in the mesh change nearly every step); counters: node-steps per second, the split of
// the step, iterations, pressure factorisations and retries (halved dt) per step, and the step
// time over one triangulation of the same nodes.
void BM_DamBreakStep(benchmark::State& state) {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "benchmarks/dam_break/dam_break.toml");
  s.dx = static_cast<double>(state.range(1)) * 1e-4;
  s.pfem.linear_solver = state.range(0) == 0 ? PfemLinearSolver::cholmod : PfemLinearSolver::eigen_cg;
  s.pfem.factorisation_reuse = static_cast<int>(state.range(2));
  PfemSimulation sim(s, nullptr, 1);
  const double start_s = static_cast<double>(state.range(3)) * 1e-3;
  while (sim.time() < start_s)
    if (const auto failure = sim.step()) {  // a failed step may not advance the time
      state.SkipWithError(failure->c_str());
      return;
    }
  for (int k = 0; k < 3; ++k) sim.step();  // past the start-up
  const CostSplit before = sim.cost();
  const long steps_before = sim.steps(), iterations_before = sim.total_iterations(),
             factorisations_before = sim.factorisations(), retries_before = sim.retries();
  for (auto _ : state) {
    const auto failure = sim.step();
    if (failure) state.SkipWithError(failure->c_str());
  }
  const double steps = static_cast<double>(sim.steps() - steps_before);
  const CostSplit& c = sim.cost();
  const double remesh = (c.remesh - before.remesh) / steps, assembly = (c.assembly - before.assembly) / steps,
               solve = (c.solve - before.solve) / steps;
  const double step_s = remesh + assembly + solve;
  // The denominator: the median of five triangulations of the step's nodes (one alone scattered
  // by 20-30 % between runs).
  std::array<double, 5> triangulations{};
  for (double& t : triangulations) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(delaunay_triangles(sim.nodes().x));
    t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  std::nth_element(triangulations.begin(), triangulations.begin() + 2, triangulations.end());
  const double triangulation_s = triangulations[2];
  state.counters["nodes"] = static_cast<double>(sim.nodes().size());
  state.counters["node_steps_per_s"] = static_cast<double>(sim.nodes().size()) / step_s;
  state.counters["remesh_s"] = remesh;
  state.counters["assembly_s"] = assembly;
  state.counters["solve_s"] = solve;
  state.counters["iterations"] = static_cast<double>(sim.total_iterations() - iterations_before) / steps;
  state.counters["factorisations"] = static_cast<double>(sim.factorisations() - factorisations_before) / steps;
  state.counters["retries"] = static_cast<double>(sim.retries() - retries_before) / steps;
  state.counters["triangulation_s"] = triangulation_s;
  state.counters["step_over_triangulation"] = step_s / triangulation_s;
  state.SetLabel(state.range(0) == 0 ? "cholmod" : "eigen_cg");
}

BENCHMARK(BM_Triangulation)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TriangulationAlphaBoundary)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Assembly)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Solve)->ArgsProduct({{10000, 100000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PressurePattern)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DamBreakStep)
    ->Args({0, 100, 0, 0})
    ->Args({1, 100, 0, 0})
    ->Args({0, 45, 0, 0})
    ->Args({0, 45, 4, 0})
    ->Args({0, 45, 0, 100})
    ->Args({0, 45, 4, 100})
    ->Iterations(10)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tf::pfem

// As in `twinflume run`: freed heap memory stays in the process (pfem/heap_policy.hpp).
int main(int argc, char** argv) {
  tf::pfem::keep_freed_heap_memory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
