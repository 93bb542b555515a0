// A paused SPH run resumed from its restart file gives the outputs of the run in one go, to the
// byte; a run killed after its restart goes on from the restart, its later rows and snapshots
// cut away; a restart of another run is refused and the folder left as it was.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "../output/run_outputs.hpp"
#include "core/scene/scene_loader.hpp"
#include "sph/sph_run.hpp"

namespace tf {
namespace {

using testing::manifest_of;
using testing::pause_at;
using testing::resume_plan;

std::filesystem::path scratch(const std::string& name) {
  return testing::scratch_dir("tf_sph_restart_test_" + name);
}

// A solitary wave from a moving paddle with adaptive steps and particle shifting: every part of
// the state that carries over a step is in play. 720 steps at dx 0.04 m, under a second.
Scene paddle_scene() {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/validation/sph/solitary_flat.toml");
  s.dx = 0.04;
  s.time.end = 1.2;
  s.output.snapshot_interval_s = 0.2;
  s.sph.shifting = SphShifting::lind;
  return s;
}

void expect_same_outputs(const std::filesystem::path& a, const std::filesystem::path& b) {
  testing::expect_same_outputs(a, b, {"gauges.csv", "probes.csv", "series.csv", "snapshots.xdmf"},
                               {"x", "y", "velocity", "pressure", "density"});
}

int run(const std::filesystem::path& dir, const RestartPlan& plan) { return run_sph(paddle_scene(), dir, 1, plan); }

// The run in one go, made once for the tests that compare with it.
const std::filesystem::path& whole() {
  static const std::filesystem::path dir = [] {
    const auto d = scratch("whole");
    EXPECT_EQ(run_sph(paddle_scene(), d, 1), 0);
    return d;
  }();
  return dir;
}

TEST(SphRestart, APausedRunResumedGivesTheRunInOneGo) {
  const auto dir = scratch("paused");
  testing::run_paused_and_resumed(dir, run, 0.53);
  const auto m = manifest_of(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["restarts"], 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "restart.h5"));  // a finished run has none
  expect_same_outputs(whole(), dir);
}

TEST(SphRestart, APauseSaysWhenAndKeepsTheStart) {
  const auto dir = scratch("pause");
  ASSERT_EQ(run(dir, pause_at(0.53)), 0);
  const auto paused = manifest_of(dir);
  EXPECT_NE(paused["reason"].get<std::string>().find("paused at t = 0.53"), std::string::npos) << paused["reason"];
  ASSERT_EQ(run(dir, resume_plan()), 0);
  EXPECT_EQ(manifest_of(dir)["started_utc"], paused["started_utc"]);
}

TEST(SphRestart, AKilledRunGoesOnFromItsLastRestart) {
  const auto dir = scratch("killed");
  testing::run_killed_after_restart(dir, run, 0.37, 0.81);
  EXPECT_EQ(manifest_of(dir)["status"], "completed");
  EXPECT_EQ(manifest_of(dir)["restarts"], 1);
  expect_same_outputs(whole(), dir);
}

TEST(SphRestart, ARestartOfAnotherRunIsRefused) {
  const auto dir = scratch("other");
  ASSERT_EQ(run(dir, pause_at(0.3)), 0);
  Scene other = paddle_scene();
  other.dx = 0.05;
  testing::expect_resume_refused(dir, [&] { run_sph(other, dir, 1, resume_plan()); }, {"restart.h5", "dx"});
}

TEST(SphRestartMissing, ResumingWithoutARestartFileSaysSo) {
  const auto dir = scratch("missing");
  std::filesystem::create_directories(dir);
  try {
    run_sph(paddle_scene(), dir, 1, resume_plan());
    FAIL() << "resumed without a restart file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no restart file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tf
