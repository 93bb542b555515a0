#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "../reference/temp_dir.hpp"
#include "core/reference/reference_data.hpp"
#include "core/scene/scene_loader.hpp"
#include "run_folder_fixture.hpp"
#include "runner/metrics_files.hpp"

namespace tf {
namespace {

using testing::TempDir;
namespace bp = nthmp_bp05;

const std::filesystem::path kBenchmarks = std::filesystem::path(TWINFLUME_SOURCE_DIR) / "benchmarks";

// metrics.csv as rows of named cells.
std::vector<std::map<std::string, std::string>> read_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream cells(line + ",");
    std::string cell;
    for (const auto& name : names) {
      std::getline(cells, cell, ',');
      row[name] = cell;
    }
    rows.push_back(row);
  }
  return rows;
}

double number(const std::string& cell) { return cell.empty() ? std::nan("") : std::stod(cell); }

// A sweep of one scene of its benchmark, with the scene's transient reference, writing to out.
SweepResults one_scene_sweep(const Scene& scene, const std::string& name, const std::filesystem::path& out) {
  SweepResults results;
  results.benchmark = scene.benchmark;
  results.out_dir = out;
  SceneSummary summary{scene, std::nullopt, ""};
  summary.transient = transient_reference(scene, scene.output.gauge_hz);
  results.scenes[name] = summary;
  return results;
}

// Composite beach case A "run" by the lab itself, scaled by 1.05 at every gauge, with the wall
// gauge peaking at the measured run-up times 0.9.
TEST(TransientMetricsFiles, CompositeBeachRowsAndRunup) {
  if (!find_reference_file(bp::gauge_file(bp::Case::A))) GTEST_SKIP() << missing_reference_message(bp::gauge_file(bp::Case::A));
  TempDir tmp;
  const Scene scene = load_scene(kBenchmarks / "composite_beach/case_A.toml");
  SweepResults results = one_scene_sweep(scene, "case_A", tmp.path());
  const auto& lab = std::get<Nthmp5Reference>(*results.scenes.at("case_A").transient);
  for (const char* solver : {"sph", "pfem"}) {
    const PlannedRun r{scene.file, "case_A", solver, 0.05, tmp.path() / "runs" / solver};
    testing::write_run(r.run_dir, scene, solver, solver == std::string("sph") ? RunStatus::completed : RunStatus::unstable,
                       [&](std::size_t g, double t) {
                         if (g == *lab.wall_gauge) {
                           const double s = 1.0 / std::cosh((t - 280.0) / 0.4);
                           return 0.9 * lab.runup_m * s * s;
                         }
                         const auto v = resample_linear({lab.record.time, lab.record.elevation[*lab.measured[g]]},
                                                        std::vector<double>{t})[0];
                         return std::isfinite(v) ? 1.05 * v : 0.0;
                       });
    results.runs.push_back(evaluate_run(r, scene, nullptr, &*results.scenes.at("case_A").transient, false));
  }
  const RunEvaluation& sph = results.runs[0];
  EXPECT_EQ(sph.reference_kind, "nthmp_bp05_measured");
  ASSERT_TRUE(sph.transient);
  for (std::size_t g = 0; g < bp::gauge_count; ++g)
    EXPECT_NEAR(sph.transient->gauges[g].max_error, 0.05, 1e-3) << scene.gauges[g].name;
  ASSERT_TRUE(sph.transient->runup);
  EXPECT_NEAR(sph.transient->runup->runup_error, -0.1, 1e-3);
  EXPECT_FALSE(results.runs[1].transient);  // unstable: no numbers

  write_metrics_files(results);
  const auto rows = read_rows(tmp.path() / "metrics.csv");
  ASSERT_EQ(rows.size(), 2 * scene.gauges.size());  // one per run and gauge, no probe rows
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("reference_kind"), "nthmp_bp05_measured");
    EXPECT_EQ(row.at("row_type"), "gauge");
    if (row.at("solver") == "pfem") {
      EXPECT_EQ(row.at("status"), "unstable");
      EXPECT_EQ(row.at("max_error"), "");
      EXPECT_EQ(row.at("runup_m"), "");
      continue;
    }
    EXPECT_NEAR(number(row.at("runup_error")), -0.1, 1e-3);  // run-level, on every row
    if (row.at("gauge") == "wall") {
      EXPECT_EQ(row.at("role"), "wall");
      EXPECT_NEAR(number(row.at("max_m")), 0.9 * 0.0274, 1e-5);
    } else {
      EXPECT_EQ(row.at("role"), "measured");
      EXPECT_NEAR(number(row.at("max_error")), 0.05, 1e-3);
      EXPECT_NEAR(number(row.at("arrival_error_s")), 0.0, 1e-6);
      EXPECT_NEAR(number(row.at("crest_error")), 0.05, 1e-3);  // the same first crest, 1.05 times
      EXPECT_FALSE(row.at("nrmse").empty());
    }
  }
  std::ifstream jin(tmp.path() / "metrics.json");
  const auto j = nlohmann::json::parse(jin);
  EXPECT_EQ(j["scenes"]["case_A"]["reference_kind"], "nthmp_bp05_measured");
  EXPECT_EQ(j["scenes"]["case_A"]["transient_reference"]["case"], "A");
  EXPECT_NEAR(j["runs"][0]["runup"]["runup_ref_m"].get<double>(), 0.0274, 1e-12);
  EXPECT_EQ(j["runs"][0]["gauges"].size(), scene.gauges.size());
  EXPECT_EQ(j["runs"][0]["gauges"][1]["role"], "measured");
  EXPECT_NEAR(j["runs"][0]["gauges"][1]["crest_error"].get<double>(), 0.05, 1e-3);
  EXPECT_TRUE(j["runs"][1]["gauges"].empty());
  EXPECT_TRUE(j["runs"][1]["runup"].is_null());
  bool runup_measure = false;
  for (const auto& c : j["convergence"]) runup_measure = runup_measure || c["measure"] == "runup_error_abs";
  EXPECT_TRUE(runup_measure);
}

