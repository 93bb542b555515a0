#pragma once
// What a run folder holds, read back for comparing two runs: a file's bytes, the manifest, and
// the snapshot file's datasets group by group (and its count of groups); and the restart plans
// of a pause and a resume. For the restart tests of both solvers.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>

#include <hdf5.h>
#include <nlohmann/json.hpp>

#include "core/output/step_loop.hpp"

namespace tf::testing {

// A fresh folder (removed first) under the system temp directory.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

inline RestartPlan pause_at(double t) {
  RestartPlan plan;
  plan.stop_at = t;
  return plan;
}

inline RestartPlan resume_plan(double stop_at = std::numeric_limits<double>::infinity()) {
  RestartPlan plan = pause_at(stop_at);
  plan.resumed = true;
  return plan;
}

inline std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline nlohmann::json manifest_of(const std::filesystem::path& dir) {
  std::ifstream in(dir / "manifest.json");
  return nlohmann::json::parse(in);
}

// The named float64 datasets of every snapshot group, in order, as one text.
inline std::string snapshot_contents(const std::filesystem::path& file, std::initializer_list<const char*> fields) {
  std::ostringstream out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  for (int k = 0;; ++k) {
    char group[32];
    std::snprintf(group, sizeof group, "snapshot_%06d", k);
    if (H5Lexists(f, group, H5P_DEFAULT) <= 0) break;
    for (const char* name : fields) {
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

// How many snapshot groups the file holds.
inline hsize_t snapshot_count(const std::filesystem::path& file) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5G_info_t info{};
  H5Gget_info(f, &info);
  H5Fclose(f);
  return info.nlinks;
}

// A run made in parts: run(plan) runs the solver into `dir` with a restart plan. paused:
// paused at t_pause, then resumed to the end.
template <class Run>
void run_paused_and_resumed(const std::filesystem::path& dir, Run&& run, double t_pause) {
  ASSERT_EQ(run(dir, pause_at(t_pause)), 0);
  EXPECT_EQ(manifest_of(dir)["status"], "running");
  EXPECT_TRUE(std::filesystem::exists(dir / "restart.h5"));
  EXPECT_TRUE(std::filesystem::exists(dir / "gauges.csv.part"));
  EXPECT_FALSE(std::filesystem::exists(dir / "gauges.csv"));
  ASSERT_EQ(run(dir, resume_plan()), 0);
}

// Killed after a restart: paused at t_restart, resumed on to t_later (rows and snapshots past
// the restart), then the restart file of t_restart put back, as after a kill before the next
// restart, and resumed to the end.
template <class Run>
void run_killed_after_restart(const std::filesystem::path& dir, Run&& run, double t_restart, double t_later) {
  ASSERT_EQ(run(dir, pause_at(t_restart)), 0);
  auto kept = dir;
  kept += ".restart.h5";
  std::filesystem::copy_file(dir / "restart.h5", kept, std::filesystem::copy_options::overwrite_existing);
  ASSERT_EQ(run(dir, resume_plan(t_later)), 0);
  std::filesystem::copy_file(kept, dir / "restart.h5", std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(kept);
  ASSERT_EQ(run(dir, resume_plan()), 0);
}

// A paused run's folder whose resume (resume()) must be refused: it throws std::runtime_error
// with every one of `words` in its message, and leaves the folder as it was.
template <class Resume>
void expect_resume_refused(const std::filesystem::path& dir, Resume&& resume, std::initializer_list<const char*> words) {
  const std::string gauges = bytes_of(dir / "gauges.csv.part");
  try {
    resume();
    ADD_FAILURE() << "resumed where it should have been refused";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    for (const char* w : words) EXPECT_NE(what.find(w), std::string::npos) << what;
  }
  EXPECT_EQ(bytes_of(dir / "gauges.csv.part"), gauges);
  EXPECT_EQ(manifest_of(dir)["status"], "running");
}

// The two folders hold the same run: every series and snapshot to the byte, the same steps.
inline void expect_same_outputs(const std::filesystem::path& a, const std::filesystem::path& b,
                                std::initializer_list<const char*> files,
                                std::initializer_list<const char*> snapshot_fields) {
  for (const char* file : files) EXPECT_EQ(bytes_of(a / file), bytes_of(b / file)) << file;
  EXPECT_EQ(snapshot_contents(a / "snapshots.h5", snapshot_fields),
            snapshot_contents(b / "snapshots.h5", snapshot_fields));
  EXPECT_EQ(manifest_of(a)["steps"], manifest_of(b)["steps"]);
}

}  // namespace tf::testing
