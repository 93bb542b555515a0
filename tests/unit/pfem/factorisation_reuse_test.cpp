// [pfem] factorisation_reuse: later steps solve with an earlier step's pressure factorisation
// (modified Newton across steps), so a run factorises less and reaches the same water, to within
// the iterations' tolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/scene/scene_loader.hpp"
#include "core/waves/paddle_law.hpp"
#include "pfem/pfem_simulation.hpp"

namespace tf::pfem {
namespace {

// The first 0.1 s of the collapsing column of the Martin & Moyce validation scene (dx 0.04 m).
std::unique_ptr<PfemSimulation> collapse(int reuse) {
  Scene s = load_scene(std::filesystem::path(TWINFLUME_SOURCE_DIR) / "tests/validation/pfem/dam_break_martin_moyce.toml");
  s.time.end = 0.1;
  s.pfem.factorisation_reuse = reuse;
  auto sim = std::make_unique<PfemSimulation>(s, nullptr, 1);
  while (!sim->finished()) EXPECT_FALSE(sim->step().has_value());
  return sim;
}

TEST(FactorisationReuse, FactorisesLessForTheSameWater) {
  const auto every_step = collapse(0), reused_for_4 = collapse(4);
  const PfemSimulation &every = *every_step, &reused = *reused_for_4;
  EXPECT_EQ(every.factorisations(), every.steps() + every.retries());  // one per attempt
  EXPECT_LT(reused.factorisations(), every.factorisations() / 2);
  ASSERT_EQ(every.nodes().size(), reused.nodes().size());
  double largest = 0;
  for (std::size_t i = 0; i < every.nodes().size(); ++i)
    largest = std::max(largest, (every.nodes().x[i] - reused.nodes().x[i]).norm());
  std::cout << "steps " << every.steps() << " and " << reused.steps() << ", factorisations " << every.factorisations()
            << " and " << reused.factorisations() << ", largest node distance " << largest << " m\n";
  EXPECT_LT(largest, 1e-3 * every.spacing());
}

}  // namespace
}  // namespace tf::pfem
