// The 6×N geometric Jacobian (thesis §2.2 in its standard form, erratum
// corrected) with the parallelogram rule of thesis §5.2: a parallelogram's
// linear column is z_i × (p_{i+1} − p_i), its angular column is 0.
#pragma once

#include "legkit/chain/forward_kinematics.hpp"

namespace legkit {

/// Jacobian of a point fixed to body `body` (index of a joint's distal frame),
/// given in the base frame: rows 0-2 linear velocity of the point, rows 3-5
/// angular velocity of the body, both in the base frame. Uses the frames of
/// the last forward_kinematics() call; columns of joints beyond `body` are 0.
template <class Chain_, class Scalar_, class Derived>
LEGKIT_FLATTEN void point_jacobian(const Data<Chain_, Scalar_>& data, std::size_t body,
                    const Vec3<Scalar_>& p_point, Eigen::MatrixBase<Derived>& J) noexcept {
  static_assert(Derived::RowsAtCompileTime == 6 && Derived::ColsAtCompileTime == Chain_::dof,
                "J is 6 x dof");
  detail::static_for<Chain_::n_joints>([&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    using Joint = typename Chain_::template joint<i>;
    constexpr int k = Chain_::dof_index[i];
    if constexpr (k >= 0) {
      if (i > body) {
        J.col(k).setZero();
      } else if constexpr (Joint::kind == JointKind::revolute ||
                           Joint::kind == JointKind::dh_revolute) {
        J.col(k).template head<3>() = data.axis[i].cross(p_point - data.p_axis[i]);
        J.col(k).template tail<3>() = data.axis[i];
      } else if constexpr (Joint::kind == JointKind::parallelogram) {
        // Only the bars turn; everything distal translates on the bar's circle.
        J.col(k).template head<3>() = data.axis[i].cross(data.X_BaseBody[i].p - data.p_axis[i]);
        J.col(k).template tail<3>().setZero();
      } else {  // prismatic, dh_prismatic
        J.col(k).template head<3>() = data.axis[i];
        J.col(k).template tail<3>().setZero();
      }
    }
  });
}

/// Jacobian of the tip frame's origin (see point_jacobian) from the frames of
/// the last forward_kinematics() call.
template <class Chain_, class Scalar_, class Derived>
void tip_jacobian(const Data<Chain_, Scalar_>& data, Eigen::MatrixBase<Derived>& J) noexcept {
  point_jacobian(data, Chain_::n_joints - 1, data.X_BaseTip().p, J);
}

/// Forward kinematics at q, then the tip Jacobian. Returns the tip pose.
/// FK is inlined in double and called in float, whichever was faster
/// (legkit_bench, FUmanoid leg: double 120 ns called, 95 ns inlined; float
/// 63 ns called, 67 ns inlined; OP3 the same way or even).
template <class Chain_, class Scalar_, class DerivedQ, class DerivedJ>
LEGKIT_FLATTEN const Pose<Scalar_>& jacobian(const Model<Chain_, Scalar_>& model, Data<Chain_, Scalar_>& data,
                              const Eigen::MatrixBase<DerivedQ>& q,
                              Eigen::MatrixBase<DerivedJ>& J) noexcept {
  if constexpr (std::is_same_v<Scalar_, float>) {
    detail::forward_kinematics_call(model, data, q);
  } else {
    forward_kinematics(model, data, q);
  }
  tip_jacobian(data, J);
  return data.X_BaseTip();
}

}  // namespace legkit
