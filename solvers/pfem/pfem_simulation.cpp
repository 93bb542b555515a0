#include "pfem/pfem_simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/waves/paddle_law.hpp"
#include "pfem/mesh_fitness.hpp"
#include "pfem/p1_triangle.hpp"

namespace tf::pfem {
namespace {

class Stopwatch {
public:
  explicit Stopwatch(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

template <class T>
std::array<T, 3> gather(const std::vector<T>& field, const Triangle& t) {
  return {field[t[0]], field[t[1]], field[t[2]]};
}

double mean_edge(const std::array<Vec2, 3>& x) {
  return ((x[1] - x[0]).norm() + (x[2] - x[1]).norm() + (x[0] - x[2]).norm()) / 3.0;
}

}  // namespace

PfemSimulation::PfemSimulation(const Scene& scene, std::unique_ptr<PaddleLaw> paddle, int threads)
    : scene_(scene), paddle_(std::move(paddle)), h_(scene.dx), t_(scene.time.start), stall_(scene.pfem.stall_steps),
      threads_(std::max(1, threads)) {
  fluid_.rho = scene.fluid.rho;
  fluid_.mu = scene.fluid.mu;
  fluid_.bulk = scene.pfem.bulk_modulus;
  fluid_.g = Vec2(0, -scene.fluid.gravity);
  alpha_.alpha = scene.pfem.alpha_shape;
  Eigen::setNbThreads(threads_);  // Eigen's sparse products follow the element loops
  pressure_solver_ = make_spd_solver(scene.pfem.linear_solver);
  nodes_ = generate_nodes(scene, paddle_x());
  place_walls(t_, nodes_);
  remesh();
  area0_ = mesh_area(mesh_.triangles, nodes_.x);
  remesh_area_change_ = 0;
  dt_cap_ = scene.pfem.dt_max;
}

PfemSimulation::~PfemSimulation() = default;

void PfemSimulation::place_walls(double t, NodeSet& nodes) const {
  const double X = paddle_ ? paddle_->displacement(t) : 0.0;
  const double V = paddle_ ? paddle_->velocity(t) : 0.0;
  const double A = paddle_ ? paddle_->acceleration(t) : 0.0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes.kind[i] == NodeKind::paddle) {
      nodes.x[i].x() = X;
      nodes.v[i] = Vec2(V, 0);
      nodes.a[i] = Vec2(A, 0);
    } else if (nodes.is_wall(i)) {
      nodes.v[i] = Vec2::Zero();
      nodes.a[i] = Vec2::Zero();
    }
  }
}

double PfemSimulation::paddle_x() const { return paddle_ ? paddle_->displacement(t_) : 0.0; }

bool PfemSimulation::outside_water_domain(const Vec2& x, double paddle_at) const {
  const Flume& f = scene_.flume;
  if (x.x() < paddle_at || x.x() < f.x_begin() || x.x() > f.x_end()) return true;
  if (x.y() < f.bed_y(x.x())) return true;
  return std::any_of(scene_.obstacles.begin(), scene_.obstacles.end(),
                     [&](const Obstacle& o) { return inside_polygon(o.vertices, x); });
}

void PfemSimulation::remesh() {
  Stopwatch watch(cost_.remesh);
  const bool first = mesh_.triangles.empty();
  const double area_old = first ? 0.0 : mesh_area(mesh_.triangles, nodes_.x);
  std::vector<std::uint64_t> previous_edges;
  std::optional<PreviousDomain> previous_domain;
  bool renumbered = false;
  if (!first) {
    if (scene_.pfem.contact_gap > 0) previous_domain.emplace(mesh_.triangles, nodes_.x, h_, scene_.pfem.contact_gap * h_);
    const double X = paddle_x();  // once: a focused or solitary paddle law is costly to evaluate
    const RegularisationCount count =
        regularise_nodes(nodes_, mesh_, h_, regularisation_, [&](const Vec2& x) { return outside_water_domain(x, X); });
    previous_edges = sorted_edges(mesh_.triangles, count.new_index);
    renumbered = count.removed > 0 || count.inserted > 0;
  }
  const std::size_t n = nodes_.size();
  wall_.resize(n);
  for (std::size_t i = 0; i < n; ++i) wall_[i] = nodes_.is_wall(i);
  const std::vector<Triangle> delaunay = delaunay_triangles(nodes_.x);
  nodes_.wet = wet_walls(delaunay, wall_, nodes_.surface, nodes_.wet);
  const NodeFlags flags{wall_, nodes_.surface, nodes_.wet, previous_edges,
                        previous_domain ? &*previous_domain : nullptr, scene_.pfem.contact_gap_walls};
  mesh_ = build_fluid_mesh(alpha_filter(delaunay, nodes_.x, nodes_.v, flags, h_, alpha_), wall_);
  for (std::size_t i = 0; i < n; ++i) {
    nodes_.surface[i] = !wall_[i] && (mesh_.free_surface[i] || !mesh_.in_mesh[i]);
    nodes_.wet[i] = wall_[i] && mesh_.in_mesh[i];
  }
  around_ = node_triangles(mesh_.triangles, n);
  pressure_pattern_current_ = false;
  if (first || renumbered) factor_age_ = -1;
  remesh_area_change_ = first ? 0.0 : mesh_area(mesh_.triangles, nodes_.x) - area_old;
  remesh_area_change_total_ += remesh_area_change_;
  x_remeshed_ = nodes_.x;
  ++remeshes_;
}

void PfemSimulation::prepare_pressure_system() {
  if (pressure_pattern_current_) return;
  Stopwatch watch(cost_.remesh);
  patches_ = node_patches(mesh_.triangles, around_, mesh_.free_velocity(wall_));
  pressure_pattern_ = SparsePattern(mesh_.triangles, around_, patches_);
  pressure_solver_->analyze(pressure_pattern_.zero_matrix());
  pressure_pattern_current_ = true;
}

bool PfemSimulation::mesh_needs_rebuild() const {
  if (scene_.pfem.remesh == RemeshPolicy::every_step) return true;
  const NodeFlags flags{wall_, nodes_.surface, nodes_.wet};
  if (!mesh_still_fit(mesh_.triangles, nodes_.x, x_remeshed_, flags, h_, alpha_, scene_.pfem.remesh_displacement))
    return true;
  const double X = paddle_x();
  const auto remove =
      plan_removal(nodes_, mesh_, h_, regularisation_, [&](const Vec2& x) { return outside_water_domain(x, X); }).remove;
  return std::find(remove.begin(), remove.end(), 1) != remove.end();
}

double PfemSimulation::allowed_dt() const {
  double vmax = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) vmax = std::max(vmax, nodes_.v[i].norm());
  double dt = scene_.pfem.dt_max;
  if (vmax > 0) dt = std::min(dt, scene_.pfem.courant * h_ / vmax);
  return std::min(dt, scene_.time.end - t_);
}

