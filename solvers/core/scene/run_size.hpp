#pragma once
// Whether a run of a scene at a spacing can fit in this machine's memory, checked before anything
// is allocated: a dx mistyped by a factor of a thousand would otherwise end in std::bad_alloc
// (SPH) or in node generation that goes on until the kernel's out-of-memory kill (PFEM).
#include <string>

#include "core/scene/scene.hpp"

namespace tf {

// Bytes of resident memory a run needs per fluid point, at the least (the peak RSS of the
// solitary_B runs at dx 0.05 m over their fluid points, 2026-12-24: SPH 96 MB for 302,496
// particles, PFEM 1281 MB for 302,463 nodes, whose pressure factor dominates).
double bytes_per_fluid_point(const std::string& solver);  // "sph" or "pfem"

// The fluid points of a run: about the initial water area over dx^2 (both solvers lay the water
// on a lattice of spacing dx).
double estimated_fluid_points(const Scene& scene, double dx);

// Throws InputError naming `where` (the key or option that set dx) when the estimated points
// times bytes_per_fluid_point exceed the machine's physical memory, with the dx that would fit.
void check_run_fits_memory(const Scene& scene, const std::string& solver, double dx,
                           const std::string& where);

}  // namespace tf
