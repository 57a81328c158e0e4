// Ray-scaling speed limiter over a gauge function on the normalised command:
// the common machinery of the box, octahedron and half-ellipsoid limits of
// thesis §6.4.2.
#pragma once

#include <cmath>
#include <limits>

#include "legkit/core/policy_status.hpp"
#include "legkit/core/scalar.hpp"
#include "legkit/filter/walk_command.hpp"
#include "legkit/limit/speed_limiter.hpp"

namespace legkit {

/// A limiter whose region is {c : Gauge_::value(u(c)) ≤ 1}, u the command
/// normalised by the per-axis maxima (the x maximum chosen by the sign of vx).
///
/// Gauge_ provides `template <class S> static S of_unit_max(const WalkCommand<S>& w)`
/// for w with max_i |w_i| = 1; the gauge is g(u) = m·of_unit_max(u/m), m = max_i |u_i|,
/// so it is positively homogeneous of degree 1, overflow-free, and exactly |u_i|
/// on the axes (which makes the limiter reach the per-axis maxima exactly).
/// shape(c) = g(u(c)): 1 on the boundary, < 1 inside, 0 at the origin.
/// Inside test: shape ≤ 1 + 8ε counts as inside, so limit() is idempotent
/// bit for bit (a limited command's shape is 1 within a few rounding errors).
/// Any finite command works, up to the scalar's largest value: where c ./ maxima
/// would overflow, c is first scaled to max-norm 1; with the maxima inside
/// SpeedLimits' band nothing then overflows or underflows enough to turn the
/// command (subnormal intermediates are flushed to 0). The limits are checked once at
/// construction (SpeedLimits::check()); invalid limits: zero command, invalid_config.
/// Cost: O(1), about 40 flops (6 divisions) per call, no branch on the data
/// beyond the inside test.
template <class Scalar_, class Gauge_>
class RayLimiter {
 public:
  using Scalar = Scalar_;
  using Command = WalkCommand<Scalar_>;
  using Limits = SpeedLimits<Scalar_>;
  using Gauge = Gauge_;

  RayLimiter() noexcept = default;
  explicit RayLimiter(const Limits& limits) noexcept : limits_(limits), check_(limits.check()) {}

  [[nodiscard]] const Limits& limits() const noexcept { return limits_; }
  /// Why the limits were refused (ok() if they were not).
  [[nodiscard]] ConfigCheck config() const noexcept { return check_; }

  /// The per-axis maxima that normalise c (x maximum by the sign of vx). Cost: O(1).
  [[nodiscard]] Command maxima_for(const Command& c) const noexcept {
    return Command(c(walk_axis::forward) < Scalar(0) ? limits_.backward_max_m_s : limits_.forward_max_m_s,
                   limits_.sideways_max_m_s, limits_.turn_max_rad_s);
  }

  /// The shape function: 1 on the boundary, < 1 inside. Always finite: the
  /// largest finite value for a NaN/inf c or one whose shape overflows; 0 for
  /// invalid limits. Cost: O(1).
  [[nodiscard]] Scalar shape(const Command& c) const noexcept {
    constexpr Scalar largest = std::numeric_limits<Scalar>::max();
    if (!check_.ok()) return Scalar(0);
    if (!c.allFinite()) return largest;
    Scalar m = Scalar(1);
    const Scalar g = m_times(gauge(normalised(c, m)), m);
    return g < largest ? g : largest;
  }

  /// Cost: O(1), see the class comment.
  [[nodiscard]] LimitedCommand<Scalar> limit(const Command& c) const noexcept {
    if (!check_.ok()) return {Command::Zero(), Scalar(0), PolicyStatus::invalid_config};
    if (!c.allFinite()) return {Command::Zero(), Scalar(0), PolicyStatus::nonfinite_input};
    Scalar m = Scalar(1);
    const Command u = normalised(c, m);  // u(c)/m
    const Scalar g = gauge(u);           // g(u(c))/m
    if (m_times(g, m) <= Scalar(1) + inside_tolerance) return {c, Scalar(1), PolicyStatus::ok};
    const Command limited = maxima_for(c).cwiseProduct(detail::quotient(u, g));
    const Scalar c_max = c.cwiseAbs().maxCoeff();  // > 0 since g > 0
    const Scalar scale = limited.cwiseAbs().maxCoeff() / c_max;
    if (!limited.allFinite() || !(scale < Scalar(1))) return {Command::Zero(), Scalar(0), PolicyStatus::nonfinite_input};
    return {limited, scale, PolicyStatus::ok};
  }

  static constexpr Scalar inside_tolerance = Scalar(8) * std::numeric_limits<Scalar>::epsilon();

 private:
  /// u(c)/m: m = 1 (u = c ./ maxima exactly, so the axes are exact) unless that
  /// or its gauge could overflow; then m = max_i |c_i| and u is computed from c/m. Subnormals flushed.
  Command normalised(const Command& c, Scalar& m) const noexcept {
    const Command a = maxima_for(c);
    Command u = detail::quotient(c, a);
    m = Scalar(1);
    // also when the gauge (at most 3·max|u|) could overflow
    if (!(u.cwiseAbs().maxCoeff() <= std::numeric_limits<Scalar>::max() / Scalar(4))) {
      m = c.cwiseAbs().maxCoeff();
      u = detail::quotient(detail::quotient(c, m), a);
    }
    detail::flush_subnormals(u);
    return u;
  }
  static Scalar m_times(Scalar g, Scalar m) noexcept { return m == Scalar(1) ? g : g * m; }

  static Scalar gauge(const Command& u) noexcept {
    const Scalar m = u.cwiseAbs().maxCoeff();
    if (!(m > Scalar(0))) return Scalar(0);
    if (!std::isfinite(m)) return m;
    Command w = detail::quotient(u, m);
    detail::flush_subnormals(w);
    return m * Gauge_::template of_unit_max<Scalar>(w);
  }

  Limits limits_{};
  ConfigCheck check_{};
};

}  // namespace legkit
