#include "sph/sph_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/waves/paddle_law.hpp"
#include "sph/density_diffusion.hpp"
#include "sph/fluid_rates.hpp"
#include "sph/kernel_correction.hpp"
#include "sph/kernels.hpp"
#include "sph/moment_corrections.hpp"
#include "sph/particle_generation.hpp"
#include "sph/wall_pressure.hpp"

namespace tf::sph {
namespace {

// shifts: null without particle shifting, else filled with its sums (1 / W(dx): inv_w_dx).
template <class Kernel, class Diffusion>
RateExtremes fluid_rates_with(bool laminar, ParticleShifts* shifts, double inv_w_dx,
                              FluidParticles& f, const CellGrid& fg, const WallParticles& w,
                              const CellGrid& wg, const Kernel& K, const Diffusion& D,
                              const RateParameters& rp, const CorrectionMatrices* L) {
  auto with_shifting = [&](const auto& S) {
    using Shifting = std::decay_t<decltype(S)>;
    return laminar ? compute_fluid_rates<Kernel, Diffusion, true, Shifting>(f, fg, w, wg, K, D, rp, S, L)
                   : compute_fluid_rates<Kernel, Diffusion, false, Shifting>(f, fg, w, wg, K, D, rp, S, L);
  };
  if (!shifts) return with_shifting(NoShifting{});
  shifts->resize(f.size());
  return with_shifting(ShiftingSums{shifts, inv_w_dx});
}

}  // namespace

SphSimulation::SphSimulation(const Scene& scene, std::unique_ptr<PaddleLaw> paddle)
    : scene_(scene), paddle_(std::move(paddle)),
      numerics_(derive_numerics(scene, paddle_.get())),
      guard_(scene.sph, numerics_) {
  const auto& o = scene_.sph;
  rp_.rho0 = numerics_.rho0;
  rp_.c0_sq = numerics_.c0 * numerics_.c0;
  rp_.gravity = numerics_.gravity;
  rp_.alpha_c0_h = o.alpha * numerics_.c0 * numerics_.h;
  rp_.eta2 = 0.01 * numerics_.h * numerics_.h;
  rp_.two_delta_h_c0 = o.diffusion == SphDiffusion::none ? 0.0 : 2.0 * o.delta * numerics_.h * numerics_.c0;
  rp_.two_mu = o.laminar_viscosity ? 2.0 * scene_.fluid.mu : 0.0;
  rp_.wall_laminar = o.wall == WallCondition::no_slip ? 1.0 : 0.0;
  rp_.holding_sq = o.wall_suction.empty() ? 0.0 : std::pow(1.25 * numerics_.dx, 2);
  shift_params_.coefficient = o.shifting_coefficient;
  shift_params_.h = numerics_.h;
  shift_params_.support = numerics_.support;
  shift_params_.dx = numerics_.dx;

  t_ = scene_.time.start;
  InitialParticles init =
      generate_particles(scene_, numerics_, paddle_ != nullptr, paddle_ ? paddle_->displacement(t_) : 0.0);
  fluid_ = std::move(init.fluid);
  walls_ = std::move(init.walls);
  const auto& n = numerics_;
  fluid_grid_ = CellGrid(n.x_min, n.y_min, n.x_max, n.y_max, n.support);
  wall_grid_ = fluid_grid_;

  if (paddle_) {
    paddle_x_ = paddle_->displacement(t_);
    paddle_v_ = paddle_->velocity(t_);
    paddle_a_ = paddle_->acceleration(t_);
    for (std::size_t i = 0; i < walls_.size(); ++i)
      if (walls_.motion[i] == WallMotion::paddle) walls_.ux[i] = paddle_v_;
  }
  for (std::size_t i = 0; i < fluid_.size(); ++i) {
    fluid_.vhx[i] = fluid_.vx[i];
    fluid_.vhy[i] = fluid_.vy[i];
  }
  wall_grid_.sort(walls_.x, walls_.y, order_);
  walls_.permute(order_, scratch_);
  sort_particles();
  evaluate_rates();
  StepHealth h;
  for (std::size_t i = 0; i < fluid_.size(); ++i) h.volume += fluid_.m[i] / fluid_.rho[i];
  guard_.set_initial_volume(h.volume);
  next_dt_ = choose_dt();
}

SphSimulation::~SphSimulation() = default;

double SphSimulation::paddle_position() const { return paddle_x_; }

void SphSimulation::sort_particles() {
  fluid_grid_.sort(fluid_.x, fluid_.y, order_);
  fluid_.permute(order_, scratch_);
  if (paddle_) {
    wall_grid_.sort(walls_.x, walls_.y, order_);
    walls_.permute(order_, scratch_);
  }
}

void SphSimulation::evaluate_rates() {
  const auto& o = scene_.sph;
  for (std::size_t i = 0; i < fluid_.size(); ++i) {
    fluid_.p[i] = terms::pressure(fluid_.rho[i], rp_.rho0, rp_.c0_sq);
    fluid_.V[i] = fluid_.m[i] / fluid_.rho[i];
  }
  extremes_ = with_kernel(o.kernel, numerics_.h, [&](const auto& K) {
    update_wall_pressure(walls_, fluid_, fluid_grid_, K, rp_, paddle_a_,
                         o.wall == WallCondition::no_slip);
    const bool laminar = o.laminar_viscosity;
    ParticleShifts* shifts = o.shifting == SphShifting::lind ? &shifts_ : nullptr;
    const double inv_w_dx = 1.0 / K.W(numerics_.dx);
    const bool antuono = o.diffusion == SphDiffusion::antuono;
    const CorrectionMatrices* L = o.kernel_correction ? &correction_ : nullptr;
    if (o.kernel_correction || antuono)
      compute_moment_corrections(fluid_, fluid_grid_, walls_, wall_grid_, K, o.kernel_correction ? &correction_ : nullptr,
                                 antuono ? &grad_x_ : nullptr, antuono ? &grad_y_ : nullptr);
    switch (o.diffusion) {
      case SphDiffusion::fourtakas:
        return fluid_rates_with(laminar, shifts, inv_w_dx, fluid_, fluid_grid_, walls_, wall_grid_, K,
                                FourtakasDiffusion{rp_.rho0 * rp_.gravity / rp_.c0_sq}, rp_, L);
      case SphDiffusion::antuono:
        return fluid_rates_with(laminar, shifts, inv_w_dx, fluid_, fluid_grid_, walls_, wall_grid_, K,
                                AntuonoDiffusion{grad_x_.data(), grad_y_.data()}, rp_, L);
      case SphDiffusion::none:
        break;
    }
    return fluid_rates_with(laminar, shifts, inv_w_dx, fluid_, fluid_grid_, walls_, wall_grid_, K,
                            NoDiffusion{}, rp_, L);
  });
}

double SphSimulation::choose_dt() const {
  const auto& o = scene_.sph;
  const double h = numerics_.h;
  double dt = o.cfl * 2.0 * h / (numerics_.c0 + extremes_.max_speed);
  if (extremes_.max_accel > 0) dt = std::min(dt, o.force_cfl * std::sqrt(h / extremes_.max_accel));
  if (numerics_.nu > 0) dt = std::min(dt, 0.05 * 2.0 * h * h / numerics_.nu);
  return dt;
}

std::optional<std::string> SphSimulation::step(double t_stop) {
  double dt = next_dt_;
  const double limit = std::min(scene_.time.end, t_stop);
  const bool lands = t_ + dt >= limit;
  if (lands) dt = std::max(limit - t_, 0.0);
  const double half = 0.5 * dt;
  FluidParticles& f = fluid_;
  const std::size_t n = f.size();
  const bool shifting = scene_.sph.shifting == SphShifting::lind;
  if (shifting) finish_particle_shifts(f, fluid_grid_, shift_params_, dt, shifts_);  // sums at x^n

  // Kick and drift; velocity and density predicted for the rate evaluation.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    f.vhx[i] = f.vx[i] + half * f.ax[i];
    f.vhy[i] = f.vy[i] + half * f.ay[i];
    f.rhoh[i] = f.rho[i] + half * f.drho[i];
    f.x[i] += dt * f.vhx[i];
    f.y[i] += dt * f.vhy[i];
    f.vx[i] = f.vhx[i] + half * f.ax[i];
    f.vy[i] = f.vhy[i] + half * f.ay[i];
    f.rho[i] = f.rhoh[i] + half * f.drho[i];
  }
  if (shifting) apply_particle_shifts(f, shifts_);
  t_ = lands ? limit : t_ + dt;
  if (paddle_) {
    const double x_new = paddle_->displacement(t_);
    paddle_v_ = paddle_->velocity(t_);
    paddle_a_ = paddle_->acceleration(t_);
    const double shift = x_new - paddle_x_;
    paddle_x_ = x_new;
    for (std::size_t i = 0; i < walls_.size(); ++i)
      if (walls_.motion[i] == WallMotion::paddle) {
        walls_.x[i] += shift;
        walls_.ux[i] = paddle_v_;
      }
  }
  sort_particles();
  evaluate_rates();

