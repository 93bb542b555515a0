#include "sph/sph_run.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <limits>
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
#include "sph/sph_simulation.hpp"

namespace tf {
namespace {

void write_snapshot(SnapshotWriter& out, const sph::SphSimulation& sim) {
  const auto& f = sim.fluid();
  std::vector<double> velocity(2 * f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    velocity[2 * i] = f.vx[i];
    velocity[2 * i + 1] = f.vy[i];
  }
  out.write_points(sim.time(), f.x, f.y,
                   {{"velocity", velocity, 2}, {"pressure", f.p, 1}, {"density", f.rho, 1}});
}

RunCounters counters_of(const sph::SphSimulation& sim, double loop_wall_s) {
  RunCounters c;
  c.n_fluid = sim.fluid().size();
  c.n_wall = sim.walls().size();
  c.steps = sim.steps();
  c.sim_time_s = sim.time() - sim.scene().time.start;
  const double particle_steps = static_cast<double>(c.n_fluid) * static_cast<double>(c.steps);
  c.extra["fluid_particle_steps_per_s"] = loop_wall_s > 0 ? particle_steps / loop_wall_s : 0.0;
  c.extra["step_loop_wall_s"] = loop_wall_s;
  c.extra["last_dt_s"] = sim.dt();
  return c;
}

// The first gauge, probe or series sample time after t (samples at t0 + k / rate): steps end on
// it, so the output series are uniformly sampled as the metrics require.
double next_sample_time(double t, double t0, const OutputRates& rates) {
  double next = std::numeric_limits<double>::infinity();
  for (const double hz : {rates.gauge_hz, rates.probe_hz, rates.series_hz}) {
    if (!(hz > 0)) continue;
    const double k = std::floor((t - t0) * hz + 1e-6) + 1.0;
    next = std::min(next, t0 + k / hz);
  }
  return next;
}

}  // namespace

int run_sph(const Scene& scene, const std::filesystem::path& out_dir, int threads, RestartPlan plan) {
  if (threads > 0) omp_set_num_threads(threads);
  const int used_threads = omp_get_max_threads();

  std::unique_ptr<PaddleLaw> paddle = make_moving_paddle_law(scene);
  sph::SphSimulation sim(scene, std::move(paddle));

  nlohmann::json numerics = to_json(scene.sph);
  numerics["derived"] = sph::to_json(sim.numerics());
  const std::unique_ptr<RunFolder> folder_ptr =
      open_run_folder(out_dir, scene, "sph", numerics, used_threads, [&](const RestartReader& r) {
        plan.branch_from.empty() ? sim.restore(r) : sim.branch_from(r);
      }, plan);
  RunFolder& folder = *folder_ptr;

  const OutputRates& rates = scene.output;
  const double t0 = scene.time.start;
  RunSchedules due(scene);
  if (plan.resumed) due.pass(sim.time());
  ProgressLine progress(sim.time(), scene.time.end, "particles");
  std::vector<double> row;
  const auto write_outputs = [&] {
    const double t = sim.time();
    write_gauge_and_probe_rows(scene, sim, t, due.gauges, due.probes, folder);
    if (due.series.due(t)) {
      const sph::Diagnostics d = sim.diagnostics();
      // dt_s: the step size the criteria give now, not the last step (shortened to land here)
      row = {t, sim.next_dt(), d.fluid_amount, d.kinetic, d.potential, d.front_x, d.max_speed};
      folder.series().write_row(row);
    }
    if (due.snapshots.due(t)) write_snapshot(folder.snapshots(), sim);
  };

  StepLoop<sph::SphSimulation> loop{"sph", sim, folder, progress,
                                    [&] { return sim.step(next_sample_time(sim.time(), t0, rates)); },
                                    write_outputs, [&] { return sim.fluid().size(); },
                                    [&](double wall_s) { return counters_of(sim, wall_s); }};
  loop.save_state = [&](RestartWriter& out) { sim.save(out); };
  loop.restart = plan;
  const LoopEnd end = run_step_loop(loop);
  if (end.status == RunStatus::running) return 0;  // paused, resumable
  if (end.status != RunStatus::completed) return 1;
  std::cerr << "sph: " << end.counters.n_fluid << " fluid particles, " << end.counters.steps
            << " steps, " << end.counters.extra["fluid_particle_steps_per_s"].get<double>()
            << " fluid particle-steps/s on " << used_threads << " threads\n";
  return 0;
}

}  // namespace tf
