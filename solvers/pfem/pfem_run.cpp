#include "pfem/pfem_run.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <variant>
#include <vector>

#include "core/output/gauge_probe_rows.hpp"
#include "core/output/numerics_json.hpp"
#include "core/output/output_schedule.hpp"
#include "core/output/progress_line.hpp"
#include "core/output/run_folder.hpp"
#include "core/output/run_start.hpp"
#include "core/output/step_loop.hpp"
#include "core/scene/scene.hpp"
#include "core/waves/paddle_law.hpp"
#include "pfem/heap_policy.hpp"
#include "pfem/pfem_simulation.hpp"

namespace tf {
namespace {

void write_snapshot(SnapshotWriter& out, const pfem::PfemSimulation& sim) {
  const pfem::NodeSet& n = sim.nodes();
  std::vector<double> x(n.size()), y(n.size()), velocity(2 * n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    x[i] = n.x[i].x();
    y[i] = n.x[i].y();
    velocity[2 * i] = n.v[i].x();
    velocity[2 * i + 1] = n.v[i].y();
  }
  std::vector<std::int32_t> triangles;
  triangles.reserve(3 * sim.mesh().triangles.size());
  for (const auto& t : sim.mesh().triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  out.write_triangles(sim.time(), x, y, triangles, {{"velocity", velocity, 2}, {"pressure", n.p, 1}});
}

RunCounters counters_of(const pfem::PfemSimulation& sim, double loop_wall_s) {
  RunCounters c;
  c.n_fluid = sim.nodes().fluid_count();
  c.n_wall = sim.nodes().size() - c.n_fluid;
  c.steps = sim.steps();
  c.sim_time_s = sim.time() - sim.scene().time.start;
  const double node_steps = static_cast<double>(sim.nodes().size()) * static_cast<double>(c.steps);
  c.extra["node_steps_per_s"] = loop_wall_s > 0 ? node_steps / loop_wall_s : 0.0;
  c.extra["mean_iterations_per_step"] =
      c.steps > 0 ? static_cast<double>(sim.total_iterations()) / static_cast<double>(c.steps) : 0.0;
  c.extra["retries"] = sim.retries();
  c.extra["remeshes"] = sim.remeshes();
  c.extra["factorisations"] = sim.factorisations();
  c.extra["remesh_s"] = sim.cost().remesh;
  c.extra["assembly_s"] = sim.cost().assembly;
  c.extra["solve_s"] = sim.cost().solve;
  c.extra["step_loop_wall_s"] = loop_wall_s;
  c.extra["last_dt_s"] = sim.dt();
  c.extra["remesh_area_change_fraction"] = sim.total_remesh_area_change() / sim.initial_area();
  return c;
}

}  // namespace

int run_pfem(const Scene& scene, const std::filesystem::path& out_dir, int threads, RestartPlan plan) {
  if (!plan.branch_from.empty())  // its mesh, factorisation in reuse and retry state hold its options
    throw std::runtime_error("a PFEM run cannot branch (--branch-from): only SPH runs do");
  if (threads > 0) omp_set_num_threads(threads);
  pfem::keep_freed_heap_memory();
  const int used_threads = omp_get_max_threads();
  std::unique_ptr<PaddleLaw> paddle = make_moving_paddle_law(scene);
  pfem::PfemSimulation sim(scene, std::move(paddle), used_threads);
  std::uint64_t remesh_bytes = 0;  // remesh.csv's size at the restart
  const std::unique_ptr<RunFolder> folder_ptr = open_run_folder(
      out_dir, scene, "pfem", to_json(scene.pfem), used_threads,
      [&](const RestartReader& r) {
        sim.restore(r);
        RestartLoad{r}("remesh_csv_bytes", remesh_bytes);
      },
      plan);
  RunFolder& folder = *folder_ptr;
  const std::vector<std::string> remesh_columns{"time_s", "fluid_area_m2", "remesh_area_change_m2",
                                                "remesh_area_change_total_m2", "nodes", "iterations", "remeshes"};
  std::unique_ptr<CsvSeriesWriter> remesh_ptr =
      plan.resumed ? std::make_unique<CsvSeriesWriter>(folder.dir() / "remesh.csv", remesh_columns, remesh_bytes)
          : std::make_unique<CsvSeriesWriter>(folder.dir() / "remesh.csv", remesh_columns);
  CsvSeriesWriter& remesh = *remesh_ptr;

  RunSchedules due(scene);
  if (plan.resumed) due.pass(sim.time());
  ProgressLine progress(sim.time(), scene.time.end, "nodes");
  std::vector<double> row;
  const auto write_outputs = [&] {
    const double t = sim.time();
    write_gauge_and_probe_rows(scene, sim, t, due.gauges, due.probes, folder);
    if (due.series.due(t)) {
      const pfem::Diagnostics d = sim.diagnostics();
      row = {t, sim.dt(), d.fluid_area, d.kinetic, d.potential, d.front_x, d.max_speed};
      folder.series().write_row(row);
      row = {t, d.fluid_area, sim.last_remesh_area_change(), sim.total_remesh_area_change(),
             static_cast<double>(sim.nodes().size()),
             static_cast<double>(sim.last_iterations()), static_cast<double>(sim.remeshes())};
      remesh.write_row(row);
    }
    if (due.snapshots.due(t)) write_snapshot(folder.snapshots(), sim);
  };

  StepLoop<pfem::PfemSimulation> loop{
      "pfem", sim, folder, progress, [&] { return sim.step(); }, write_outputs,
      [&] { return sim.nodes().size(); }, [&](double wall_s) { return counters_of(sim, wall_s); },
      [&] { remesh.flush(); }, [&](bool whole) { whole ? remesh.close() : remesh.close_incomplete(); }};
  loop.save_state = [&](RestartWriter& out) {
    sim.save(out);
    RestartSave{out}("remesh_csv_bytes", std::uint64_t{remesh.bytes_written()});
  };
  loop.restart = plan;
  const LoopEnd end = run_step_loop(loop);
  if (end.status == RunStatus::running) return 0;  // paused, resumable
  if (end.status != RunStatus::completed) return 1;
  const RunCounters& c = end.counters;
  std::cerr << "pfem: " << sim.nodes().size() << " nodes, " << c.steps << " steps, "
            << c.extra.at("node_steps_per_s").get<double>() << " node-steps/s, "
            << c.extra.at("mean_iterations_per_step").get<double>() << " iterations/step on "
            << used_threads << " threads\n";
  return 0;
}

}  // namespace tf
