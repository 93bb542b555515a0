#include "sph/particles.hpp"

namespace tf::sph {
namespace {
void reorder(std::vector<double>& field, const std::vector<std::uint32_t>& order,
             std::vector<double>& scratch) {
  scratch.resize(field.size());
  for (std::size_t i = 0; i < order.size(); ++i) scratch[i] = field[order[i]];
  field.swap(scratch);
}

template <class T>
void reorder(std::vector<T>& field, const std::vector<std::uint32_t>& order) {
  std::vector<T> moved(field.size());
  for (std::size_t i = 0; i < order.size(); ++i) moved[i] = field[order[i]];
  field.swap(moved);
}
}  // namespace

void FluidParticles::resize(std::size_t n) {
  for (auto* f : {&x, &y, &vx, &vy, &rho, &p, &V, &m, &vhx, &vhy, &rhoh, &ax, &ay, &drho})
    f->resize(n, 0.0);
}

void FluidParticles::permute(const std::vector<std::uint32_t>& order, std::vector<double>& scratch) {
  for (auto* f : {&x, &y, &vx, &vy, &rho, &m, &vhx, &vhy, &rhoh})
    reorder(*f, order, scratch);
}

void WallParticles::resize(std::size_t n) {
  for (auto* f : {&x, &y, &m, &p, &rho, &V, &ux, &uy, &vx, &vy}) f->resize(n, 0.0);
  motion.resize(n, WallMotion::fixed);
  holds.resize(n, 0);
}

void WallParticles::permute(const std::vector<std::uint32_t>& order, std::vector<double>& scratch) {
  for (auto* f : {&x, &y, &m, &p, &rho, &V, &ux, &uy, &vx, &vy}) reorder(*f, order, scratch);
  reorder(motion, order);
  reorder(holds, order);
}

}  // namespace tf::sph
