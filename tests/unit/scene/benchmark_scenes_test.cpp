// The benchmark scene files against the facts they encode (cases.md, the paper's Table 1 and 2,
// and the NTHMP BP05 geometry of SOURCE.md).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/reference/nthmp_bp05.hpp"
#include "core/scene/initial_water.hpp"
#include "core/scene/scene_loader.hpp"

namespace tf {
namespace {

const std::filesystem::path kBenchmarks = std::filesystem::path(TWINFLUME_SOURCE_DIR) / "benchmarks";

TEST(BenchmarkScenes, RegularWavesHaveThePapersDepthPeriodAndStroke) {
  const Scene u15 = load_scene(kBenchmarks / "regular/U15.toml");
  const Scene u24 = load_scene(kBenchmarks / "regular/U24.toml");
  EXPECT_DOUBLE_EQ(u15.flume.paddle_depth(), 1.0);
  const auto& p15 = std::get<RegularPaddle>(u15.paddle);
  const auto& p24 = std::get<RegularPaddle>(u24.paddle);
  EXPECT_DOUBLE_EQ(p15.period, 3.01);
  EXPECT_DOUBLE_EQ(p15.stroke, 0.12);
  EXPECT_DOUBLE_EQ(p24.period, 2.15);
  EXPECT_DOUBLE_EQ(p24.stroke, 0.22);
  EXPECT_DOUBLE_EQ(u15.time.end, 51.0);
  EXPECT_DOUBLE_EQ(u24.time.end, 56.0);
  EXPECT_DOUBLE_EQ(u15.dx, 0.025);
  ASSERT_EQ(u15.gauges.size(), 6u);
  // 50 m flat bottom, then a 1:50 beach.
  EXPECT_DOUBLE_EQ(u15.flume.bed_y(50.0), 0.0);
  EXPECT_NEAR(u15.flume.bed_y(60.0), 10.0 / 50.0, 1e-12);
  EXPECT_TRUE(u15.assumed.count("gauge"));
}

TEST(BenchmarkScenes, SolitaryAMatchesTableOnesWaterArea) {
  const Scene s = load_scene(kBenchmarks / "solitary_A/solitary_A.toml");
  // Table 1: 164480 SPH particles at dx = 0.05 m, about 411 m2; the assumed geometry gives 415.
  EXPECT_NEAR(initial_water_area(s), 415.0, 1.0);
  EXPECT_NEAR(initial_water_area(s), 164480 * 0.05 * 0.05, 0.02 * 411.2);
  EXPECT_DOUBLE_EQ(std::get<SolitaryPaddle>(s.paddle).height, 1.0);
  EXPECT_DOUBLE_EQ(s.gauges.back().x, 90.0);  // WM, the paper's gauge at the upper beach toe
}

TEST(BenchmarkScenes, SolitaryBMatchesTableOnesWaterArea) {
  const Scene s = load_scene(kBenchmarks / "solitary_B/solitary_B.toml");
  // Table 1: 75510 SPH particles at dx = 0.1 m, about 755 m2.
  EXPECT_NEAR(initial_water_area(s), 75510 * 0.1 * 0.1, 0.01 * 755.1);
  EXPECT_NEAR(s.flume.depth(250.0), 0.3, 1e-9);
  EXPECT_NEAR((231.4 - 185.0) / (3.5 - 0.3), 14.5, 1e-9);
}

TEST(BenchmarkScenes, FocusedImpactBoxAndProbesSitWhereThePaperSays) {
  const Scene s = load_scene(kBenchmarks / "focused_impact/focused_impact.toml");
  const auto& p = std::get<FocusedPaddle>(s.paddle);
  EXPECT_EQ(p.components, 32);
  EXPECT_DOUBLE_EQ(p.x_focus, 11.104);
  const Obstacle* box = s.find_obstacle("box");
  ASSERT_NE(box, nullptr);
  EXPECT_DOUBLE_EQ(box->vertices[0].x(), 12.677);
  // The air gap under the box: 4.58 cm above still water (paper).
  EXPECT_NEAR(box->vertices[0].y() - s.flume.still_water_level, 0.0458, 1e-12);
  EXPECT_EQ(s.probes.size(), 4u);
  EXPECT_DOUBLE_EQ(s.flume.bed_y(23.0), 0.7);  // 1:10 beach from x = 16 m reaches still water
}

TEST(BenchmarkScenes, CompositeBeachFollowsTheNthmpGeometry) {
  namespace bp = nthmp_bp05;
  const char* names[] = {"case_A.toml", "case_B.toml", "case_C.toml"};
  for (int c = 0; c < 3; ++c) {
    const Scene s = load_scene(kBenchmarks / "composite_beach" / names[c]);
    EXPECT_DOUBLE_EQ(s.flume.paddle_depth(), bp::still_water_depth);
    EXPECT_DOUBLE_EQ(s.flume.x_end(), bp::wall_position);
    for (double x : {5.0, 15.04, 16.0, 19.4, 21.0, 22.33, 23.0, 23.23})
      EXPECT_NEAR(s.flume.depth(x), bp::still_water_depth_at(x), 1e-6) << names[c] << " x = " << x;
    ASSERT_EQ(s.gauges.size(), bp::gauge_count + 1);  // G4..G10, then the run-up gauge "wall"
    EXPECT_DOUBLE_EQ(s.gauges[0].x, bp::g4_positions[c]);
    for (std::size_t g = 1; g < bp::gauge_count; ++g) {
      EXPECT_EQ(s.gauges[g].name, bp::gauge_names[g]);
      EXPECT_DOUBLE_EQ(s.gauges[g].x, bp::g5_to_g10_positions[g - 1]);
    }
    // On the wall: the run-up gauge.
    EXPECT_EQ(s.gauges.back().name, "wall");
    EXPECT_TRUE(s.gauges.back().on_right_wall);
    EXPECT_DOUBLE_EQ(s.gauges.back().x, bp::wall_position);
    EXPECT_DOUBLE_EQ(s.time.start, 258.0);  // lab clock of the first paddle sample
  }
}

}  // namespace
}  // namespace tf
