#include "runner/metrics_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../reference/temp_dir.hpp"
#include "core/metrics/sampled_signal.hpp"
#include "core/scene/scene_loader.hpp"
#include "run_folder_fixture.hpp"

namespace tf {
namespace {

using testing::TempDir;

// U15 runs written with RunFolder whose gauges hold the linear theory scaled by 1 + eps(dx):
// the metrics must give back eps as the height error and eps rms(theory)/H as the nrmse, and
// an order 2 for eps = 4 dx^2.
class MetricsFiles : public ::testing::Test {
protected:
  MetricsFiles() {
    scene_ = load_scene(std::string(TWINFLUME_SOURCE_DIR) + "/benchmarks/regular/U15.toml");
    reference_ = *regular_reference(scene_, scene_.output.gauge_hz);
    results_.benchmark = "regular";
    results_.out_dir = tmp_.path();
    results_.scenes["U15"] = {scene_, reference_, "theory/U15.csv"};
  }
  void add_run(const std::string& solver, double dx, RunStatus status, double eps) {
    PlannedRun r{scene_.file, "U15", solver, dx, tmp_.path() / "runs" / "U15" / solver / dx_label(dx)};
    const auto& ref = reference_;
    testing::write_run(
        r.run_dir, scene_, solver, status,
        [&](std::size_t g, double t) {
          const auto v = resample_linear({ref.linear.time, ref.linear.eta[g]}, std::vector<double>{t});
          return (1 + eps) * v[0];
        },
        0.002);
    results_.runs.push_back(evaluate_run(r, scene_, &reference_, false));
  }

  TempDir tmp_;
  Scene scene_;
  RegularReference reference_;
  SweepResults results_;
};

TEST_F(MetricsFiles, RunMeasuresAreTheKnownDistortion) {
  add_run("sph", 0.1, RunStatus::completed, 0.04);
  const RunEvaluation& e = results_.runs[0];
  EXPECT_EQ(e.status, "completed");
  EXPECT_NEAR(e.fluid_amount_drift, 0.002, 1e-6);
  ASSERT_EQ(e.gauges.size(), 6u);
  for (const auto& g : e.gauges) {
    EXPECT_NEAR(g.height_error, 0.04, 3e-3) << g.gauge;
    EXPECT_NEAR(g.phase_error_T, 0.0, 1e-4) << g.gauge;
  }
  ASSERT_TRUE(e.decay);
  EXPECT_NEAR(e.decay->decay, 0.0, 2e-3);  // theory does not decay
}

TEST_F(MetricsFiles, UnstableRunHasStatusButNoResults) {
  add_run("pfem", 0.1, RunStatus::unstable, 0.0);
  EXPECT_EQ(results_.runs[0].status, "unstable");
  EXPECT_TRUE(results_.runs[0].gauges.empty());
  write_metrics_files(results_);
  std::ifstream in(tmp_.path() / "metrics.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_NE(row.find(",unstable,,"), std::string::npos) << row;  // status, then no height
  // metrics.json says how far it got against the scene's span (the report's stability map)
  std::ifstream jin(tmp_.path() / "metrics.json");
  const auto run = nlohmann::json::parse(jin)["runs"][0];
  EXPECT_EQ(run["failure_time_s"], scene_.time.end);
  EXPECT_EQ(run["time_start_s"], scene_.time.start);
  EXPECT_EQ(run["time_end_s"], scene_.time.end);
  EXPECT_EQ(run["reason"], "test status");
}

TEST_F(MetricsFiles, RunWithoutManifestOrStillRunningIsFailed) {
  const PlannedRun none{scene_.file, "U15", "sph", 0.1, tmp_.path() / "never"};
  const RunEvaluation e = evaluate_run(none, scene_, &reference_, false);
  EXPECT_EQ(e.status, "failed");
  EXPECT_TRUE(e.gauges.empty());
  const auto dir = tmp_.path() / "killed";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "manifest.json") << R"({"status": "running", "reason": ""})";
  const RunEvaluation k = evaluate_run({scene_.file, "U15", "sph", 0.1, dir}, scene_, &reference_, false);
  EXPECT_EQ(k.status, "failed");
  EXPECT_NE(k.reason.find("running"), std::string::npos);
}

TEST_F(MetricsFiles, FilesHoldTheColumnsAndTheObservedOrder) {
  for (double dx : {0.1, 0.05, 0.025}) add_run("sph", dx, RunStatus::completed, 4 * dx * dx);
  write_metrics_files(results_);

  std::ifstream in(tmp_.path() / "metrics.csv");
  std::string header;
  std::getline(in, header);
  for (const char* column : {"scene", "solver", "dx", "gauge", "height_m", "height_ref_m", "height_error",
                             "phase_error_T", "nrmse", "status", "wall_s"})
    EXPECT_NE(("," + header + ",").find(std::string(",") + column + ","), std::string::npos) << column;
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 3 * 6);  // one per run and gauge

  std::ifstream jin(tmp_.path() / "metrics.json");
  const auto j = nlohmann::json::parse(jin);
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_EQ(j["runs"][0]["status"], "completed");
  EXPECT_EQ(j["runs"][0]["n_fluid"], 1000);
  EXPECT_TRUE(j["runs"][0]["provenance"].contains("commit"));
  EXPECT_EQ(j["scenes"]["U15"]["assumed"].size(), scene_.assumed.size());
  bool found = false;
  for (const auto& c : j["convergence"])
    if (c["measure"] == "nrmse_mean" && c["solver"] == "sph") {
      found = true;
      EXPECT_NEAR(c["order_least_squares"].get<double>(), 2.0, 1e-6);  // nrmse is exactly eps rms / H
      ASSERT_EQ(c["pairwise"].size(), 2u);
    }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace tf
