#pragma once
// The SPH driver: runs a scene and writes its run folder (core/output/run_folder.hpp): gauges at
// output.gauge_hz, probes at probe_hz, series at series_hz, particle snapshots (velocity,
// pressure, density) every snapshot_interval_s and at snapshot_times, manifest checkpoints every
// few seconds of wall time, a restart file every plan.every_wall_s, and a progress line on
// stderr. plan.resumed: goes on from the folder's restart file (core/output/run_start.hpp), or
// with plan.branch_from from that run folder's, as a branch (core/output/run_branch.hpp).
// Returns the exit code: 0 completed or paused at plan.stop_at, 1 unstable or failed (the
// reason, step and time in the manifest). threads <= 0: OpenMP default.
#include <filesystem>

#include "core/output/step_loop.hpp"

namespace tf {

struct Scene;

int run_sph(const Scene& scene, const std::filesystem::path& out_dir, int threads, RestartPlan plan = {});

}  // namespace tf
