// Centre of pressure of one foot from its four load cells at known positions,
// and the lateral load difference d = (p_bl + p_fl) − (p_br + p_fr) that feeds
// the ankle/hip strategy (thesis §6.5.3).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>

#include "legkit/core/policy_status.hpp"
#include "legkit/sensors/readings.hpp"

namespace legkit {

template <class Scalar_>
struct CenterOfPressureParams {
  FootCellLayout<Scalar_> layout{};
  /// Per-cell offsets subtracted from the readings, N (calibration; default none).
  std::array<Scalar_, load_cell::count> cell_offset_N{};
  /// Below this total load the CoP is not defined, N (assumed: about 2% of the
  /// FUmanoid's 47 N weight, above the cells' noise).
  Scalar_ min_total_load_N = Scalar_(1.0);

  /// Cell positions finite with |x|, |y| <= 10 m; offsets and min_total_load_N
  /// finite with |.| <= 1e9 (any unit of the readings), no subnormal; min_total_load_N >= 0.
  [[nodiscard]] ConfigCheck check() const noexcept {
    detail::ConfigChecker c;
    for (const auto& p : layout.p_Foot_cell_m) c.bounded(p.x(), 10.0, "layout").bounded(p.y(), 10.0, "layout");
    for (const Scalar_ o : cell_offset_N) c.bounded(o, 1e9, "cell_offset_N");
    c.bounded(min_total_load_N, 1e9, "min_total_load_N")
        .require(min_total_load_N >= Scalar_(0), ConfigError::negative, "min_total_load_N");
    return c.result();
  }
};

template <class Scalar_>
struct CenterOfPressure {
  /// CoP in the foot frame, m; the origin if !valid.
  Eigen::Matrix<Scalar_, 2, 1> p_Foot_cop_m = Eigen::Matrix<Scalar_, 2, 1>::Zero();
  /// Sum of the (offset-corrected, clamped ≥ 0) cell loads used, N.
  Scalar_ total_load_N = Scalar_(0);
  bool valid = false;
  PolicyStatus status = PolicyStatus::ok;
};

/// CoP = Σ w_i·p_i / Σ w_i with w_i = max(0, reading_i − offset_i). Negative
/// corrected loads are clamped to 0 (a cell cannot pull), so the CoP always lies
/// in the convex hull of the cells. A NaN/inf cell is left out (status
/// nonfinite_input); a dead cell reading 0 simply carries no weight, a
/// saturated one pulls the CoP towards itself (exclude it via its offset or a
/// detector's cell_dead()). Total load below min_total_load_N (or overflowing): !valid, origin.
/// Parameters failing check(): !valid, origin, invalid_config.
/// Cost: O(1), the check (about 20 compares) and about 20 flops.
template <class Scalar_>
[[nodiscard]] CenterOfPressure<Scalar_> center_of_pressure(const FootLoadCells<Scalar_>& cells,
                                                           const CenterOfPressureParams<Scalar_>& params = {}) noexcept {
  CenterOfPressure<Scalar_> out;
  if (!params.check().ok()) {
    out.status = PolicyStatus::invalid_config;
    return out;
  }
  Eigen::Matrix<Scalar_, 2, 1> moment = Eigen::Matrix<Scalar_, 2, 1>::Zero();
  for (std::size_t c = 0; c < load_cell::count; ++c) {
    // a subnormal weight would leave its moment with too few digits: 0 instead
    const Scalar_ w = detail::flush_subnormal(Scalar_(cells.load_N[c] - params.cell_offset_N[c]));
    if (!std::isfinite(w)) {
      out.status = PolicyStatus::nonfinite_input;
      continue;
    }
    if (w > Scalar_(0)) {
      out.total_load_N += w;
      moment += w * params.layout.p_Foot_cell_m[c];
    }
  }
  if (std::isfinite(out.total_load_N) && out.total_load_N >= params.min_total_load_N && out.total_load_N > Scalar_(0)) {
    const Eigen::Matrix<Scalar_, 2, 1> p = moment / out.total_load_N;
    if (p.allFinite()) {
      out.p_Foot_cop_m = p;
      out.valid = true;
    }
  }
  if (!std::isfinite(out.total_load_N)) out.total_load_N = Scalar_(0);
  return out;
}

/// A load difference between two edges of one foot, N, and whether it is usable.
template <class Scalar_>
struct LoadDifference {
  Scalar_ d_N = Scalar_(0);  ///< first edge minus second, N (lateral: left − right; sagittal: front − back)
  PolicyStatus status = PolicyStatus::ok;
};
template <class Scalar_> using LateralLoadDifference = LoadDifference<Scalar_>;

namespace detail {
/// (p_a + p_b) − (p_c + p_d), offset-corrected; non-finite: 0, nonfinite_input.
template <class Scalar_>
[[nodiscard]] LoadDifference<Scalar_> edge_load_difference(const FootLoadCells<Scalar_>& cells,
                                                           const std::array<Scalar_, load_cell::count>& cell_offset_N,
                                                           std::size_t a, std::size_t b, std::size_t c,
                                                           std::size_t d) noexcept {
  const auto p = [&](std::size_t k) { return cells.load_N[k] - cell_offset_N[k]; };
  const Scalar_ diff = (p(a) + p(b)) - (p(c) + p(d));
  if (!std::isfinite(diff)) return {Scalar_(0), PolicyStatus::nonfinite_input};
  return {diff, PolicyStatus::ok};
}
}  // namespace detail

/// d = (p_bl + p_fl) − (p_br + p_fr) of the support foot (offset-corrected).
/// Any NaN/inf cell, or an overflowing result: d = 0 (the neutral input of
/// the ankle/hip PD controller), status nonfinite_input. Cost: O(1), 8 flops.
template <class Scalar_>
[[nodiscard]] LoadDifference<Scalar_> lateral_load_difference(
    const FootLoadCells<Scalar_>& cells, const std::array<Scalar_, load_cell::count>& cell_offset_N = {}) noexcept {
  return detail::edge_load_difference(cells, cell_offset_N, load_cell::back_left, load_cell::front_left,
                                      load_cell::back_right, load_cell::front_right);
}

/// The sagittal counterpart: d = (p_fl + p_fr) − (p_bl + p_br), > 0 with the
/// load on the toes. Same failure values and cost as lateral_load_difference.
template <class Scalar_>
[[nodiscard]] LoadDifference<Scalar_> sagittal_load_difference(
    const FootLoadCells<Scalar_>& cells, const std::array<Scalar_, load_cell::count>& cell_offset_N = {}) noexcept {
  return detail::edge_load_difference(cells, cell_offset_N, load_cell::front_left, load_cell::front_right,
                                      load_cell::back_left, load_cell::back_right);
}

}  // namespace legkit
