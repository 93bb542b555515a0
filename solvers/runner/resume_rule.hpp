#pragma once
// When a sweep may keep a run folder instead of running it again (issue 5, "Resumable"):
// a finished run (manifest status completed or unstable, and gauges.csv, probes.csv and
// series.csv renamed from their .part files) whose inputs match what would be run now:
// the scene file's SHA-256, the solver, the numerics, dx and the source commit. Anything else —
// no folder, no or unreadable manifest, status running (a killed run) or failed, a .part file
// left, changed inputs — is run again from scratch. The commit is build_commit(), the one the
// binary was built from: a commit that is not built (a README edit) keeps the runs; built from a
// work tree with local changes ("<hash>-dirty"), an edit of the code alone does not rerun a run:
// commit and build first, or delete the run folders. One sweep per output folder at a time (a run
// another sweep is making says "running" and would be cleared).
// A killed or paused run (status running) that left a restart file (restart.h5) and
// whose inputs match is resumed from it instead (`twinflume run --resume`), its outputs up to
// the restart kept.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace tf {

struct RunInputs {
  std::string scene_sha256;
  std::string solver;
  nlohmann::json numerics;  // to_json(scene options): null values (derived, like c0) match anything
  double dx = 0;
  std::string commit;       // build_commit() of this binary
};

enum class RunVerdict { keep, resume, run };

struct RunInspection {
  RunVerdict verdict = RunVerdict::run;
  std::string why;  // for the log: "completed, inputs unchanged", "status running (killed?)", ...
};

// Which code may have made a run that is kept: this binary's only (the rule above), or any
// (`twinflume sweep --measure-only`: the commit and the solver options' defaults are not
// compared; the scene file, solver and dx still are, and each run's manifest keeps the commit
// that made it).
enum class CodeRule { same, any };

RunInspection inspect_run(const std::filesystem::path& run_dir, const RunInputs& expected,
                          CodeRule code = CodeRule::same);

// Every key of `expected` is in `actual` with an equal value (objects compared key by key,
// null in expected matching anything); keys only in `actual` (figures the solver derived) are
// ignored.
bool numerics_match(const nlohmann::json& expected, const nlohmann::json& actual);

}  // namespace tf
