// Kinematics core, in one run on the same legs and the same 64 cycled
// configurations: FK to the sole, the 6×N Jacobian, CoM and CoM + CoM
// Jacobian of the FUmanoid and OP3 (left) legs by legkit, by the hand-written
// baselines (bench/handwritten_*.hpp: the limit of code written for one leg)
// and, for FK and Jacobian, by KDL on its minimal chains (support/kdl_minimal.hpp);
// numeric IK from a warm seed against KDL's LMA; a scaling sweep over
// revolute chains. The load average is printed into the benchmark context
// (and each kinematics benchmark's "load" counter), since the figures are
// only comparable as ratios within one run on this shared machine.
#include "handwritten_fumanoid.hpp"
#include "handwritten_op3.hpp"

#include "support/chains.hpp"
#include "support/kdl_minimal.hpp"

#include "legkit/chain/numeric_ik.hpp"
#include "legkit/robots/op3.hpp"

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

using namespace legkit;
using namespace legkit::testing;

namespace {

constexpr int kConfigs = 64;

/// The 1-minute load average, or -1 where getloadavg() fails.
double load_average() {
  double load[1] = {-1.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

/// The load at start-up, in the context every output format prints.
const bool load_in_context = [] {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", load_average());
  benchmark::AddCustomContext("load_average_1min", text);
  return true;
}();

using Op3Leg = op3::LegChain;

template <class Chain_> const ChainGeometry<Chain_, double>& geometry_of();
template <> const ChainGeometry<FumanoidLeg, double>& geometry_of<FumanoidLeg>() {
  static const auto g = fumanoid::leg_geometry<double>(fumanoid::Side::left);
  return g;
}
template <> const ChainGeometry<Op3Leg, double>& geometry_of<Op3Leg>() {
  static const auto g = op3::leg_geometry<double>(op3::Side::left);
  return g;
}

/// The hand-written baseline of each reference leg.
template <class Chain_, class S> struct Handwritten;
template <class S> struct Handwritten<FumanoidLeg, S> { using type = bench::HandwrittenFumanoidLeg<S>; };
template <class S> struct Handwritten<Op3Leg, S> { using type = bench::HandwrittenOp3Leg<S>; };

template <class Chain_, class S> std::vector<Vec<S, Chain_::dof>> configurations(const Model<Chain_, S>& m) {
  std::mt19937 rng(64);
  std::vector<Vec<S, Chain_::dof>> qs;
  for (int i = 0; i < kConfigs; ++i) qs.push_back(random_configuration(m, rng));
  return qs;
}

enum Op { kFk, kJacobian, kCom, kComJacobian };

/// One chain operation on the 64 cycled configurations (FK included in all).
template <Op op, class Chain_, class S>
void run_operation(benchmark::State& state, const Model<Chain_, S>& model,
                   const std::vector<Vec<S, Chain_::dof>>& qs) {
  Data<Chain_, S> data;
  Mat<S, 6, Chain_::dof> J;
  Mat<S, 3, Chain_::dof> J_com;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = qs[i++ % qs.size()];
    if constexpr (op == kFk) benchmark::DoNotOptimize(forward_kinematics(model, data, q).p.data());
    if constexpr (op == kJacobian) jacobian(model, data, q, J), benchmark::DoNotOptimize(J.data());
    if constexpr (op == kCom) benchmark::DoNotOptimize(center_of_mass(model, data, q).data());
    if constexpr (op == kComJacobian) benchmark::DoNotOptimize(com_jacobian(model, data, q, J_com).data());
    benchmark::ClobberMemory();
  }
  state.counters["load"] = load_average();
}

template <Op op, class Chain_, class S> void BM_Operation(benchmark::State& state) {
  const Model<Chain_, S> model(geometry_of<Chain_>());
  run_operation<op>(state, model, configurations(model));
}

/// The same operation by the hand-written baseline, same configurations.
template <Op op, class Chain_, class S> void BM_Handwritten(benchmark::State& state) {
  const Model<Chain_, S> model(geometry_of<Chain_>());
  typename Handwritten<Chain_, S>::type hand(model);
  if (!hand.structure()) state.SkipWithError("the baseline does not fit this leg");
  const auto qs = configurations(model);
  Mat<S, 6, Chain_::dof> J;
  Mat<S, 3, Chain_::dof> J_com;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = qs[i++ % qs.size()];
    if constexpr (op == kFk) {
      const Pose<S> X = hand.fk(q);
      benchmark::DoNotOptimize(X);
    }
    if constexpr (op == kJacobian) {
      const Pose<S> X = hand.jacobian(q, J);
      benchmark::DoNotOptimize(X);
      benchmark::DoNotOptimize(J.data());
    }
    if constexpr (op == kCom) {
      const Vec3<S> c = hand.com(q);
      benchmark::DoNotOptimize(c);
    }
    if constexpr (op == kComJacobian) {
      const Vec3<S> c = hand.com_jacobian(q, J_com);
      benchmark::DoNotOptimize(c);
      benchmark::DoNotOptimize(J_com.data());
    }
    benchmark::ClobberMemory();
  }
  state.counters["load"] = load_average();
}

/// The success check of both numeric IKs: the solver reports success and the
/// answer's FK (on its own chain) is within the tolerances of the target,
/// measured by KDL's diff (position norm, rotation angle).
bool at_target(bool reported_ok, const KDL::Frame& F, const KDL::Frame& target, double tol_p, double tol_r) {
  return reported_ok && (F.p - target.p).Norm() <= tol_p && KDL::diff(F.M, target.M).Norm() <= tol_r;
}

/// Warm seed: the target is FK(q), the seed q moved by 0.05 rad per joint
/// (what the previous frame gives a walker). Success is checked after the
/// timed loop on the last answer per target (the solver is deterministic).
template <class Chain_, class S> void BM_NumericIk(benchmark::State& state) {
  const Model<Chain_, S> model(geometry_of<Chain_>());
  Data<Chain_, S> data;
  const auto qs = configurations(model);
  std::vector<Pose<S>> targets;
  std::vector<Vec<S, Chain_::dof>> seeds, answers(kConfigs);
  std::vector<char> reported(kConfigs, 0);
  for (const auto& q : qs) {
    targets.push_back(forward_kinematics(model, data, q));
    seeds.push_back(model.clamp(q + Vec<S, Chain_::dof>::Constant(S(0.05))));
  }
  IkOptions<S> options;
  if constexpr (std::is_same_v<S, float>) options.tolerance_position = options.tolerance_rotation = S(2e-5);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kConfigs;
    PoseTask<S> task;
    task.X_target = targets[k];
    const auto r = solve_ik(model, data, seeds[k], options, task);
    reported[k] = r.ok();
    answers[k] = r.q;
    benchmark::DoNotOptimize(answers[k].data());
  }
  std::size_t ok = 0;
  const std::size_t n = std::min<std::size_t>(i, kConfigs);
  for (std::size_t k = 0; k < n; ++k)
    ok += at_target(reported[k], to_kdl(forward_kinematics(model, data, answers[k]).template cast<double>()),
                    to_kdl(targets[k].template cast<double>()), double(options.tolerance_position),
                    double(options.tolerance_rotation));
  state.counters["success"] = double(ok) / double(n);
}

