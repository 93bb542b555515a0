#include "core/output/numerics_json.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include <toml.hpp>

#include "core/scene/toml_table.hpp"

namespace tf {
namespace {

using nlohmann::json;

// The JSON as a TOML table body: numbers printed to round-trip exactly, null values left out.
std::string as_toml(const json& j) {
  std::string text;
  for (const auto& [key, value] : j.items()) {
    if (value.is_null()) continue;
    std::string v;
    if (value.is_string()) {
      v = "\"" + value.get<std::string>() + "\"";
    } else if (value.is_number_float()) {
      char number[40];
      std::snprintf(number, sizeof number, "%.17g", value.get<double>());
      v = number;
    } else {
      v = value.dump();  // booleans and integers read the same in TOML
    }
    text += key + " = " + v + "\n";
  }
  return text;
}

// Reads `j` back through the scene parser: parse_* rejects any key that is not a scene key, and
// a field missing from the JSON comes back as its default.
template <class Options, class Parse>
Options parse_back(const json& j, const char* table, Parse parse) {
  std::istringstream in(as_toml(j));
  const toml::value root = toml::parse(in, "numerics.toml");
  TomlTable t(root, "numerics.toml", table);
  return parse(t);
}

TEST(NumericsJson, SphRoundTripsThroughTheSceneParser) {
  SphOptions o;  // every field away from its default
  o.kernel = SphKernel::cubic_spline;
  o.h_over_dx = 1.7;
  o.alpha = 0.05;
  o.laminar_viscosity = true;
  o.diffusion = SphDiffusion::antuono;
  o.delta = 0.2;
  o.c0 = 35.0;
  o.cfl = 0.3;
  o.force_cfl = 0.3;
  o.wall = WallCondition::no_slip;
  o.shifting = SphShifting::lind;
  o.shifting_coefficient = 1.5;
  o.wall_suction = {"box", "pier"};
  o.kernel_correction = true;
  o.max_density_deviation = 0.05;
  o.dt_floor = 1e-8;
  o.max_mass_drift = 1e-4;
  const json j = to_json(o);
  EXPECT_EQ(j.size(), 17u);
  EXPECT_EQ(j["kernel"], "cubic_spline");
  EXPECT_EQ(j["c0"], 35.0);

  const SphOptions r = parse_back<SphOptions>(j, "sph", parse_sph_options);
  EXPECT_EQ(r.kernel, o.kernel);
  EXPECT_EQ(r.h_over_dx, o.h_over_dx);
  EXPECT_EQ(r.alpha, o.alpha);
  EXPECT_EQ(r.laminar_viscosity, o.laminar_viscosity);
  EXPECT_EQ(r.diffusion, o.diffusion);
  EXPECT_EQ(r.delta, o.delta);
  EXPECT_EQ(r.c0, o.c0);
  EXPECT_EQ(r.cfl, o.cfl);
  EXPECT_EQ(r.force_cfl, o.force_cfl);
  EXPECT_EQ(r.wall, o.wall);
  EXPECT_EQ(r.shifting, o.shifting);
  EXPECT_EQ(r.shifting_coefficient, o.shifting_coefficient);
  EXPECT_EQ(r.wall_suction, o.wall_suction);
  EXPECT_EQ(r.kernel_correction, o.kernel_correction);
  EXPECT_EQ(r.max_density_deviation, o.max_density_deviation);
  EXPECT_EQ(r.dt_floor, o.dt_floor);
  EXPECT_EQ(r.max_mass_drift, o.max_mass_drift);
}

TEST(NumericsJson, DerivedSoundSpeedIsNull) {
  const json j = to_json(SphOptions{});
  ASSERT_TRUE(j.contains("c0"));
  EXPECT_TRUE(j["c0"].is_null());
  EXPECT_EQ(j["kernel"], "wendland_c2");
  EXPECT_EQ(j["diffusion"], "fourtakas");
  EXPECT_EQ(j["wall"], "free_slip");
  EXPECT_EQ(j["shifting"], "none");
  EXPECT_FALSE(parse_back<SphOptions>(j, "sph", parse_sph_options).c0.has_value());
}

TEST(NumericsJson, PfemRoundTripsThroughTheSceneParser) {
  PfemOptions o;
  o.alpha_shape = 1.4;
  o.bulk_modulus = 2.0e8;
  o.velocity_tolerance = 1e-6;
  o.pressure_tolerance = 1e-7;
  o.max_iterations = 12;
  o.courant = 0.3;
  o.dt_max = 5e-4;
  o.dt_floor = 1e-8;
  o.stall_steps = 250;
  o.theta = 0.6;
  o.remesh = RemeshPolicy::on_quality;
  o.remesh_displacement = 0.1;
  o.linear_solver = PfemLinearSolver::eigen_cg;
  o.max_area_drift = 0.02;
  o.factorisation_reuse = 4;
  o.contact_gap = 0.1;
  o.contact_gap_walls = false;
  const json j = to_json(o);
  EXPECT_EQ(j.size(), 17u);
  EXPECT_EQ(j["remesh"], "on_quality");
  EXPECT_EQ(j["linear_solver"], "eigen_cg");
  EXPECT_TRUE(j["max_iterations"].is_number_integer());

  const PfemOptions r = parse_back<PfemOptions>(j, "pfem", parse_pfem_options);
  EXPECT_EQ(r.alpha_shape, o.alpha_shape);
  EXPECT_EQ(r.bulk_modulus, o.bulk_modulus);
  EXPECT_EQ(r.velocity_tolerance, o.velocity_tolerance);
  EXPECT_EQ(r.pressure_tolerance, o.pressure_tolerance);
  EXPECT_EQ(r.max_iterations, o.max_iterations);
  EXPECT_EQ(r.courant, o.courant);
  EXPECT_EQ(r.dt_max, o.dt_max);
  EXPECT_EQ(r.dt_floor, o.dt_floor);
  EXPECT_EQ(r.stall_steps, o.stall_steps);
  EXPECT_EQ(r.factorisation_reuse, o.factorisation_reuse);
  EXPECT_EQ(r.contact_gap, o.contact_gap);
  EXPECT_EQ(r.contact_gap_walls, o.contact_gap_walls);
  EXPECT_EQ(r.theta, o.theta);
  EXPECT_EQ(r.remesh, o.remesh);
  EXPECT_EQ(r.remesh_displacement, o.remesh_displacement);
  EXPECT_EQ(r.linear_solver, o.linear_solver);
  EXPECT_EQ(r.max_area_drift, o.max_area_drift);
}

}  // namespace
}  // namespace tf
