// The contact-edge term: hydrostatic water is at rest at the shoreline.
#include <gtest/gtest.h>

#include "pfem/fic_terms.hpp"

namespace tf::pfem {
namespace {

// One fluid node over two bed nodes of a 1:50 beach, both of its edges free surface meeting
// the bed (the shoreline triangle), with the hydrostatic pressure rho g (1 - y) of still water
// at y = 1. The force on the fluid node, m rho g + A pbar grad N (v_n = 0), plus the contact
// terms of its two edges is the integral of N (rho g - grad p) = 0.
TEST(ContactEdge, HydrostaticShorelineIsAtRest) {
  const FluidConstants f;
  const std::array<Vec2, 3> x{Vec2(95.0, 0.9), Vec2(95.2, 0.904), Vec2(95.05, 1.0)};  // bed, bed, fluid
  const P1Triangle e(x[0], x[1], x[2]);
  ASSERT_GT(e.area, 0.0);
  std::array<double, 3> p{};
  for (int k = 0; k < 3; ++k) p[k] = f.rho * -f.g.y() * (1.0 - x[k].y());
  LocalMatrix K;
  std::array<Vec2, 3> rhs;
  const std::array<Vec2, 3> zero{Vec2::Zero(), Vec2::Zero(), Vec2::Zero()};
  momentum_terms(e, {zero, zero, 0.01}, p, f, K, rhs);
  const double weight = e.area / 3.0 * f.rho * -f.g.y();
  // Traction-free form: the fluid node is pushed out across its edges to the bed nodes by
  // the integral of N p n, (l / 6) p_bed n on each edge (p = 0 at the fluid node).
  Vec2 push = Vec2::Zero();
  for (const int b : {0, 1}) {
    const Vec2 edge = x[b] - x[2];
    Vec2 n(edge.y(), -edge.x());
    n.normalize();
    if (n.dot(x[1 - b] - x[2]) > 0) n = -n;  // outward
    push += edge.norm() * p[b] / 6.0 * n;
  }
  EXPECT_NEAR((rhs[2] - push).norm(), 0.0, 1e-9 * weight);
  EXPECT_GT(push.norm(), 0.5 * weight);  // no small effect: more than half the node's weight
  contact_edge_terms(e, 0, x, p, rhs);  // edge (1, 2)
  contact_edge_terms(e, 1, x, p, rhs);  // edge (2, 0)
  EXPECT_NEAR(rhs[2].norm(), 0.0, 1e-9 * weight);
}

// A contact edge facing down (a void under the water at a wall's foot) keeps the traction-free
// form: the term adds nothing.
TEST(ContactEdge, ASurfaceFacingDownIsLeftTractionFree) {
  const std::array<Vec2, 3> x{Vec2(0.0, 0.1), Vec2(0.0, 0.0), Vec2(0.1, 0.05)};  // wall, wall, fluid
  const P1Triangle e(x[0], x[1], x[2]);
  ASSERT_GT(e.area, 0.0);
  std::array<Vec2, 3> rhs{Vec2(1, 2), Vec2(3, 4), Vec2(5, 6)};
  const std::array<Vec2, 3> before = rhs;
  contact_edge_terms(e, 0, x, {1000.0, 2000.0, 0.0}, rhs);  // edge (1, 2): outward normal down
  for (int a = 0; a < 3; ++a) EXPECT_EQ(rhs[a], before[a]);
}

}  // namespace
}  // namespace tf::pfem
