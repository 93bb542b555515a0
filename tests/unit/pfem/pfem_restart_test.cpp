// A paused PFEM run resumed from its restart file gives the outputs of the run in one go, to the
// byte (remesh.csv too); a run killed after its restart goes on from it, its later rows and
// snapshots cut away. A pause waits for a step after which no factorisation is carried over.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../output/run_outputs.hpp"
#include "core/scene/scene_loader.hpp"
#include "pfem/pfem_run.hpp"

namespace tf {
namespace {

using testing::manifest_of;
using testing::pause_at;

std::filesystem::path scratch(const std::string& name) {
  return testing::scratch_dir("tf_pfem_restart_test_" + name);
}

// A solitary wave from a moving paddle, remeshed on quality, with factorisations reused across
// steps: every part of the state that carries over a step is in play. About 600 steps.
Scene paddle_scene() {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/validation/pfem/solitary_flat.toml");
  s.dx = 0.04;
  s.time.end = 1.5;
  s.output.snapshot_interval_s = 0.25;
  return s;
}

void expect_same_outputs(const std::filesystem::path& a, const std::filesystem::path& b) {
  testing::expect_same_outputs(a, b, {"gauges.csv", "probes.csv", "series.csv", "remesh.csv", "snapshots.xdmf"},
                               {"x", "y", "velocity", "pressure"});
}

int run(const std::filesystem::path& dir, const RestartPlan& plan) { return run_pfem(paddle_scene(), dir, 1, plan); }

// The run in one go, made once for the tests that compare with it.
const std::filesystem::path& whole() {
  static const std::filesystem::path dir = [] {
    const auto d = scratch("whole");
    EXPECT_EQ(run_pfem(paddle_scene(), d, 1), 0);
    return d;
  }();
  return dir;
}

TEST(PfemRestart, APausedRunResumedGivesTheRunInOneGo) {
  EXPECT_LT(manifest_of(whole())["factorisations"].get<long>(), manifest_of(whole())["steps"].get<long>())
      << "the scene reuses factorisations across steps, which a restart must respect";
  const auto dir = scratch("paused");
  testing::run_paused_and_resumed(dir, run, 0.61);
  const auto m = manifest_of(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["restarts"], 1);
  EXPECT_EQ(m["retries"], manifest_of(whole())["retries"]);
  EXPECT_EQ(m["remeshes"], manifest_of(whole())["remeshes"]);
  expect_same_outputs(whole(), dir);
}

TEST(PfemRestart, APauseWaitsForAStepThatCarriesNoFactorisationOver) {
  const auto dir = scratch("pause");
  ASSERT_EQ(run(dir, pause_at(0.61)), 0);
  const double paused_at = testing::manifest_of(dir)["sim_time_s"].get<double>();
  EXPECT_GE(paused_at, 0.61 - 1e-9);
  EXPECT_LE(paused_at, 0.61 + 6 * 0.005);  // factorisation_reuse + 1 steps of 5 ms at most
}

TEST(PfemRestart, AKilledRunGoesOnFromItsLastRestart) {
  const auto dir = scratch("killed");
  testing::run_killed_after_restart(dir, run, 0.43, 1.02);
  EXPECT_EQ(manifest_of(dir)["status"], "completed");
  expect_same_outputs(whole(), dir);
}

}  // namespace
}  // namespace tf