  // Second kick, fused with the guards' scan.
  const double rho0 = rp_.rho0, band = scene_.sph.max_density_deviation;
  std::size_t non_finite = 0, outside = 0, density_out = 0;
  double worst = 0, volume = 0;
#pragma omp parallel for schedule(static) reduction(+ : non_finite, outside, density_out, volume) \
    reduction(max : worst)
  for (std::size_t i = 0; i < n; ++i) {
    f.vx[i] = f.vhx[i] + half * f.ax[i];
    f.vy[i] = f.vhy[i] + half * f.ay[i];
    f.rho[i] = f.rhoh[i] + half * f.drho[i];
    f.p[i] = terms::pressure(f.rho[i], rho0, rp_.c0_sq);
    const bool finite = std::isfinite(f.x[i]) && std::isfinite(f.y[i]) && std::isfinite(f.vx[i]) &&
                        std::isfinite(f.vy[i]) && std::isfinite(f.rho[i]);
    non_finite += finite ? 0 : 1;
    outside += (finite && !guard_.inside(f.x[i], f.y[i])) ? 1 : 0;
    const double dev = std::abs(f.rho[i] / rho0 - 1.0);
    density_out += dev > band ? 1 : 0;
    worst = std::max(worst, dev);
    volume += f.m[i] / f.rho[i];
  }
  dt_ = dt;
  ++steps_;
  next_dt_ = choose_dt();
  StepHealth health{non_finite, outside, density_out, worst, volume};
  auto verdict = guard_.verdict(health, next_dt_);
  if (verdict && non_finite + outside + density_out > 0) *verdict += where_unstable();
  return verdict;
}

