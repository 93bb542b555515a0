// A paused PFEM run resumed from its restart file gives the outputs of the run in one go, to the
// byte (remesh.csv too), also when it paused with a pressure factorisation in reuse; a run
// killed after its restart goes on from it, its later rows and snapshots cut away. A pause takes
// the first step that reaches its time; with either pressure solver. A damaged factorisation in
// the file is refused, and so is a branch (--branch-from), which only SPH runs make.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../output/run_outputs.hpp"
#include "core/output/restart_file.hpp"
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
  const auto dir = scratch("paused");
  testing::run_paused_and_resumed(dir, run, 0.61);
  const auto m = manifest_of(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["restarts"], 1);
  EXPECT_EQ(m["retries"], manifest_of(whole())["retries"]);
  EXPECT_EQ(m["remeshes"], manifest_of(whole())["remeshes"]);
  EXPECT_EQ(m["factorisations"], manifest_of(whole())["factorisations"]);
  expect_same_outputs(whole(), dir);
}

// Paused at t_pause, where the next step may reuse the factorisation (made 1 to
// factorisation_reuse steps before), and resumed: the resumed run must factorise the kept matrix
// again, or it would factorise afresh where the run in one go (in `once`) did not, and its
// pressures differ.
void expect_resumed_mid_reuse(const Scene& scene, const std::filesystem::path& once, const std::string& name,
                              double t_pause) {
  ASSERT_LT(manifest_of(once)["factorisations"].get<long>(), manifest_of(once)["steps"].get<long>())
      << "the scene must reuse factorisations across steps";
  const auto dir = scratch(name);
  ASSERT_EQ(run_pfem(scene, dir, 1, pause_at(t_pause)), 0);
  const double paused_at = manifest_of(dir)["sim_time_s"].get<double>();
  EXPECT_GE(paused_at, t_pause - 1e-9);
  EXPECT_LE(paused_at, t_pause + 0.005 + 1e-9) << "a pause takes the first step that reaches its time (dt_max 5 ms)";
  {
    const RestartReader restart(dir / "restart.h5");
    std::vector<std::int32_t> age;
    restart.get("factor_age", age);
    ASSERT_EQ(age.size(), 1u);
    ASSERT_GE(age[0], 1) << "pick another pause time: no factorisation in reuse there";
    ASSERT_LE(age[0], scene.pfem.factorisation_reuse) << "pick another pause time";
    std::vector<double> values;
    restart.get("factor_matrix_values", values);
    EXPECT_FALSE(values.empty());
  }
  ASSERT_EQ(run_pfem(scene, dir, 1, testing::resume_plan()), 0);
  EXPECT_EQ(manifest_of(dir)["status"], "completed");
  EXPECT_EQ(manifest_of(dir)["factorisations"], manifest_of(once)["factorisations"]);
  expect_same_outputs(once, dir);
}

TEST(PfemRestart, APauseWithAFactorisationInReuseResumesTheSameRun) {
  expect_resumed_mid_reuse(paddle_scene(), whole(), "reuse", 0.83);
}

// The conjugate-gradient solver's incomplete-Cholesky preconditioner is what a resumed run makes
// again from the kept matrix.
TEST(PfemRestart, WithConjugateGradientsTooAPauseMidReuseResumesTheSameRun) {
  Scene scene = paddle_scene();
  scene.pfem.linear_solver = PfemLinearSolver::eigen_cg;
  const auto once = scratch("cg_whole");
  ASSERT_EQ(run_pfem(scene, once, 1), 0);
  expect_resumed_mid_reuse(scene, once, "cg_reuse", 0.83);
}

// A restart file whose kept factorisation names a row beyond the nodes (a damaged file) is
// refused, naming the file, before anything in the folder changes.
TEST(PfemRestart, ADamagedFactorisationIsRefused) {
  const auto dir = scratch("damaged");
  ASSERT_EQ(run(dir, pause_at(0.83)), 0);
  {
    const hid_t f = H5Fopen((dir / "restart.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t d = H5Dopen2(f, "factor_matrix_inner", H5P_DEFAULT);
    ASSERT_GE(d, 0);
    const hid_t space = H5Dget_space(d);
    std::vector<std::int32_t> inner(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Sclose(space);
    ASSERT_FALSE(inner.empty());
    H5Dread(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, inner.data());
    inner[inner.size() / 2] = 1 << 30;
    H5Dwrite(d, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, inner.data());
    H5Dclose(d);
    H5Fclose(f);
  }
  testing::expect_resume_refused(dir, [&] { run(dir, testing::resume_plan()); },
                                 {"restart.h5", "pressure factorisation names row 1073741824"});
}

TEST(PfemRestart, AKilledRunGoesOnFromItsLastRestart) {
  const auto dir = scratch("killed");
  testing::run_killed_after_restart(dir, run, 0.43, 1.02);
  EXPECT_EQ(manifest_of(dir)["status"], "completed");
  expect_same_outputs(whole(), dir);
}

TEST(PfemRestart, ABranchIsRefused) {
  const auto parent = scratch("branch_parent"), branch = scratch("branch");
  ASSERT_EQ(run(parent, pause_at(0.2)), 0);
  RestartPlan plan = testing::resume_plan();
  plan.branch_from = parent;
  testing::expect_resume_refused(parent, [&] { run(branch, plan); }, {"PFEM", "branch"});
  EXPECT_FALSE(std::filesystem::exists(branch));
}

}  // namespace
}  // namespace tf
