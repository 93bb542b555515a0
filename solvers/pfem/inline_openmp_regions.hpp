#pragma once
// While an InlineOpenMpRegions lives, every OpenMP parallel region opened on its thread runs its
// body directly on that thread, as the team of one a serialised region has, but without
// libgomp's team set-up and the futex wake that ends each such region. Regions opened on other
// threads, or when no guard lives, go to libgomp as usual.
//
// Why: Debian 12's CHOLMOD opens num_threads(4) regions (CHOLMOD_OMP_NUM_THREADS, a constant of
// its build) around the small loops of every supernode: some 70,000 regions in one 1e5-node
// pressure factorisation and solve. Serialised through libgomp they cost 27 % of its CPU time
// (benchmarks/pfem_speed/README.md).
//
// How: a `#pragma omp parallel` compiles (GCC) to a call of GOMP_parallel(fn, data, ...), which
// this file defines: inside a guard it calls fn(data); otherwise it forwards to libgomp's. The
// regions' worksharing loops are then orphaned constructs, which bind to the initial task's team
// of one, so omp_get_num_threads() is 1 and a loop runs all its iterations. As a second
// line the guard also sets max-active-levels to 0, so a region that still reaches libgomp is
// serialised rather than forked.
namespace tf::pfem {

class InlineOpenMpRegions {
public:
  InlineOpenMpRegions();
  ~InlineOpenMpRegions();
  InlineOpenMpRegions(const InlineOpenMpRegions&) = delete;
  InlineOpenMpRegions& operator=(const InlineOpenMpRegions&) = delete;

private:
  bool was_inline_;
  int max_active_levels_;
};

}  // namespace tf::pfem
