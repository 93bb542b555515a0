// `twinflume run SCENE.toml --solver sph|pfem [--dx D] [--threads N] [--out DIR]
//  [--restart-every MIN] [--stop-at T] [--resume | --branch-from DIR]`: runs a scene and writes
// its run folder (default runs/<scene name>_<solver>_dx<dx>). A run keeps a restart file there,
// so one killed or paused goes on with --resume (core/output/step_loop.hpp); --branch-from goes
// on from another run's restart file under this scene's options (core/output/run_branch.hpp).
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/scene_input.hpp"
#include "core/scene/run_size.hpp"
#include "pfem/pfem_run.hpp"
#include "sph/sph_run.hpp"

namespace tf::cli {
namespace {

struct RunArgs {
  std::string scene;
  std::string solver;
  std::optional<double> dx;
  int threads = 0;
  std::string out;
  double restart_every_min = 10;
  std::optional<double> stop_at;
  bool resume = false;
  std::string branch_from;
};

std::string default_out(const Scene& s, const std::string& solver) {
  std::ostringstream dx;
  dx << s.dx;
  return "runs/" + s.name + "_" + solver + "_dx" + dx.str();
}

int run(const RunArgs& a) {
  const SceneInput input = read_scene(a.scene, a.dx);
  check_run_fits_memory(input.scene, a.solver, input.scene.dx, a.dx ? "--dx" : "resolution.dx");
  const std::string out = a.out.empty() ? default_out(input.scene, a.solver) : a.out;
  std::cerr << "twinflume: running " << input.scene.name << " with " << a.solver << " into "
            << out << "\n";
  RestartPlan plan;
  plan.every_wall_s = 60.0 * a.restart_every_min;
  if (a.stop_at) plan.stop_at = *a.stop_at;
  plan.resumed = a.resume || !a.branch_from.empty();
  plan.branch_from = a.branch_from;
  const int code = a.solver == "pfem" ? run_pfem(input.scene, out, a.threads, plan)
                                      : run_sph(input.scene, out, a.threads, plan);
  return code == 0 ? kExitOk : kExitRunFailed;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = add_command(app, "run", "Run a scene with a solver and write its run folder",
                              [args] { return run(*args); });
  cmd->add_option("scene", args->scene, "scene file (TOML)")->required();
  cmd->add_option("--solver", args->solver, "sph or pfem")
      ->required()
      ->check(CLI::IsMember({"sph", "pfem"}));
  cmd->add_option("--dx", args->dx, "particle spacing, m (overrides the scene's dx)");
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: all)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", args->out, "run folder (default runs/<scene>_<solver>_dx<dx>)");
  cmd->add_option("--restart-every", args->restart_every_min,
                  "write the folder's restart file (restart.h5) every MIN minutes of wall time, 0 "
                  "never (default 10)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--stop-at", args->stop_at,
                  "pause once the scene clock reaches T s (a restart file, status running)");
  CLI::Option* resume = cmd->add_flag("--resume", args->resume,
                                      "go on from the run folder's restart file (a killed or paused run of "
                                      "the same scene file, dx, options and binary)");
  cmd->add_option("--branch-from", args->branch_from,
                  "SPH: start the run folder as a branch of the run in DIR, going on from DIR's restart "
                  "file under this scene's options (same flume and dx; e.g. another wall treatment "
                  "for the last seconds); the folder takes DIR's gauge, probe and series rows up to "
                  "there and records the branch in its manifest (branched_from)")
      ->check(CLI::ExistingDirectory)
      ->excludes(resume);
}

}  // namespace tf::cli
