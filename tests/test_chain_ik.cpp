// Damped-least-squares numeric IK (thesis §5.2, erratum corrected): reachable
// targets converge, unreachable ones report failure, the output is always
// finite and inside the limits; stacked tasks; bad input.
#include "support/chains.hpp"

#include "legkit/chain/numeric_ik.hpp"

#include <doctest/doctest.h>

using namespace legkit;
using namespace legkit::testing;

namespace {

template <class Chain_>
void check_reachable(const ChainGeometry<Chain_, double>& g, const Vec<double, Chain_::dof>& seed,
                     int samples, double required_rate) {
  const Model<Chain_, double> model(g);
  Data<Chain_, double> data;
  std::mt19937 rng(2026);
  int converged = 0, iterations = 0, worst_iterations = 0;
  for (int n = 0; n < samples; ++n) {
    PoseTask<double> task;
    task.X_target = forward_kinematics(model, data, random_configuration(model, rng));
    const auto r = solve_ik(model, data, seed, IkOptions<double>{}, task);
    REQUIRE(detail::all_finite(r.q));
    REQUIRE(model.within_limits(r.q));
    if (r.ok()) {
      ++converged;
      // Converged means the FK of the answer really is at the target.
      const Pose<double> X = forward_kinematics(model, data, r.q);
      CHECK((X.p - task.X_target.p).norm() <= 1e-6);
      CHECK(rotation_error(task.X_target.R, X.R).norm() <= 1e-6);
    }
    iterations += r.iterations;
    worst_iterations = std::max(worst_iterations, r.iterations);
  }
  const double rate = double(converged) / samples;
  INFO("converged " << converged << " of " << samples << " (" << 100 * rate << " %), mean iterations "
                    << double(iterations) / samples << ", worst " << worst_iterations);
  CHECK(rate >= required_rate);
}

template <class Chain_>
void check_unreachable(const ChainGeometry<Chain_, double>& g, const Vec<double, Chain_::dof>& seed, int samples) {
  const Model<Chain_, double> model(g);
  Data<Chain_, double> data;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int failed = 0;
  for (int n = 0; n < samples; ++n) {
    // Targets 0.6 to 1.0 m from the base: beyond every leg's reach.
    Vec3<double> dir(u(rng), u(rng), u(rng));
    dir.normalize();
    PoseTask<double> task;
    task.X_target.p = dir * (0.6 + 0.4 * (u(rng) + 1) / 2);
    const auto r = solve_ik(model, data, seed, IkOptions<double>{}, task);
    REQUIRE(detail::all_finite(r.q));
    REQUIRE(model.within_limits(r.q));
    REQUIRE(detail::is_finite(r.position_error));
    failed += r.status != IkStatus::converged;
  }
  CHECK(failed == samples);
}

}  // namespace

TEST_CASE("Numeric IK: 10^4 reachable FUmanoid sole poses from the nominal stance converge (>= 99.9 %)") {
  check_reachable(fumanoid::leg_geometry<double>(fumanoid::Side::left), fumanoid::nominal_stance<double>(), 10000, 0.999);
}

TEST_CASE("Numeric IK: reachable poses of the standard 6-DoF leg converge (>= 99.9 %)") {
  Vec<double, 6> seed;
  seed << 0, 0, -0.4, 0.8, -0.4, 0;
  check_reachable(six_dof_leg_geometry(), seed, 10000, 0.999);
}

TEST_CASE("Numeric IK: 10^4 unreachable targets all fail, finite and inside the limits") {
  check_unreachable(fumanoid::leg_geometry<double>(fumanoid::Side::right), fumanoid::nominal_stance<double>(), 10000);
  Vec<double, 6> seed;
  seed << 0, 0, -0.4, 0.8, -0.4, 0;
  check_unreachable(six_dof_leg_geometry(), seed, 2000);
}

TEST_CASE_TEMPLATE("Numeric IK: NaN or infinite seed or target is invalid input, output stays safe", S, float, double) {
  const Model<fumanoid::LegChain, S> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  Data<fumanoid::LegChain, S> data;
  const auto seed = fumanoid::nominal_stance<S>();
  for (S bad : {std::numeric_limits<S>::quiet_NaN(), std::numeric_limits<S>::infinity()}) {
    PoseTask<S> task;
    task.X_target = forward_kinematics(model, data, seed);
    task.X_target.p.y() = bad;
    auto r = solve_ik(model, data, seed, IkOptions<S>{}, task);
    CHECK(r.status == IkStatus::invalid_input);
    CHECK(detail::all_finite(r.q));
    CHECK(model.within_limits(r.q));
    auto bad_seed = seed;
    bad_seed(fumanoid::HIP_ROLL) = bad;
    task.X_target = forward_kinematics(model, data, seed);
    r = solve_ik(model, data, bad_seed, IkOptions<S>{}, task);
    CHECK(r.status == IkStatus::invalid_input);
    CHECK(detail::all_finite(r.q));
    CHECK(model.within_limits(r.q));
  }
}

