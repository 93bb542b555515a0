#pragma once
// Numerics of the SPH solver, read from a scene's [sph] table. Every field has a documented
// default (benchmarks/README.md lists them); parse_sph_options validates each value.
#include <optional>
#include <string>
#include <vector>

namespace tf {

class TomlTable;

enum class SphKernel { wendland_c2, cubic_spline };
enum class SphDiffusion { none, antuono, fourtakas };
enum class WallCondition { free_slip, no_slip };
enum class SphShifting { none, lind };

struct SphOptions {
  SphKernel kernel = SphKernel::wendland_c2;
  double h_over_dx = 1.5;               // smoothing length over particle spacing; 1.5 keeps the
                                        // lattice gradient moment of the Wendland kernel within
                                        // 0.3 % of 1 (1.3: 2.6 %, a hydrostatic error as large)
  double alpha = 0.02;                  // Monaghan artificial viscosity coefficient
  bool laminar_viscosity = false;       // add the fluid's mu as a laminar term
  SphDiffusion diffusion = SphDiffusion::fourtakas;
  double delta = 0.1;                   // density-diffusion coefficient
  std::optional<double> c0;             // numerical sound speed; derived when absent
  double cfl = 0.2;                     // acoustic Courant number (paper eq. 9)
  double force_cfl = 0.25;              // dt <= force_cfl sqrt(h / |a|max)
  WallCondition wall = WallCondition::free_slip;  // free_slip: walls enter the artificial
                                        // viscosity with the fluid's velocity mirrored in them
                                        // and skip the laminar term; no_slip: both terms see
                                        // 2 u_w - v~ (Adami 2012); solvers/sph/wall_pressure.hpp
  SphShifting shifting = SphShifting::none;  // lind: Fickian particle shifting (Lind et al.
                                        // 2012), delta r = -D grad C with D = A h |v| dt (Skillen
                                        // et al. 2013), tangential only near the free surface,
                                        // at most 0.1 dx per step (solvers/sph/particle_shifting.hpp)
  std::vector<std::string> wall_suction;  // obstacles whose walls hold the water touching them:
                                        // their pair pressure with a fluid particle within
                                        // 1.25 dx of them is not floored at zero unless the
                                        // particle closes on them, so suction under a structure
                                        // is kept (solvers/sph/fluid_rates.hpp, sph_terms.hpp)
  bool kernel_correction = false;       // pressure term with the corrected kernel gradient
                                        // 1/2 (L_a + L_b) grad W (Bonet & Lok 1999),
                                        // solvers/sph/kernel_correction.hpp
  double shifting_coefficient = 2.0;    // A of D = A h |v| dt (Skillen et al. 2013: 1 to 6)
  double max_density_deviation = 0.3;   // |rho/rho0 - 1| above this: unstable (the band of
                                        // DualSPHysics, 700-1300 kg/m3: a splash or an impact at
                                        // Mach v/c0 = 0.1 moves single particles by 10 % and more)
  double dt_floor = 1e-7;               // s; dt below this: unstable
  double max_mass_drift = 0.05;         // fluid volume sum(m/rho) relative to its start; above
                                        // this: unstable (SPH mass is exact per particle; the
                                        // volume moves by ~0.1 % with compression, by far more
                                        // when particles crowd into walls or blow up)
};

SphOptions parse_sph_options(TomlTable& table);

const char* to_string(SphKernel k);
const char* to_string(SphDiffusion d);
const char* to_string(WallCondition w);
const char* to_string(SphShifting s);

}  // namespace tf
