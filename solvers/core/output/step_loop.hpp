#pragma once
// The driver loop both solvers share (issue 3, "Stability guards"; issue 4 the same): outputs at
// the start and after every step, the progress line, a manifest checkpoint every 10 s of wall
// time, a restart file (restart_file.hpp) every RestartPlan::every_wall_s, and the ways a run
// ends:
// - a stability guard fires: status unstable with the reason and the step, exit code 1;
// - an exception: status failed with its message, exit code 1 (series stay .part files);
// - the scene clock reaches RestartPlan::stop_at (at the first step that reaches or passes it):
//   a restart file, status running ("paused"), the series left as .part files for
//   `twinflume run --resume`;
// - the scene's end: status completed.
// Simulation needs time(), steps() and dt(); step() returns the reason when a guard fired.
#include <chrono>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "core/output/progress_line.hpp"
#include "core/output/restart_file.hpp"
#include "core/output/run_folder.hpp"

namespace tf {

struct RestartPlan {
  double every_wall_s = 0;  // a restart file this often (wall clock); 0: none
  double stop_at = std::numeric_limits<double>::infinity();  // pause once the scene clock is here
  bool resumed = false;         // the run goes on from a restart file (no outputs at its start):
  std::filesystem::path branch_from;  // another run folder's (run_branch.hpp), else its own
  double loop_wall_before_s = 0;  // the step loop's wall time of the parts before
};

template <class Simulation>
struct StepLoop {
  const char* solver;  // "sph" or "pfem", for the messages
  Simulation& sim;
  RunFolder& folder;
  ProgressLine& progress;
  std::function<std::optional<std::string>()> step;
  std::function<void()> write_outputs;
  std::function<std::size_t()> count;                  // particles or nodes, for the progress line
  std::function<RunCounters(double loop_wall_s)> counters;
  std::function<void()> flush = [] {};                 // the solver's own files, at each checkpoint
  std::function<void(bool whole)> close = [](bool) {};  // before the manifest's end: whole unless failed
  std::function<void(RestartWriter&)> save_state = nullptr;  // null: the solver has no restarts
  RestartPlan restart{};
};

struct LoopEnd {
  RunStatus status;  // completed, unstable, failed, or running for a run paused at stop_at
  RunCounters counters;
};

// The restart file's meta: the run it belongs to, its clock, and the folder's output positions.
inline nlohmann::json restart_meta(RunFolder& folder, double time_s, long steps, double loop_wall_s) {
  nlohmann::json meta = folder.identity();
  meta["time_s"] = time_s;
  meta["steps"] = steps;
  meta["loop_wall_s"] = loop_wall_s;
  meta["folder"] = folder.restart_state();
  return meta;
}

// Runs to the end or to the pause (its folder is finished or suspended then, and the reason of an
// unstable or failed run printed).
template <class Simulation>
LoopEnd run_step_loop(const StepLoop<Simulation>& l) {
  const auto loop_start = std::chrono::steady_clock::now();
  auto last_checkpoint = loop_start, last_restart = loop_start;
  const auto wall = [&] {
    return l.restart.loop_wall_before_s +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  };
  const auto finish_progress = [&] { l.progress.finish(l.sim.time(), l.sim.steps(), l.sim.dt(), l.count()); };
  const auto write_restart = [&] {
    l.flush();
    RestartWriter out(l.folder.restart_path());
    l.save_state(out);
    out.commit(restart_meta(l.folder, l.sim.time(), l.sim.steps(), wall()));
    last_restart = std::chrono::steady_clock::now();
  };
  try {
    if (!l.restart.resumed) l.write_outputs();
    while (!l.sim.finished()) {
      const auto failure = l.step();
      l.write_outputs();
      l.progress.update(l.sim.time(), l.sim.steps(), l.sim.dt(), l.count());
      if (failure) {
        finish_progress();
        const std::string reason = *failure + " (step " + std::to_string(l.sim.steps()) + ")";
        std::cerr << "twinflume: " << l.solver << " run unstable at t = " << l.sim.time() << " s: " << reason << "\n";
        l.close(true);
        RunCounters c = l.counters(wall());
        l.folder.finish(RunStatus::unstable, reason, l.sim.time(), c);
        return {RunStatus::unstable, c};
      }
      if (l.save_state && l.sim.time() >= l.restart.stop_at && !l.sim.finished()) {
        finish_progress();
        write_restart();
        std::ostringstream reason;
        reason << "paused at t = " << l.sim.time() << " s (--stop-at); `twinflume run --resume` goes on";
        RunCounters c = l.counters(wall());
        l.close(false);
        l.folder.suspend(reason.str(), c);
        std::cerr << "twinflume: " << l.solver << " run " << reason.str() << "\n";
        return {RunStatus::running, c};
      }
      const auto now = std::chrono::steady_clock::now();
      if (now - last_checkpoint > std::chrono::seconds(10)) {
        l.flush();
        l.folder.checkpoint(l.counters(wall()));
        last_checkpoint = now;
        if (l.save_state && l.restart.every_wall_s > 0 &&
            std::chrono::duration<double>(now - last_restart).count() >= l.restart.every_wall_s)
          write_restart();
      }
    }
  } catch (const std::exception& e) {
    finish_progress();
    l.close(false);
    RunCounters c = l.counters(wall());
    l.folder.finish(RunStatus::failed, e.what(), l.sim.time(), c);
    std::cerr << "twinflume: " << l.solver << " run failed: " << e.what() << "\n";
    return {RunStatus::failed, c};
  }
  finish_progress();
  l.close(true);
  RunCounters final_counters = l.counters(wall());
  l.folder.finish(RunStatus::completed, "", 0, final_counters);
  return {RunStatus::completed, final_counters};
}

}  // namespace tf