/// The worst case a caller can meet: targets 0.8 m away, beyond the leg's
/// reach, from the nominal stance, with the default restarts.
void BM_NumericIkUnreachable(benchmark::State& state) {
  const Model<FumanoidLeg, double> model(geometry_of<FumanoidLeg>());
  Data<FumanoidLeg, double> data;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pose<double>> targets(kConfigs);
  for (auto& X : targets) X.p = Vec3<double>(u(rng), u(rng), u(rng)).normalized() * 0.8;
  const auto seed = fumanoid::nominal_stance<double>();
  std::size_t i = 0, failed = 0, n = 0;
  for (auto _ : state) {
    PoseTask<double> task;
    task.X_target = targets[i++ % kConfigs];
    const auto r = solve_ik(model, data, seed, IkOptions<double>{}, task);
    failed += !r.ok();
    ++n;
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["reported_failure"] = double(failed) / double(n);
}

template <class Chain_> void BM_KdlFk(benchmark::State& state) {
  const Model<Chain_, double> model(geometry_of<Chain_>());
  const KdlChain kdl = make_kdl_minimal_chain(model);
  KDL::ChainFkSolverPos_recursive solver(kdl.chain);
  std::vector<KDL::JntArray> qs;
  for (const auto& q : configurations(model)) qs.push_back(kdl.expand(q));
  KDL::Frame F;
  std::size_t i = 0;
  for (auto _ : state) {
    solver.JntToCart(qs[i++ % kConfigs], F);
    benchmark::DoNotOptimize(F.p.data);
    benchmark::ClobberMemory();
  }
  state.counters["load"] = load_average();
}

template <class Chain_> void BM_KdlJacobian(benchmark::State& state) {
  const Model<Chain_, double> model(geometry_of<Chain_>());
  const KdlChain kdl = make_kdl_minimal_chain(model);
  KDL::ChainJntToJacSolver solver(kdl.chain);
  KDL::Jacobian J(kdl.chain.getNrOfJoints());
  std::vector<KDL::JntArray> qs;
  for (const auto& q : configurations(model)) qs.push_back(kdl.expand(q));
  std::size_t i = 0;
  for (auto _ : state) {
    solver.JntToJac(qs[i++ % kConfigs], J);
    benchmark::DoNotOptimize(J.data.data());
    benchmark::ClobberMemory();
  }
  state.counters["load"] = load_average();
}

/// KDL's Levenberg-Marquardt IK, same targets and warm seeds. On the FUmanoid
/// chain KDL sees 9 independent joints (it cannot keep a parallelogram's
/// coupling); on the OP3 leg the chains are identical.
template <class Chain_> void BM_KdlLmaIk(benchmark::State& state) {
  const Model<Chain_, double> model(geometry_of<Chain_>());
  Data<Chain_, double> data;
  const KdlChain kdl = make_kdl_minimal_chain(model);
  // Unit weights and eps 1e-6: KDL stops when |(dp, dr)| < 1e-6, the same
  // 1e-6 m / 1e-6 rad that legkit's default IkOptions ask for.
  const Eigen::Matrix<double, 6, 1> L = Eigen::Matrix<double, 6, 1>::Ones();
  KDL::ChainIkSolverPos_LMA solver(kdl.chain, L, 1e-6, 500, 1e-15);
  std::vector<KDL::Frame> targets;
  std::vector<KDL::JntArray> seeds;
  for (const auto& q : configurations(model)) {
    targets.push_back(to_kdl(forward_kinematics(model, data, q)));
    seeds.push_back(kdl.expand(model.clamp(q + Vec<double, Chain_::dof>::Constant(0.05))));
  }
  std::vector<KDL::JntArray> answers(kConfigs, KDL::JntArray(kdl.chain.getNrOfJoints()));
  std::vector<char> reported(kConfigs, 0);
  KDL::ChainFkSolverPos_recursive fk(kdl.chain);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kConfigs;
    reported[k] = solver.CartToJnt(seeds[k], targets[k], answers[k]) >= 0;
    benchmark::DoNotOptimize(answers[k].data.data());
  }
  std::size_t ok = 0;
  const std::size_t n = std::min<std::size_t>(i, kConfigs);
  for (std::size_t k = 0; k < n; ++k) {
    KDL::Frame F;
    fk.JntToCart(answers[k], F);
    ok += at_target(reported[k], F, targets[k], 1e-6, 1e-6);
  }
  state.counters["success"] = double(ok) / double(n);
}