bool PfemSimulation::iterate(double dt) {
  const PfemOptions& o = scene_.pfem;
  const std::size_t n = nodes_.size();
  const std::size_t ne = mesh_.triangles.size();
  const std::vector<Vec2> x_n = nodes_.x, v_n = nodes_.v, a_n = nodes_.a;
  const double theta = o.theta;
  const std::vector<double> p_n = nodes_.p;
  place_walls(t_ + dt, nodes_);
  const std::vector<std::uint8_t> free_v = mesh_.free_velocity(wall_);
  std::vector<std::uint8_t> fixed_p(n);
  for (std::size_t i = 0; i < n; ++i) {
    fixed_p[i] = !mesh_.in_mesh[i];
    if (free_v[i]) {  // the first guess is the explicit step v_n + dt a_n: the same fixed point, nearer to it
      nodes_.v[i] = v_n[i] + dt * a_n[i];
      nodes_.x[i] = x_n[i] + 0.5 * dt * (v_n[i] + nodes_.v[i]);
    } else if (!wall_[i]) {
      nodes_.v[i] = v_n[i] + dt * fluid_.g;  // isolated: ballistic
    }
    if (fixed_p[i]) nodes_.p[i] = 0;
  }
  std::vector<P1Triangle> geo(ne);
  std::vector<double> h_e(ne);
  std::vector<LocalMatrix> local(ne);
  std::vector<std::array<Vec2, 3>> rhs_v(ne);
  std::vector<std::array<double, 3>> rhs_p(ne);
  Eigen::MatrixXd dV(static_cast<Eigen::Index>(n), 2), dP(static_cast<Eigen::Index>(n), 1);
  std::vector<double> momentum_diagonal;
  // Floors of ||v|| and ||p|| for water at rest: the step's gravity kick g dt and the
  // hydrostatic pressure of one spacing, per node.
  const double root_n = std::sqrt(static_cast<double>(n));
  const double v_floor = o.velocity_tolerance * root_n * scene_.fluid.gravity * dt;
  const double p_floor = o.pressure_tolerance * root_n * fluid_.rho * scene_.fluid.gravity * h_;
  // Modified Newton on the residuals: the matrices are assembled and factorised at the first
  // iteration only; every iteration solves for the correction of its current residuals (zero
  // at the fixed unknowns), so the fixed point is the same. With factorisation_reuse the
  // pressure system keeps an earlier step's factorisation while the nodes and the fixed
  // pressures are those it was built with and dt is within a factor 2 of its dt (J is
  // nearly linear in dt there; not so where the compressibility M / (K dt) takes over, as in a
  // last sliver of a step), and is factorised afresh (max_iterations more) when that has not
  // converged within kStaleIterations.
  const bool reuse = factor_age_ >= 0 && factor_age_ <= o.factorisation_reuse && fixed_p == factor_fixed_p_ &&
                     dt >= 0.5 * factor_dt_ && dt <= 2.0 * factor_dt_;
  const int factorise_at = reuse ? kStaleIterations + 1 : 1;  // the iteration that factorises the pressure
  for (int it = 1; it < factorise_at + o.max_iterations; ++it) {
    ++total_iterations_;
    const bool factorise = it == 1;
    const bool factorise_pressure = it == factorise_at;
    Eigen::MatrixXd Rv = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), 2);
    {
      Stopwatch watch(cost_.assembly);
#pragma omp parallel for schedule(static) num_threads(threads_)
      for (std::size_t e = 0; e < ne; ++e) {
        const Triangle& t = mesh_.triangles[e];
        const auto xe = gather(nodes_.x, t);
        const auto pe = gather(nodes_.p, t);
        const auto ve = gather(nodes_.v, t);
        geo[e] = P1Triangle(xe[0], xe[1], xe[2]);
        h_e[e] = mean_edge(xe);
        momentum_terms(geo[e], {gather(v_n, t), gather(a_n, t), dt, theta}, pe, fluid_, local[e], rhs_v[e]);
        for (int k = 0; k < 3; ++k)
          if ((mesh_.surface_edge_mask[e] & (1u << k)) && wall_[t[(k + 1) % 3]] != wall_[t[(k + 2) % 3]])
            contact_edge_terms(geo[e], k, xe, pe, rhs_v[e]);
        for (int i = 0; i < 3; ++i)  // the element's residual at the current velocities
          for (int j = 0; j < 3; ++j) rhs_v[e][i] -= local[e][3 * i + j] * ve[j];
      }
      for (std::size_t e = 0; e < ne; ++e)
        for (int k = 0; k < 3; ++k) {
          Rv(mesh_.triangles[e][k], 0) += rhs_v[e][k].x();
          Rv(mesh_.triangles[e][k], 1) += rhs_v[e][k].y();
        }
      for (std::size_t i = 0; i < n; ++i)
        if (!free_v[i]) Rv.row(static_cast<Eigen::Index>(i)).setZero();
    }
    {
      // The momentum correction dv = Rv / diag(A): A = rho M / (theta dt) + mu L is diagonal to
      // within mu theta dt / (rho h^2) (1e-5 for water), so each iteration is a Jacobi step of
      // the momentum folded into the outer iterations, at the same fixed point.
      Stopwatch watch(cost_.solve);
      if (factorise) momentum_diagonal = assembled_diagonal(mesh_.triangles, local, n);
      for (std::size_t i = 0; i < n; ++i) {
        const auto r = static_cast<Eigen::Index>(i);
        dV.row(r) = free_v[i] ? Eigen::RowVector2d(Rv.row(r) / momentum_diagonal[i]) : Eigen::RowVector2d::Zero();
      }
    }
    double dv2 = 0, v2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 dv(dV(static_cast<Eigen::Index>(i), 0), dV(static_cast<Eigen::Index>(i), 1));
      nodes_.v[i] += dv;
      dv2 += dv.squaredNorm();
      v2 += nodes_.v[i].squaredNorm();
    }
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), 1);
    {
      Stopwatch watch(cost_.assembly);
#pragma omp parallel for schedule(static) num_threads(threads_)
      for (std::size_t e = 0; e < ne; ++e) {
        const Triangle& t = mesh_.triangles[e];
        const double tau = continuity_terms(geo[e], h_e[e], gather(nodes_.v, t), gather(a_n, t), gather(nodes_.p, t),
                                            gather(p_n, t), dt, fluid_, local[e], rhs_p[e]);
        for (int k = 0; k < 3; ++k) {
          if (!(mesh_.surface_edge_mask[e] & (1u << k))) continue;
          const std::array<std::uint8_t, 3> fluid{!wall_[t[0]], !wall_[t[1]], !wall_[t[2]]};
          free_surface_terms(geo[e], k, tau, gather(nodes_.x, t), gather(nodes_.p, t), fluid, local[e], rhs_p[e]);
        }
      }
      for (std::size_t e = 0; e < ne; ++e)
        for (int k = 0; k < 3; ++k) R(mesh_.triangles[e][k], 0) -= rhs_p[e][k];
      for (std::size_t i = 0; i < n; ++i)
        if (fixed_p[i]) R(static_cast<Eigen::Index>(i), 0) = 0;
    }
    try {
      if (factorise_pressure) {
        prepare_pressure_system();
        SparseMatrix J = pressure_pattern_.zero_matrix();
        {
          Stopwatch watch(cost_.assembly);
          std::vector<double> schur(pressure_pattern_.extra_offset(patches_.size()));
#pragma omp parallel num_threads(threads_)
          {
            std::vector<Vec2> d;  // per-thread scratch
#pragma omp for schedule(static)
            for (std::size_t c = 0; c < patches_.size(); ++c) {
              const auto patch = patches_[c];
              const std::size_t m = patch.size();
              schur_block(patch, around_[static_cast<std::size_t>(patch[0])], mesh_.triangles, geo, theta * dt, fluid_,
                          std::span<double>(schur).subspan(pressure_pattern_.extra_offset(c), m * m), d);
            }
          }
          pressure_pattern_.scatter(local, J);
          pressure_pattern_.scatter_extra(schur, J);
          fix_unknowns(J, fixed_p);
        }
        Stopwatch watch(cost_.solve);
        ++factorisations_;
        pressure_solver_->factorize(J);  // a throw fails the step, and step() drops the factorisation
        factor_matrix_ = std::move(J);
        factor_age_ = 0;
        factor_fixed_p_ = fixed_p;
        factor_dt_ = dt;
      }
      Stopwatch watch(cost_.solve);
      dP.setZero();
      pressure_solver_->solve(R, dP);
      if (factor_dt_ != dt) dP *= factor_dt_ / dt;  // J = tau L + theta dt D M^-1 D^T + ...: about linear in dt
    } catch (const std::runtime_error&) {
      return false;
    }
    double dp2 = 0, p2 = 0;
    bool finite = true;
    for (std::size_t i = 0; i < n; ++i) {
      nodes_.p[i] += dP(static_cast<Eigen::Index>(i), 0);
      dp2 += dP(static_cast<Eigen::Index>(i), 0) * dP(static_cast<Eigen::Index>(i), 0);
      p2 += nodes_.p[i] * nodes_.p[i];
      if (!wall_[i]) nodes_.x[i] = x_n[i] + 0.5 * dt * (v_n[i] + nodes_.v[i]);
      finite = finite && std::isfinite(nodes_.p[i]) && nodes_.v[i].allFinite() && nodes_.x[i].allFinite();
    }
    if (!finite) return false;
    if (it >= 2 && std::sqrt(dv2) <= o.velocity_tolerance * std::sqrt(v2) + v_floor &&
        std::sqrt(dp2) <= o.pressure_tolerance * std::sqrt(p2) + p_floor) {
      for (std::size_t i = 0; i < n; ++i)  // wall nodes: their law's, set by place_walls
        if (!wall_[i])
          nodes_.a[i] = mesh_.in_mesh[i] ? theta_rule_acceleration(nodes_.v[i], v_n[i], a_n[i], dt, theta) : fluid_.g;
      last_iterations_ = it;
      return true;
    }
  }
  return false;
}

