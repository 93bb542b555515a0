// The initial water's area against closed forms, and the memory check that refuses a dx whose
// run cannot fit (a dx mistyped by a factor of a thousand) before anything is allocated.
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>
#include <string>

#include "core/scene/initial_water.hpp"
#include "core/scene/input_error.hpp"
#include "core/scene/run_size.hpp"
#include "core/scene/scene_loader.hpp"

namespace tf {
namespace {

// A closed tank 4 m long, 0.5 m of still water on a flat bed.
Scene flat_tank() {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/scenes/valid_minimal.toml");
  s.flume.bathymetry = {Vec2(0.0, 0.0), Vec2(4.0, 0.0)};
  s.flume.water_x_max = 4.0;
  s.obstacles.clear();
  return s;
}

TEST(InitialWater, FlatTankIsLengthTimesDepthWithOrWithoutASloshingMode) {
  Scene s = flat_tank();
  EXPECT_NEAR(initial_water_area(s), 2.0, 1e-9);
  s.initial_surface.amplitude = 0.1;  // y_s = 0.5 + 0.1 cos(pi x / 4): the cosine's area is zero
  EXPECT_NEAR(initial_water_area(s), 2.0, 1e-8);
  EXPECT_NEAR(initial_surface_y(s, 0.0), 0.6, 1e-12);
  EXPECT_NEAR(initial_surface_y(s, 4.0), 0.4, 1e-12);
}

TEST(InitialWater, ADamBreakColumnAndADryBeachCountOnlyTheWater) {
  Scene s = flat_tank();
  s.flume.water_x_max = 1.2;  // a column 1.2 m wide
  EXPECT_NEAR(initial_water_area(s), 0.6, 1e-9);
  s = flat_tank();
  s.flume.bathymetry = {Vec2(0.0, 0.0), Vec2(2.0, 0.0), Vec2(4.0, 1.0)};  // a 1:2 beach dry above 0.5 m
  EXPECT_NEAR(initial_water_area(s), 2.0 * 0.5 + 0.5 * 1.0 * 0.5, 1e-6);
}

TEST(RunSize, ADxThatCannotFitIsRefusedNamingItsKeyAndTheDxThatFits) {
  const Scene s = flat_tank();
  EXPECT_NO_THROW(check_run_fits_memory(s, "pfem", 0.001, "--dx"));  // 2e6 nodes, 6 GB at most
  try {
    check_run_fits_memory(s, "sph", 1e-7, "--dx");  // 2e14 particles
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--dx");
    EXPECT_NE(e.expected().find("about 2e+14 fluid points"), std::string::npos) << e.what();
    EXPECT_NE(e.expected().find("dx >= "), std::string::npos) << e.what();
  }
  EXPECT_GT(bytes_per_fluid_point("pfem"), bytes_per_fluid_point("sph"));
  EXPECT_NEAR(estimated_fluid_points(s, 0.01), 2.0e4, 1e-6);
}

}  // namespace
}  // namespace tf
