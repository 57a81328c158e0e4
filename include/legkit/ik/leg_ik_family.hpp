// What every leg IK generated from a chain type shares (leg_ik.hpp): the
// solver family read from the chain's joint kinds and axes at compile time,
// the fit of the real chain to that family, the checked answer, and the
// tolerances an answer is checked with.
#pragma once

#include "legkit/core/pose.hpp"
#include "legkit/ik/fumanoid_leg_ik.hpp"
#include "legkit/ik/leg_ik_result.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

namespace legkit {

enum class LegIkFamily { none, six_dof, fumanoid };

namespace detail {

/// The axes (in the chain type's joint frames) of the degrees of freedom, or
/// an empty list if some DoF joint is not a plain revolute joint.
template <class Chain_> constexpr std::array<Axis, (Chain_::dof > 0 ? Chain_::dof : 1)> dof_axes() noexcept {
  std::array<Axis, (Chain_::dof > 0 ? Chain_::dof : 1)> a{};
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    const auto one = [&](auto Ic) {
      constexpr std::size_t i = decltype(Ic)::value;
      using J = typename Chain_::template joint<i>;
      if constexpr (J::kind == JointKind::revolute) a[static_cast<std::size_t>(Chain_::dof_index[i])] = J::axis;
    };
    (one(std::integral_constant<std::size_t, I>{}), ...);
  }(std::make_index_sequence<Chain_::n_joints>{});
  return a;
}

template <class Chain_> constexpr bool all_dof_revolute() noexcept {
  for (std::size_t i = 0; i < Chain_::n_joints; ++i)
    if (Chain_::kinds[i] != JointKind::fixed && Chain_::kinds[i] != JointKind::revolute) return false;
  return true;
}

template <class Chain_> constexpr LegIkFamily leg_ik_family() noexcept {
  if constexpr (std::is_same_v<Chain_, fumanoid::LegChain>) {
    return LegIkFamily::fumanoid;
  } else if constexpr (Chain_::dof == 6 && all_dof_revolute<Chain_>()) {
    constexpr auto a = dof_axes<Chain_>();
    constexpr Axis X = Axis::X, Y = Axis::Y, Z = Axis::Z;
    const bool hip = (a[0] == Z && a[1] == X && a[2] == Y) || (a[0] == Y && a[1] == X && a[2] == Z) ||
                     (a[0] == X && a[1] == Y && a[2] == Z);
    const bool knee = a[3] == Y;
    const bool ankle = (a[4] == Y && a[5] == X) || (a[4] == X && a[5] == Y);
    return hip && knee && ankle ? LegIkFamily::six_dof : LegIkFamily::none;
  } else {
    return LegIkFamily::none;
  }
}

/// Whether R is a rotation to within tol (orthonormal, det +1) and finite.
template <class S> bool is_rotation_matrix(const Mat3<S>& R, const S& tol) noexcept {
  if (!all_finite(R)) return false;
  const Mat3<S> E = R.transpose() * R - Mat3<S>::Identity();
  return E.cwiseAbs().maxCoeff() <= tol && R.determinant() > S(0);
}

/// Orthonormality slack of a target rotation: √ε (1.5e-8 double, 3.5e-4 float).
template <class S> S rotation_slack() noexcept {
  using std::sqrt;
  return sqrt(std::numeric_limits<S>::epsilon());
}

}  // namespace detail

/// How far the real chain departs from its family's assumptions, measured at
/// construction (m): `exact` when the departure is at rounding level, so the
/// closed form is the answer; otherwise answers take Newton steps on the chain.
template <class Scalar_> struct LegIkFit {
  LegIkFamily family = LegIkFamily::none;
  bool valid = false;      ///< the geometry can be solved (finite, non-degenerate axes); else every call fails
  bool exact = false;      ///< departure at rounding level: the closed form alone meets the tolerance
  Scalar_ hip_axes_miss{};    ///< six_dof: largest distance of a hip axis from the hip point
  Scalar_ ankle_axes_miss{};  ///< six_dof: largest distance of an ankle axis from the ankle point
  Scalar_ offsets_miss{};     ///< fumanoid: largest placement/bar number outside the §5.1 parametrisation
};

/// A leg IK answer with its check on the real chain.
template <class Scalar_, int Dof> struct LegIkSolution : LegIkResult<Scalar_, Dof> {
  Scalar_ position_error{};  ///< m, real chain FK of q against the target (ok: ≤ tolerance)
  Scalar_ rotation_error{};  ///< rad
  int newton_steps = 0;      ///< Newton (or LM) steps taken on the exact chain
  bool warm = false;         ///< answered by a warm start's Newton steps (solve with q_warm), not the closed form
};

namespace detail {

/// Whether the real chain's FK pose X of an answer meets the target within
/// `tol` (m and rad), the errors written into `res`. The rotation error is
/// |axis-angle| from the skew part, valid below π/2 (trace > 1 checked).
template <class S, int Dof>
bool meets_target(const Pose<S>& X_target, const Pose<S>& X, const S& tol, LegIkSolution<S, Dof>& res) noexcept {
  const Mat3<S> M = X_target.R * X.R.transpose();
  const Vec3<S> e(M(2, 1) - M(1, 2), M(0, 2) - M(2, 0), M(1, 0) - M(0, 1));
  res.position_error = (X_target.p - X.p).norm();
  res.rotation_error = S(0.5) * e.norm();
  return res.position_error <= tol && res.rotation_error <= tol && M.trace() > S(1);
}

}  // namespace detail

template <class Chain_, class Scalar_, LegIkFamily F = detail::leg_ik_family<Chain_>()> class LegIk {
  static_assert(F != LegIkFamily::none,
                "LegIk: this chain is of no supported closed-form family (six revolute joints: hip Z-X-Y, "
                "Y-X-Z or X-Y-Z, knee Y, ankle Y-X or X-Y; or fumanoid::LegChain). Use solve_ik "
                "(legkit/chain/numeric_ik.hpp) for it.");
};

}  // namespace legkit
