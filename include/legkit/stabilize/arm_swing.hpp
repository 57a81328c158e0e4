// Counter arm swing (thesis §6.5.2): each arm swings opposite to the leg on
// its side, so the arms' yaw moment cancels part of the legs'.
#pragma once

#include "legkit/stabilize/support_foot_load.hpp"

#include <cmath>

namespace legkit::stabilize {

template <class Scalar_> struct ArmSwingParams {
  /// Shoulder pitch per metre of the same-side foot's forward offset, rad/m
  /// (assumed: 4 rad/m, 0.14 rad at the thesis' 72 mm step; tune on the robot).
  Scalar_ gain_rad_per_m = Scalar_(4);
  /// Largest swing, rad (assumed).
  Scalar_ max_rad = Scalar_(0.4);

  [[nodiscard]] ConfigCheck check() const noexcept {
    legkit::detail::ConfigChecker c;
    c.bounded(gain_rad_per_m, 1e3, "gain_rad_per_m").bounded(max_rad, 3.2, "max_rad")
        .require(max_rad >= Scalar_(0), ConfigError::negative, "max_rad");
    return c.result();
  }
};

/// The foot's forward offset of the sagittal oscillator, approximated as
/// x ≈ −cos(tick)·s/2 (−s/2 at lift-off, +s/2 at touchdown, back in stance);
/// adds shoulder_pitch_rad = clamp(gain·x, ±max) on that side: positive pitch
/// about +y moves the hanging arm backward while its leg is forward.
/// Neutral unless walking; non-finite plan or phase: neutral, nonfinite_input.
template <class Scalar_> class ArmSwing {
 public:
  using Scalar = Scalar_;
  using Params = ArmSwingParams<Scalar_>;
  ArmSwing() noexcept = default;
  explicit ArmSwing(const Params& p) noexcept : params_(p), config_(p.check()) {}

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    if (!config_.ok()) {
      status_ = StabilizerStatus::invalid_config;
      return;
    }
    if (!stabilising_state(in.state)) {
      status_ = StabilizerStatus::inactive;
      return;
    }
    const Scalar deg = pi_v<Scalar> / Scalar(180);
    const Scalar xl = -std::cos(in.left.tick * deg) * in.plan.length_m / Scalar(2);
    const Scalar xr = -std::cos(in.right.tick * deg) * in.plan.length_m / Scalar(2);
    if (!std::isfinite(xl) || !std::isfinite(xr)) {
      status_ = StabilizerStatus::nonfinite_input;
      return;
    }
    out.leg[0].shoulder_pitch_rad += std::clamp(params_.gain_rad_per_m * xl, -params_.max_rad, params_.max_rad);
    out.leg[1].shoulder_pitch_rad += std::clamp(params_.gain_rad_per_m * xr, -params_.max_rad, params_.max_rad);
    status_ = StabilizerStatus::ok;
  }
  void reset() noexcept { status_ = StabilizerStatus::inactive; }
  [[nodiscard]] StabilizerStatus status() const noexcept { return status_; }
  [[nodiscard]] ConfigCheck config() const noexcept { return config_; }

 private:
  Params params_{};
  ConfigCheck config_ = Params{}.check();
  StabilizerStatus status_ = StabilizerStatus::inactive;
};

static_assert(gait::Stabilizer<ArmSwing<double>>);

}  // namespace legkit::stabilize