// ---- scaling sweep: revolute chains of 6, 12, 24, 48 joints ----------------
template <std::size_t N, Op op> void BM_Scaling(benchmark::State& state) {
  const Model<RevoluteChain<N>, double> model(revolute_chain_geometry<N>());
  run_operation<op>(state, model, configurations(model));
}

}  // namespace

// Kinematics core: Chain/<operation>/<leg>/<implementation>/<scalar>.
#define LEGKIT_BENCH_LEG(Leg, name)                                                                             \
  BENCHMARK(BM_Operation<kFk, Leg, double>)->Name("Chain/Fk/" name "/legkit/double");                          \
  BENCHMARK(BM_Handwritten<kFk, Leg, double>)->Name("Chain/Fk/" name "/hand/double");                          \
  BENCHMARK(BM_KdlFk<Leg>)->Name("Chain/Fk/" name "/KDL/double");                                               \
  BENCHMARK(BM_Operation<kFk, Leg, float>)->Name("Chain/Fk/" name "/legkit/float");                            \
  BENCHMARK(BM_Handwritten<kFk, Leg, float>)->Name("Chain/Fk/" name "/hand/float");                            \
  BENCHMARK(BM_Operation<kJacobian, Leg, double>)->Name("Chain/Jacobian/" name "/legkit/double");              \
  BENCHMARK(BM_Handwritten<kJacobian, Leg, double>)->Name("Chain/Jacobian/" name "/hand/double");              \
  BENCHMARK(BM_KdlJacobian<Leg>)->Name("Chain/Jacobian/" name "/KDL/double");                                   \
  BENCHMARK(BM_Operation<kJacobian, Leg, float>)->Name("Chain/Jacobian/" name "/legkit/float");                \
  BENCHMARK(BM_Handwritten<kJacobian, Leg, float>)->Name("Chain/Jacobian/" name "/hand/float");                \
  BENCHMARK(BM_Operation<kCom, Leg, double>)->Name("Chain/Com/" name "/legkit/double");                        \
  BENCHMARK(BM_Handwritten<kCom, Leg, double>)->Name("Chain/Com/" name "/hand/double");                        \
  BENCHMARK(BM_Operation<kCom, Leg, float>)->Name("Chain/Com/" name "/legkit/float");                          \
  BENCHMARK(BM_Handwritten<kCom, Leg, float>)->Name("Chain/Com/" name "/hand/float");                          \
  BENCHMARK(BM_Operation<kComJacobian, Leg, double>)->Name("Chain/ComJacobian/" name "/legkit/double");        \
  BENCHMARK(BM_Handwritten<kComJacobian, Leg, double>)->Name("Chain/ComJacobian/" name "/hand/double");        \
  BENCHMARK(BM_Operation<kComJacobian, Leg, float>)->Name("Chain/ComJacobian/" name "/legkit/float");          \
  BENCHMARK(BM_Handwritten<kComJacobian, Leg, float>)->Name("Chain/ComJacobian/" name "/hand/float");          \
  BENCHMARK(BM_NumericIk<Leg, double>)->Name("Chain/NumericIk/" name "/legkit/double");                        \
  BENCHMARK(BM_NumericIk<Leg, float>)->Name("Chain/NumericIk/" name "/legkit/float");                          \
  BENCHMARK(BM_KdlLmaIk<Leg>)->Name("Chain/NumericIk/" name "/KDL_LMA/double")

