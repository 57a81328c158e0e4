// Scalar and fixed-size Eigen aliases used throughout legkit.
// Every algorithm is templated on the scalar so it runs on float, double and an
// autodiff scalar (Eigen's AutoDiffScalar), as Pinocchio does.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <type_traits>

namespace legkit {

template <class Scalar_> using Vec3 = Eigen::Matrix<Scalar_, 3, 1>;
template <class Scalar_> using Mat3 = Eigen::Matrix<Scalar_, 3, 3>;
template <class Scalar_, int N> using Vec = Eigen::Matrix<Scalar_, N, 1>;
template <class Scalar_, int Rows, int Cols> using Mat = Eigen::Matrix<Scalar_, Rows, Cols>;

/// pi in the scalar's own precision.
template <class Scalar_> inline constexpr Scalar_ pi_v = Scalar_(3.14159265358979323846L);

/// Standard gravity, m/s^2 (CGPM 1901 conventional value).
template <class Scalar_> inline constexpr Scalar_ gravity_v = Scalar_(9.80665L);

namespace detail {

/// The plain value of a scalar: itself for float/double, .value() for autodiff.
template <class S> constexpr auto value_of(const S& x) noexcept {
  if constexpr (std::is_arithmetic_v<S>) {
    return x;
  } else {
    return value_of(x.value());
  }
}

template <class S> constexpr bool is_finite(const S& x) noexcept {
  return std::isfinite(value_of(x));
}

template <class Derived> bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!is_finite(m(i, j))) return false;
  return true;
}

template <class S> constexpr S clamp(const S& x, const S& lo, const S& hi) noexcept {
  return x < lo ? lo : (hi < x ? hi : x);
}

/// Each coefficient of v clamped to [−bound, bound] (bound ≥ 0): a sanity
/// bound on a physical reading, so later arithmetic cannot overflow.
template <class S, int N> [[nodiscard]] Vec<S, N> clamp_abs(const Vec<S, N>& v, const S& bound) noexcept {
  Vec<S, N> out;
  for (Eigen::Index i = 0; i < N; ++i) out(i) = clamp(v(i), S(-bound), bound);
  return out;
}

/// a ./ b and a / b coefficient by coefficient, each a plain scalar division.
/// Why not Eigen's cwiseQuotient or operator/: with NEON (ARMv7, Cortex-A8)
/// Eigen divides float packets by a reciprocal estimate and two Newton steps,
/// which is not correctly rounded (up to ~1e-7 relative: the speed limiters
/// lost idempotence and exact maxima, issue 13), and for a divisor near the
/// float maximum the reciprocal is subnormal, which NEON flushes to zero. NEON
/// has no divide instruction and GCC does not vectorise a float division for
/// it, so these stay IEEE divisions (VFP vdiv) with vectorisation on.
template <class S, int N> [[nodiscard]] Vec<S, N> quotient(const Vec<S, N>& a, const Vec<S, N>& b) noexcept {
  Vec<S, N> q;
  for (Eigen::Index i = 0; i < N; ++i) q(i) = a(i) / b(i);
  return q;
}
template <class S, int N> [[nodiscard]] Vec<S, N> quotient(const Vec<S, N>& a, const S& b) noexcept {
  Vec<S, N> q;
  for (Eigen::Index i = 0; i < N; ++i) q(i) = a(i) / b;
  return q;
}

}  // namespace detail
}  // namespace legkit
