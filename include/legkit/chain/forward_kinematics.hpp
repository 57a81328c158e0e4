// Forward kinematics (thesis §2.2, §5.2): the pose of every joint's distal
// frame in the base frame. The loop over joints is unrolled at compile time;
// each joint kind applies only its own cheap transform.
#pragma once

#include "legkit/chain/model.hpp"
#include "legkit/core/static_for.hpp"

namespace legkit {
namespace detail {

/// The joint frame's origin: the parent's moved by the placement's offset
/// (classified at model construction: none, along one axis, general). The
/// parent's rotation is read column by column, as it was written.
template <class S>
void place_origin(const JointModel<S>& j, const Pose<S>& X_parent, Vec3<S>& p) noexcept {
  const Mat3<S>& R = X_parent.R;
  switch (j.p0_kind) {
    case Translation::zero: p = X_parent.p; break;
    case Translation::x: p = R.col(0) * j.p0(0) + X_parent.p; break;
    case Translation::y: p = R.col(1) * j.p0(1) + X_parent.p; break;
    case Translation::z: p = R.col(2) * j.p0(2) + X_parent.p; break;
    case Translation::general:
      p.noalias() = R * j.p0;
      p += X_parent.p;
      break;
  }
}

/// The joint frame: parent body frame moved by the joint's placement (the
/// common cases, no rotation or no offset, skip their products).
template <class S>
void place(const JointModel<S>& j, const Pose<S>& X_parent, Pose<S>& X_joint) noexcept {
  place_origin(j, X_parent, X_joint.p);
  if (j.R0_is_identity) {
    for (int c = 0; c < 3; ++c) X_joint.R.col(c) = X_parent.R.col(c);
  } else {
    X_joint.R.noalias() = X_parent.R * j.R0;
  }
}

/// The first joint's frame: its placement in the base frame.
template <class S> void place_first(const JointModel<S>& j, Pose<S>& X_joint) noexcept {
  X_joint.p = j.p0;
  X_joint.R = j.R0;
}

template <class Joint, bool First, class S, class Chain>
void fk_step(const JointModel<S>& j, const Pose<S>& X_parent, const S& q, Data<Chain, S>& d,
             std::size_t i) noexcept {
  using std::cos; using std::sin;
  Pose<S>& X = d.X_BaseBody[i];
  const auto place = [&] {
    if constexpr (First) {
      place_first(j, X);
    } else {
      detail::place(j, X_parent, X);
    }
  };
  if constexpr (Joint::kind == JointKind::fixed) {
    place();
  } else if constexpr (Joint::kind == JointKind::revolute) {
    const S c = cos(q), s = S(Joint::sign) * sin(q);
    if (!First && j.R0_is_identity) {
      // The common case in one step: the parent's columns, turned about the
      // axis (post_rotate's products, without the copy in between).
      constexpr int a = static_cast<int>(Joint::axis), ci = (a + 1) % 3, cj = (a + 2) % 3;
      const Mat3<S>& P = X_parent.R;
      place_origin(j, X_parent, X.p);
      d.axis[i] = P.col(a) * S(Joint::sign);
      d.p_axis[i] = X.p;
      X.R.col(a) = P.col(a);
      X.R.col(ci) = c * P.col(ci) + s * P.col(cj);
      X.R.col(cj) = c * P.col(cj) - s * P.col(ci);
    } else {
      place();
      d.axis[i] = X.R.col(static_cast<int>(Joint::axis)) * S(Joint::sign);
      d.p_axis[i] = X.p;
      detail::post_rotate<Joint::axis>(X.R, c, s);
    }
  } else if constexpr (Joint::kind == JointKind::prismatic) {
    place();
    d.axis[i] = X.R.col(static_cast<int>(Joint::axis)) * S(Joint::sign);
    d.p_axis[i] = X.p;
    X.p += d.axis[i] * q;
  } else if constexpr (Joint::kind == JointKind::parallelogram) {
    place();
    d.axis[i] = X.R.col(static_cast<int>(Joint::axis)) * S(Joint::sign);
    d.p_axis[i] = X.p;
    d.cos_q[i] = S(cos(q));
    d.sin_q[i] = S(S(Joint::sign) * sin(q));
    const Vec3<S> bar = detail::rotate_vector<Joint::axis>(j.bar, d.cos_q[i], d.sin_q[i]);
    X.p.noalias() += X.R * bar;  // orientation unchanged: the second axis turns back by -q
  } else {  // DH rows: the joint axis is the parent frame's z
    const S theta = Joint::kind == JointKind::dh_revolute ? j.dh_theta + q : j.dh_theta;
    const S dz = Joint::kind == JointKind::dh_prismatic ? j.dh_d + q : j.dh_d;
    d.axis[i] = X_parent.R.col(2);
    d.p_axis[i] = X_parent.p;
    X.R = X_parent.R;
    const S c = cos(theta), s = sin(theta);
    detail::post_rotate<Axis::Z>(X.R, c, s);
    X.p = X_parent.p + d.axis[i] * dz + X.R.col(0) * j.dh_r;
    detail::post_rotate<Axis::X>(X.R, j.dh_cos_alpha, j.dh_sin_alpha);
  }
}

}  // namespace detail

/// Fills data.X_BaseBody (every joint's distal frame), data.axis and
/// data.p_axis for configuration q. Returns the tip pose X_BaseTip.
template <class Chain_, class Scalar_, class Derived>
LEGKIT_FLATTEN const Pose<Scalar_>& forward_kinematics(const Model<Chain_, Scalar_>& model,
                                        Data<Chain_, Scalar_>& data,
                                        const Eigen::MatrixBase<Derived>& q) noexcept {
  static_assert(Derived::SizeAtCompileTime == Chain_::dof, "q has the chain's DoF count");
  const Pose<Scalar_> X_identity{};
  detail::static_for<Chain_::n_joints>([&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    using Joint = typename Chain_::template joint<i>;
    constexpr int k = Chain_::dof_index[i];
    const Pose<Scalar_>& X_parent = i == 0 ? X_identity : data.X_BaseBody[i == 0 ? 0 : i - 1];
    const Scalar_ qi = k >= 0 ? Scalar_(q(k >= 0 ? k : 0)) : Scalar_(0);
    detail::fk_step<Joint, i == 0>(model.joints[i], X_parent, qi, data, i);
  });
  return data.X_BaseTip();
}

}  // namespace legkit
