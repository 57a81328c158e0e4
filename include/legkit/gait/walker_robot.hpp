// The robot adaptor of the walker: what Walker<...> needs to know about a
// robot (thesis §8: "only the IK is hardware-specific"). A robot is ported by
// writing one small adaptor over its leg IK and joint order; the walker code
// never changes (legkit/robots/fumanoid_walk.hpp, op3_walk.hpp).
#pragma once

#include "legkit/chain/geometry.hpp"
#include "legkit/core/scalar.hpp"
#include "legkit/ik/leg_ik_result.hpp"

#include <concepts>
#include <cstdint>
#include <type_traits>

namespace legkit::gait {

/// Where the walker wants one sole: position in the torso frame (REP-103) and
/// yaw about the torso's z; the sole stays parallel to the ground.
template <class Scalar_> struct FootTarget {
  Vec3<Scalar_> p_TorsoSole = Vec3<Scalar_>::Zero();
  Scalar_ yaw_rad = Scalar_(0);
};

/// What a leg IK call reported: ok, or the nearest safe solution (clamped) and why.
struct LegSolve {
  LegIkStatus status = LegIkStatus::ok;
  bool clamped = false;
};

/// A joint of the whole-body vector by its role, for stabilisers that turn a
/// hip or an ankle: index in the robot's joint vector (−1: the robot has no
/// such joint) and the sign that maps a turn about the torso's +x (roll) or +y
/// (pitch) axis, rad, to the joint angle.
template <class Scalar_> struct JointRole {
  int index = -1;
  Scalar_ sign = Scalar_(1);
};
template <class Scalar_> struct LegJointRoles {
  JointRole<Scalar_> hip_roll{}, hip_pitch{}, ankle_pitch{}, ankle_roll{}, shoulder_pitch{}, shoulder_roll{};
};

/// A type R models WalkerRobot if it names its scalar and whole-body joint
/// count and provides, all noexcept:
///  * `neutral_sole(side)`: the sole's place in the torso frame in the
///    standing stance (CoM over the feet' midpoint), m;
///  * `leg_length()`: hip to sole in that stance, m (the pendulum's l);
///  * `com_height()`: the CoM's height above the soles in that stance, m;
///  * `stance()`, `lower()`, `upper()`: the whole-body joint vector standing,
///    and its limits (rad);
///  * `solve_leg(side, target, q)`: that leg's joints for the target written
///    into the whole-body q, always finite and inside the limits (nearest mode);
///  * `roles(side)`: the joints stabilisers may move.
template <class R>
concept WalkerRobot = requires(R r, const R cr, Side side, const FootTarget<typename R::Scalar>& target,
                               Vec<typename R::Scalar, R::dof>& q) {
  typename R::Scalar;
  requires R::dof > 0;
  { cr.neutral_sole(side) } noexcept -> std::convertible_to<Vec3<typename R::Scalar>>;
  { cr.leg_length() } noexcept -> std::convertible_to<typename R::Scalar>;
  { cr.com_height() } noexcept -> std::convertible_to<typename R::Scalar>;
  { cr.stance() } noexcept -> std::convertible_to<Vec<typename R::Scalar, R::dof>>;
  { cr.lower() } noexcept -> std::convertible_to<Vec<typename R::Scalar, R::dof>>;
  { cr.upper() } noexcept -> std::convertible_to<Vec<typename R::Scalar, R::dof>>;
  { r.solve_leg(side, target, q) } noexcept -> std::same_as<LegSolve>;
  { cr.roles(side) } noexcept -> std::same_as<LegJointRoles<typename R::Scalar>>;
};

}  // namespace legkit::gait

namespace legkit::detail {

/// Every joint target finite and inside [lower, upper]: a non-finite one
/// takes hold's value (the last frame's) first. Returns how many changed.
template <class Scalar_, int Dof>
std::uint8_t clamp_joints(Vec<Scalar_, Dof>& q, const std::type_identity_t<Vec<Scalar_, Dof>>& hold,
                          const std::type_identity_t<Vec<Scalar_, Dof>>& lower,
                          const std::type_identity_t<Vec<Scalar_, Dof>>& upper) noexcept {
  std::uint8_t clamped = 0;
  for (int j = 0; j < Dof; ++j) {
    Scalar_ v = q(j);
    if (!legkit::detail::is_finite(v)) v = hold(j);
    const Scalar_ c = legkit::detail::clamp(v, lower(j), upper(j));
    if (c != q(j)) ++clamped;
    q(j) = c;
  }
  return clamped;
}

}  // namespace legkit::detail