std::string SphSimulation::where_unstable() const {
  const auto& f = fluid_;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const bool finite = std::isfinite(f.x[i]) && std::isfinite(f.y[i]) && std::isfinite(f.vx[i]) &&
                        std::isfinite(f.vy[i]) && std::isfinite(f.rho[i]);
    if (finite && guard_.inside(f.x[i], f.y[i]) &&
        std::abs(f.rho[i] / rp_.rho0 - 1.0) <= scene_.sph.max_density_deviation)
      continue;
    return "; first: particle at (" + std::to_string(f.x[i]) + ", " + std::to_string(f.y[i]) +
           ") m, velocity (" + std::to_string(f.vx[i]) + ", " + std::to_string(f.vy[i]) +
           ") m/s, rho " + std::to_string(f.rho[i]) + " kg/m3";
  }
  return "";
}

Diagnostics SphSimulation::diagnostics() const {
  Diagnostics d;
  const auto& f = fluid_;
  double front = -1e300, v2max = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double v2 = f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i];
    d.fluid_amount += f.m[i] / f.rho[i];
    d.kinetic += 0.5 * f.m[i] * v2;
    d.potential += f.m[i] * numerics_.gravity * f.y[i];
    front = std::max(front, f.x[i]);
    v2max = std::max(v2max, v2);
  }
  d.front_x = front + 0.5 * numerics_.dx;
  d.max_speed = std::sqrt(v2max);
  return d;
}

}  // namespace tf::sph
