// ZMP reference from a footstep sequence (thesis §6.3.2, Abb. 6.4(b); digest §5.3):
// the ZMP rests on the support foot during single support and moves linearly to the
// next foot during double support — the step function of Kajita et al. 2003 with ramps.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <ranges>
#include <span>
#include <type_traits>

#include <Eigen/Core>

#include "legkit/zmp/zmp_error.hpp"

namespace legkit::zmp {

/// One support phase: the sole centre p_W_foot_m and heading yaw_rad of the support
/// foot in the world frame; the ZMP rests there for single_support_s, then moves
/// linearly to the next footstep's ZMP within double_support_s (ignored for the last
/// footstep, where the ZMP stays). The first and last entries are usually the mid-point
/// between both feet (initial / final stance), with yaw the body heading.
template <class Scalar_>
struct Footstep {
  using Scalar = Scalar_;
  Eigen::Matrix<Scalar_, 2, 1> p_W_foot_m = Eigen::Matrix<Scalar_, 2, 1>::Zero();
  Scalar_ yaw_rad = Scalar_(0);
  Scalar_ single_support_s = Scalar_(0);
  Scalar_ double_support_s = Scalar_(0);
};

/// Any contiguous sequence of Footstep<S>: std::vector, std::array, std::span, C array.
template <class Range_>
concept FootstepRange =
    std::ranges::contiguous_range<Range_> && std::ranges::sized_range<Range_> &&
    requires { typename std::ranges::range_value_t<Range_>::Scalar; } &&
    std::same_as<std::ranges::range_value_t<Range_>,
                 Footstep<typename std::ranges::range_value_t<Range_>::Scalar>>;

template <FootstepRange Range_>
using FootstepScalar = typename std::ranges::range_value_t<Range_>::Scalar;

namespace detail {
template <FootstepRange Range_>
[[nodiscard]] std::span<const Footstep<FootstepScalar<Range_>>> footstep_span(const Range_& r) noexcept {
  return {std::ranges::data(r), std::ranges::size(r)};
}
}  // namespace detail

/// Where in the sequence a time falls. In double support `index` is the foot the ZMP
/// leaves and `ramp` in [0, 1) how far it has moved towards index + 1.
template <class Scalar_>
struct ZmpPhase {
  std::size_t index = 0;
  bool double_support = false;
  Scalar_ ramp = Scalar_(0);
};

/// none, or bad_footsteps if the sequence is empty, a pose or duration is not finite,
/// or a duration is negative.
template <FootstepRange Steps_>
[[nodiscard]] ZmpError validate_footsteps(const Steps_& steps_in) noexcept {
  using std::isfinite;
  using Scalar_ = FootstepScalar<Steps_>;
  const auto steps = detail::footstep_span(steps_in);
  if (steps.empty()) return ZmpError::bad_footsteps;
  for (const auto& s : steps) {
    if (!s.p_W_foot_m.allFinite() || !isfinite(s.yaw_rad) || !isfinite(s.single_support_s) ||
        !isfinite(s.double_support_s) || s.single_support_s < Scalar_(0) ||
        s.double_support_s < Scalar_(0))
      return ZmpError::bad_footsteps;
  }
  return ZmpError::none;
}

/// Time from the start until the ZMP reaches the last footstep, plus that step's
/// single support time (the last double support is not counted).
template <FootstepRange Steps_>
[[nodiscard]] FootstepScalar<Steps_> sequence_duration(const Steps_& steps_in) noexcept {
  using Scalar_ = FootstepScalar<Steps_>;
  const auto steps = detail::footstep_span(steps_in);
  Scalar_ t = Scalar_(0);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    t += steps[i].single_support_s;
    if (i + 1 < steps.size()) t += steps[i].double_support_s;
  }
  return t;
}

/// Phase at time t_s (t < 0 counts as the start, t past the end as the last footstep).
/// Linear in the number of steps; precondition: validate_footsteps(steps) == none.
template <FootstepRange Steps_>
[[nodiscard]] ZmpPhase<FootstepScalar<Steps_>> zmp_phase_at(const Steps_& steps_in,
                                                          FootstepScalar<Steps_> t_s) noexcept {
  using Scalar_ = FootstepScalar<Steps_>;
  const auto steps = detail::footstep_span(steps_in);
  ZmpPhase<Scalar_> ph;
  if (steps.empty()) return ph;
  Scalar_ t0 = Scalar_(0);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    ph.index = i;
    const Scalar_ t_ss_end = t0 + steps[i].single_support_s;
    if (t_s < t_ss_end || i + 1 == steps.size()) return ph;
    const Scalar_ t_ds_end = t_ss_end + steps[i].double_support_s;
    if (t_s < t_ds_end) {
      ph.double_support = true;
      ph.ramp = std::clamp((t_s - t_ss_end) / steps[i].double_support_s, Scalar_(0), Scalar_(1));
      return ph;
    }
    t0 = t_ds_end;
  }
  return ph;
}