std::optional<std::string> PfemSimulation::step() {
  if (mesh_needs_rebuild()) remesh();
  const double allowed = allowed_dt();
  double dt = std::min(dt_cap_, allowed);  // dt_cap_: a retried step's dt, growing back by 1.25 a step
  const NodeSet saved = nodes_;
  bool retried = false;
  while (!iterate(dt)) {
    nodes_ = saved;
    factor_age_ = -1;  // the retry factorises afresh
    ++retries_;
    retried = true;
    dt *= 0.5;
    if (dt < scene_.pfem.dt_floor) {
      std::ostringstream why;
      why << "the velocity-pressure iteration did not converge in " << scene_.pfem.max_iterations
          << " iterations down to the dt floor " << scene_.pfem.dt_floor << " s";
      return why.str();
    }
  }
  t_ += dt;
  dt_ = dt;
  ++steps_;
  if (factor_age_ >= 0) ++factor_age_;
  dt_cap_ = retried ? dt : std::min(scene_.pfem.dt_max, 1.25 * dt_cap_);
  stall_.record(dt, allowed);
  return check_guards();
}

std::optional<std::string> PfemSimulation::check_guards() const {
  const Flume& f = scene_.flume;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (!nodes_.x[i].allFinite() || !nodes_.v[i].allFinite() || !std::isfinite(nodes_.p[i]))
      return "NaN in the nodal solution";
    if (wall_[i]) continue;
    const Vec2& x = nodes_.x[i];
    const double xc = std::clamp(x.x(), f.x_begin(), f.x_end());
    if (x.x() < f.x_begin() - h_ || x.x() > f.x_end() + h_ || x.y() < f.bed_y(xc) - h_) {
      std::ostringstream why;
      why << "a fluid node left the flume at (" << x.x() << ", " << x.y() << ")";
      return why.str();
    }
  }
  const double drift = std::abs(mesh_area(mesh_.triangles, nodes_.x) / area0_ - 1.0);
  if (drift > scene_.pfem.max_area_drift) {
    std::ostringstream why;
    why << "fluid area drifted by " << drift * 100 << " % (max_area_drift " << scene_.pfem.max_area_drift * 100
        << " %)";
    return why.str();
  }
  return stall_.verdict();
}

}  // namespace tf::pfem