// A focused run whose FP1 sees a 40 ms triangle of 2 kPa at 18.74 s and BP1 a suction dip: one
// probe row per probe with the peak, the suction and the impulse.
TEST(TransientMetricsFiles, FocusedProbeRows) {
  TempDir tmp;
  const Scene scene = load_scene(kBenchmarks / "focused_impact/focused_impact.toml");
  SweepResults results = one_scene_sweep(scene, "focused_impact", tmp.path());
  const auto& lin = std::get<FocusedReference>(*results.scenes.at("focused_impact").transient).linear;

  const PlannedRun r{scene.file, "focused_impact", "pfem", 0.014, tmp.path() / "run"};
  {
    RunFolder f(r.run_dir, scene, "pfem", to_json(scene.pfem), 1);
    testing::write_rows(f, scene,
                        [&](std::size_t g, double t) {
                          return resample_linear({lin.time, lin.eta[g]}, std::vector<double>{t})[0];
                        },
                        0.0);
    const auto n = static_cast<long>((scene.time.end - scene.time.start) * scene.output.probe_hz + 1e-9);
    for (long i = 0; i <= n; ++i) {
      const double t = scene.time.start + static_cast<double>(i) / scene.output.probe_hz;
      const double fp1 = std::abs(t - 18.74) < 0.02 ? 2000.0 * (1 - std::abs(t - 18.74) / 0.02) : 0.0;
      const double bp1 = t > 18.7 && t < 18.8 ? 500.0 : (t > 18.9 && t < 19.0 ? -300.0 : 0.0);
      f.probes().write_row(std::vector<double>{t, fp1, 0.5 * fp1, bp1, 0.0});
    }
    f.finish(RunStatus::completed, "", scene.time.end, testing::counters_of(scene));
  }
  results.runs.push_back(evaluate_run(r, scene, nullptr, &*results.scenes.at("focused_impact").transient, false));
  const RunEvaluation& e = results.runs[0];
  EXPECT_EQ(e.reference_kind, "focused_linear");
  ASSERT_TRUE(e.transient);
  for (const auto& g : e.transient->gauges) EXPECT_NEAR(g.max_error, 0.0, 1e-3) << g.gauge;

  write_metrics_files(results);
  const auto rows = read_rows(tmp.path() / "metrics.csv");
  ASSERT_EQ(rows.size(), scene.gauges.size() + scene.probes.size());
  std::map<std::string, std::map<std::string, std::string>> probe;
  for (const auto& row : rows)
    if (row.at("row_type") == "probe") probe[row.at("gauge")] = row;
  ASSERT_EQ(probe.size(), 4u);
  EXPECT_NEAR(number(probe["FP1"].at("p_max_pa")), 2000.0, 1e-6);
  EXPECT_NEAR(number(probe["FP1"].at("t_p_max_s")), 18.74, 1e-6);
  EXPECT_NEAR(number(probe["FP1"].at("impulse_pa_s")), 2000.0 * 0.02, 1e-3);
  EXPECT_NEAR(number(probe["FP2"].at("impulse_pa_s")), 1000.0 * 0.02, 1e-3);
  EXPECT_NEAR(number(probe["BP1"].at("p_min_pa")), -300.0, 1e-6);
  EXPECT_EQ(probe["BP2"].at("p_max_pa"), "");  // dry
  std::ifstream jin(tmp.path() / "metrics.json");
  const auto j = nlohmann::json::parse(jin);
  ASSERT_EQ(j["runs"][0]["probes"].size(), 4u);
  EXPECT_FALSE(j["runs"][0]["probes"][3]["reached"].get<bool>());
  EXPECT_TRUE(j["scenes"]["focused_impact"]["transient_reference"]["t_impact_s"].is_number());
}

// The scene record of solitary_A names the Grilli et al. (1997) class of each rising slope:
// the upper 1:10 beach, toe depth 3 m, H = 1 m: S0 = 1.521 x 0.1 / sqrt(1/3) = 0.263, plunging.
TEST(TransientMetricsFiles, SolitarySlopesCarryTheGrilliClass) {
  TempDir tmp;
  const Scene scene = load_scene(kBenchmarks / "solitary_A/solitary_A.toml");
  SweepResults results = one_scene_sweep(scene, "solitary_A", tmp.path());
  write_metrics_files(results);
  std::ifstream jin(tmp.path() / "metrics.json");
  const auto slopes = nlohmann::json::parse(jin)["scenes"]["solitary_A"]["transient_reference"]["slopes"];
  ASSERT_TRUE(slopes.contains("x 90-130 m")) << slopes.dump();
  const auto& upper = slopes["x 90-130 m"];
  EXPECT_NEAR(upper["slope"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(upper["grilli_S0"].get<double>(), 1.521 * 0.1 / std::sqrt(1.0 / 3.0), 1e-9);
  EXPECT_EQ(upper["breaking_class"], "plunging");
}

}  // namespace
}  // namespace tf