/// ZMP point of one footstep: sole centre plus an offset given in the foot frame
/// (x forward along the foot's yaw, y left), e.g. to put the ZMP slightly inside.
template <class Scalar_>
[[nodiscard]] Eigen::Matrix<Scalar_, 2, 1> footstep_zmp(
    const Footstep<Scalar_>& s, const Eigen::Matrix<Scalar_, 2, 1>& p_Foot_zmp_m) noexcept {
  using std::cos;
  using std::sin;
  const Scalar_ c = cos(s.yaw_rad), sn = sin(s.yaw_rad);
  Eigen::Matrix<Scalar_, 2, 1> p = s.p_W_foot_m;
  p.x() += c * p_Foot_zmp_m.x() - sn * p_Foot_zmp_m.y();
  p.y() += sn * p_Foot_zmp_m.x() + c * p_Foot_zmp_m.y();
  return p;
}

/// The reference ZMP in the world frame at time t_s [m]. p_Foot_zmp_m: see footstep_zmp.
template <FootstepRange Steps_, class Scalar_ = FootstepScalar<Steps_>>
[[nodiscard]] Eigen::Matrix<Scalar_, 2, 1> zmp_reference_at(
    const Steps_& steps_in, std::type_identity_t<Scalar_> t_s,
    const Eigen::Matrix<Scalar_, 2, 1>& p_Foot_zmp_m = Eigen::Matrix<Scalar_, 2, 1>::Zero()) noexcept {
  const auto steps = detail::footstep_span(steps_in);
  if (steps.empty()) return Eigen::Matrix<Scalar_, 2, 1>::Zero();
  const ZmpPhase<Scalar_> ph = zmp_phase_at(steps, t_s);
  const Eigen::Matrix<Scalar_, 2, 1> a = footstep_zmp(steps[ph.index], p_Foot_zmp_m);
  if (!ph.double_support) return a;
  const Eigen::Matrix<Scalar_, 2, 1> b = footstep_zmp(steps[ph.index + 1], p_Foot_zmp_m);
  return a + ph.ramp * (b - a);
}

/// Offline helper (allocates): the reference sampled at k·dt for k = 0 .. K−1, with
/// K = ceil(sequence_duration / dt) + ceil(pad_s / dt) + 1; padded samples hold the
/// last footstep's ZMP. Rows are samples, columns (x, y). Errors: bad_footsteps,
/// non_positive_sample_time.
template <FootstepRange Steps_, class Scalar_ = FootstepScalar<Steps_>>
[[nodiscard]] Result<Eigen::Matrix<Scalar_, Eigen::Dynamic, 2>> sample_zmp_reference(
    const Steps_& steps_in, std::type_identity_t<Scalar_> dt_s,
    std::type_identity_t<Scalar_> pad_s = Scalar_(0),
    const Eigen::Matrix<Scalar_, 2, 1>& p_Foot_zmp_m = Eigen::Matrix<Scalar_, 2, 1>::Zero()) {
  const auto steps = detail::footstep_span(steps_in);
  if (const ZmpError e = validate_footsteps(steps); e != ZmpError::none) return e;
  if (!(std::isfinite(dt_s) && dt_s > Scalar_(0))) return ZmpError::non_positive_sample_time;
  if (!(std::isfinite(pad_s) && pad_s >= Scalar_(0))) return ZmpError::bad_horizon;
  // 1e-3 of a sample absorbs rounding of the durations (0.005f is not 0.005)
  const double k_main = std::ceil(double(sequence_duration(steps)) / double(dt_s) - 1e-3);
  const double k_pad = std::ceil(double(pad_s) / double(dt_s) - 1e-3);
  if (k_main + k_pad > 1e8) return ZmpError::bad_horizon;
  const Eigen::Index K = Eigen::Index(k_main + k_pad) + 1;
  Eigen::Matrix<Scalar_, Eigen::Dynamic, 2> ref(K, 2);
  for (Eigen::Index k = 0; k < K; ++k)
    ref.row(k) = zmp_reference_at(steps, Scalar_(k) * dt_s, p_Foot_zmp_m).transpose();
  return ref;
}

}  // namespace legkit::zmp
