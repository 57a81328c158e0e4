// Centre of mass and its 3×N Jacobian by augmented bodies (thesis §2.2, §5.2,
// after Boulic et al. 1996). The column of a parallelogram joint is derived
// from ∂G/∂q (digest erratum): the distal mass translates by z × (p_{i+1} − p_i),
// the bars' own mass turns about the axis.
#pragma once

#include "legkit/chain/forward_kinematics.hpp"

namespace legkit {

/// Fills data.subtree_moment, data.p_com_bar (parallelograms) and data.p_com
/// from the frames of the last forward_kinematics() call; returns the CoM of
/// the chain including its base body, in the base frame. A massless chain
/// returns the base frame origin.
template <class Chain_, class Scalar_>
LEGKIT_FLATTEN const Vec3<Scalar_>& center_of_mass(const Model<Chain_, Scalar_>& model,
                                                   Data<Chain_, Scalar_>& data) noexcept {
  Vec3<Scalar_> moment_distal = Vec3<Scalar_>::Zero();  // Σ m·p of the bodies beyond
  detail::static_for_reverse<Chain_::n_joints>([&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    using Joint = typename Chain_::template joint<i>;
    const detail::JointModel<Scalar_>& j = model.joints[i];
    const Pose<Scalar_>& X = data.X_BaseBody[i];
    // m·(R·c + p) = R·(m·c) + m·p: the body's first moment, c never formed.
    if (j.has_mass) {
      if (!j.com_at_origin) moment_distal.noalias() += X.R * j.mass_com;
      moment_distal += j.mass * X.p;
    }
    if constexpr (Joint::kind == JointKind::parallelogram) {
      // The bars turn with q about the axis through p_axis.
      const Vec3<Scalar_> c_rel =
          X.R * detail::rotate_vector<Joint::axis>(j.bar_com, data.cos_q[i], data.sin_q[i]);
      data.p_com_bar[i] = data.p_axis[i] + c_rel;
      moment_distal += j.bar_mass * data.p_com_bar[i];
    }
    data.subtree_moment[i] = moment_distal;
  });
  const Scalar_ m_total = model.total_mass;
  if (m_total > Scalar_(0)) {
    data.p_com = (moment_distal + model.base_mass * model.base_com) / m_total;
  } else {
    data.p_com.setZero();
  }
  return data.p_com;
}

/// The 3×N Jacobian of the chain's CoM, from the quantities of the last
/// center_of_mass() call. A massless chain gives a zero Jacobian.
template <class Chain_, class Scalar_, class Derived>
LEGKIT_FLATTEN void com_jacobian(const Model<Chain_, Scalar_>& model, const Data<Chain_, Scalar_>& data,
                  Eigen::MatrixBase<Derived>& J) noexcept {
  static_assert(Derived::RowsAtCompileTime == 3 && Derived::ColsAtCompileTime == Chain_::dof,
                "J is 3 x dof");
  const Scalar_ inv_m = model.total_mass > Scalar_(0) ? Scalar_(1) / model.total_mass : Scalar_(0);
  detail::static_for<Chain_::n_joints>([&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    using Joint = typename Chain_::template joint<i>;
    constexpr int k = Chain_::dof_index[i];
    if constexpr (k >= 0) {
      const Vec3<Scalar_>& z = data.axis[i];
      const Scalar_ m = model.subtree_mass[i];
      if constexpr (Joint::kind == JointKind::revolute || Joint::kind == JointKind::dh_revolute) {
        J.col(k) = inv_m * z.cross(data.subtree_moment[i] - m * data.p_axis[i]);
      } else if constexpr (Joint::kind == JointKind::parallelogram) {
        const Scalar_ m_bar = model.joints[i].bar_mass;
        J.col(k) = inv_m * ((m - m_bar) * z.cross(data.X_BaseBody[i].p - data.p_axis[i]) +
                            m_bar * z.cross(data.p_com_bar[i] - data.p_axis[i]));
      } else {  // prismatic kinds: the whole distal mass slides along z
        J.col(k) = (inv_m * m) * z;
      }
    }
  });
}

/// Forward kinematics at q, the CoM, and its Jacobian. Returns the CoM.
template <class Chain_, class Scalar_, class DerivedQ, class DerivedJ>
LEGKIT_FLATTEN const Vec3<Scalar_>& com_jacobian(const Model<Chain_, Scalar_>& model, Data<Chain_, Scalar_>& data,
                                  const Eigen::MatrixBase<DerivedQ>& q,
                                  Eigen::MatrixBase<DerivedJ>& J) noexcept {
  detail::forward_kinematics_call(model, data, q);
  center_of_mass(model, data);
  com_jacobian(model, data, J);
  return data.p_com;
}

/// Forward kinematics at q and the chain's CoM.
template <class Chain_, class Scalar_, class DerivedQ>
LEGKIT_FLATTEN const Vec3<Scalar_>& center_of_mass(const Model<Chain_, Scalar_>& model,
                                    Data<Chain_, Scalar_>& data,
                                    const Eigen::MatrixBase<DerivedQ>& q) noexcept {
  detail::forward_kinematics_call(model, data, q);
  return center_of_mass(model, data);
}

}  // namespace legkit
