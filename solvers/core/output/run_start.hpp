#pragma once
// How both solvers' drivers open their run folder: fresh; or, for `twinflume run --resume`, from
// the folder's restart file: its run must be this one (run_identity), the simulation takes its
// state, and the folder's outputs are cut back to the restart (RunFolder's resuming constructor);
// or, for `--branch-from PARENT`, from PARENT's restart file into a new folder (run_branch.hpp).
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/output/restart_file.hpp"
#include "core/output/run_branch.hpp"
#include "core/output/run_folder.hpp"
#include "core/output/step_loop.hpp"

namespace tf {

// restore: the simulation takes its state from the file (and the solver the positions of its own
// outputs; for a branch, plan.branch_from set, the solver checks that the state fits its scene).
// On resume, plan.loop_wall_before_s is set. Throws std::runtime_error (naming the file) when
// there is no restart file or it belongs to another run; nothing in the folder has changed then.
inline std::unique_ptr<RunFolder> open_run_folder(const std::filesystem::path& dir, const Scene& scene,
                                                  const std::string& solver, const nlohmann::json& numerics,
                                                  int threads, const std::function<void(const RestartReader&)>& restore,
                                                  RestartPlan& plan) {
  if (!plan.resumed) return std::make_unique<RunFolder>(dir, scene, solver, numerics, threads);
  const bool branch = !plan.branch_from.empty();
  const RestartReader restart(restart_file_of(branch ? plan.branch_from : dir));
  const nlohmann::json& meta = restart.meta();
  if (branch)
    check_restart_matches(restart.path(), meta, {{"solver", solver}, {"dx", scene.dx}},
                          "a branch goes on from a run of the same solver and dx");
  else
    check_restart_matches(restart.path(), meta, run_identity(scene, solver, numerics),
                          "a run resumes with the scene file, solver, dx, options and binary it started with");
  restore(restart);
  const nlohmann::json state = branch ? start_branch_folder(plan.branch_from, dir, restart) : meta.at("folder");
  plan.loop_wall_before_s = meta.value("loop_wall_s", 0.0);
  std::cerr << "twinflume: " << (branch ? "branching " + plan.branch_from.string() + " into " : "resuming ")
            << dir.string() << " at t = " << meta.value("time_s", 0.0) << " s, step " << meta.value("steps", 0L)
            << "\n";
  return std::make_unique<RunFolder>(dir, scene, solver, numerics, threads, state);
}

}  // namespace tf
