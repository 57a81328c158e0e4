// The joint kinds a chain is made of (thesis §2.2, §5.2). A kind is a type:
// it fixes the structure (axis, sign, coupling) at compile time; its numbers
// (placement, DH row, bar vector, limits, masses) live in JointGeometry.
#pragma once

#include "legkit/core/rotation.hpp"

namespace legkit {

enum class JointKind { revolute, prismatic, fixed, dh_revolute, dh_prismatic, parallelogram };

namespace detail {
/// What the one-axis kinds share: the kind, the axis, its sign, one DoF.
template <JointKind K, Axis A, int Sign> struct AxisJoint {
  static_assert(Sign == 1 || Sign == -1, "Sign is +1 or -1");
  static constexpr JointKind kind = K;
  static constexpr Axis axis = A;
  static constexpr int sign = Sign;
  static constexpr int dof = 1;
};
}  // namespace detail

/// Rotation by Sign·q about axis A of the joint frame (placed by origin).
template <Axis A, int Sign = 1> struct Revolute : detail::AxisJoint<JointKind::revolute, A, Sign> {};

/// Translation by Sign·q along axis A of the joint frame (placed by origin).
template <Axis A, int Sign = 1> struct Prismatic : detail::AxisJoint<JointKind::prismatic, A, Sign> {};

/// A rigid offset (origin only), e.g. the FUmanoid knee piece or the sole.
struct Fixed {
  static constexpr JointKind kind = JointKind::fixed;
  static constexpr int dof = 0;
};

/// Standard DH row with θ the variable: Rz(θ0 + q)·Tz(d)·Tx(r)·Rx(α).
struct DhRevolute {
  static constexpr JointKind kind = JointKind::dh_revolute;
  static constexpr int dof = 1;
};

/// Standard DH row with d the variable: Rz(θ0)·Tz(d0 + q)·Tx(r)·Rx(α).
struct DhPrismatic {
  static constexpr JointKind kind = JointKind::dh_prismatic;
  static constexpr int dof = 1;
};

/// A sheared parallelogram (thesis §4.1, §5.2): one actuated angle q turns the
/// bars by Sign·q about axis A; the distal frame sits at the end of the bar
/// vector and keeps the joint frame's orientation (in FK: two parallel revolute
/// axes, the second at −q). The bars may carry mass (JointGeometry::bar_body).
template <Axis A, int Sign = 1> struct Parallelogram : detail::AxisJoint<JointKind::parallelogram, A, Sign> {};

}  // namespace legkit