TEST_CASE_TEMPLATE("Numeric IK with stacked tasks: sole pose and CoM together", S, float, double) {
  // A leg whose base carries the rest of the robot: move the CoM over the
  // sole while the sole stays put (what a support leg does when swaying).
  auto g = fumanoid::leg_geometry<double>(fumanoid::Side::left);
  g.base = {3.6, {0.0, -0.05, 0.12}};  // upper body and the other leg, lumped (assumed)
  const Model<fumanoid::LegChain, S> model(g);
  Data<fumanoid::LegChain, S> data;
  const auto q0 = fumanoid::nominal_stance<S>();
  PoseTask<S> foot;
  foot.X_target = forward_kinematics(model, data, q0);
  const Vec3<S> c0 = center_of_mass(model, data);
  ComTask<S> com;
  com.p_target = c0 + Vec3<S>(S(0), S(0.02), S(-0.01));
  IkOptions<S> options;
  if constexpr (std::is_same_v<S, float>) {
    options.tolerance_position = S(2e-5);
    options.tolerance_rotation = S(1e-4);
  }
  options.max_iterations = 200;
  // The CoM is given in the base frame: the foot task keeps the sole, the
  // base (torso) cannot move, so only a compatible CoM target is reachable:
  // take one produced by a known configuration.
  auto q1 = q0;
  q1(fumanoid::HIP_ROLL) = S(0.1);
  q1(fumanoid::FOOT_ROLL) = S(-0.1);
  q1(fumanoid::KNEE_TOP) = S(-0.6);
  forward_kinematics(model, data, q1);
  foot.X_target = data.X_BaseTip();
  com.p_target = center_of_mass(model, data);
  const auto r = solve_ik(model, data, q0, options, foot, com);
  INFO(to_string(r.status) << " after " << r.iterations << " iterations, errors " << r.position_error << " m, "
                           << r.rotation_error << " rad");
  CHECK(r.ok());
  forward_kinematics(model, data, r.q);
  CHECK(static_cast<double>((center_of_mass(model, data) - com.p_target).norm()) <= static_cast<double>(options.tolerance_position));
}

TEST_CASE("Numeric IK respects tight joint limits and reports when they hold it back") {
  auto g = fumanoid::leg_geometry<double>(fumanoid::Side::left);
  g.joints[0].limits = {-0.1, 0.1};  // HIP_YAW nearly locked
  const Model<fumanoid::LegChain, double> model(g);
  Data<fumanoid::LegChain, double> data;
  auto q = fumanoid::nominal_stance<double>();
  q(fumanoid::HIP_YAW) = 0.5;  // outside the new limits: FK is still defined
  PoseTask<double> task;
  task.X_target = forward_kinematics(model, data, q);
  const auto r = solve_ik(model, data, fumanoid::nominal_stance<double>(), IkOptions<double>{}, task);
  CHECK(r.status != IkStatus::converged);
  CHECK(model.within_limits(r.q));
  CHECK(r.q(fumanoid::HIP_YAW) == doctest::Approx(0.1));
}

TEST_CASE("Numeric IK with locked joints keeps them at the seed (the walker's HIP_PITCH and FOOT_PITCH)") {
  const Model<fumanoid::LegChain, double> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  Data<fumanoid::LegChain, double> data;
  IkOptions<double> options;
  options.locked = (1ull << fumanoid::HIP_PITCH) | (1ull << fumanoid::FOOT_PITCH);
  std::mt19937 rng(99);
  int converged = 0;
  for (int n = 0; n < 1000; ++n) {
    auto q = random_configuration(model, rng);
    q(fumanoid::HIP_PITCH) = 0;
    q(fumanoid::FOOT_PITCH) = 0;
    PoseTask<double> task;
    task.X_target = forward_kinematics(model, data, q);
    const auto r = solve_ik(model, data, fumanoid::nominal_stance<double>(), options, task);
    CHECK(r.q(fumanoid::HIP_PITCH) == 0.0);
    CHECK(r.q(fumanoid::FOOT_PITCH) == 0.0);
    converged += r.ok();
  }
  INFO("converged " << converged << " of 1000");
  CHECK(converged >= 999);
}

TEST_CASE("Numeric IK tells unreachable from stuck: beyond the reach is out_of_reach, without a descent") {
  const Model<fumanoid::LegChain, double> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  Data<fumanoid::LegChain, double> data;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    Vec3<double> dir(u(rng), u(rng), u(rng));
    dir.normalize();
    PoseTask<double> task;
    task.X_target.p = model.joints[0].p0 + dir * (detail::reach_bound(model) * (1.01 + 0.5 * std::abs(u(rng))));
    const auto r = solve_ik(model, data, fumanoid::nominal_stance<double>(), IkOptions<double>{}, task);
    CHECK(r.status == IkStatus::out_of_reach);
    CHECK(r.iterations == 0);
    CHECK(model.within_limits(r.q));
  }
  // The bound is a bound: no configuration inside the limits reaches past it.
  for (int n = 0; n < 2000; ++n) {
    Vec<double, fumanoid::LEG_DOF> q;
    for (int k = 0; k < fumanoid::LEG_DOF; ++k) q(k) = std::uniform_real_distribution<double>(model.q_lower(k), model.q_upper(k))(rng);
    CHECK((forward_kinematics(model, data, q).p - model.joints[0].p0).norm() <= detail::reach_bound(model));
  }
}

