// Ray-scaling speed limiter over a gauge function on the normalised command:
// the common machinery of the box, octahedron and half-ellipsoid limits of
// thesis §6.4.2.
#pragma once

#include <cmath>
#include <limits>

#include "legkit/core/policy_status.hpp"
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
template <class Scalar_, class Gauge_>
class RayLimiter {
 public:
  using Scalar = Scalar_;
  using Command = WalkCommand<Scalar_>;
  using Limits = SpeedLimits<Scalar_>;
  using Gauge = Gauge_;

  RayLimiter() noexcept = default;
  explicit RayLimiter(const Limits& limits) noexcept : limits_(limits), valid_(limits.valid()) {}

  [[nodiscard]] const Limits& limits() const noexcept { return limits_; }

  /// The per-axis maxima that normalise c (x maximum by the sign of vx).
  [[nodiscard]] Command maxima_for(const Command& c) const noexcept {
    return Command(c(walk_axis::forward) < Scalar(0) ? limits_.backward_max_m_s : limits_.forward_max_m_s,
                   limits_.sideways_max_m_s, limits_.turn_max_rad_s);
  }

  /// The shape function: 1 on the boundary, < 1 inside. Always finite: the
  /// largest finite value for a NaN/inf c or one whose shape overflows; 0 for
  /// invalid limits.
  [[nodiscard]] Scalar shape(const Command& c) const noexcept {
    constexpr Scalar largest = std::numeric_limits<Scalar>::max();
    if (!valid_) return Scalar(0);
    if (!c.allFinite()) return largest;
    const Scalar g = gauge(c.cwiseQuotient(maxima_for(c)));
    return g < largest ? g : largest;
  }

  [[nodiscard]] LimitedCommand<Scalar> limit(const Command& c) const noexcept {
    if (!valid_) return {Command::Zero(), Scalar(0), PolicyStatus::invalid_config};
    if (!c.allFinite()) return {Command::Zero(), Scalar(0), PolicyStatus::nonfinite_input};
    const Command a = maxima_for(c);
    Command u = c.cwiseQuotient(a);
    if (!u.allFinite()) u = (c / c.cwiseAbs().maxCoeff()).cwiseQuotient(a);  // |c/a| overflowed
    const Scalar g = gauge(u);
    if (g <= Scalar(1) + inside_tolerance) return {c, Scalar(1), PolicyStatus::ok};
    const Command limited = a.cwiseProduct(u / g);
    const Scalar m = c.cwiseAbs().maxCoeff();  // > 0 since g > 1
    return {limited, limited.cwiseAbs().maxCoeff() / m, PolicyStatus::ok};
  }

  static constexpr Scalar inside_tolerance = Scalar(8) * std::numeric_limits<Scalar>::epsilon();

 private:
  static Scalar gauge(const Command& u) noexcept {
    const Scalar m = u.cwiseAbs().maxCoeff();
    if (!(m > Scalar(0))) return Scalar(0);
    if (!std::isfinite(m)) return m;
    return m * Gauge_::template of_unit_max<Scalar>(Command(u / m));
  }

  Limits limits_{};
  bool valid_ = true;
};

}  // namespace legkit
