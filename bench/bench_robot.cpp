// Whole-robot FK + CoM (issue 14, item 3) beside its parts measured alone, in
// the same run: a Biped (both legs and a rigid upper body,
// center_of_mass(robot, data, q_left, q_right)) and the Humanoid tree (legs,
// waist, arms, head: center_of_mass(robot, data, q)) of the FUmanoid, the OP3
// and (Humanoid only: it has a waist) the G1, against one leg's FK + CoM
// (center_of_mass(leg, data, q)) and each upper-body chain's FK + CoM alone,
// on the same 64 cycled whole-robot configurations. scripts/bench-report turns
// them into whole / (2 × leg + upper body), target ≤ 1.3×.
// "leg" is the left leg; the right one is measured too, since a mirrored
// placement may fall into another placement class.
// Names: Robot/<robot>/<biped|humanoid|leg|right_leg|waist|limb/I>/<scalar>.
#include "whole_robots.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <vector>

using namespace legkit;
using namespace legkit::bench;

namespace {

constexpr int kConfigs = kRobotConfigs;

double load_now() {
  double load[1] = {-1.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

/// Whole humanoid: FK of every chain and the whole-robot CoM.
template <class R, class S> void BM_Humanoid(benchmark::State& state) {
  const auto robot = R::template humanoid<S>();
  HumanoidData<typename HumanoidOf<R, S>::Chains, S> data;
  const auto qs = robot_configurations<R, S>();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(center_of_mass(robot, data, qs[i++ % kConfigs]).data());
    benchmark::ClobberMemory();
  }
  state.counters["load"] = load_now();
}

/// Biped: both legs' FK + CoM and the whole-robot CoM (the legs' parts of the same configurations).
template <class R, class S> void BM_Biped(benchmark::State& state) {
  const auto robot = R::template biped<S>();
  using H = HumanoidOf<R, S>;
  using Leg = typename H::Chains::Leg;
  static_assert(std::is_same_v<typename decltype(robot)::Leg, Model<Leg, S>>, "Biped and Humanoid share the leg");
  BipedData<Leg, S> data;
  const auto ql = part_configurations<R, S, -1>(), qr = part_configurations<R, S, -3>();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % kConfigs;
    benchmark::DoNotOptimize(center_of_mass(robot, data, ql[k], qr[k]).data());
    benchmark::ClobberMemory();
  }
  state.counters["load"] = load_now();
}

/// One chain of the humanoid alone: FK + CoM of that chain at its part of the configurations.
/// Part: -1 the left leg, -3 the right leg, -2 the waist, I >= 0 limb I.
template <class R, class S, int Part> void BM_Part(benchmark::State& state) {
  const auto robot = R::template humanoid<S>();
  const auto& model = part_model<Part>(robot);
  Data<typename std::remove_cvref_t<decltype(model)>::Chain, S> data;
  const auto qs = part_configurations<R, S, Part>();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(center_of_mass(model, data, qs[i++ % kConfigs]).data());
    benchmark::ClobberMemory();
  }
  state.counters["load"] = load_now();
}

template <class R, class S> void register_robot(const std::string& robot, const std::string& scalar) {
  const auto name = [&](const std::string& what) { return "Robot/" + robot + "/" + what + "/" + scalar; };
  if constexpr (R::has_biped) benchmark::RegisterBenchmark(name("biped").c_str(), BM_Biped<R, S>);
  benchmark::RegisterBenchmark(name("humanoid").c_str(), BM_Humanoid<R, S>);
  benchmark::RegisterBenchmark(name("leg").c_str(), BM_Part<R, S, -1>);
  benchmark::RegisterBenchmark(name("right_leg").c_str(), BM_Part<R, S, -3>);
  benchmark::RegisterBenchmark(name("waist").c_str(), BM_Part<R, S, -2>);
  detail::static_for<HumanoidOf<R, S>::n_limbs>([&](auto I) {
    constexpr int i = int(decltype(I)::value);
    benchmark::RegisterBenchmark(name("limb/" + std::to_string(i)).c_str(), BM_Part<R, S, i>);
  });
}

const bool registered = [] {
  register_robot<Fumanoid, double>("fumanoid", "double");
  register_robot<Fumanoid, float>("fumanoid", "float");
  register_robot<Op3, double>("op3", "double");
  register_robot<Op3, float>("op3", "float");
  register_robot<G1, double>("g1", "double");
  register_robot<G1, float>("g1", "float");
  return true;
}();

}  // namespace