TEST_CASE_TEMPLATE("The reach bound holds on chains of every joint kind: no configuration reaches past it, so a reachable "
                   "target is never out_of_reach", S, float, double) {
  // The synthetic chain (support/chains.hpp): revolute, prismatic, DH rows, parallelogram bars, fixed joints,
  // rotated placements; prismatic travel ±1.5 m (its limits).
  double closest = 0;  // the largest share of the bound a tip reached
  for (unsigned geometry = 1; geometry <= 10; ++geometry) {
    const Model<SyntheticChain, S> model(synthetic_geometry(geometry));
    Data<SyntheticChain, S> data;
    const S reach = detail::reach_bound(model);
    REQUIRE(detail::is_finite(reach));
    std::mt19937 rng(300 + geometry);
    IkOptions<S> o;
    o.restarts = 0;
    o.max_iterations = 5;  // the status of interest is decided before any descent
    S farthest(0);
    for (int n = 0; n < 500; ++n) {
      const auto q = random_configuration(model, rng);
      PoseTask<S> task;
      task.X_target = forward_kinematics(model, data, q);
      const S r = (task.X_target.p - model.joints[0].p0).norm();
      farthest = r > farthest ? r : farthest;
      REQUIRE(r <= reach);
      CHECK(solve_ik(model, data, random_configuration(model, rng), o, task).status != IkStatus::out_of_reach);
    }
    INFO("geometry " << geometry << ": farthest tip " << farthest << " m of the bound " << reach << " m");
    CHECK(farthest > S(0.2) * reach);  // the configurations explore the chain, the bound is not vacuous
    closest = std::max(closest, double(farthest / reach));
  }
  MESSAGE("10 synthetic chains, 500 configurations each: the farthest tip reached ", 100.0 * closest, " % of the bound");
}

TEST_CASE("Numeric IK: a target held back by a limit is joint_limit, not singular") {
  auto g = fumanoid::leg_geometry<double>(fumanoid::Side::left);
  g.joints[0].limits = {-0.1, 0.1};  // HIP_YAW nearly locked
  const Model<fumanoid::LegChain, double> model(g);
  Data<fumanoid::LegChain, double> data;
  auto q = fumanoid::nominal_stance<double>();
  q(fumanoid::HIP_YAW) = 0.5;
  PoseTask<double> task;
  task.X_target = forward_kinematics(model, data, q);
  IkOptions<double> o;
  o.restarts = 0;
  const auto r = solve_ik(model, data, fumanoid::nominal_stance<double>(), o, task);
  CHECK(r.status == IkStatus::joint_limit);
  CHECK(std::string(to_string(r.status)) == "held by joint limits");
}

TEST_CASE("Numeric IK with an unbounded joint (±inf limits): finite q, no NaN error taken for 0 (issue 13, finding 4)") {
  auto g = fumanoid::leg_geometry<double>(fumanoid::Side::left);
  const double inf = std::numeric_limits<double>::infinity();
  g.joints[0].limits = {-inf, inf};
  g.joints[2].limits = {-inf, 1.2};
  const Model<fumanoid::LegChain, double> model(g);
  Data<fumanoid::LegChain, double> data;
  Vec<double, fumanoid::LEG_DOF> nan_seed = Vec<double, fumanoid::LEG_DOF>::Constant(std::numeric_limits<double>::quiet_NaN());
  CHECK(detail::all_finite(model.clamp(nan_seed)));
  std::mt19937 rng(19);
  int converged = 0;
  for (int n = 0; n < 200; ++n) {
    auto q = fumanoid::nominal_stance<double>();
    q(fumanoid::HIP_YAW) = std::uniform_real_distribution<double>(-0.8, 0.8)(rng);
    PoseTask<double> task;
    task.X_target = forward_kinematics(model, data, q);
    const auto r = solve_ik(model, data, Vec<double, fumanoid::LEG_DOF>::Zero(), IkOptions<double>{}, task);
    REQUIRE(detail::all_finite(r.q));
    REQUIRE(detail::is_finite(r.position_error));
    converged += r.ok();
    if (r.ok()) CHECK((forward_kinematics(model, data, r.q).p - task.X_target.p).norm() <= 1e-6);
  }
  CHECK(converged >= 190);
  // The spread seeds of the restarts are finite too.
  for (int k = 0; k < 8; ++k) CHECK(detail::all_finite(detail::spread_seed(model, k)));
}
