// Gyro feedback: the torso's low-passed angular rate from the IMU into the
// leg joints, bounded — the hip and ankle roll with the roll rate, the hip
// and ankle pitch with the pitch rate. Not in the thesis (its stabilisers read
// the foot pressure sensors, §6.5): the IMU-only feedback of position-servo
// walkers, for a robot without foot load cells (the Unitree G1 model).
#pragma once

#include "legkit/gait/stabilizer.hpp"
#include "legkit/stabilize/stabilizer_status.hpp"
#include "legkit/stabilize/support_foot_load.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace legkit::stabilize {

/// Which legs a stabiliser corrects.
enum class LegSet : std::uint8_t { both, support, swing };

/// Gains in rad per rad/s; 0 (the default) turns a path off, so the default
/// parameters are the do-nothing model. The signs depend on the robot's
/// servos and gait: tune on the robot (robots/unitree_g1_walk.hpp has the G1's).
template <class Scalar_> struct GyroFeedbackParams {
  Scalar_ hip_roll_per_rad_s = Scalar_(0);    ///< hip roll per rad/s of roll rate
  Scalar_ ankle_roll_per_rad_s = Scalar_(0);  ///< ankle roll per rad/s of roll rate
  Scalar_ hip_pitch_per_rad_s = Scalar_(0);   ///< hip pitch per rad/s of pitch rate
  Scalar_ ankle_pitch_per_rad_s = Scalar_(0); ///< ankle pitch per rad/s of pitch rate
  LegSet legs = LegSet::both;
  /// Largest correction of each joint, rad (assumed: 0.12 rad; tune on the robot).
  Scalar_ max_rad = Scalar_(0.12);
  /// Time constant of the rates' first-order low-pass, s (assumed: 20 ms, two 100 Hz frames).
  Scalar_ tau_s = Scalar_(0.02);

  [[nodiscard]] ConfigCheck check() const noexcept {
    legkit::detail::ConfigChecker c;
    c.bounded(hip_roll_per_rad_s, 10.0, "hip_roll_per_rad_s")
        .bounded(ankle_roll_per_rad_s, 10.0, "ankle_roll_per_rad_s")
        .bounded(hip_pitch_per_rad_s, 10.0, "hip_pitch_per_rad_s")
        .bounded(ankle_pitch_per_rad_s, 10.0, "ankle_pitch_per_rad_s")
        .require(legs == LegSet::both || legs == LegSet::support || legs == LegSet::swing, ConfigError::out_of_range,
                 "legs")
        .bounded(max_rad, 1.0, "max_rad")
        .require(max_rad >= Scalar_(0), ConfigError::negative, "max_rad")
        .magnitude(tau_s, 1e-6, 1e3, "tau_s");
    return c.result();
  }
};

/// Per frame while walking: ω̄ = low-pass(gyro (x, y), torso frame), then on
/// each corrected leg hip_roll_rad += clamp(k_hr·ω̄ₓ, ±max), ankle_roll_rad +=
/// clamp(k_ar·ω̄ₓ, ±max), hip_pitch_rad += clamp(k_hp·ω̄ᵧ, ±max), ankle_pitch_rad
/// += clamp(k_ap·ω̄ᵧ, ±max); rates bounded to ±1000 rad/s first. Not walking: neutral, the filter restarted. No
/// sensors, a non-finite rate or dt: neutral, the filter restarted,
/// nonfinite_input. Invalid parameters: neutral, invalid_config.
template <class Scalar_> class GyroFeedback {
 public:
  using Scalar = Scalar_;
  using Params = GyroFeedbackParams<Scalar_>;
  using Vec2 = Eigen::Matrix<Scalar_, 2, 1>;
  GyroFeedback() noexcept = default;
  explicit GyroFeedback(const Params& p) noexcept : params_(p), config_(p.check()) {}

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    if (!config_.ok()) {
      status_ = StabilizerStatus::invalid_config;
      return;
    }
    if (!stabilising_state(in.state)) {
      reset();
      return;
    }
    const Vec2 w = in.sensors ? Vec2(in.sensors->imu.gyro_rad_s(0), in.sensors->imu.gyro_rad_s(1))
                              : Vec2::Constant(std::numeric_limits<Scalar>::quiet_NaN());
    if (!w.allFinite() || !std::isfinite(in.dt_s)) {
      rate_.setZero();
      status_ = StabilizerStatus::nonfinite_input;
      return;
    }
    // No gyro reads a thousand rad/s: bounded, so the filter's difference cannot overflow.
    const Vec2 w_bounded = legkit::detail::clamp_abs(w, Scalar(1e3));
    const Scalar dt = std::max(in.dt_s, Scalar(0));
    rate_ += (dt / (params_.tau_s + dt)) * (w_bounded - rate_);
    legkit::detail::flush_subnormals(rate_);
    const Scalar m = params_.max_rad;
    const auto bounded = [m](Scalar gain, Scalar rate) { return std::clamp(gain * rate, -m, m); };
    const Scalar hip_roll = bounded(params_.hip_roll_per_rad_s, rate_(0));
    const Scalar ankle_roll = bounded(params_.ankle_roll_per_rad_s, rate_(0));
    const Scalar hip_pitch = bounded(params_.hip_pitch_per_rad_s, rate_(1));
    const Scalar ankle_pitch = bounded(params_.ankle_pitch_per_rad_s, rate_(1));
    const std::size_t support = side_index(other(in.swing));
    for (std::size_t k = 0; k < 2; ++k) {
      if ((params_.legs == LegSet::support && k != support) || (params_.legs == LegSet::swing && k == support)) continue;
      gait::LegCorrection<Scalar>& c = out.leg[k];
      c.hip_roll_rad += hip_roll;
      c.ankle_roll_rad += ankle_roll;
      c.hip_pitch_rad += hip_pitch;
      c.ankle_pitch_rad += ankle_pitch;
    }
    status_ = StabilizerStatus::ok;
  }
  void reset() noexcept {
    rate_.setZero();
    status_ = StabilizerStatus::inactive;
  }
  /// The low-passed (roll, pitch) rate of the last frame, rad/s.
  [[nodiscard]] const Vec2& rate_rad_s() const noexcept { return rate_; }
  [[nodiscard]] StabilizerStatus status() const noexcept { return status_; }
  [[nodiscard]] ConfigCheck config() const noexcept { return config_; }

 private:
  Params params_{};
  ConfigCheck config_ = Params{}.check();
  Vec2 rate_ = Vec2::Zero();
  StabilizerStatus status_ = StabilizerStatus::inactive;
};

static_assert(gait::Stabilizer<GyroFeedback<double>>);
static_assert(gait::Stabilizer<GyroFeedback<float>>);

}  // namespace legkit::stabilize
