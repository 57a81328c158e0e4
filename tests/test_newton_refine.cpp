// newton_refine (ik/newton_refine.hpp): Newton steps on an exact 6-DoF chain.
// Properties, on the OP3 leg and seeded random pitch-roll-yaw legs with 4 cm
// hip offsets, float and double: from a seed near a solution it converges
// quadratically to the tolerance; the postcondition that data holds the FK of
// the returned q (LegIk reuses it); data_current gives the same answer without
// the first FK; a seed far from any solution or a too large step is reported
// as not converged with q finite.
#include "legkit/ik/leg_ik_family.hpp"
#include "legkit/ik/newton_refine.hpp"
#include "legkit/robots/op3.hpp"

#include "support/chains.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace legkit;

namespace {

using RandomPitchRollYaw = Chain<Revolute<Axis::Y>, Revolute<Axis::X, -1>, Revolute<Axis::Z>, Revolute<Axis::Y, -1>,
                                 Revolute<Axis::Y>, Revolute<Axis::X>, Fixed>;

template <class S> S tol() { return std::is_same_v<S, float> ? S(2e-5) : S(1e-12); }

/// q uniform in the middle 80 % of the limits.
template <class C, class S> Vec<S, 6> random_q(const Model<C, S>& m, std::mt19937& rng) {
  Vec<S, 6> q;
  for (int k = 0; k < 6; ++k) {
    const S mid = S(0.5) * (m.q_lower(k) + m.q_upper(k)), half = S(0.4) * (m.q_upper(k) - m.q_lower(k));
    q(k) = std::uniform_real_distribution<S>(mid - half, mid + half)(rng);
  }
  return q;
}

/// data holds exactly the FK of q (newton_refine's postcondition).
template <class C, class S> bool holds_fk_of(const Model<C, S>& m, const Data<C, S>& data, const Vec<S, 6>& q) {
  Data<C, S> fresh;
  const Pose<S>& X = forward_kinematics(m, fresh, q);
  return data.X_BaseTip().p == X.p && data.X_BaseTip().R == X.R;
}

template <class C, class S> void check_refine(const Model<C, S>& m, std::mt19937& rng, int n) {
  Data<C, S> data, fresh;
  std::uniform_real_distribution<S> u(S(-1), S(1));
  int converged = 0, regular = 0;
  for (int t = 0; t < n; ++t) {
    const Vec<S, 6> q_true = random_q(m, rng);
    const Pose<S> X = forward_kinematics(m, data, q_true);
    Vec<S, 6> q = q_true;
    for (int k = 0; k < 6; ++k) q(k) += S(2e-3) * u(rng);  // a closed form's miss: ~1 mm at the sole
    NewtonOptions<S> o;
    o.tolerance_position = o.tolerance_rotation = tol<S>();
    // A near-singular pose (straight knee) may need more steps; count the regular ones.
    Mat<S, 6, 6> J;
    tip_jacobian(data, J);
    const bool well = J.jacobiSvd().singularValues()(5) > S(0.02);
    regular += well;
    const Vec<S, 6> q0 = q;
    const RefineResult<S> r = newton_refine(m, data, X, q, o);
    REQUIRE(detail::all_finite(q));
    CHECK(holds_fk_of(m, data, q));  // the postcondition
    const Pose<S>& Xq = forward_kinematics(m, fresh, q);
    if (!well) continue;
    CHECK(r.converged);
    converged += r.converged;
    CHECK(r.steps <= (std::is_same_v<S, float> ? 4 : 3));  // quadratic: 1e-3 -> 1e-6 -> 1e-12
    CHECK(r.position_error <= tol<S>());
    CHECK((Xq.p - X.p).norm() <= tol<S>());
    // data_current: the same steps and the same q without the first FK.
    Vec<S, 6> q2 = q0;
    forward_kinematics(m, data, q2);
    o.data_current = true;
    const RefineResult<S> r2 = newton_refine(m, data, X, q2, o);
    CHECK(r2.steps == r.steps);
    CHECK(q2 == q);
  }
  MESSAGE(converged << " of " << regular << " well-conditioned seeds converged (" << n << " in all)");
  CHECK(regular > n / 2);
}

}  // namespace

