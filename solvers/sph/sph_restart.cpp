// SphSimulation's restart state (sph_simulation.hpp): the particles whole, the shifting sums of
// the last rate evaluation (used by the next step's shift), clock, steps and paddle, named once
// for both saving and loading; and what a branch takes from its own scene instead. Not kept,
// since each step makes them again before use: the shift itself (ParticleShifts::dx, dy), the
// rates' extremes, the kernel correction and gradient scratch, the neighbour grids (rebuilt by
// restore()).
#include <cstdint>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/output/restart_file.hpp"
#include "sph/sph_simulation.hpp"

namespace tf::sph {

template <class Self, class Visit>
void SphSimulation::visit_state(Self& self, Visit&& visit) {
  auto& f = self.fluid_;
  visit("fluid_x", f.x), visit("fluid_y", f.y), visit("fluid_vx", f.vx), visit("fluid_vy", f.vy);
  visit("fluid_rho", f.rho), visit("fluid_p", f.p), visit("fluid_V", f.V), visit("fluid_m", f.m);
  visit("fluid_vhx", f.vhx), visit("fluid_vhy", f.vhy), visit("fluid_rhoh", f.rhoh);
  visit("fluid_ax", f.ax), visit("fluid_ay", f.ay), visit("fluid_drho", f.drho);
  auto& w = self.walls_;
  visit("wall_x", w.x), visit("wall_y", w.y), visit("wall_m", w.m), visit("wall_p", w.p);
  visit("wall_rho", w.rho), visit("wall_V", w.V), visit("wall_ux", w.ux), visit("wall_uy", w.uy);
  visit("wall_vx", w.vx), visit("wall_vy", w.vy), visit("wall_motion", w.motion), visit("wall_holds", w.holds);
  auto& s = self.shifts_;
  visit("shift_gx", s.gx), visit("shift_gy", s.gy), visit("shift_nx", s.nx), visit("shift_ny", s.ny);
  visit("shift_region", s.region), visit("shift_surface_before", s.surface_before);
  visit("time", self.t_), visit("dt", self.dt_), visit("next_dt", self.next_dt_);
  visit("steps", self.steps_);
  visit("paddle_x", self.paddle_x_), visit("paddle_v", self.paddle_v_), visit("paddle_a", self.paddle_a_);
}

void SphSimulation::save(RestartWriter& out) const {
  visit_state(*this, RestartSave{out});
  out.put("initial_volume", std::vector<double>{guard_.initial_volume()});
}

void SphSimulation::restore(const RestartReader& in) {
  visit_state(*this, RestartLoad{in});
  double initial_volume = 0;
  RestartLoad{in}("initial_volume", initial_volume);
  guard_.set_initial_volume(initial_volume);
  const auto same_size = [&](std::size_t n, std::initializer_list<std::size_t> sizes, const char* what) {
    for (const std::size_t m : sizes)
      if (m != n) throw std::runtime_error(in.path().string() + ": its " + what + " arrays differ in length");
  };
  const auto& f = fluid_;
  same_size(f.size(), {f.y.size(), f.vx.size(), f.vy.size(), f.rho.size(), f.p.size(), f.V.size(),
                       f.m.size(), f.vhx.size(), f.vhy.size(), f.rhoh.size(), f.ax.size(), f.ay.size(),
                       f.drho.size()}, "fluid");
  const auto& w = walls_;
  same_size(w.size(), {w.y.size(), w.m.size(), w.p.size(), w.rho.size(), w.V.size(), w.ux.size(),
                       w.uy.size(), w.vx.size(), w.vy.size(), w.motion.size(), w.holds.size()}, "wall");
  // The saved particles are in the cell order of their last sort and have not moved since, so
  // sorting again rebuilds the grids without reordering them (the counting sort is stable).
  for (auto [grid, x, y] : {std::tuple{&fluid_grid_, &fluid_.x, &fluid_.y},
                            std::tuple{&wall_grid_, &walls_.x, &walls_.y}}) {
    grid->sort(*x, *y, order_);
    for (std::size_t i = 0; i < order_.size(); ++i)
      if (order_[i] != i)
        throw std::runtime_error(in.path().string() + ": its particles are not in cell order");
  }
}

void SphSimulation::branch_from(const RestartReader& in) {
  const auto refuse = [&](const std::string& why) {
    return std::runtime_error(in.path().string() + ": cannot branch into scene " + scene_.name + ": " + why);
  };
  const nlohmann::json parent = in.meta().value("numerics", nlohmann::json::object()).value("derived", nlohmann::json());
  const nlohmann::json own = to_json(numerics_);
  for (const char* key : {"h_m", "support_m", "c0_mps", "wall_layers"})
    if (!parent.is_object() || parent.value(key, nlohmann::json()) != own.at(key))
      throw refuse(std::string("its numerics.derived.") + key + " is " +
                   (parent.is_object() ? parent.value(key, nlohmann::json()).dump() : "missing") +
                   ", this scene's is " + own.at(key).dump());
  const WallParticles scene_walls = walls_;
  const std::size_t scene_fluid = fluid_.size();
  restore(in);
  if (fluid_.size() != scene_fluid || walls_.size() != scene_walls.size())
    throw refuse("it holds " + std::to_string(fluid_.size()) + " fluid and " + std::to_string(walls_.size()) +
                 " wall particles, this scene makes " + std::to_string(scene_fluid) + " and " +
                 std::to_string(scene_walls.size()));
  // Fixed walls never move: each restored one is at a wall position of this scene, whose hold it takes.
  std::map<std::pair<double, double>, std::uint8_t> holds;
  for (std::size_t i = 0; i < scene_walls.size(); ++i)
    if (scene_walls.motion[i] == WallMotion::fixed) holds[{scene_walls.x[i], scene_walls.y[i]}] = scene_walls.holds[i];
  for (std::size_t i = 0; i < walls_.size(); ++i) {
    if (walls_.motion[i] != WallMotion::fixed) continue;
    const auto it = holds.find({walls_.x[i], walls_.y[i]});
    if (it == holds.end())
      throw refuse("its fixed wall particle at (" + std::to_string(walls_.x[i]) + ", " + std::to_string(walls_.y[i]) +
                   ") m is not one of this scene's");
    walls_.holds[i] = it->second;
  }
  if (scene_.sph.shifting == SphShifting::lind && shifts_.gx.size() != fluid_.size())
    throw refuse("it was made without particle shifting, whose sums a branch that shifts ([sph] shifting) needs");
}

}  // namespace tf::sph
