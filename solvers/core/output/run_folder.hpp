#pragma once
// The run folder shared by both solvers (README, "Run outputs"):
//   manifest.json  provenance, numerics, counts, cost, status (written at start as "running",
//                  rewritten atomically at every checkpoint and at the end)
//   gauges.csv     time_s, one column per gauge (m above still water)
//   probes.csv     time_s, one column per probe (Pa)
//   series.csv     time_s, dt_s, fluid_amount, kinetic_J, potential_J, front_x_m, max_speed_mps
//   snapshots.h5 + snapshots.xdmf  field snapshots (ParaView opens the .xdmf)
// CSV files are streamed to "<name>.part" and renamed when the run ends (completed or
// unstable), so a killed run never leaves a file that looks complete; a failed run keeps them
// as .part (flushed, with the rows up to the failure).
//
// manifest.json keys (flat; counters.extra is merged in at the top level and may not reuse a
// key of its own):
//   status (running | completed | unstable | failed), reason ("" while running),
//   failure_time_s (scene clock; null while running and when completed),
//   solver, scene (the scene file's path), scene_sha256, scene_name, benchmark,
//   numerics (the solver's options, defaults filled in), dx, time_start_s, time_end_s,
//   n_fluid, n_wall, steps, sim_time_s,
//   wall_s, cpu_s (process CPU time, user + system, since the RunFolder was made), threads,
//   peak_rss_mb (of the process),
//   commit (git HEAD of the source tree, "-dirty" with local changes, "unknown" without git),
//   host, started_utc, updated_utc, finished_utc (null until finished; ISO 8601 UTC),
//   twinflume_version, restarts (how many times the run was resumed from its restart file; wall_s
//   and cpu_s then sum every part up to its last restart, started_utc is the first part's),
//   branched_from (only in a branch, run_branch.hpp: the run it went on from, and where).
// restart.h5 (restart_file.hpp) holds the state of a run that is running or paused, so that
// `twinflume run --resume` goes on from it; a finished run has none.
#include <array>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/output/csv_series_writer.hpp"
#include "core/output/restart_file.hpp"
#include "core/output/snapshot_writer.hpp"

namespace tf {

struct Scene;

enum class RunStatus { running, completed, unstable, failed };
const char* to_string(RunStatus s);

// What the solver reports at the end (and at checkpoints).
struct RunCounters {
  std::size_t n_fluid = 0;  // fluid particles (SPH) or fluid nodes (PFEM)
  std::size_t n_wall = 0;   // wall/dummy particles or wall nodes
  long steps = 0;
  double sim_time_s = 0;    // simulated time covered (scene clock minus start)
  nlohmann::json extra = nlohmann::json::object();  // solver-specific figures (e.g. throughput)
};

class RunFolder {
public:
  // Creates `dir` (and parents), opens the outputs (gauge and probe columns from the scene),
  // writes manifest.json with status "running". numerics: the solver's options with defaults
  // filled in (numerics_json.hpp). Throws std::runtime_error when a file cannot be made.
  RunFolder(std::filesystem::path dir, const Scene& scene, std::string solver,
            nlohmann::json numerics, int threads);
  // Resumes the folder of a killed or paused run from the `folder` part of its restart file's
  // meta (restart_state()): the CSV series are cut back to their rows at the restart and
  // appended, snapshots written after it are dropped (a state without "snapshots", a branch's
  // (run_branch.hpp), starts a snapshot file). Throws std::runtime_error when an output cannot
  // be resumed.
  RunFolder(std::filesystem::path dir, const Scene& scene, std::string solver,
            nlohmann::json numerics, int threads, const nlohmann::json& resume);
  ~RunFolder();  // an unfinished folder is finished as "failed" ("run ended without a status")

  CsvSeriesWriter& gauges() { return *gauges_; }
  CsvSeriesWriter& probes() { return *probes_; }
  CsvSeriesWriter& series() { return *series_; }
  SnapshotWriter& snapshots() { return *snapshots_; }

  // Flushes the CSV series and rewrites manifest.json (status running) with the counters so
  // far. Throws std::invalid_argument when counters.extra is not an object or reuses a manifest
  // key, std::logic_error after finish().
  void checkpoint(const RunCounters& counters);
  // Closes every output and writes the final manifest. failure_time_s: scene clock of the
  // failure (ignored when completed). Throws std::invalid_argument for status running or a bad
  // counters.extra (nothing is closed then), std::logic_error when called twice; the manifest is
  // written even when closing an output fails (that error is rethrown afterwards).
  void finish(RunStatus status, const std::string& reason, double failure_time_s,
              const RunCounters& counters);

  // Leaves the run resumable: the manifest says running with `reason`, the CSV series stay
  // .part files (flushed), and the folder counts as finished for the destructor.
  void suspend(const std::string& reason, const RunCounters& counters);
  // The outputs' positions now (after flushing them), the figures so far: what a restart file
  // keeps for the constructor that resumes.
  nlohmann::json restart_state();
  // The keys that name this run for a restart (solver, scene_sha256, dx, commit, numerics).
  const nlohmann::json& identity() const { return identity_; }

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path restart_path() const { return restart_file_of(dir_); }

private:
  nlohmann::json manifest(RunStatus status, const std::string& reason, double failure_time_s,
                          const RunCounters& counters) const;
  RunFolder(std::filesystem::path dir, const Scene& scene, std::string solver,
            nlohmann::json numerics, int threads, const nlohmann::json* resume);
  void write_manifest(const nlohmann::json& m) const;
  double wall_so_far_s() const;  // of this part and the parts before a resume
  double cpu_so_far_s() const;
  void abandon_outputs() noexcept;  // closes every output, leaving the CSVs as .part

  std::filesystem::path dir_;
  nlohmann::json identity_;  // run_identity() of this run
  nlohmann::json base_;      // fixed part of the manifest (identity_ and the rest)
  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_s_ = 0;
  double wall_before_s_ = 0, cpu_before_s_ = 0;  // of the parts before a resume
  int restarts_ = 0;
  double time_start_s_ = 0;    // scene clock at the start of the run
  RunCounters last_counters_;  // of the last checkpoint, for a run that ends without finish()
  bool finished_ = false;
  std::unique_ptr<CsvSeriesWriter> gauges_, probes_, series_;
  std::unique_ptr<SnapshotWriter> snapshots_;
};

// The keys that name a run for a restart: solver, scene_sha256, dx, commit (this binary's),
// numerics. RunFolder::identity() gives its run's.
nlohmann::json run_identity(const Scene& scene, const std::string& solver, const nlohmann::json& numerics);

// The scene's digest, the manifest's scene_sha256: of its file, or of the file and the bases it
// extends (sha256_of_files).
std::string scene_sha256(const Scene& scene);

// The names of the CSV series above.
inline constexpr const char* kGaugesCsv = "gauges.csv";
inline constexpr const char* kProbesCsv = "probes.csv";
inline constexpr const char* kSeriesCsv = "series.csv";
inline constexpr std::array<const char*, 3> kSeriesCsvFiles{kGaugesCsv, kProbesCsv, kSeriesCsv};

// Column names of series.csv, in order.
const std::vector<std::string>& series_columns();

}  // namespace tf
