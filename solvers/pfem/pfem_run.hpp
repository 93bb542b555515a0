#pragma once
// The PFEM driver: runs a scene and writes its run folder (core/output/run_folder.hpp): gauges at
// output.gauge_hz, probes at probe_hz, series at series_hz, triangle-mesh snapshots (velocity,
// pressure) every snapshot_interval_s and at snapshot_times, manifest checkpoints every 10 s of
// wall time, and the progress line on stderr. Besides the shared outputs, remesh.csv holds per
// series row the fluid area, the area change of the last remesh and the sum of all remeshes'
// changes so far (the rest of the drift is the steps' own), the node count and the
// iterations of the last step. The manifest's extra: node_steps_per_s, mean_iterations_per_step,
// retries, remesh_s, assembly_s, solve_s (wall-clock split of the step loop), last_dt_s,
// remesh_area_change_fraction (the remeshes' share of the area drift, over the initial area).
// Returns the exit code: 0 completed, 1 unstable or failed (the reason, step and time in the
// manifest; 0 also for a run paused at plan.stop_at). threads <= 0: OpenMP default. A restart
// file every plan.every_wall_s; plan.resumed: goes on from it (core/output/run_start.hpp).
// plan.branch_from is refused (std::runtime_error): a PFEM run does not branch.
#include <filesystem>

#include "core/output/step_loop.hpp"

namespace tf {

struct Scene;

int run_pfem(const Scene& scene, const std::filesystem::path& out_dir, int threads, RestartPlan plan = {});

}  // namespace tf
