#include "runner/resume_rule.hpp"

#include <gtest/gtest.h>

#include <optional>

#include <sys/wait.h>
#include <unistd.h>

#include "../reference/temp_dir.hpp"
#include "core/output/provenance.hpp"
#include "core/output/restart_file.hpp"
#include "run_folder_fixture.hpp"

namespace tf {
namespace {

using testing::TempDir;

class ResumeRule : public ::testing::Test {
protected:
  ResumeRule() {
    scene_.file = tmp_.write("scene.toml", "[scene]\nname = \"s\"\n");
    scene_.name = "s";
    scene_.benchmark = "unit";
    scene_.dx = 0.05;
    scene_.time = {0.0, 2.0};
    scene_.output.gauge_hz = 10;
    scene_.gauges = {{"G1", 1.0}};
    expected_ = {sha256_of_file(scene_.file), "sph", to_json(scene_.sph), 0.05,
                 build_commit()};
  }
  std::filesystem::path run(const std::string& name, RunStatus status) {
    const auto dir = tmp_.path() / name;
    testing::write_run(dir, scene_, "sph", status, [](std::size_t, double) { return 0.0; });
    return dir;
  }

  TempDir tmp_;
  Scene scene_;
  RunInputs expected_;
};

TEST_F(ResumeRule, FinishedRunWithSameInputsIsKept) {
  EXPECT_EQ(inspect_run(run("done", RunStatus::completed), expected_).verdict, RunVerdict::keep);
  EXPECT_EQ(inspect_run(run("unstable", RunStatus::unstable), expected_).verdict, RunVerdict::keep);
}

TEST_F(ResumeRule, FailedOrMissingRunIsRun) {
  EXPECT_EQ(inspect_run(run("failed", RunStatus::failed), expected_).verdict, RunVerdict::run);
  EXPECT_EQ(inspect_run(tmp_.path() / "never", expected_).verdict, RunVerdict::run);
}

// A child process writes part of a run and dies without finishing: no destructor runs, as when
// a sweep is killed. The folder holds .part files and a manifest saying running; with
// restart_at, also a restart file of that scene clock.
std::filesystem::path killed_run(const std::filesystem::path& dir, const Scene& scene,
                                 std::optional<double> restart_at) {
  const pid_t pid = fork();
  if (pid == 0) {
    RunFolder f(dir, scene, "sph", to_json(scene.sph), 1);
    testing::write_rows(f, scene, [](std::size_t, double) { return 0.0; }, 0.0);
    f.checkpoint(testing::counters_of(scene));
    if (restart_at) {
      RestartWriter out(f.restart_path());
      out.commit({{"time_s", *restart_at}});
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return dir;
}

TEST_F(ResumeRule, KilledRunIsRunAgain) {
  const auto dir = killed_run(tmp_.path() / "killed", scene_, std::nullopt);
  ASSERT_TRUE(std::filesystem::exists(dir / "gauges.csv.part"));
  ASSERT_FALSE(std::filesystem::exists(dir / "gauges.csv"));
  const RunInspection i = inspect_run(dir, expected_);
  EXPECT_EQ(i.verdict, RunVerdict::run);
  EXPECT_NE(i.why.find("running"), std::string::npos) << i.why;
}

TEST_F(ResumeRule, KilledRunWithARestartFileIsResumed) {
  const auto dir = killed_run(tmp_.path() / "killed", scene_, 1.25);
  const RunInspection i = inspect_run(dir, expected_);
  EXPECT_EQ(i.verdict, RunVerdict::resume);
  EXPECT_NE(i.why.find("t = 1.25 s"), std::string::npos) << i.why;
  RunInputs e = expected_;
  e.dx = 0.025;
  EXPECT_EQ(inspect_run(dir, e).verdict, RunVerdict::run);  // another run: made from scratch
}

TEST_F(ResumeRule, ToMeasureAPausedRunSaysWhoMadeItNotThatItsInputsAreUnchanged) {
  const auto dir = killed_run(tmp_.path() / "killed", scene_, 1.25);
  RunInputs e = expected_;
  e.commit = "0123456789abcdef";
  const RunInspection i = inspect_run(dir, e, CodeRule::any);
  EXPECT_EQ(i.verdict, RunVerdict::resume);
  EXPECT_NE(i.why.find("t = 1.25 s, made by commit " + build_commit()), std::string::npos) << i.why;
  EXPECT_EQ(i.why.find("inputs unchanged"), std::string::npos) << i.why;
}

TEST_F(ResumeRule, AnUnreadableRestartFileIsRunAgain) {
  const auto dir = killed_run(tmp_.path() / "killed", scene_, std::nullopt);
  tmp_.write("killed/restart.h5", "not HDF5");
  EXPECT_EQ(inspect_run(dir, expected_).verdict, RunVerdict::run);
}

TEST_F(ResumeRule, CompletedManifestWithPartFileIsRunAgain) {
  const auto dir = run("half", RunStatus::completed);
  std::filesystem::rename(dir / "series.csv", dir / "series.csv.part");
  EXPECT_EQ(inspect_run(dir, expected_).verdict, RunVerdict::run);
}

TEST_F(ResumeRule, ChangedInputsAreRunAgain) {
  const auto dir = run("done", RunStatus::completed);
  RunInputs e = expected_;
  e.scene_sha256 = sha256_hex("another scene");
  EXPECT_EQ(inspect_run(dir, e).verdict, RunVerdict::run);
  e = expected_;
  e.solver = "pfem";
  EXPECT_EQ(inspect_run(dir, e).verdict, RunVerdict::run);
  e = expected_;
  e.dx = 0.025;
  EXPECT_EQ(inspect_run(dir, e).verdict, RunVerdict::run);
  e = expected_;
  e.commit = "0123456789abcdef";
  EXPECT_EQ(inspect_run(dir, e).verdict, RunVerdict::run);
  e = expected_;
  e.numerics["alpha"] = 0.05;
  EXPECT_EQ(inspect_run(dir, e).verdict, RunVerdict::run);
}

TEST_F(ResumeRule, ToMeasureAnyCodeMayHaveMadeTheRunButTheSceneSolverAndDxMustMatch) {
  const auto dir = run("done", RunStatus::completed);
  RunInputs e = expected_;
  e.commit = "0123456789abcdef";
  e.numerics["alpha"] = 0.05;  // a default the other code did not have
  const RunInspection i = inspect_run(dir, e, CodeRule::any);
  EXPECT_EQ(i.verdict, RunVerdict::keep);
  EXPECT_NE(i.why.find("made by commit " + build_commit()), std::string::npos) << i.why;
  e.scene_sha256 = sha256_hex("another scene");
  EXPECT_EQ(inspect_run(dir, e, CodeRule::any).verdict, RunVerdict::run);
  e = expected_;
  e.solver = "pfem";
  EXPECT_EQ(inspect_run(dir, e, CodeRule::any).verdict, RunVerdict::run);
  e = expected_;
  e.dx = 0.025;
  EXPECT_EQ(inspect_run(dir, e, CodeRule::any).verdict, RunVerdict::run);
  EXPECT_EQ(inspect_run(run("failed", RunStatus::failed), expected_, CodeRule::any).verdict, RunVerdict::run);
}

TEST(NumericsMatch, NullIsDerivedAndExtraKeysAreIgnored) {
  const nlohmann::json expected = {{"alpha", 0.02}, {"c0", nullptr}, {"kernel", "wendland_c2"}};
  EXPECT_TRUE(numerics_match(expected, {{"alpha", 0.02}, {"c0", 31.3}, {"kernel", "wendland_c2"}, {"h", 0.07}}));
  EXPECT_FALSE(numerics_match(expected, {{"alpha", 0.02}, {"c0", 31.3}, {"kernel", "cubic_spline"}}));
  EXPECT_FALSE(numerics_match(expected, {{"alpha", 0.02}, {"c0", 31.3}}));
  EXPECT_TRUE(numerics_match({{"cfl", 1}}, {{"cfl", 1.0}}));
}

}  // namespace
}  // namespace tf
