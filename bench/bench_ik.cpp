// Geometric leg IK (ik/fumanoid_leg_ik.hpp, ik/six_dof_leg_ik.hpp, the OP3's
// closed form + exact-chain check) beside legkit's numeric IK and KDL's
// ChainIkSolverPos_LMA and ChainIkSolverPos_NR_JL, on the same 64 cycled
// reachable targets, numeric solvers from a warm seed (q + 0.05 rad). The
// generated LegIk<Chain, S> (ik/leg_ik.hpp) per family: the OP3 (hip axes
// 0.1 mm apart: closed form + Newton), the G1 (3 cm, tilted: closed form +
// target corrections + Newton), a random pitch-roll-yaw leg with 4 cm / 2 cm
// offsets, an exact yaw-roll-pitch leg, the FUmanoid; beside solve_ik and KDL
// LMA on the same chains and targets (q uniform in 80 % of the limits). KDL
// runs on its minimal chains (support/kdl_minimal.hpp: fixed placements folded
// into the segments, as a URDF parse gives), the peer at its best.
#include "support/kdl_minimal.hpp"

#include "support/chains.hpp"

#include "legkit/chain/numeric_ik.hpp"
#include "legkit/ik/leg_ik.hpp"
#include "legkit/robots/unitree_g1.hpp"
#include "legkit/ik/fumanoid_leg_ik.hpp"
#include "legkit/robots/op3.hpp"

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include <algorithm>
#include <random>
#include <vector>

using namespace legkit;
using namespace legkit::testing;

