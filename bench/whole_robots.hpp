// The whole robots the whole-robot benchmarks (bench_robot.cpp) and their
// instruction counter (tools/robot_ops.cpp) share: each robot's Humanoid and
// (where it has one) Biped, and 64 seeded whole-robot configurations.
#pragma once

#include "support/chains.hpp"

#include "legkit/chain/biped.hpp"
#include "legkit/chain/humanoid.hpp"
#include "legkit/robots/fumanoid.hpp"
#include "legkit/robots/op3.hpp"
#include "legkit/robots/unitree_g1.hpp"

#include <random>
#include <vector>

namespace legkit::bench {

inline constexpr int kRobotConfigs = 64;

/// Each robot's whole-robot models; has_biped: whether a Biped (rigid upper body) exists for it.
struct Fumanoid {
  static constexpr bool has_biped = true;
  template <class S> static auto humanoid() { return fumanoid::make_humanoid<S>(); }
  template <class S> static auto biped() { return fumanoid::make_robot<S>(); }
};
struct Op3 {
  static constexpr bool has_biped = true;
  template <class S> static auto humanoid() { return op3::make_humanoid<S>(); }
  template <class S> static auto biped() { return op3::make_robot<S>(); }
};
struct G1 {
  static constexpr bool has_biped = false;
  template <class S> static auto humanoid() { return unitree_g1::make_humanoid<S>(); }
};

template <class R, class S> using HumanoidOf = decltype(R::template humanoid<S>());

/// 64 whole-robot configurations, each chain's part uniform in its limits (seeded).
template <class R, class S> std::vector<typename HumanoidOf<R, S>::Configuration> robot_configurations() {
  const auto robot = R::template humanoid<S>();
  std::mt19937 rng(14);
  std::vector<typename HumanoidOf<R, S>::Configuration> out(kRobotConfigs);
  for (auto& q : out)
    robot.for_each_part([&](const auto& model, int offset) {
      constexpr int n = std::remove_cvref_t<decltype(model)>::dof;
      if constexpr (n > 0) q.template segment<n>(offset) = testing::random_configuration(model, rng);
    });
  return out;
}

/// One chain of the humanoid: Part -1 the left leg, -3 the right leg, -2 the waist, I >= 0 limb I.
template <int Part, class H> const auto& part_model(const H& robot) {
  if constexpr (Part == -1) return robot.left_leg;
  else if constexpr (Part == -3) return robot.right_leg;
  else if constexpr (Part == -2) return robot.waist;
  else return std::get<std::size_t(Part)>(robot.limbs);
}

/// That chain's part of a whole-robot configuration.
template <int Part, class H, class Q> auto part_q(const Q& q) {
  using M = std::remove_cvref_t<decltype(part_model<Part>(std::declval<const H&>()))>;
  Vec<typename H::Scalar, M::dof> out;
  if constexpr (Part == -1) out = H::leg_q(q, Side::left);
  else if constexpr (Part == -3) out = H::leg_q(q, Side::right);
  else if constexpr (Part == -2) out = H::waist_q(q);
  else out = H::template limb_q<std::size_t(Part)>(q);
  return out;
}

/// One chain's parts of robot_configurations(): Part as for part_model (-3 the right leg).
template <class R, class S, int Part> auto part_configurations() {
  using H = HumanoidOf<R, S>;
  using M = std::remove_cvref_t<decltype(part_model<Part>(std::declval<const H&>()))>;
  std::vector<Vec<S, M::dof>> out;
  for (const auto& q : robot_configurations<R, S>()) out.push_back(part_q<Part, H>(q));
  return out;
}

}  // namespace legkit::bench
