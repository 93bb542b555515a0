// A paused SPH run resumed from its restart file gives the outputs of the run in one go, to the
// byte; a run killed after its restart goes on from the restart, its later rows and snapshots
// cut away; a restart of another run is refused and the folder left as it was.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <hdf5.h>
#include <nlohmann/json.hpp>

#include "core/scene/scene_loader.hpp"
#include "sph/sph_run.hpp"

namespace tf {
namespace {

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json manifest(const std::filesystem::path& dir) {
  std::ifstream in(dir / "manifest.json");
  return nlohmann::json::parse(in);
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("tf_sph_restart_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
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

RestartPlan pause_at(double t) {
  RestartPlan plan;
  plan.stop_at = t;
  return plan;
}

RestartPlan resume(double stop_at = std::numeric_limits<double>::infinity()) {
  RestartPlan plan = pause_at(stop_at);
  plan.resumed = true;
  return plan;
}

// The snapshot file's datasets, group by group, as one text to compare.
std::string snapshot_contents(const std::filesystem::path& file) {
  std::ostringstream out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  for (int k = 0;; ++k) {
    char group[32];
    std::snprintf(group, sizeof group, "snapshot_%06d", k);
    if (H5Lexists(f, group, H5P_DEFAULT) <= 0) break;
    for (const char* name : {"x", "y", "velocity", "pressure", "density"}) {
      const hid_t d = H5Dopen2(f, (std::string(group) + "/" + name).c_str(), H5P_DEFAULT);
      const hid_t space = H5Dget_space(d);
      std::string data(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)) * sizeof(double), '\0');
      H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
      out << group << "/" << name << ":" << data;
      H5Sclose(space);
      H5Dclose(d);
    }
  }
  H5Fclose(f);
  return out.str();
}

void expect_same_outputs(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* file : {"gauges.csv", "probes.csv", "series.csv", "snapshots.xdmf"})
    EXPECT_EQ(bytes_of(a / file), bytes_of(b / file)) << file;
  EXPECT_EQ(snapshot_contents(a / "snapshots.h5"), snapshot_contents(b / "snapshots.h5"));
  EXPECT_EQ(manifest(a)["steps"], manifest(b)["steps"]);
}

class SphRestart : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    whole_ = new std::filesystem::path(scratch("whole"));
    ASSERT_EQ(run_sph(paddle_scene(), *whole_, 1), 0);
  }
  static void TearDownTestSuite() { delete whole_; }
  static std::filesystem::path* whole_;
};
std::filesystem::path* SphRestart::whole_ = nullptr;

TEST_F(SphRestart, APausedRunResumedGivesTheRunInOneGo) {
  const auto dir = scratch("paused");
  ASSERT_EQ(run_sph(paddle_scene(), dir, 1, pause_at(0.53)), 0);
  const auto paused = manifest(dir);
  EXPECT_EQ(paused["status"], "running");
  EXPECT_NE(paused["reason"].get<std::string>().find("paused at t = 0.53"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "restart.h5"));
  EXPECT_TRUE(std::filesystem::exists(dir / "gauges.csv.part"));
  EXPECT_FALSE(std::filesystem::exists(dir / "gauges.csv"));

  ASSERT_EQ(run_sph(paddle_scene(), dir, 1, resume()), 0);
  const auto m = manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["restarts"], 1);
  EXPECT_EQ(m["started_utc"], paused["started_utc"]);
  EXPECT_FALSE(std::filesystem::exists(dir / "restart.h5"));  // a finished run has none
  expect_same_outputs(*whole_, dir);
}

TEST_F(SphRestart, AKilledRunGoesOnFromItsLastRestart) {
  const auto dir = scratch("killed");
  ASSERT_EQ(run_sph(paddle_scene(), dir, 1, pause_at(0.37)), 0);
  const auto restart = dir.parent_path() / "tf_sph_restart_test_killed.h5";
  std::filesystem::copy_file(dir / "restart.h5", restart, std::filesystem::copy_options::overwrite_existing);
  // On past the restart (rows and two snapshots more), then "killed": the restart file is the
  // one of 0.37 s again, as after a kill before the next restart.
  ASSERT_EQ(run_sph(paddle_scene(), dir, 1, resume(0.81)), 0);
  std::filesystem::copy_file(restart, dir / "restart.h5", std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(restart);

  ASSERT_EQ(run_sph(paddle_scene(), dir, 1, resume()), 0);
  EXPECT_EQ(manifest(dir)["status"], "completed");
  EXPECT_EQ(manifest(dir)["restarts"], 1);
  expect_same_outputs(*whole_, dir);
}

TEST_F(SphRestart, ARestartOfAnotherRunIsRefused) {
  const auto dir = scratch("other");
  ASSERT_EQ(run_sph(paddle_scene(), dir, 1, pause_at(0.3)), 0);
  const std::string gauges = bytes_of(dir / "gauges.csv.part");
  Scene other = paddle_scene();
  other.dx = 0.05;
  try {
    run_sph(other, dir, 1, resume());
    FAIL() << "resumed another run";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("restart.h5"), std::string::npos) << what;
    EXPECT_NE(what.find("dx"), std::string::npos) << what;
  }
  EXPECT_EQ(bytes_of(dir / "gauges.csv.part"), gauges);
  EXPECT_EQ(manifest(dir)["status"], "running");
}

TEST(SphRestartMissing, ResumingWithoutARestartFileSaysSo) {
  const auto dir = scratch("missing");
  std::filesystem::create_directories(dir);
  try {
    run_sph(paddle_scene(), dir, 1, resume());
    FAIL() << "resumed without a restart file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no restart file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tf
