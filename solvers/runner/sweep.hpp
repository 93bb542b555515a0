#pragma once
// One benchmark sweep end to end (issue 5): plan every (scene, solver, dx), keep the runs the
// resume rule allows, run the others as child processes `twinflume run ...` (at most `jobs` at a
// time, with an overall progress line), write each scene's theory CSV with `twinflume theory`,
// then evaluate every run and write metrics.csv and metrics.json.
//
// Output folder:
//   metrics.csv, metrics.json
//   runs/<scene>/<solver>/dx<dx>/   the run folders (README "Run outputs")
//   logs/<scene>.<solver>.dx<dx>.log  each run's standard output and error
//   theory/<scene>.csv              the theory at the gauges (the gauges.csv layout): regular,
//                                   solitary (first order), focused (linear)
//   reference/<scene>.csv           the lab record at the gauges, same layout (composite beach)
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "runner/metrics_files.hpp"

namespace tf {

struct SweepOptions {
  std::filesystem::path benchmark_dir;
  std::filesystem::path out_dir;
  std::vector<std::string> solvers;
  std::map<std::string, std::vector<std::string>> scene_solvers;  // sweep.toml's [scene_solvers]
  std::vector<double> dx;
  std::string resolution_set;  // for the record: "quick", "default", "paper" or "custom"
  int jobs = 1;                // runs at once
  int threads = 1;             // threads per run
  std::filesystem::path executable;  // the twinflume program (/proc/self/exe)
  // Run nothing: measure the finished runs of the output folder whatever commit made them
  // (resume_rule.hpp, CodeRule::any); a run that is not there, not finished, or of another
  // scene file is left as it is and listed as failed, "not measured", with why.
  bool measure_only = false;
};

// Throws InputError for a bad benchmark folder, scene or dx; a run that fails is reported in
// the results, not thrown. progress: where the progress lines go.
SweepResults run_sweep(const SweepOptions& options, std::ostream& progress);

}  // namespace tf