LEGKIT_BENCH_LEG(FumanoidLeg, "fumanoid");
LEGKIT_BENCH_LEG(Op3Leg, "op3");
BENCHMARK(BM_NumericIkUnreachable)->Name("Chain/NumericIk/fumanoid/unreachable/double");
BENCHMARK(BM_Scaling<6, kFk>)->Name("Chain/Scaling/Fk/6");
BENCHMARK(BM_Scaling<12, kFk>)->Name("Chain/Scaling/Fk/12");
BENCHMARK(BM_Scaling<24, kFk>)->Name("Chain/Scaling/Fk/24");
BENCHMARK(BM_Scaling<48, kFk>)->Name("Chain/Scaling/Fk/48");
BENCHMARK(BM_Scaling<6, kJacobian>)->Name("Chain/Scaling/Jacobian/6");
BENCHMARK(BM_Scaling<12, kJacobian>)->Name("Chain/Scaling/Jacobian/12");
BENCHMARK(BM_Scaling<24, kJacobian>)->Name("Chain/Scaling/Jacobian/24");
BENCHMARK(BM_Scaling<48, kJacobian>)->Name("Chain/Scaling/Jacobian/48");
BENCHMARK(BM_Scaling<6, kCom>)->Name("Chain/Scaling/Com/6");
BENCHMARK(BM_Scaling<12, kCom>)->Name("Chain/Scaling/Com/12");
BENCHMARK(BM_Scaling<24, kCom>)->Name("Chain/Scaling/Com/24");
BENCHMARK(BM_Scaling<48, kCom>)->Name("Chain/Scaling/Com/48");
BENCHMARK(BM_Scaling<6, kComJacobian>)->Name("Chain/Scaling/ComJacobian/6");
BENCHMARK(BM_Scaling<12, kComJacobian>)->Name("Chain/Scaling/ComJacobian/12");
BENCHMARK(BM_Scaling<24, kComJacobian>)->Name("Chain/Scaling/ComJacobian/24");
BENCHMARK(BM_Scaling<48, kComJacobian>)->Name("Chain/Scaling/ComJacobian/48");
