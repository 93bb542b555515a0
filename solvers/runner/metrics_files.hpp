#pragma once
// The sweep's results (issues 5 and 6): metrics.csv, one row per run and gauge (and per run and
// probe where the reference kind measures probes), and metrics.json, per run its counts, cost,
// drift, status, provenance and measures, per scene its reference and assumed values, and per
// scene and solver the observed convergence orders. Both are written atomically
// (atomic_file.hpp) into the sweep's output folder. Errors are signed fractions; a number that
// cannot be had is an empty CSV cell and a JSON null.
//
// metrics.csv columns, in this order:
//   scene, solver, dx, gauge (the gauge's or probe's name), x_m, status,
//   height_m, height_ref_m, height_error, crest_m, crest_stokes2_m, phase_lag_s, phase_error_T,
//   nrmse, nrmse_stokes2, peak_error, window_start_s, window_end_s, waves,
//   wall_s, cpu_s, n_fluid, n_wall, steps, threads            (run-level: every row of the run)
//   reference_kind (regular_theory, nthmp_bp05_measured, solitary_theory, focused_linear, none),
//   row_type (gauge or probe), role (gauge_role: measured, theory, linear, wall, none; "" for
//   regular gauges and probes),
//   max_m, t_max_s, max_ref_m, t_max_ref_s, max_error, max_ref_clipped (1 where the lab record
//   is clipped at its gauge's range: no max_error), arrival_s, arrival_ref_s,
//   arrival_error_s, crest_ref_m, crest_error (the lab record's first crest and the run's
//   first crest's error against it), nrmse_third_order          (transient gauges)
//   runup_m, t_runup_s, runup_ref_m, runup_error,
//   crest_speed_mps, crest_speed_ref_mps, crest_speed_error     (run-level: every row of the run)
//   p_max_pa, t_p_max_s, p_min_pa, t_p_min_s, impulse_pa_s, impulse_start_s, impulse_end_s
//                                                               (probe rows)
// For transient gauges height_*, crest_m, nrmse and window_* hold the measures of
// event_gauge_metrics.hpp; for probe rows window_* is the event window.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scene/scene.hpp"
#include "runner/run_evaluation.hpp"

namespace tf {

struct SceneSummary {
  Scene scene;
  std::optional<RegularReference> reference;
  std::filesystem::path theory_csv;  // relative to the output folder ("" when there is none)
  std::optional<TransientReference> transient;  // composite beach, solitary, focused scenes
  std::filesystem::path reference_csv;  // the lab record in the gauges.csv layout, relative ("" when none)
  // "regular_theory", the transient kind, or "none".
  std::string reference_kind() const;
};

struct SweepResults {
  std::string benchmark;
  std::filesystem::path benchmark_dir;
  std::filesystem::path out_dir;
  std::string resolution_set;  // "quick", "default", "paper" or "custom" (--dx)
  int jobs = 1;
  int threads = 1;
  double wall_s = 0;  // of the whole sweep
  std::map<std::string, SceneSummary> scenes;  // by scene file stem
  std::vector<RunEvaluation> runs;
};

// Convergence measures per scene and solver from its completed runs, each with the observed
// order (convergence.hpp) when two or more resolutions have a finite, non-zero value. Regular:
// mean |height_error| and mean nrmse over the gauges, and |phase_error_T| at the farthest gauge.
// Transient, over the gauges with a reference: mean |max_error| (composite beach, focused), mean
// |height_error| (solitary, focused), mean nrmse, and |runup_error| (composite beach),
// |crest_speed_error| (solitary).
nlohmann::json convergence_json(const SweepResults& results);

std::string metrics_csv(const SweepResults& results);
nlohmann::json metrics_json(const SweepResults& results);

// Writes <out_dir>/metrics.csv and <out_dir>/metrics.json.
void write_metrics_files(const SweepResults& results);

}  // namespace tf
