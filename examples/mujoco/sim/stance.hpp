// A standing pose for any robot on legkit's humanoid model: waist and limbs
// where the caller puts them, both soles level at a given height below the
// pelvis, and the pelvis shifted over the soles until the whole-robot CoM lies
// above the middle between them (static balance, thesis §3.2). The legs come
// from a leg IK given as a type, so a robot switches solvers in one line.
#pragma once

#include "legkit/chain/humanoid.hpp"

#include <optional>

namespace legkit::sim {

/// q_upper gives the waist and limbs (its leg entries are ignored); the soles
/// are placed level at p_PelvisSole (left; the right one mirrored in y),
/// both shifted along x until the CoM is com_ahead_m ahead of their midpoint
/// (e.g. over the middle of feet that reach further forward than back). Empty
/// if a leg IK fails. LegIk: any type whose solve(Pose) returns something with
/// ok() and q (the leg IK of legkit/ik/, e.g. LegIk<Chain, double>).
template <class LegIk, class Chains_>
std::optional<typename Humanoid<Chains_, double>::Configuration> balanced_stance(
    const HumanoidGeometry<Chains_, double>& geometry, typename Humanoid<Chains_, double>::Configuration q_upper,
    const Vec3<double>& p_PelvisSole, LegIk left, LegIk right, double com_ahead_m = 0.0) {
  using H = Humanoid<Chains_, double>;
  const H robot(geometry);
  HumanoidData<Chains_, double> data;
  typename H::Configuration q = q_upper;
  double dx = 0.0;
  for (int it = 0; it < 20; ++it) {
    for (Side side : {Side::left, Side::right}) {
      Pose<double> X;
      X.p = Vec3<double>(p_PelvisSole.x() + dx, side == Side::left ? p_PelvisSole.y() : -p_PelvisSole.y(), p_PelvisSole.z());
      const auto r = (side == Side::left ? left : right).solve(X);
      if (!r.ok()) return std::nullopt;
      q.template segment<Chains_::leg_dof>(Chains_::leg_offset(side)) = r.q;
    }
    const Vec3<double> c = center_of_mass(robot, data, q);
    const double mid = 0.5 * (X_PelvisSole(data, Side::left).p.x() + X_PelvisSole(data, Side::right).p.x()) + com_ahead_m;
    if (std::abs(c.x() - mid) < 1e-9) break;
    dx += c.x() - mid;  // move the soles under the CoM
  }
  return q;
}

}  // namespace legkit::sim
