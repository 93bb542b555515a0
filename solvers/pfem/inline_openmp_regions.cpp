#include "pfem/inline_openmp_regions.hpp"

#include <dlfcn.h>
#include <omp.h>

#include <cstdio>
#include <cstdlib>

namespace {

thread_local bool regions_inline = false;

using ParallelEntry = void (*)(void (*)(void*), void*, unsigned, unsigned);

ParallelEntry libgomp_parallel() {
  static const ParallelEntry entry = [] {
    auto* found = reinterpret_cast<ParallelEntry>(dlvsym(RTLD_NEXT, "GOMP_parallel", "GOMP_4.0"));
    if (!found) {
      std::fputs("twinflume: libgomp's GOMP_parallel (GOMP_4.0) not found\n", stderr);
      std::abort();
    }
    return found;
  }();
  return entry;
}

}  // namespace

// GCC's entry of a parallel region (libgomp ABI, GOMP_4.0): the program's definition takes
// precedence over libgomp's for the program and for the libraries it loads (CHOLMOD).
extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags) {
  if (regions_inline) {
    fn(data);
    return;
  }
  libgomp_parallel()(fn, data, num_threads, flags);
}

namespace tf::pfem {

InlineOpenMpRegions::InlineOpenMpRegions()
    : was_inline_(regions_inline), max_active_levels_(omp_get_max_active_levels()) {
  libgomp_parallel();  // fail here, not inside a library, if the entry cannot be found
  omp_set_max_active_levels(0);
  regions_inline = true;
}

InlineOpenMpRegions::~InlineOpenMpRegions() {
  regions_inline = was_inline_;
  omp_set_max_active_levels(max_active_levels_);
}

}  // namespace tf::pfem
