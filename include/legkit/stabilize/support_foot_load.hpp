// The support foot's load as the coronal stabilisers read it (thesis §6.5.3):
// which foot carries the robot, its normalised lateral load difference
// d / Σp with d = (p_bl + p_fl) − (p_br + p_fr), the sagittal one (front −
// back) for the sagittal ankle strategy, and its centre of pressure.
#pragma once

#include "legkit/core/policy_status.hpp"
#include "legkit/gait/stabilizer.hpp"
#include "legkit/sensors/center_of_pressure.hpp"
#include "legkit/stabilize/stabilizer_status.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace legkit::stabilize {

/// 0 for the left side, 1 for the right (the order of StabilizerOutput::leg).
[[nodiscard]] constexpr std::size_t side_index(Side s) noexcept { return s == Side::left ? 0 : 1; }
/// +1 for the left side (+y), −1 for the right.
template <class Scalar_> [[nodiscard]] constexpr Scalar_ side_sign(Side s) noexcept {
  return s == Side::left ? Scalar_(1) : Scalar_(-1);
}
[[nodiscard]] constexpr Side other(Side s) noexcept { return s == Side::left ? Side::right : Side::left; }

template <class Scalar_> struct SupportLoadParams {
  /// Per foot (left, right) and cell: the offsets subtracted from the readings,
  /// N — the same calibration the foot-contact detector gets (thesis §4.2.1).
  std::array<std::array<Scalar_, load_cell::count>, 2> cell_offset_N{};
  /// Where the cells sit in the foot frame (assumed as FootCellLayout; measure on the robot).
  FootCellLayout<Scalar_> layout{};
  /// Below this corrected total the foot carries nothing usable, N (assumed:
  /// about 10 % of the FUmanoid's 47 N weight, far above the cells' noise).
  Scalar_ min_load_N = Scalar_(5);

  [[nodiscard]] ConfigCheck check() const noexcept {
    legkit::detail::ConfigChecker c;
    for (const auto& foot : cell_offset_N)
      for (const Scalar_ o : foot) c.bounded(o, 1e9, "cell_offset_N");
    for (const auto& p : layout.p_Foot_cell_m) c.bounded(p.x(), 10.0, "layout").bounded(p.y(), 10.0, "layout");
    c.magnitude(min_load_N, 1e-9, 1e9, "min_load_N");
    return c.result();
  }
};

template <class Scalar_> struct SupportLoad {
  Side side = Side::left;  ///< the support foot
  Scalar_ d_norm = Scalar_(0);         ///< d / Σp in [−1, 1]; > 0: load on the foot's left (+y) edge
  Scalar_ dx_norm = Scalar_(0);        ///< the sagittal (p_fl + p_fr − p_bl − p_br) / Σp in [−1, 1]; > 0: on the toes
  Scalar_ total_N = Scalar_(0);
  Eigen::Matrix<Scalar_, 2, 1> p_Foot_cop_m = Eigen::Matrix<Scalar_, 2, 1>::Zero();
  StabilizerStatus status = StabilizerStatus::no_support_load;
  [[nodiscard]] bool ok() const noexcept { return status == StabilizerStatus::ok; }
};

/// The support foot: the stance leg of the clock (the one not swinging) while
/// it is loaded, else whichever single foot is loaded; the more loaded one in
/// double support. Any non-finite cell of that foot: nonfinite_input; less
/// than min_load_N on it (a lifted robot, dead cells): no_support_load.
/// Neutral values (d_norm 0) unless ok. Cost: O(1), about 40 flops.
template <class Scalar_>
[[nodiscard]] SupportLoad<Scalar_> support_foot_load(const gait::StabilizerInput<Scalar_>& in,
                                                     const SupportLoadParams<Scalar_>& params) noexcept {
  SupportLoad<Scalar_> out;
  if (in.sensors == nullptr) return out;
  const std::array<const FootLoadCells<Scalar_>*, 2> cells{&in.sensors->left_foot, &in.sensors->right_foot};
  std::array<Scalar_, 2> total{};
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t c = 0; c < load_cell::count; ++c)
      total[k] += cells[k]->load_N[c] - params.cell_offset_N[k][c];
  const Side stance = other(in.swing);
  Side s = stance;
  const bool any_loaded = in.contact.loaded[0] || in.contact.loaded[1];
  if (!in.contact.loaded[side_index(stance)] && any_loaded)
    s = in.contact.loaded[0] ? Side::left : Side::right;
  else if (in.contact.loaded[0] && in.contact.loaded[1] && std::isfinite(total[0]) && std::isfinite(total[1]))
    s = total[0] >= total[1] ? Side::left : Side::right;
  out.side = s;
  const std::size_t k = side_index(s);
  const LoadDifference<Scalar_> d = lateral_load_difference(*cells[k], params.cell_offset_N[k]);
  const LoadDifference<Scalar_> dx = sagittal_load_difference(*cells[k], params.cell_offset_N[k]);
  if (d.status != PolicyStatus::ok || dx.status != PolicyStatus::ok || !std::isfinite(total[k])) {
    out.status = StabilizerStatus::nonfinite_input;
    return out;
  }
  if (!(total[k] >= params.min_load_N)) return out;  // no_support_load
  CenterOfPressureParams<Scalar_> cp;
  cp.layout = params.layout;
  cp.cell_offset_N = params.cell_offset_N[k];
  cp.min_total_load_N = params.min_load_N;
  const CenterOfPressure<Scalar_> cop = center_of_pressure(*cells[k], cp);
  out.total_N = total[k];
  out.d_norm = std::clamp(d.d_N / total[k], Scalar_(-1), Scalar_(1));
  out.dx_norm = std::clamp(dx.d_N / total[k], Scalar_(-1), Scalar_(1));
  if (cop.valid) out.p_Foot_cop_m = cop.p_Foot_cop_m;
  out.status = StabilizerStatus::ok;
  return out;
}

/// The walker states in which a stabiliser corrects (walking in any form).
[[nodiscard]] constexpr bool stabilising_state(gait::WalkerState s) noexcept {
  return s == gait::WalkerState::starting || s == gait::WalkerState::walking || s == gait::WalkerState::stopping;
}

}  // namespace legkit::stabilize
