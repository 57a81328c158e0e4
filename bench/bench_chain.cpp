// Kinematics core against KDL, in one run on the same chains and the same 64
// cycled configurations: FK to the sole, the 6×N Jacobian, CoM, CoM Jacobian
// and numeric IK from a warm seed; plus a scaling sweep over revolute chains.
#include "support/chains.hpp"
#include "support/kdl_minimal.hpp"

#include "legkit/chain/numeric_ik.hpp"

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

using namespace legkit;
using namespace legkit::testing;

namespace {

constexpr int kConfigs = 64;

template <class Chain_> const ChainGeometry<Chain_, double>& geometry_of();
template <> const ChainGeometry<FumanoidLeg, double>& geometry_of<FumanoidLeg>() {
  static const auto g = fumanoid::leg_geometry<double>(fumanoid::Side::left);
  return g;
}
template <> const ChainGeometry<SixDofLeg, double>& geometry_of<SixDofLeg>() {
  static const auto g = six_dof_leg_geometry();
  return g;
}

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
}

template <Op op, class Chain_, class S> void BM_Operation(benchmark::State& state) {
  const Model<Chain_, S> model(geometry_of<Chain_>());
  run_operation<op>(state, model, configurations(model));
}

/// Warm seed: the target is FK(q), the seed q moved by 0.05 rad per joint
/// (what the previous frame gives a walker).
template <class Chain_, class S> void BM_NumericIk(benchmark::State& state) {
  const Model<Chain_, S> model(geometry_of<Chain_>());
  Data<Chain_, S> data;
  const auto qs = configurations(model);
  std::vector<Pose<S>> targets;
  std::vector<Vec<S, Chain_::dof>> seeds;
  for (const auto& q : qs) {
    targets.push_back(forward_kinematics(model, data, q));
    seeds.push_back(model.clamp(q + Vec<S, Chain_::dof>::Constant(S(0.05))));
  }
  IkOptions<S> options;
  if constexpr (std::is_same_v<S, float>) options.tolerance_position = options.tolerance_rotation = S(2e-5);
  std::size_t i = 0, ok = 0, n = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kConfigs;
    PoseTask<S> task;
    task.X_target = targets[k];
    const auto r = solve_ik(model, data, seeds[k], options, task);
    ok += r.ok();
    ++n;
    benchmark::DoNotOptimize(r.q.data());
  }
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
}

/// KDL's Levenberg-Marquardt IK, same targets and warm seeds. On the FUmanoid
/// chain KDL sees 9 independent joints (it cannot keep a parallelogram's
/// coupling); on the 6-DoF leg the chains are identical.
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
  KDL::JntArray out(kdl.chain.getNrOfJoints());
  KDL::ChainFkSolverPos_recursive fk(kdl.chain);
  std::size_t i = 0, ok = 0, n = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kConfigs;
    solver.CartToJnt(seeds[k], targets[k], out);
    state.PauseTiming();
    KDL::Frame F;
    fk.JntToCart(out, F);
    ok += (F.p - targets[k].p).Norm() <= 1e-6 && KDL::diff(F.M, targets[k].M).Norm() <= 1e-6;
    ++n;
    state.ResumeTiming();
    benchmark::DoNotOptimize(out.data.data());
  }
  state.counters["success"] = double(ok) / double(n);
}

// ---- scaling sweep: revolute chains of 6, 12, 24, 48 joints ----------------
template <std::size_t N, Op op> void BM_Scaling(benchmark::State& state) {
  const Model<RevoluteChain<N>, double> model(revolute_chain_geometry<N>());
  run_operation<op>(state, model, configurations(model));
}

}  // namespace

BENCHMARK(BM_Operation<kFk, FumanoidLeg, double>)->Name("Chain/Fk/fumanoid/double");
BENCHMARK(BM_Operation<kFk, FumanoidLeg, float>)->Name("Chain/Fk/fumanoid/float");
BENCHMARK(BM_KdlFk<FumanoidLeg>)->Name("Chain/Fk/fumanoid/KDL");
BENCHMARK(BM_Operation<kJacobian, FumanoidLeg, double>)->Name("Chain/Jacobian/fumanoid/double");
BENCHMARK(BM_Operation<kJacobian, FumanoidLeg, float>)->Name("Chain/Jacobian/fumanoid/float");
BENCHMARK(BM_KdlJacobian<FumanoidLeg>)->Name("Chain/Jacobian/fumanoid/KDL");
BENCHMARK(BM_Operation<kCom, FumanoidLeg, double>)->Name("Chain/Com/fumanoid/double");
BENCHMARK(BM_Operation<kCom, FumanoidLeg, float>)->Name("Chain/Com/fumanoid/float");
BENCHMARK(BM_Operation<kComJacobian, FumanoidLeg, double>)->Name("Chain/ComJacobian/fumanoid/double");
BENCHMARK(BM_Operation<kComJacobian, FumanoidLeg, float>)->Name("Chain/ComJacobian/fumanoid/float");
BENCHMARK(BM_NumericIk<FumanoidLeg, double>)->Name("Chain/NumericIk/fumanoid/double");
BENCHMARK(BM_NumericIk<FumanoidLeg, float>)->Name("Chain/NumericIk/fumanoid/float");
BENCHMARK(BM_KdlLmaIk<FumanoidLeg>)->Name("Chain/NumericIk/fumanoid/KDL_LMA");
BENCHMARK(BM_NumericIkUnreachable)->Name("Chain/NumericIk/fumanoid/unreachable/double");
BENCHMARK(BM_Operation<kFk, SixDofLeg, double>)->Name("Chain/Fk/sixdof/double");
BENCHMARK(BM_KdlFk<SixDofLeg>)->Name("Chain/Fk/sixdof/KDL");
BENCHMARK(BM_Operation<kJacobian, SixDofLeg, double>)->Name("Chain/Jacobian/sixdof/double");
BENCHMARK(BM_KdlJacobian<SixDofLeg>)->Name("Chain/Jacobian/sixdof/KDL");
BENCHMARK(BM_NumericIk<SixDofLeg, double>)->Name("Chain/NumericIk/sixdof/double");
BENCHMARK(BM_KdlLmaIk<SixDofLeg>)->Name("Chain/NumericIk/sixdof/KDL_LMA");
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
