// Forward kinematics (thesis §2.2, §5.2): the pose of every joint's distal
// frame in the base frame. The loop over joints is unrolled at compile time;
// each joint kind applies only its own cheap transform.
#pragma once

#include "legkit/chain/model.hpp"
#include "legkit/core/static_for.hpp"

namespace legkit {
namespace detail {

/// to = from, column by column. Why not Eigen's Mat3 assignment: for float it
/// copies the nine entries as two 4-float packets and one float, which straddle
/// the columns, while the column arithmetic is scalar; the two met in shuffles
/// and in stores reloaded as packets (about 100 instructions of a float leg FK).
/// (Written out: a loop over the columns is not always unrolled at -O2, and a
/// run-time column index keeps a local frame out of registers.)
template <class S> void copy_columns(const Mat3<S>& from, Mat3<S>& to) noexcept {
  to.col(0) = from.col(0);
  to.col(1) = from.col(1);
  to.col(2) = from.col(2);
}
template <class S> void copy_frame(const Pose<S>& from, Pose<S>& to) noexcept {
  copy_columns(from.R, to.R);
  to.p = from.p;
}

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
    copy_columns(X_parent.R, X_joint.R);
  } else {
    X_joint.R.noalias() = X_parent.R * j.R0;
  }
}

/// The first joint's frame: its placement in the base frame.
template <class S> void place_first(const JointModel<S>& j, Pose<S>& X_joint) noexcept {
  X_joint.p = j.p0;
  copy_columns(j.R0, X_joint.R);
}

/// R = P·Rot_A(angle) given c, s: the axis column is P's, the other two turn
/// (post_rotate's products, written into R without a copy in between).
template <Axis A, class S> void turn_columns(const Mat3<S>& P, const S& c, const S& s, Mat3<S>& R) noexcept {
  constexpr int a = static_cast<int>(A), ci = (a + 1) % 3, cj = (a + 2) % 3;
  R.col(a) = P.col(a);
  R.col(ci) = c * P.col(ci) + s * P.col(cj);
  R.col(cj) = c * P.col(cj) - s * P.col(ci);
}

/// cos and sin of the angle each joint turns by (revolute and parallelogram:
/// q, with the joint's sign on sin; DH rows: theta), all computed before the
/// first frame. Why: a libm call clobbers every SSE register, so sincos calls
/// between the frame products made the compiler spill the parent frame before
/// each call and reload it after (about 130 of the 790 instructions of the
/// FUmanoid leg's float FK).
template <class S, std::size_t N> struct JointAngles {
  std::array<S, N> c{}, s{};
};

template <class Chain, class S, class Derived>
void joint_angles(const Model<Chain, S>& model, const Eigen::MatrixBase<Derived>& q,
                  JointAngles<S, Chain::n_joints>& t) noexcept {
  using std::cos; using std::sin;
  static_for<Chain::n_joints>([&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    using Joint = typename Chain::template joint<i>;
    constexpr int k = Chain::dof_index[i];
    const S qi = k >= 0 ? S(q(k >= 0 ? k : 0)) : S(0);
    if constexpr (Joint::kind == JointKind::revolute || Joint::kind == JointKind::parallelogram) {
      t.c[i] = cos(qi);
      t.s[i] = S(Joint::sign) * sin(qi);
    } else if constexpr (Joint::kind == JointKind::dh_revolute || Joint::kind == JointKind::dh_prismatic) {
      const S theta = Joint::kind == JointKind::dh_revolute ? model.joints[i].dh_theta + qi : model.joints[i].dh_theta;
      t.c[i] = cos(theta);
      t.s[i] = sin(theta);
    }
  });
}

