// InlineOpenMpRegions: inside the guard a parallel region runs once, on the calling thread, not
// as a region of libgomp (nesting level 0, where a region that libgomp serialised has level 1),
// and its worksharing loop covers every iteration once; outside it (and after it) the same
// region forks its team as usual.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <thread>
#include <vector>

#include "pfem/inline_openmp_regions.hpp"

namespace tf::pfem {
namespace {

struct RegionRun {
  int bodies = 0;        // how many threads ran the region's body
  int team_size = 0;     // omp_get_num_threads() inside
  bool on_caller = true; // every body ran on the calling thread
  int level = -1;        // omp_get_level() inside
};

RegionRun run_region() {
  std::atomic<int> bodies{0}, team_size{0}, level{-1};
  std::atomic<bool> on_caller{true};
  const std::thread::id caller = std::this_thread::get_id();
#pragma omp parallel num_threads(2)
  {
    ++bodies;
    team_size = omp_get_num_threads();
    level = omp_get_level();
    if (std::this_thread::get_id() != caller) on_caller = false;
  }
  return {bodies.load(), team_size.load(), on_caller.load(), level.load()};
}

TEST(InlineOpenMpRegions, RunsARegionOnceOnTheCallingThread) {
  const InlineOpenMpRegions inline_regions;
  const RegionRun run = run_region();
  EXPECT_EQ(run.bodies, 1);
  EXPECT_EQ(run.team_size, 1);
  EXPECT_TRUE(run.on_caller);
  EXPECT_EQ(run.level, 0) << "the region went through libgomp";
}

TEST(InlineOpenMpRegions, AParallelLoopInsideCoversEveryIterationOnce) {
  std::vector<int> hits(1000, 0);
  {
    const InlineOpenMpRegions inline_regions;
#pragma omp parallel for num_threads(4) schedule(static)
    for (int i = 0; i < 1000; ++i) ++hits[static_cast<std::size_t>(i)];
  }
  for (const int h : hits) ASSERT_EQ(h, 1);
}

TEST(InlineOpenMpRegions, RegionsForkAgainOnceTheGuardIsGone) {
  if (omp_get_dynamic() || omp_get_thread_limit() < 2) GTEST_SKIP() << "the runtime may give a region fewer threads";
  const int levels = omp_get_max_active_levels();
  {
    const InlineOpenMpRegions outer;
    { const InlineOpenMpRegions nested; }
    EXPECT_EQ(run_region().level, 0) << "the nested guard's end ended the outer one";
  }
  EXPECT_EQ(omp_get_max_active_levels(), levels);
  const RegionRun run = run_region();
  EXPECT_EQ(run.bodies, 2);
  EXPECT_EQ(run.team_size, 2);
  EXPECT_EQ(run.level, 1);
}

TEST(InlineOpenMpRegions, OtherThreadsKeepTheirTeams) {
  if (omp_get_dynamic() || omp_get_thread_limit() < 2) GTEST_SKIP() << "the runtime may give a region fewer threads";
  const InlineOpenMpRegions inline_regions;
  RegionRun elsewhere;
  std::thread([&] { elsewhere = run_region(); }).join();
  EXPECT_EQ(elsewhere.bodies, 2);
}

}  // namespace
}  // namespace tf::pfem
