// Scene loading: values, defaults and the errors' file, line and key.
#include <gtest/gtest.h>

#include <fstream>

#include "core/scene/input_error.hpp"
#include "core/scene/scene_loader.hpp"

namespace tf {
namespace {

const std::filesystem::path kMinimal =
    std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/scenes/valid_minimal.toml";

// valid_minimal.toml with the first occurrence of each `from` replaced by its `to`.
std::filesystem::path write_variant(const std::string& name,
                                    std::initializer_list<std::pair<std::string, std::string>> edits) {
  std::ifstream in(kMinimal);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const auto path = std::filesystem::temp_directory_path() / ("twinflume_" + name + ".toml");
  std::ofstream(path) << text;
  return path;
}

std::filesystem::path write_variant(const std::string& name, const std::string& from, const std::string& to) {
  return write_variant(name, {{from, to}});
}

TEST(SceneLoader, ReadsTheMinimalSceneWithDefaults) {
  const Scene s = load_scene(kMinimal);
  EXPECT_EQ(s.name, "minimal");
  EXPECT_DOUBLE_EQ(s.fluid.rho, 1000.0);
  EXPECT_DOUBLE_EQ(s.flume.paddle_depth(), 0.5);
  EXPECT_DOUBLE_EQ(s.flume.water_x_max, 6.0);  // default: the whole flume
  EXPECT_NEAR(s.flume.bed_y(5.0), 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(s.time.start, 0.0);
  EXPECT_DOUBLE_EQ(s.output.gauge_hz, 50.0);                 // documented default
  EXPECT_EQ(s.sph.kernel, SphKernel::wendland_c2);            // documented default
  EXPECT_DOUBLE_EQ(s.pfem.alpha_shape, 1.25);                 // documented default
  EXPECT_EQ(s.assumed.at("gauge.G1.x"), "test value");
  EXPECT_EQ(s.probes.at(0).face, "box.front");
}

TEST(SceneLoader, ErrorNamesFileLineKeyAndExpectation) {
  const auto path = write_variant("negative_rho", "rho = 1000.0", "rho = -5.0");
  try {
    load_scene(path);
    FAIL() << "a negative density was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 7u);  // the line of `rho = -5.0` in valid_minimal.toml
    EXPECT_EQ(e.key(), "fluid.rho");
    EXPECT_NE(e.expected().find("positive"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(path.string() + ":7: key 'fluid.rho'"), std::string::npos);
  }
}

TEST(SceneLoader, ErrorInAnArrayOfTablesNamesTheElement) {
  const auto path = write_variant("far_gauge", "x = 2.0", "x = 60.0");
  try {
    load_scene(path);
    FAIL() << "a gauge outside the flume was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "gauge[0].x");
    EXPECT_EQ(e.line(), 24u);
  }
}

TEST(SceneLoader, ARunupGaugeStandsOnTheRightWall) {
  const Scene s = load_scene(
      write_variant("runup_gauge", {{"x = 2.0", "face = \"right_wall\""}, {"gauge.G1.x", "gauge.G1.face"}}));
  ASSERT_EQ(s.gauges.size(), 1u);
  EXPECT_TRUE(s.gauges[0].on_right_wall);
  EXPECT_DOUBLE_EQ(s.gauges[0].x, s.flume.x_end());
  EXPECT_FALSE(load_scene(kMinimal).gauges[0].on_right_wall);
}

TEST(SceneLoader, ARunupGaugeNeedsTheRightWallAndNoX) {
  const std::pair<std::string, std::string> bad[] = {{"face = \"bottom\"", "gauge[0].face"},
                                                     {"x = 2.0\nface = \"right_wall\"", "gauge[0].x"}};
  for (const auto& [to, key] : bad) {
    try {
      load_scene(write_variant("bad_runup_gauge", "x = 2.0", to));
      FAIL() << to << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << to;
    }
  }
  try {
    load_scene(write_variant("open_end", {{"right_wall = true", "right_wall = false"},
                                          {"x = 2.0", "face = \"right_wall\""}}));
    FAIL() << "a run-up gauge without a right wall was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "gauge[0].face");
  }
}

TEST(SceneLoader, SolverSectionsOverrideDefaults) {
  const auto path = write_variant("solver_sections", "[assumed]",
                                  "[sph]\nkernel = \"cubic_spline\"\nh_over_dx = 1.2\nc0 = 30.0\n\n"
                                  "[pfem]\nalpha_shape = 1.4\nlinear_solver = \"eigen_cg\"\n\n[assumed]");
  const Scene s = load_scene(path);
  EXPECT_EQ(s.sph.kernel, SphKernel::cubic_spline);
  EXPECT_DOUBLE_EQ(s.sph.h_over_dx, 1.2);
  ASSERT_TRUE(s.sph.c0.has_value());
  EXPECT_DOUBLE_EQ(*s.sph.c0, 30.0);
  EXPECT_DOUBLE_EQ(s.pfem.alpha_shape, 1.4);
  EXPECT_EQ(s.pfem.linear_solver, PfemLinearSolver::eigen_cg);
}

TEST(SceneLoader, WallSuctionNamesObstaclesOfTheScene) {
  EXPECT_EQ(load_scene(write_variant("suction", "[assumed]", "[sph]\nwall_suction = [\"box\"]\n\n[assumed]")).sph.wall_suction,
            std::vector<std::string>{"box"});
  try {
    load_scene(write_variant("suction_typo", "[assumed]", "[sph]\nwall_suction = [\"bx\"]\n\n[assumed]"));
    FAIL() << "wall_suction naming no obstacle was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "sph.wall_suction");
    EXPECT_NE(std::string(e.what()).find("'bx'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tf
