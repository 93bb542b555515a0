// A paused SPH run resumed from its restart file gives the outputs of the run in one go, to the
// byte; a run killed after its restart goes on from the restart, its later rows and snapshots
// cut away; a restart of another run is refused and the folder left as it was. A branch
// (--branch-from) under the same options gives the run in one go too, takes the walls' hold
// from its own scene, and is refused for another spacing or for shifting the parent never did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "../output/run_outputs.hpp"
#include "core/output/restart_file.hpp"
#include "core/scene/scene_loader.hpp"
#include "core/waves/paddle_law.hpp"
#include "sph/sph_run.hpp"
#include "sph/sph_simulation.hpp"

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

RestartPlan branch_plan(const std::filesystem::path& parent, double stop_at = std::numeric_limits<double>::infinity()) {
  RestartPlan plan = resume_plan(stop_at);
  plan.branch_from = parent;
  return plan;
}

std::size_t holding_walls(const sph::SphSimulation& sim) {
  const auto& holds = sim.walls().holds;
  return static_cast<std::size_t>(std::count(holds.begin(), holds.end(), std::uint8_t{1}));
}

// Branched at 0.53 s, paused at 0.9 s and resumed: the rows of the run in one go, its own
// snapshots from the branch on (0.6 to 1.2 s), the parent left paused.
TEST(SphBranch, UnderTheSameOptionsGivesTheRunInOneGo) {
  const auto parent = scratch("branch_parent"), branch = scratch("branch");
  ASSERT_EQ(run(parent, pause_at(0.53)), 0);
  const std::string parent_gauges = testing::bytes_of(parent / "gauges.csv.part");
  ASSERT_EQ(run(branch, branch_plan(parent, 0.9)), 0);
  ASSERT_EQ(run(branch, resume_plan()), 0);
  for (const char* file : {"gauges.csv", "probes.csv", "series.csv"})
    EXPECT_EQ(testing::bytes_of(whole() / file), testing::bytes_of(branch / file)) << file;
  const auto m = manifest_of(branch);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["steps"], manifest_of(whole())["steps"]);
  EXPECT_EQ(m["restarts"], 2);
  EXPECT_EQ(m["branched_from"]["folder"], std::filesystem::absolute(parent).string());
  EXPECT_NEAR(m["branched_from"]["time_s"].get<double>(), 0.53, 0.01);
  EXPECT_EQ(testing::snapshot_count(whole() / "snapshots.h5"), 7u);
  EXPECT_EQ(testing::snapshot_count(branch / "snapshots.h5"), 4u);
  EXPECT_EQ(manifest_of(parent)["status"], "running");
  EXPECT_EQ(testing::bytes_of(parent / "gauges.csv.part"), parent_gauges);
}

// tests/scenes/valid_minimal.toml's box, held in the branch's scene only.
TEST(SphBranch, TakesTheHoldOfItsOwnScene) {
  Scene plain = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/scenes/valid_minimal.toml");
  plain.time.end = 0.2;
  Scene holding = plain;
  holding.sph.wall_suction = {"box"};
  const auto parent = scratch("hold_parent");
  ASSERT_EQ(run_sph(plain, parent, 1, pause_at(0.1)), 0);
  const sph::SphSimulation fresh(holding, make_moving_paddle_law(holding));
  sph::SphSimulation branched(holding, make_moving_paddle_law(holding));
  branched.branch_from(RestartReader(parent / "restart.h5"));
  EXPECT_GT(holding_walls(fresh), 0u);
  EXPECT_EQ(holding_walls(branched), holding_walls(fresh));
  sph::SphSimulation resumed(plain, make_moving_paddle_law(plain));
  resumed.restore(RestartReader(parent / "restart.h5"));
  EXPECT_EQ(holding_walls(resumed), 0u);
}

TEST(SphBranch, OfAnotherSpacingIsRefused) {
  const auto parent = scratch("branch_dx_parent"), branch = scratch("branch_dx");
  ASSERT_EQ(run(parent, pause_at(0.3)), 0);
  Scene other = paddle_scene();
  other.dx = 0.05;
  testing::expect_resume_refused(parent, [&] { run_sph(other, branch, 1, branch_plan(parent)); },
                                 {"restart.h5", "dx", "branch"});
  EXPECT_FALSE(std::filesystem::exists(branch));
}

TEST(SphBranch, CannotTurnShiftingOn) {
  const auto parent = scratch("branch_shift_parent"), branch = scratch("branch_shift");
  Scene plain = paddle_scene();
  plain.sph.shifting = SphShifting::none;
  ASSERT_EQ(run_sph(plain, parent, 1, pause_at(0.3)), 0);
  testing::expect_resume_refused(parent, [&] { run_sph(paddle_scene(), branch, 1, branch_plan(parent)); },
                                 {"restart.h5", "particle shifting"});
  EXPECT_FALSE(std::filesystem::exists(branch));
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
