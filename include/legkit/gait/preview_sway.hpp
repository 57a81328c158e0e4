// A weight shift from ZMP preview control (thesis §7's named future work:
// with the footsteps known ahead, take the CoM pattern from the preview
// controller online; Kajita et al. 2003): the ZMP reference steps from
// support sole to support sole along the walker's coming landings
// (WeightShiftInput), and the torso is shifted by the preview CoM minus the
// place the oscillators alone give it.
#pragma once

#include "legkit/gait/weight_shift.hpp"
#include "legkit/zmp/preview_controller.hpp"

#include <array>
#include <cmath>
#include <optional>

namespace legkit::gait {

/// PreviewSway: a WeightShift. Construct it with the robot's CoM height
/// (outside the frame: the controller's design allocates once); default
/// constructed, or with a design that failed, it gives no shift (ok() false).
/// Capacity: the preview window's samples (at least the horizon + 1).
template <class Scalar_, int Capacity = 256> class PreviewSway {
 public:
  using Scalar = Scalar_;
  static constexpr bool wants_footsteps = true;

  PreviewSway() = default;
  /// com_height_m: the robot's CoM height (WalkerRobot::com_height()).
  /// dt_s: the controller's sample time (assumed: 10 ms, the walker's frames
  /// in the MuJoCo examples; a frame runs round(dt/dt_s) samples). preview_s:
  /// 1 s (assumed: four steps at 4 steps/s; Kajita 2003 uses 1.6 s).
  /// sagittal: also shift along x (assumed off: the oscillators carry the
  /// torso forward, the preview sways it sideways).
  explicit PreviewSway(const Scalar& com_height_m, const Scalar& dt_s = Scalar(0.01), const Scalar& preview_s = Scalar(1),
                       bool sagittal = false) {
    zmp::PreviewConfig<Scalar> c;
    c.dt_s = dt_s;
    c.com_height_m = com_height_m;
    c.preview_s = preview_s;
    auto r = zmp::PreviewController<Scalar>::create(c);
    if (r && r->horizon() + 1 <= Capacity) {
      controller_ = *r;
      dt_ = dt_s;
    }
    sagittal_ = sagittal;
  }

  [[nodiscard]] bool ok() const noexcept { return controller_.has_value(); }

  Vec<Scalar, 2> shift(const WeightShiftInput<Scalar>& in) noexcept {
    if (!controller_ || !(in.scale > Scalar(0)) || !(in.steps_per_s > Scalar(0)) || in.n_landing == 0) {
      started_ = false;
      return Vec<Scalar, 2>::Zero();
    }
    const Vec<Scalar, 2> torso = -in.support_sole;  // the oscillators' torso, support-sole frame
    if (!started_) {
      x_.reset(torso.x());
      y_.reset(torso.y());
      started_ = true;
      swing_ = in.swing;
    } else if (in.swing != swing_) {  // a new step: the frame moves to the new support sole
      x_.x(0) -= landing_.x();
      y_.x(0) -= landing_.y();
      swing_ = in.swing;
    }
    landing_ = in.landing[0];
    // The ZMP reference: the current support sole for the rest of this step,
    // then each landing for a step; the slow start's scale shrinks the sway
    // toward the torso's line.
    const Scalar T = Scalar(1) / in.steps_per_s, rest = (Scalar(1) - in.step_progress) * T;
    const int n = controller_->horizon() + 1;
    for (int j = 0; j < n; ++j) {
      const Scalar t = Scalar(j) * dt_;
      Vec<Scalar, 2> p = Vec<Scalar, 2>::Zero();
      if (t >= rest) {
        const std::size_t n_l = in.n_landing;
        std::size_t i = static_cast<std::size_t>((t - rest) / T);
        if (in.stops && i + 1 >= n_l) {  // standing: between the last two support soles
          p = (in.landing[n_l - 1] + (n_l >= 2 ? in.landing[n_l - 2] : Vec<Scalar, 2>::Zero())) / Scalar(2);
        } else {
          p = in.landing[i < n_l ? i : n_l - 1];
        }
      }
      wx_[std::size_t(j)] = p.x();
      wy_[std::size_t(j)] = torso.y() + in.scale * (p.y() - torso.y());
    }
    const Eigen::Map<const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> wx(wx_.data(), n), wy(wy_.data(), n);
    const int steps = dt_ > Scalar(0) ? int(std::lround(in.dt_s / dt_)) : 0;
    for (int k = 0; k < steps && k < 100; ++k) {
      if (sagittal_) (void)controller_->step(wx, x_);
      (void)controller_->step(wy, y_);
    }
    Vec<Scalar, 2> out(sagittal_ ? x_.x(0) - torso.x() : Scalar(0), y_.x(0) - torso.y());
    // The closing step ends in standing, with no shift: the LIPM cannot come
    // to rest between the feet within the step, so the shift is blended out
    // over it (smoothly, so the torso does not jerk).
    if (in.stops && in.n_landing == 1) out *= (Scalar(1) + std::cos(pi_v<Scalar> * in.step_progress)) / Scalar(2);
    if (!legkit::detail::all_finite(out)) {
      started_ = false;
      return Vec<Scalar, 2>::Zero();
    }
    return out;
  }
  void reset() noexcept { started_ = false; }

 private:
  std::optional<zmp::PreviewController<Scalar>> controller_{};
  Scalar dt_ = Scalar(0);
  bool sagittal_ = false, started_ = false;
  Side swing_ = Side::left;
  Vec<Scalar, 2> landing_ = Vec<Scalar, 2>::Zero();
  zmp::PreviewAxisState<Scalar> x_{}, y_{};
  std::array<Scalar, Capacity> wx_{}, wy_{};
};

static_assert(WeightShift<PreviewSway<double>>);

}  // namespace legkit::gait