namespace {

constexpr int kTargets = 64;

/// Reachable configurations of each leg on its solver's default branch.
std::vector<Vec<double, 7>> fumanoid_configurations(fumanoid::Side side) {
  using namespace legkit::fumanoid;
  const fumanoid::LegIk<double> ik(side);
  std::mt19937 rng(71);
  std::vector<Vec<double, 7>> out;
  while (out.size() < kTargets) {
    Vec<double, 7> q = Vec<double, 7>::Zero();
    for (int k : {HIP_YAW, HIP_ROLL, KNEE_TOP, KNEE_BOTTOM})
      q(k) = std::uniform_real_distribution<double>(0.8 * ik.lower()(k), 0.8 * ik.upper()(k))(rng);
    q(FOOT_ROLL) = -q(HIP_ROLL);
    const double delta = q(KNEE_BOTTOM) - q(KNEE_TOP);
    if (delta > 0.2 && delta < 2.5) out.push_back(q);
  }
  return out;
}

std::vector<Vec<double, 6>> op3_configurations(op3::Side side) {
  op3::LegIk<double> ik(side);
  const auto& g = ik.closed_form().geometry();
  std::mt19937 rng(73);
  std::vector<Vec<double, 6>> out;
  while (out.size() < kTargets) {
    Vec<double, 6> q;
    for (int k = 0; k < 6; ++k)
      q(k) = std::uniform_real_distribution<double>(0.8 * ik.model().q_lower(k), 0.8 * ik.model().q_upper(k))(rng);
    const double knee = g.axis_sign[3] * q(op3::KNEE), ankle = g.axis_sign[4] * q(op3::ANK_PITCH);
    if (std::abs(q(op3::KNEE)) > 0.2 && g.thigh * std::cos(knee + ankle) + g.shank * std::cos(ankle) > 0.02)
      out.push_back(q);
  }
  return out;
}

template <class S> void BM_FumanoidGeometric(benchmark::State& state) {
  const fumanoid::LegIk<S> ik(fumanoid::Side::left);
  const Model<fumanoid::LegChain, double> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  Data<fumanoid::LegChain, double> data;
  std::vector<std::pair<Vec3<S>, S>> targets;
  for (const auto& q : fumanoid_configurations(fumanoid::Side::left))
    targets.emplace_back(forward_kinematics(model, data, q).p.template cast<S>(), S(q(fumanoid::HIP_YAW)));
  std::size_t i = 0, ok = 0;
  for (auto _ : state) {
    const auto& t = targets[i++ % kTargets];
    const auto r = ik.solve_torso(t.first, t.second);
    ok += r.ok();
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["success"] = double(ok) / double(i);
}

/// op3::LegIk; check: with check_on_chain (one FK on the exact chain, Newton steps if needed).
template <class S, bool check> void BM_Op3Geometric(benchmark::State& state) {
  op3::LegIk<S> ik(op3::Side::left);
  ik.check_on_chain = check;
  const Model<op3::LegChain, double> model(op3::leg_geometry<double>(op3::Side::left));
  Data<op3::LegChain, double> data;
  std::vector<Pose<S>> targets;
  for (const auto& q : op3_configurations(op3::Side::left))
    targets.push_back(forward_kinematics(model, data, q).template cast<S>());
  std::size_t i = 0, ok = 0;
  for (auto _ : state) {
    const auto r = ik.solve(targets[i++ % kTargets]);
    ok += r.ok();
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["success"] = double(ok) / double(i);
}

/// The closed form alone (no check on the exact chain), OP3 numbers.
template <class S> void BM_SixDofClosedForm(benchmark::State& state) {
  const SixDofLegIk<S> ik(op3::six_dof_geometry<S>(op3::Side::left));
  const Model<op3::LegChain, double> model(op3::leg_geometry<double>(op3::Side::left));
  Data<op3::LegChain, double> data;
  std::vector<Pose<S>> targets;
  for (const auto& q : op3_configurations(op3::Side::left))
    targets.push_back(forward_kinematics(model, data, q).template cast<S>());
  std::size_t i = 0;
  for (auto _ : state) {
    const auto r = ik.solve(targets[i++ % kTargets]);
    benchmark::DoNotOptimize(r.q.data());
  }
}

/// One walker frame: both legs.
void BM_FrameFumanoid(benchmark::State& state) {
  const fumanoid::LegIk<double> left(fumanoid::Side::left), right(fumanoid::Side::right);
  const double h = fumanoid::stance_height<double>();
  std::size_t i = 0;
  for (auto _ : state) {
    const double sway = 0.01 * double(i++ % kTargets) / kTargets;
    const auto l = left.solve_torso(Vec3<double>(0.02, 0.05 + sway, -h), 0.0);
    const auto r = right.solve_torso(Vec3<double>(-0.02, -0.05 + sway, -h), 0.0);
    benchmark::DoNotOptimize(l.q.data());
    benchmark::DoNotOptimize(r.q.data());
  }
}

void BM_FrameOp3(benchmark::State& state) {
  op3::LegIk<double> left(op3::Side::left), right(op3::Side::right);
  std::size_t i = 0;
  for (auto _ : state) {
    const double sway = 0.01 * double(i++ % kTargets) / kTargets;
    const auto l = left.solve(Pose<double>{Mat3<double>::Identity(), Vec3<double>(0.02, 0.035 + sway, -0.25)});
    const auto r = right.solve(Pose<double>{Mat3<double>::Identity(), Vec3<double>(-0.02, -0.035 + sway, -0.25)});
    benchmark::DoNotOptimize(l.q.data());
    benchmark::DoNotOptimize(r.q.data());
  }
}

template <class Chain_, int N> struct Problem {
  Model<Chain_, double> model;
  std::vector<Vec<double, N>> qs;
};

Problem<fumanoid::LegChain, 7> fumanoid_problem() {
  return {Model<fumanoid::LegChain, double>(fumanoid::leg_geometry<double>(fumanoid::Side::left)),
          fumanoid_configurations(fumanoid::Side::left)};
}
Problem<op3::LegChain, 6> op3_problem() {
  return {Model<op3::LegChain, double>(op3::leg_geometry<double>(op3::Side::left)),
          op3_configurations(op3::Side::left)};
}

/// Legs of the generated LegIk's families, for the per-family benchmarks.
using RandomPitchRollYaw = Chain<Revolute<Axis::Y>, Revolute<Axis::X, -1>, Revolute<Axis::Z>, Revolute<Axis::Y, -1>,
                                 Revolute<Axis::Y>, Revolute<Axis::X>, Fixed>;
using ExactYawRollPitch = legkit::testing::SixDofLeg;

template <class Chain_> std::vector<Vec<double, Chain_::dof>> uniform_configurations(const Model<Chain_, double>& m) {
  std::mt19937 rng(79);
  std::vector<Vec<double, Chain_::dof>> out;
  while (out.size() < kTargets) {
    Vec<double, Chain_::dof> q;
    for (int k = 0; k < Chain_::dof; ++k) {
      const double mid = 0.5 * (m.q_lower(k) + m.q_upper(k)), half = 0.4 * (m.q_upper(k) - m.q_lower(k));
      q(k) = std::uniform_real_distribution<double>(mid - half, mid + half)(rng);
    }
    out.push_back(q);
  }
  return out;
}

ChainGeometry<RandomPitchRollYaw, double> random_pitch_roll_yaw_geometry() {
  std::mt19937 rng(83);
  return legkit::testing::random_leg<RandomPitchRollYaw>(rng, true);
}

Problem<unitree_g1::LegChain, 6> g1_problem() {
  Model<unitree_g1::LegChain, double> m(unitree_g1::leg_geometry<double>(Side::left));
  return {m, uniform_configurations(m)};
}
Problem<RandomPitchRollYaw, 6> random_problem() {
  Model<RandomPitchRollYaw, double> m(random_pitch_roll_yaw_geometry());
  return {m, uniform_configurations(m)};
}
Problem<ExactYawRollPitch, 6> exact_problem() {
  Model<ExactYawRollPitch, double> m(legkit::testing::six_dof_leg_geometry());
  return {m, uniform_configurations(m)};
}
Problem<op3::LegChain, 6> op3_uniform_problem() {
  Model<op3::LegChain, double> m(op3::leg_geometry<double>(Side::left));
  return {m, uniform_configurations(m)};
}

/// The generated LegIk on a problem's chain (built from the model's own
/// geometry), counters: success and Newton/LM steps per target.
template <class P, class G> void BM_LegIk(benchmark::State& state, P (*make)(), G (*geometry)()) {
  const P p = make();
  using C = typename decltype(p.model)::Chain;
  LegIk<C, double> ik(geometry());
  Data<C, double> data;
  std::vector<Pose<double>> targets;
  for (const auto& q : p.qs) targets.push_back(forward_kinematics(p.model, data, q));
  std::size_t i = 0, ok = 0;
  long steps = 0;
  for (auto _ : state) {
    const auto r = ik.solve(targets[i++ % kTargets]);
    ok += r.ok();
    steps += r.newton_steps;
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["success"] = double(ok) / double(i);
  state.counters["steps"] = double(steps) / double(i);
  state.counters["exact"] = ik.fit().exact ? 1.0 : 0.0;
}

/// The generated LegIk warm-started (solve with q_warm) from the same seeds
/// as BM_Numeric (q + 0.05 rad, clamped): Newton steps on the exact chain from
/// the seed, the cold solve where they miss. Counters: success, steps, and the
/// share the warm steps answered.
template <class P, class G> void BM_LegIkWarm(benchmark::State& state, P (*make)(), G (*geometry)()) {
  const P p = make();
  using C = typename decltype(p.model)::Chain;
  using Q = std::remove_cvref_t<decltype(p.qs[0])>;
  LegIk<C, double> ik(geometry());
  Data<C, double> data;
  std::vector<Pose<double>> targets;
  std::vector<Q> seeds;
  for (const auto& q : p.qs) {
    targets.push_back(forward_kinematics(p.model, data, q));
    seeds.push_back(p.model.clamp(q + Q::Constant(0.05)));
  }
  std::size_t i = 0, ok = 0, warm = 0;
  long steps = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kTargets;
    const auto r = ik.solve(targets[k], LegIkMode::exact, seeds[k]);
    ok += r.ok();
    warm += r.warm;
    steps += r.newton_steps;
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["success"] = double(ok) / double(i);
  state.counters["steps"] = double(steps) / double(i);
  state.counters["warm"] = double(warm) / double(i);
}

ChainGeometry<unitree_g1::LegChain, double> g1_geometry() { return unitree_g1::leg_geometry<double>(Side::left); }
ChainGeometry<op3::LegChain, double> op3_geometry() { return op3::leg_geometry<double>(Side::left); }
ChainGeometry<ExactYawRollPitch, double> exact_geometry() { return legkit::testing::six_dof_leg_geometry(); }

/// The generated LegIk reached from the FUmanoid chain type, same targets as BM_FumanoidGeometric.
void BM_LegIkFumanoid(benchmark::State& state) {
  LegIk<fumanoid::LegChain, double> ik(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  const Model<fumanoid::LegChain, double> model(fumanoid::leg_geometry<double>(fumanoid::Side::left));
  Data<fumanoid::LegChain, double> data;
  std::vector<std::pair<Vec3<double>, double>> targets;
  for (const auto& q : fumanoid_configurations(fumanoid::Side::left))
    targets.emplace_back(forward_kinematics(model, data, q).p, q(fumanoid::HIP_YAW));
  std::size_t i = 0, ok = 0;
  for (auto _ : state) {
    const auto& t = targets[i++ % kTargets];
    const auto r = ik.solve(t.first, t.second);
    ok += r.ok();
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["success"] = double(ok) / double(i);
}

/// The success check both the legkit and the KDL numeric solvers get: the
/// solver reports success and the answer's FK (each on its own chain) is within
/// 1e-6 m and 1e-6 rad of the target, both measured by KDL's diff.
bool at_target(bool reported_ok, const KDL::Frame& F, const KDL::Frame& target) {
  return reported_ok && (F.p - target.p).Norm() <= 1e-6 && KDL::diff(F.M, target.M).Norm() <= 1e-6;
}

/// legkit's solve_ik from the warm seed q + 0.05 rad (clamped). The check runs
/// after the timed loop on the last answer per target (the solver is
/// deterministic), so no timer pauses enter the figure.
template <class P> void BM_Numeric(benchmark::State& state, P (*make)()) {
  const P p = make();
  using Q = std::remove_cvref_t<decltype(p.qs[0])>;
  Data<typename decltype(p.model)::Chain, double> data;
  std::vector<Pose<double>> targets;
  std::vector<Q> seeds, answers(kTargets);
  std::vector<char> reported(kTargets, 0);
  for (const auto& q : p.qs) {
    targets.push_back(forward_kinematics(p.model, data, q));
    seeds.push_back(p.model.clamp(q + Q::Constant(0.05)));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kTargets;
    const auto r = solve_ik(p.model, data, seeds[k], IkOptions<double>{}, PoseTask<double>{targets[k], 1.0, 0.1});
    reported[k] = r.ok();
    answers[k] = r.q;
    benchmark::DoNotOptimize(answers[k].data());
  }
  std::size_t ok = 0;
  for (std::size_t k = 0; k < std::min<std::size_t>(i, kTargets); ++k)
    ok += at_target(reported[k], to_kdl(forward_kinematics(p.model, data, answers[k])), to_kdl(targets[k]));
  state.counters["success"] = double(ok) / double(std::min<std::size_t>(i, kTargets));
}

/// What the restarts cost where they run: solve_ik from q = 0 with the
/// default options but `restarts` = the argument, on targets no configuration
/// inside the limits reaches (the problem's configurations with the knee
/// 0.6 rad beyond its range: FK of a model with the knee's limits widened).
/// Counters: iterations per call, share reported as failures.
template <class P> void BM_NumericHeld(benchmark::State& state, P (*make)()) {
  const P p = make();
  using Q = std::remove_cvref_t<decltype(p.qs[0])>;
  auto wide = p.model;
  constexpr int knee = 3;
  wide.q_lower(knee) -= 10.0;
  wide.q_upper(knee) += 10.0;
  Data<typename decltype(p.model)::Chain, double> data;
  std::vector<Pose<double>> targets;
  for (Q q : p.qs) {
    q(knee) = std::abs(p.model.q_lower(knee)) > std::abs(p.model.q_upper(knee)) ? p.model.q_lower(knee) - 0.6
                                                                                   : p.model.q_upper(knee) + 0.6;
    targets.push_back(forward_kinematics(wide, data, q));
  }
  IkOptions<double> o;
  o.restarts = static_cast<int>(state.range(0));
  std::size_t i = 0, failed = 0;
  long iterations = 0;
  for (auto _ : state) {
    const auto r = solve_ik(p.model, data, Q::Zero().eval(), o, PoseTask<double>{targets[i++ % kTargets], 1.0, 0.1});
    failed += !r.ok();
    iterations += r.iterations;
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["reported_failure"] = double(failed) / double(i);
  state.counters["iterations"] = double(iterations) / double(i);
}

/// KDL on the minimal chain of the same model (a parallelogram as two KDL
/// joints that KDL solves independently), same targets and seeds, success
/// checked as for legkit. Solver 0: LMA, 1: NR_JL.
template <class P> void BM_Kdl(benchmark::State& state, P (*make)(), int solver_kind) {
  const P p = make();
  Data<typename decltype(p.model)::Chain, double> data;
  const KdlChain kdl = make_kdl_minimal_chain(p.model);
  const unsigned n = kdl.chain.getNrOfJoints();
  // LMA: KDL's default iteration limits (500 iterations, joint increments
  // 1e-15); unit weights and eps 1e-6 instead of the default (1, 1, 1, 0.01,
  // 0.01, 0.01) and 1e-5, which its header gives for industrial arms of 0.5-3 m:
  // KDL stops at |L·(dp, dr)| < eps, so these ask for the same 1e-6 m /
  // 1e-6 rad that legkit's IK and the success check use.
  const Eigen::Matrix<double, 6, 1> L = Eigen::Matrix<double, 6, 1>::Ones();
  KDL::ChainIkSolverPos_LMA lma(kdl.chain, L, 1e-6, 500, 1e-15);
  KDL::ChainFkSolverPos_recursive fk(kdl.chain);
  // NR_JL and its velocity solver at KDL's defaults (100 iterations, eps 1e-6 per twist component).
  KDL::ChainIkSolverVel_pinv vel(kdl.chain);
  KDL::JntArray lo(n), hi(n);
  for (unsigned j = 0; j < n; ++j) {
    lo(j) = p.model.q_lower(kdl.dof_of_joint[j]);
    hi(j) = p.model.q_upper(kdl.dof_of_joint[j]);
  }
  KDL::ChainIkSolverPos_NR_JL nr_jl(kdl.chain, lo, hi, fk, vel);
  std::vector<KDL::Frame> targets;
  std::vector<KDL::JntArray> seeds;
  for (const auto& q : p.qs) {
    targets.push_back(to_kdl(forward_kinematics(p.model, data, q)));
    seeds.push_back(kdl.expand(p.model.clamp(q + std::remove_cvref_t<decltype(q)>::Constant(0.05))));
  }
  std::vector<KDL::JntArray> answers(kTargets, KDL::JntArray(n));
  std::vector<char> reported(kTargets, 0);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kTargets;
    const int rc = solver_kind == 0 ? lma.CartToJnt(seeds[k], targets[k], answers[k])
                                    : nr_jl.CartToJnt(seeds[k], targets[k], answers[k]);
    reported[k] = rc >= 0;
    benchmark::DoNotOptimize(answers[k].data.data());
  }
  std::size_t ok = 0;
  for (std::size_t k = 0; k < std::min<std::size_t>(i, kTargets); ++k) {
    KDL::Frame F;
    fk.JntToCart(answers[k], F);
    ok += at_target(reported[k], F, targets[k]);
  }
  state.counters["success"] = double(ok) / double(std::min<std::size_t>(i, kTargets));
}

}  // namespace

BENCHMARK(BM_FumanoidGeometric<double>)->Name("Ik/fumanoid/geometric/double");
BENCHMARK(BM_FumanoidGeometric<float>)->Name("Ik/fumanoid/geometric/float");
BENCHMARK_CAPTURE(BM_Numeric, fumanoid, fumanoid_problem)->Name("Ik/fumanoid/numeric/double");
BENCHMARK_CAPTURE(BM_Kdl, fumanoid_lma, fumanoid_problem, 0)->Name("Ik/fumanoid/KDL_LMA");
BENCHMARK_CAPTURE(BM_Kdl, fumanoid_nrjl, fumanoid_problem, 1)->Name("Ik/fumanoid/KDL_NR_JL");
BENCHMARK(BM_Op3Geometric<double, false>)->Name("Ik/op3/geometric/double");
BENCHMARK(BM_Op3Geometric<float, false>)->Name("Ik/op3/geometric/float");
BENCHMARK(BM_Op3Geometric<double, true>)->Name("Ik/op3/geometric_checked/double");
BENCHMARK(BM_Op3Geometric<float, true>)->Name("Ik/op3/geometric_checked/float");
BENCHMARK(BM_SixDofClosedForm<double>)->Name("Ik/op3/closed_form_only/double");
BENCHMARK(BM_SixDofClosedForm<float>)->Name("Ik/op3/closed_form_only/float");
BENCHMARK_CAPTURE(BM_Numeric, op3, op3_problem)->Name("Ik/op3/numeric/double");
BENCHMARK_CAPTURE(BM_Kdl, op3_lma, op3_problem, 0)->Name("Ik/op3/KDL_LMA");
BENCHMARK_CAPTURE(BM_Kdl, op3_nrjl, op3_problem, 1)->Name("Ik/op3/KDL_NR_JL");
BENCHMARK(BM_FrameFumanoid)->Name("Ik/frame_both_legs/fumanoid/double");
BENCHMARK(BM_FrameOp3)->Name("Ik/frame_both_legs/op3/double");

// The generated LegIk per family, with solve_ik (warm seed) and KDL LMA on the same targets.
BENCHMARK_CAPTURE(BM_LegIk, exact_yaw_roll_pitch, exact_problem, exact_geometry)->Name("LegIk/exact_yaw_roll_pitch/generated");
BENCHMARK_CAPTURE(BM_Numeric, exact_yaw_roll_pitch, exact_problem)->Name("LegIk/exact_yaw_roll_pitch/numeric");
BENCHMARK_CAPTURE(BM_Kdl, exact_yaw_roll_pitch, exact_problem, 0)->Name("LegIk/exact_yaw_roll_pitch/KDL_LMA");
BENCHMARK_CAPTURE(BM_LegIk, op3, op3_uniform_problem, op3_geometry)->Name("LegIk/op3/generated");
BENCHMARK_CAPTURE(BM_Numeric, op3, op3_uniform_problem)->Name("LegIk/op3/numeric");
BENCHMARK_CAPTURE(BM_Kdl, op3, op3_uniform_problem, 0)->Name("LegIk/op3/KDL_LMA");
BENCHMARK_CAPTURE(BM_LegIkWarm, op3, op3_uniform_problem, op3_geometry)->Name("LegIk/op3/generated_warm");
BENCHMARK_CAPTURE(BM_LegIk, g1, g1_problem, g1_geometry)->Name("LegIk/g1_pitch_roll_yaw/generated");
BENCHMARK_CAPTURE(BM_Numeric, g1, g1_problem)->Name("LegIk/g1_pitch_roll_yaw/numeric");
BENCHMARK_CAPTURE(BM_Kdl, g1, g1_problem, 0)->Name("LegIk/g1_pitch_roll_yaw/KDL_LMA");
BENCHMARK_CAPTURE(BM_LegIkWarm, g1, g1_problem, g1_geometry)->Name("LegIk/g1_pitch_roll_yaw/generated_warm");
BENCHMARK_CAPTURE(BM_LegIk, random, random_problem, random_pitch_roll_yaw_geometry)->Name("LegIk/random_pitch_roll_yaw_4cm/generated");
BENCHMARK_CAPTURE(BM_Numeric, random, random_problem)->Name("LegIk/random_pitch_roll_yaw_4cm/numeric");
BENCHMARK_CAPTURE(BM_Kdl, random, random_problem, 0)->Name("LegIk/random_pitch_roll_yaw_4cm/KDL_LMA");
BENCHMARK_CAPTURE(BM_LegIkWarm, random, random_problem, random_pitch_roll_yaw_geometry)
    ->Name("LegIk/random_pitch_roll_yaw_4cm/generated_warm");
BENCHMARK(BM_LegIkFumanoid)->Name("LegIk/fumanoid/generated");

// The restarts' cost on targets the limits hold (not in bench-report's tables;
// the README quotes them with this filter: --benchmark_filter=IkHeld/).
BENCHMARK_CAPTURE(BM_NumericHeld, op3, op3_uniform_problem)->Name("IkHeld/op3")->Arg(0)->Arg(4)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_NumericHeld, g1, g1_problem)->Name("IkHeld/g1")->Arg(0)->Arg(4)->Arg(16)->Unit(benchmark::kMicrosecond);
