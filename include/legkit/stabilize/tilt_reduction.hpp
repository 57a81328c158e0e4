// Tilt reduction (thesis §6.5.4): a robot standing slightly crooked lands one
// foot late; each completed step's impact error feeds an I controller that
// shifts the torso (through the IK) toward the late foot until the impacts
// are on time again.
#pragma once

#include "legkit/stabilize/support_foot_load.hpp"

#include <algorithm>
#include <cmath>

namespace legkit::stabilize {

template <class Scalar_> struct TiltReductionParams {
  /// Torso shift per second of impact lateness per step, m/s (assumed: 10 ms
  /// late moves the torso 0.5 mm per step; tune on the robot).
  Scalar_ ki_m_per_s = Scalar_(0.05);
  /// Largest shift, m. Measured in the MuJoCo FUmanoid with its left hip roll
  /// zero 1.5° off (push_experiments --tilt-arms, 8 runs): 1 cm left the
  /// feet's impact errors as without tilt reduction (−2.3 / +12.7 ms); 2 cm
  /// brought them to +4.0 / +8.7 ms. Tune on the robot.
  Scalar_ max_shift_m = Scalar_(0.02);
  /// Impact errors beyond this are pushes or missed steps, not a tilt, s (assumed: a quarter step at 4 steps/s).
  Scalar_ max_error_s = Scalar_(0.06);

  [[nodiscard]] ConfigCheck check() const noexcept {
    legkit::detail::ConfigChecker c;
    c.bounded(ki_m_per_s, 10.0, "ki_m_per_s")
        .require(ki_m_per_s >= Scalar_(0), ConfigError::negative, "ki_m_per_s")
        .bounded(max_shift_m, 0.2, "max_shift_m")
        .require(max_shift_m >= Scalar_(0), ConfigError::negative, "max_shift_m")
        .magnitude(max_error_s, 1e-4, 10.0, "max_error_s");
    return c.result();
  }
};

/// At each new completed step (StabilizerInput::timing changes its last side)
/// with an on-time, early or late impact: I += ki·e·(+1 left foot, −1 right),
/// e its signed impact error (late > 0) clipped to ±max_error_s, I clamped to
/// ±max_shift_m; adds I to torso_shift_m.y every frame (> 0: toward +y, the
/// left). Missed impacts and non-finite errors leave I unchanged
/// (nonfinite_input for the latter). The shift persists while standing.
template <class Scalar_> class TiltReduction {
 public:
  using Scalar = Scalar_;
  using Params = TiltReductionParams<Scalar_>;
  TiltReduction() noexcept = default;
  explicit TiltReduction(const Params& p) noexcept : params_(p), config_(p.check()) {}

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    if (!config_.ok()) {
      status_ = StabilizerStatus::invalid_config;
      return;
    }
    status_ = StabilizerStatus::ok;
    const gait::StepTiming<Scalar>& t = in.timing;
    const bool new_step = have_ && (t.last_side != last_side_ || t.last != last_timing_ || t.last_error_s != last_error_);
    have_ = true;
    last_side_ = t.last_side;
    last_timing_ = t.last;
    last_error_ = t.last_error_s;
    if (new_step && (t.last == gait::ImpactTiming::on_time || t.last == gait::ImpactTiming::early ||
                     t.last == gait::ImpactTiming::late)) {
      if (!std::isfinite(t.last_error_s)) {
        status_ = StabilizerStatus::nonfinite_input;
      } else {
        const Scalar e = std::clamp(t.last_error_s, -params_.max_error_s, params_.max_error_s);
        shift_ = std::clamp(legkit::detail::flush_subnormal(shift_ + params_.ki_m_per_s * e * side_sign<Scalar>(t.last_side)),
                            -params_.max_shift_m, params_.max_shift_m);
      }
    }
    out.torso_shift_m.y() += shift_;
  }
  void reset() noexcept {
    shift_ = Scalar(0);
    have_ = false;
    status_ = StabilizerStatus::ok;
  }
  [[nodiscard]] Scalar shift_m() const noexcept { return shift_; }
  [[nodiscard]] StabilizerStatus status() const noexcept { return status_; }
  [[nodiscard]] ConfigCheck config() const noexcept { return config_; }

 private:
  Params params_{};
  ConfigCheck config_ = Params{}.check();
  Scalar shift_ = Scalar(0);
  bool have_ = false;
  Side last_side_ = Side::left;
  gait::ImpactTiming last_timing_ = gait::ImpactTiming::none;
  Scalar last_error_ = Scalar(0);
  StabilizerStatus status_ = StabilizerStatus::ok;
};

static_assert(gait::Stabilizer<TiltReduction<double>>);

}  // namespace legkit::stabilize
