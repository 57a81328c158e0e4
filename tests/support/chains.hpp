// Chains the property tests run on: the FUmanoid leg, a standard 6-DoF leg
// (hip yaw-roll-pitch, knee, ankle pitch-roll) and a long synthetic chain that
// uses every joint kind with rotated placements, DH rows and massive bars.
// Plus seeded random configurations within limits.
#pragma once

#include "legkit/chain/model.hpp"
#include "legkit/robots/fumanoid.hpp"

#include <random>

namespace legkit::testing {

using FumanoidLeg = fumanoid::LegChain;

/// A standard 6-DoF humanoid leg with a sole offset (numbers assumed, not a robot's).
using SixDofLeg = Chain<Revolute<Axis::Z>, Revolute<Axis::X>, Revolute<Axis::Y>, Revolute<Axis::Y>,
                        Revolute<Axis::Y>, Revolute<Axis::X>, Fixed>;

inline ChainGeometry<SixDofLeg, double> six_dof_leg_geometry() {
  ChainGeometry<SixDofLeg, double> g{};
  g.base = {1.5, {0.0, 0.0, 0.1}};
  g.joints[0].origin = {0.0, 0.035, -0.03, 0, 0, 0};
  g.joints[0].limits = {-1.2, 1.2};
  g.joints[0].body = {0.05, {0.0, 0.0, -0.01}};
  g.joints[1].limits = {-0.5, 0.8};
  g.joints[1].body = {0.15, {0.01, 0.0, 0.0}};
  g.joints[2].limits = {-1.6, 1.0};
  g.joints[2].body = {0.12, {0.0, 0.0, -0.06}};
  g.joints[3].origin = {0.0, 0.0, -0.11, 0, 0, 0};
  g.joints[3].limits = {0.0, 2.3};
  g.joints[3].body = {0.07, {0.0, 0.0, -0.05}};
  g.joints[4].origin = {0.0, 0.0, -0.11, 0, 0, 0};
  g.joints[4].limits = {-1.2, 1.2};
  g.joints[4].body = {0.15, {0.0, 0.0, 0.0}};
  g.joints[5].limits = {-0.8, 0.8};
  g.joints[5].body = {0.07, {0.02, 0.0, -0.02}};
  g.joints[6].origin = {0.0, 0.0, -0.03, 0, 0, 0};
  return g;
}

/// 16 joints, 14 DoF: every kind, both signs, rotated placements.
using SyntheticChain =
    Chain<Revolute<Axis::Z, -1>, Prismatic<Axis::X>, DhRevolute, Parallelogram<Axis::X, -1>,
          Fixed, Revolute<Axis::Y>, DhPrismatic, Parallelogram<Axis::Z>, Revolute<Axis::X, -1>,
          Prismatic<Axis::Y, -1>, DhRevolute, Revolute<Axis::Z>, Fixed, Parallelogram<Axis::Y>,
          Revolute<Axis::Y, -1>, DhRevolute>;

/// Random numbers for the synthetic chain, from a seed.
inline ChainGeometry<SyntheticChain, double> synthetic_geometry(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> len(-0.1, 0.1), ang(-3.0, 3.0), mass(0.05, 0.5);
  ChainGeometry<SyntheticChain, double> g{};
  g.base = {mass(rng), {len(rng), len(rng), len(rng)}};
  for (auto& j : g.joints) {
    j.origin = {len(rng), len(rng), len(rng), ang(rng), ang(rng), ang(rng)};
    j.dh = {ang(rng), len(rng), len(rng), ang(rng)};
    j.bar = {len(rng), len(rng), len(rng)};
    j.limits = {-1.5, 1.5};
    j.body = {mass(rng), {len(rng), len(rng), len(rng)}};
    j.bar_body = {mass(rng), {len(rng), len(rng), len(rng)}};
  }
  return g;
}

/// A long revolute-only chain (for scaling sweeps): N joints alternating axes.
template <std::size_t... I> auto revolute_chain_type(std::index_sequence<I...>)
    -> Chain<Revolute<static_cast<Axis>(I % 3)>...>;
template <std::size_t N> using RevoluteChain = decltype(revolute_chain_type(std::make_index_sequence<N>{}));

template <std::size_t N> ChainGeometry<RevoluteChain<N>, double> revolute_chain_geometry() {
  ChainGeometry<RevoluteChain<N>, double> g{};
  for (std::size_t i = 0; i < N; ++i) {
    g.joints[i].origin = {0.01, 0.0, -0.03, 0, 0, 0};
    g.joints[i].body = {0.1, {0.0, 0.0, -0.015}};
  }
  return g;
}

/// Uniform random configuration inside the model's limits.
template <class Chain_, class S, class Rng>
Vec<S, Chain_::dof> random_configuration(const Model<Chain_, S>& model, Rng& rng) {
  Vec<S, Chain_::dof> q;
  for (int k = 0; k < Chain_::dof; ++k) {
    std::uniform_real_distribution<double> u(static_cast<double>(model.q_lower(k)),
                                             static_cast<double>(model.q_upper(k)));
    q(k) = S(u(rng));
  }
  return q;
}

/// A seeded random six-revolute leg of chain type C (issue 12's test legs): hip axes up to 4 cm apart, ankle axes
/// up to 2 cm, placements tilted up to 10°, sides mirrored in y, asymmetric masses.
template <class C> ChainGeometry<C, double> random_leg(std::mt19937& rng, bool left, bool offsets = true) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.1, 0.35), mass(0.05, 1.5);
  const auto ball = [&](double r) {
    std::array<double, 3> v{};
    do { v = {u(rng), u(rng), u(rng)}; } while (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > 1.0);
    for (double& x : v) x *= offsets ? r : 0.0;
    return v;
  };
  const auto tilt = [&](double a) { return offsets ? a * u(rng) : 0.0; };
  ChainGeometry<C, double> g{};
  const double side = left ? 1.0 : -1.0;
  g.base = {mass(rng), {0.01 * u(rng), 0.01 * u(rng), 0.1}};
  g.joints[0].origin = {0.01 * u(rng), side * (0.05 + 0.05 * std::abs(u(rng))), -0.03 - 0.07 * std::abs(u(rng)),
                        tilt(0.05), tilt(0.05), tilt(0.05)};
  const auto h1 = ball(0.04), h2 = ball(0.04), a5 = ball(0.02);
  g.joints[1].origin = {h1[0], h1[1], h1[2], tilt(0.17), tilt(0.17), tilt(0.17)};
  g.joints[2].origin = {h2[0], h2[1], h2[2], tilt(0.17), tilt(0.17), tilt(0.17)};
  g.joints[3].origin = {0.02 * u(rng), 0.02 * u(rng), -len(rng), tilt(0.05), tilt(0.05), tilt(0.05)};
  g.joints[4].origin = {0.02 * u(rng), 0.02 * u(rng), -len(rng), tilt(0.05), tilt(0.05), tilt(0.05)};
  g.joints[5].origin = {a5[0], a5[1], a5[2], tilt(0.17), tilt(0.17), tilt(0.17)};
  g.joints[6].origin = {0.03 * u(rng), 0.01 * u(rng), -0.02 - 0.04 * std::abs(u(rng)), 0, 0, 0};
  for (std::size_t i = 0; i < 6; ++i) {
    g.joints[i].limits = {-0.5 - std::abs(u(rng)), 0.5 + std::abs(u(rng))};
    g.joints[i].body = {mass(rng), {0.03 * u(rng), 0.03 * u(rng), -0.05 * std::abs(u(rng))}};
  }
  g.joints[3].limits = u(rng) > 0 ? Limits<double>{-0.1, 2.4} : Limits<double>{-2.4, 0.1};
  return g;
}

}  // namespace legkit::testing
