// The result of a geometric leg IK (thesis §5.1; design: failure is a value):
// joint angles, or the reason there are none; in the nearest mode also the
// closest safe solution with a flag saying it was clamped.
#pragma once

#include "legkit/core/scalar.hpp"

#include <limits>

namespace legkit {

enum class LegIkStatus {
  ok,             ///< an exact solution inside the joint limits
  too_far,        ///< leg too long: the target is beyond the maximum reach (circles do not meet)
  too_near,       ///< leg too short: the target is inside the minimum reach (circles do not meet)
  joint_limit,    ///< a solution exists on the chosen branch, but joint `joint` is outside its limits
  invalid_input,  ///< a NaN or infinite target or option (or a solver built from an unusable geometry)
  not_a_rotation, ///< the target's rotation is not one (not orthonormal within √ε, or det < 0)
};

constexpr const char* to_string(LegIkStatus s) noexcept {
  switch (s) {
    case LegIkStatus::ok: return "ok";
    case LegIkStatus::too_far: return "out of reach: too far";
    case LegIkStatus::too_near: return "out of reach: too near";
    case LegIkStatus::joint_limit: return "joint limit";
    case LegIkStatus::invalid_input: return "invalid input";
    case LegIkStatus::not_a_rotation: return "target rotation is not a rotation";
  }
  return "?";
}

enum class LegIkMode {
  exact,    ///< q only when status == ok; otherwise q is the limit-clamped zero pose (hold, do not send)
  nearest,  ///< on failure q reaches the nearest reachable point instead, and clamped is set
};

/// Invariant: q is finite and inside the joint limits whatever the status.
template <class Scalar_, int Dof> struct LegIkResult {
  Vec<Scalar_, Dof> q = Vec<Scalar_, Dof>::Zero();
  LegIkStatus status = LegIkStatus::invalid_input;
  int joint = -1;        ///< joint_limit: the first joint (index in q) outside its limits; else -1
  bool clamped = false;  ///< nearest mode: q is the nearest safe solution, not an exact one

  bool ok() const noexcept { return status == LegIkStatus::ok; }
  /// q may be sent to the servos: exact, or the clamped nearest solution.
  bool usable() const noexcept { return ok() || clamped; }
};

namespace detail {

/// The verification tolerance of a leg IK answer on the exact chain, m and rad:
/// 1e-12 in double, 50 ulp (6e-6) in float (FK rounding of a 0.3 m leg).
template <class S> S leg_ik_tolerance() noexcept {
  const S t = S(50) * std::numeric_limits<S>::epsilon();
  return t > S(1e-12) ? t : S(1e-12);
}

/// x wrapped by whole turns to the value nearest to `centre`.
template <class S> S wrap_near(const S& x, const S& centre) noexcept {
  using std::round;
  const S turn = S(2) * pi_v<S>;
  return x - turn * round((x - centre) / turn);
}

/// Joint-limit check that forgives rounding: a value within `slack` outside a
/// limit is snapped onto it. Returns false if q is further out.
template <class S> bool snap_into(S& q, const S& lo, const S& hi, const S& slack) noexcept {
  if (q < lo) {
    if (q < lo - slack) return false;
    q = lo;
  } else if (q > hi) {
    if (q > hi + slack) return false;
    q = hi;
  }
  return true;
}

/// Rounding slack of the limit checks: a few ulps of a radian.
template <class S> constexpr S limit_slack() noexcept { return S(64) * std::numeric_limits<S>::epsilon(); }

}  // namespace detail
}  // namespace legkit
