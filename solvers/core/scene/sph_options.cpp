#include "core/scene/sph_options.hpp"

#include "core/scene/named_choice.hpp"

namespace tf {
namespace {
constexpr NameTable<SphKernel, 2> kKernels{{{SphKernel::wendland_c2, "wendland_c2"},
                                            {SphKernel::cubic_spline, "cubic_spline"}}};
constexpr NameTable<SphDiffusion, 3> kDiffusions{{{SphDiffusion::none, "none"},
                                                  {SphDiffusion::antuono, "antuono"},
                                                  {SphDiffusion::fourtakas, "fourtakas"}}};
constexpr NameTable<WallCondition, 2> kWalls{{{WallCondition::free_slip, "free_slip"},
                                              {WallCondition::no_slip, "no_slip"}}};
constexpr NameTable<SphShifting, 2> kShiftings{{{SphShifting::none, "none"},
                                                {SphShifting::lind, "lind"}}};
}  // namespace

SphOptions parse_sph_options(TomlTable& t) {
  SphOptions o;
  o.kernel = read_choice(t, "kernel", kKernels, o.kernel);
  o.h_over_dx = t.positive_or("h_over_dx", o.h_over_dx);
  if (o.h_over_dx < 1.0 || o.h_over_dx > 2.5)
    t.fail("h_over_dx", "expected a smoothing length ratio from 1.0 to 2.5");
  o.alpha = t.non_negative_or("alpha", o.alpha);
  o.laminar_viscosity = t.flag_or("laminar_viscosity", o.laminar_viscosity);
  o.diffusion = read_choice(t, "diffusion", kDiffusions, o.diffusion);
  o.delta = t.non_negative_or("delta", o.delta);
  if (t.has("c0")) o.c0 = t.positive("c0");
  o.cfl = t.positive_or("cfl", o.cfl);
  if (o.cfl > 1.0) t.fail("cfl", "expected a Courant number in (0, 1]");
  o.force_cfl = t.positive_or("force_cfl", o.force_cfl);
  if (o.force_cfl > 1.0) t.fail("force_cfl", "expected a number in (0, 1]");
  o.wall = read_choice(t, "wall", kWalls, o.wall);
  if (t.has("wall_suction")) o.wall_suction = t.texts("wall_suction");
  o.kernel_correction = t.flag_or("kernel_correction", o.kernel_correction);
  o.shifting = read_choice(t, "shifting", kShiftings, o.shifting);
  o.shifting_coefficient = t.positive_or("shifting_coefficient", o.shifting_coefficient);
  if (o.shifting_coefficient > 10.0)
    t.fail("shifting_coefficient", "expected a shifting coefficient A in (0, 10]");
  o.max_density_deviation = t.positive_or("max_density_deviation", o.max_density_deviation);
  o.dt_floor = t.positive_or("dt_floor", o.dt_floor);
  o.max_mass_drift = t.positive_or("max_mass_drift", o.max_mass_drift);
  t.finish();
  return o;
}

const char* to_string(SphKernel k) { return name_of(k, kKernels); }
const char* to_string(SphDiffusion d) { return name_of(d, kDiffusions); }
const char* to_string(WallCondition w) { return name_of(w, kWalls); }
const char* to_string(SphShifting s) { return name_of(s, kShiftings); }

}  // namespace tf