/// One joint's frame X from its parent's; c, s from joint_angles(). Both
/// frames are locals of forward_kinematics() (kept in registers; Data is only
/// written, never read back, so stores into it cannot force reloads).
template <class Joint, bool First, class S, class Chain>
void fk_step(const JointModel<S>& j, const Pose<S>& X_parent, const S& q, const S& c, const S& s,
             Data<Chain, S>& d, std::size_t i, Pose<S>& X) noexcept {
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
    constexpr int a = static_cast<int>(Joint::axis);
    if (j.R0_is_identity) {
      // The common case in one step: the parent's columns turned about the
      // axis. A first joint's parent is the identity (a constant the compiler
      // sees), so its products by 0 and 1 fold away: the same operations as
      // turning the stored R0 = I, hence the same results.
      const Mat3<S>& P = X_parent.R;
      if constexpr (First) {
        X.p = j.p0;
      } else {
        place_origin(j, X_parent, X.p);
      }
      d.axis[i] = P.col(a) * S(Joint::sign);
      d.p_axis[i] = X.p;
      turn_columns<Joint::axis>(P, c, s, X.R);
    } else {
      place();
      d.axis[i] = X.R.col(a) * S(Joint::sign);
      d.p_axis[i] = X.p;
      detail::post_rotate<Joint::axis>(X.R, c, s);
    }
  } else if constexpr (Joint::kind == JointKind::prismatic) {
    place();
    const Vec3<S> axis = X.R.col(static_cast<int>(Joint::axis)) * S(Joint::sign);
    d.axis[i] = axis;
    d.p_axis[i] = X.p;
    X.p += axis * q;
  } else if constexpr (Joint::kind == JointKind::parallelogram) {
    place();
    d.axis[i] = X.R.col(static_cast<int>(Joint::axis)) * S(Joint::sign);
    d.p_axis[i] = X.p;
    d.cos_q[i] = c;
    d.sin_q[i] = s;
    const Vec3<S> bar = detail::rotate_vector<Joint::axis>(j.bar, c, s);
    X.p.noalias() += X.R * bar;  // orientation unchanged: the second axis turns back by -q
  } else {  // DH rows: the joint axis is the parent frame's z
    const S dz = Joint::kind == JointKind::dh_prismatic ? j.dh_d + q : j.dh_d;
    const Vec3<S> axis = X_parent.R.col(2);
    d.axis[i] = axis;
    d.p_axis[i] = X_parent.p;
    copy_columns(X_parent.R, X.R);
    detail::post_rotate<Axis::Z>(X.R, c, s);
    X.p = X_parent.p + axis * dz + X.R.col(0) * j.dh_r;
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
  detail::JointAngles<Scalar_, Chain_::n_joints> t;
  detail::joint_angles(model, q, t);
  Pose<Scalar_> X_parent{};  // the base frame, then each joint's frame in turn
  detail::static_for<Chain_::n_joints>([&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    using Joint = typename Chain_::template joint<i>;
    constexpr int k = Chain_::dof_index[i];
    const Scalar_ qi = k >= 0 ? Scalar_(q(k >= 0 ? k : 0)) : Scalar_(0);
    Pose<Scalar_> X;
    detail::fk_step<Joint, i == 0>(model.joints[i], X_parent, qi, t.c[i], t.s[i], data, i, X);
    detail::copy_frame(X, data.X_BaseBody[i]);
    detail::copy_frame(X, X_parent);
  });
  return data.X_BaseTip();
}

namespace detail {
/// forward_kinematics() as a call, for the CoM algorithms (and the float
/// Jacobian). Why: flattened into center_of_mass(model, data, q), GCC forwarded
/// the stored frames to the CoM pass in registers, more than there are, and
/// spilled them (float CoM of the FUmanoid leg 1445 instructions, about 1220
/// with the call).
template <class Chain_, class Scalar_, class Derived>
LEGKIT_NOINLINE const Pose<Scalar_>& forward_kinematics_call(const Model<Chain_, Scalar_>& model,
                                                               Data<Chain_, Scalar_>& data,
                                                               const Eigen::MatrixBase<Derived>& q) noexcept {
  return forward_kinematics(model, data, q);
}
}  // namespace detail

}  // namespace legkit