TEST_CASE_TEMPLATE("newton_refine converges from near seeds; data holds the FK of the q returned", S, float, double) {
  std::mt19937 rng(41);
  check_refine(Model<op3::LegChain, S>(op3::leg_geometry<S>(Side::left)), rng, 300);
  for (int leg = 0; leg < 5; ++leg) {
    const ChainGeometry<RandomPitchRollYaw, double> g = legkit::testing::random_leg<RandomPitchRollYaw>(rng, leg % 2 == 0);
    check_refine(Model<RandomPitchRollYaw, S>(g), rng, 200);
  }
}

TEST_CASE_TEMPLATE("newton_refine: a far seed or a step beyond max_step is not converged; q stays finite", S, float,
                   double) {
  const Model<op3::LegChain, S> m(op3::leg_geometry<S>(Side::left));
  Data<op3::LegChain, S> data;
  std::mt19937 rng(43);
  NewtonOptions<S> o;
  o.tolerance_position = o.tolerance_rotation = tol<S>();
  for (int t = 0; t < 100; ++t) {
    const Pose<S> X = forward_kinematics(m, data, random_q(m, rng));
    Vec<S, 6> q = random_q(m, rng);  // a seed unrelated to the target
    o.max_step = S(0.05);
    o.max_steps = 8;
    const RefineResult<S> r = newton_refine(m, data, X, q, o);
    CHECK(detail::all_finite(q));
    CHECK(holds_fk_of(m, data, q));  // also where it stopped early: LegIk's FK cache relies on it
    if (r.converged) {  // only if the path stayed in small steps: then it is a real solution
      CHECK((forward_kinematics(m, data, q).p - X.p).norm() <= tol<S>());
    }
  }
  // Out of reach: 1 m below the hip. Never converged, q finite.
  Pose<S> far = forward_kinematics(m, data, Vec<S, 6>::Zero());
  far.p.z() -= S(1);
  Vec<S, 6> q = Vec<S, 6>::Zero();
  q(3) = S(0.3);
  o.max_step = S(0.2);
  const RefineResult<S> r = newton_refine(m, data, far, q, o);
  CHECK_FALSE(r.converged);
  CHECK(detail::all_finite(q));
  CHECK(holds_fk_of(m, data, q));
  CHECK(r.position_error > S(0.5));
  // max_steps = 0: the error of the seed, no step.
  Vec<S, 6> q0 = Vec<S, 6>::Zero();
  o.max_steps = 0;
  const RefineResult<S> r0 = newton_refine(m, data, far, q0, o);
  CHECK(r0.steps == 0);
  CHECK(q0 == Vec<S, 6>::Zero());
  CHECK(holds_fk_of(m, data, q0));
}

TEST_CASE_TEMPLATE("newton_refine with the default options converges to the FK's rounding level", S, float, double) {
  const Model<op3::LegChain, S> m(op3::leg_geometry<S>(Side::left));
  Data<op3::LegChain, S> data;
  std::mt19937 rng(44);
  const NewtonOptions<S> o;
  CHECK(o.tolerance_position == detail::leg_ik_tolerance<S>());
  int converged = 0;
  for (int t = 0; t < 100; ++t) {
    const Vec<S, 6> q_true = random_q(m, rng);
    const Pose<S> X = forward_kinematics(m, data, q_true);
    Vec<S, 6> q = q_true;
    q(3) += S(1e-3);
    const RefineResult<S> r = newton_refine(m, data, X, q, o);
    converged += r.converged;
    if (r.converged) CHECK(r.position_error <= o.tolerance_position);
  }
  CHECK(converged >= 95);
}
