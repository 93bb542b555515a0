// The PFEM driver writes a complete run folder, and a stability guard ends a run as unstable
// with its reason, readable outputs and exit code 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scene/scene_loader.hpp"
#include "pfem/pfem_run.hpp"

namespace tf {
namespace {

nlohmann::json manifest(const std::filesystem::path& dir) {
  std::ifstream in(dir / "manifest.json");
  return nlohmann::json::parse(in);
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("tf_pfem_run_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(PfemRun, WritesACompletedRunFolder) {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/validation/pfem/hydrostatic_tank.toml");
  s.time.end = 0.05;
  s.output.snapshot_interval_s = 0.05;
  const auto dir = scratch("completed");
  EXPECT_EQ(run_pfem(s, dir, 1), 0);
  const auto m = manifest(dir);
  EXPECT_EQ(m["status"], "completed");
  EXPECT_EQ(m["solver"], "pfem");
  EXPECT_GT(m["node_steps_per_s"].get<double>(), 0.0);
  EXPECT_GE(m["mean_iterations_per_step"].get<double>(), 2.0);
  for (const char* key : {"remesh_s", "assembly_s", "solve_s"}) EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_EQ(m["numerics"]["linear_solver"], "cholmod");
  for (const char* f : {"gauges.csv", "probes.csv", "series.csv", "remesh.csv", "snapshots.h5", "snapshots.xdmf"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::filesystem::remove_all(dir);
}

// remesh.csv rows as numbers, the header skipped.
std::vector<std::vector<double>> csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::vector<double> row;
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(PfemRun, RemeshAreaChangesAddUpToTheirTotal) {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/validation/pfem/dam_break_martin_moyce.toml");
  s.time.end = 0.1;
  s.output.series_hz = 1e6;  // a row after every step, so every remesh is seen
  const auto dir = scratch("remesh_total");
  ASSERT_EQ(run_pfem(s, dir, 1), 0);
  const auto rows = csv_rows(dir / "remesh.csv");
  ASSERT_GT(rows.size(), 10u);
  double sum = 0, largest = 0;
  for (const auto& r : rows) {
    sum += r[2];  // remesh_area_change_m2
    largest = std::max(largest, std::abs(r[2]));
  }
  EXPECT_GT(largest, 0.0);  // the collapsing column does change its mesh
  EXPECT_NEAR(rows.back()[3], sum, 1e-12 + 1e-9 * largest * static_cast<double>(rows.size()));
  EXPECT_NEAR(manifest(dir)["remesh_area_change_fraction"].get<double>() * (rows.front()[1] - rows.front()[2]),
              rows.back()[3], 1e-9);
  std::filesystem::remove_all(dir);
}

// remesh = "on_quality": water at rest keeps its first mesh; a collapsing column is remeshed.
TEST(PfemRun, OnQualityRemeshesOnlyWhenTheMeshNeedsIt) {
  Scene still = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/validation/pfem/hydrostatic_tank.toml");
  still.time.end = 0.2;
  still.pfem.remesh = RemeshPolicy::on_quality;
  const auto dir = scratch("on_quality_still");
  ASSERT_EQ(run_pfem(still, dir, 1), 0);
  auto m = manifest(dir);
  EXPECT_GT(m["steps"].get<long>(), 10);
  EXPECT_EQ(m["remeshes"].get<long>(), 1);  // the initial mesh only
  Scene column = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/validation/pfem/dam_break_martin_moyce.toml");
  column.time.end = 0.1;
  column.pfem.remesh = RemeshPolicy::on_quality;
  const auto moving = scratch("on_quality_column");
  ASSERT_EQ(run_pfem(column, moving, 1), 0);
  m = manifest(moving);
  EXPECT_GT(m["remeshes"].get<long>(), 2);
  EXPECT_LE(m["remeshes"].get<long>(), m["steps"].get<long>() + 1);
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(moving);
}

TEST(PfemRun, AreaDriftGuardEndsTheRunAsUnstable) {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/validation/pfem/dam_break_martin_moyce.toml");
  s.time.end = 0.2;
  s.pfem.max_area_drift = 1e-9;  // the collapsing column changes its area by more than this
  const auto dir = scratch("unstable");
  EXPECT_EQ(run_pfem(s, dir, 1), 1);
  const auto m = manifest(dir);
  EXPECT_EQ(m["status"], "unstable");
  EXPECT_NE(m["reason"].get<std::string>().find("fluid area drifted"), std::string::npos) << m["reason"];
  EXPECT_TRUE(std::filesystem::exists(dir / "series.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace tf
