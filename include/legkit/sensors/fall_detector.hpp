// Fall detection from the IMU: tilt and tilt rate with hysteresis, reporting
// the direction (forward, backward, left, right) so the walker can play the
// matching fall motion (thesis §6.1.3).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>

#include "legkit/core/policy_status.hpp"
#include "legkit/sensors/readings.hpp"

namespace legkit {

enum class FallDirection : std::uint8_t { none = 0, forward, backward, left, right };

/// Thresholds on |roll| and |pitch| separately. Defaults assumed (the thesis
/// gives none); tune on the robot so that pushes it survives do not trigger.
template <class Scalar_>
struct FallDetectorParams {
  /// Falling when a tilt exceeds this, rad (35°).
  Scalar_ tilt_fall_rad = Scalar_(0.61);
  /// Or when a tilt exceeds this gate, rad (15°) ...
  Scalar_ tilt_gate_rad = Scalar_(0.26);
  /// ... while tilting further away from upright faster than this, rad/s.
  Scalar_ tilt_rate_fall_rad_s = Scalar_(1.5);
  /// Re-armed (hysteresis) once both tilts are below this, rad (8.5°).
  Scalar_ tilt_recover_rad = Scalar_(0.15);

  [[nodiscard]] bool valid() const noexcept {
    using std::isfinite;
    return isfinite(tilt_fall_rad) && isfinite(tilt_gate_rad) && isfinite(tilt_rate_fall_rad_s) &&
           isfinite(tilt_recover_rad) && Scalar_(0) <= tilt_recover_rad && tilt_recover_rad < tilt_gate_rad &&
           tilt_gate_rad <= tilt_fall_rad && tilt_rate_fall_rad_s > Scalar_(0);
  }
};

struct FallUpdate {
  bool falling = false;       ///< latched until the robot is upright again
  bool fall_started = false;  ///< true in the one frame the fall is detected
  FallDirection direction = FallDirection::none;  ///< of the current fall
  double time_s = 0.0;        ///< frame time at which the current fall was detected
  PolicyStatus status = PolicyStatus::ok;
};

/// Per axis (roll with gyro x, pitch with gyro y) an axis is falling when
/// |tilt| ≥ tilt_fall, or |tilt| ≥ tilt_gate and the rate moves the tilt away
/// from upright at ≥ tilt_rate_fall. The first falling frame emits one event
/// with the direction of the axis with the larger |tilt|/tilt_fall (pitch > 0:
/// forward, < 0: backward; roll > 0: right, < 0: left, REP-103). The state stays
/// falling (no new event) until both |roll| and |pitch| < tilt_recover.
/// NaN/inf in roll, pitch or gyro x/y: state held, no event, nonfinite_input.
template <class Scalar_>
class FallDetector {
 public:
  using Scalar = Scalar_;
  using Params = FallDetectorParams<Scalar_>;

  FallDetector() noexcept = default;
  explicit FallDetector(const Params& params) noexcept : params_(params), valid_(params.valid()) {}

  FallUpdate update(double time_s, const ImuReading<Scalar>& imu) noexcept {
    state_.fall_started = false;
    if (!valid_) {
      state_ = FallUpdate{};
      state_.status = PolicyStatus::invalid_config;
      return state_;
    }
    const Scalar roll = imu.roll_rad, pitch = imu.pitch_rad;
    const Scalar roll_rate = imu.gyro_rad_s.x(), pitch_rate = imu.gyro_rad_s.y();
    if (!std::isfinite(roll) || !std::isfinite(pitch) || !std::isfinite(roll_rate) || !std::isfinite(pitch_rate)) {
      state_.status = PolicyStatus::nonfinite_input;
      return state_;
    }
    state_.status = PolicyStatus::ok;
    if (state_.falling) {
      if (std::abs(roll) < params_.tilt_recover_rad && std::abs(pitch) < params_.tilt_recover_rad) {
        state_.falling = false;
        state_.direction = FallDirection::none;
      }
      return state_;
    }
    if (axis_falling(roll, roll_rate) || axis_falling(pitch, pitch_rate)) {
      state_.falling = true;
      state_.fall_started = true;
      state_.time_s = time_s;
      if (std::abs(pitch) >= std::abs(roll)) {
        state_.direction = pitch >= Scalar(0) ? FallDirection::forward : FallDirection::backward;
      } else {
        state_.direction = roll >= Scalar(0) ? FallDirection::right : FallDirection::left;
      }
    }
    return state_;
  }

  void reset() noexcept { state_ = FallUpdate{}; }
  [[nodiscard]] const FallUpdate& state() const noexcept { return state_; }
  [[nodiscard]] PolicyStatus status() const noexcept { return valid_ ? state_.status : PolicyStatus::invalid_config; }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

 private:
  [[nodiscard]] bool axis_falling(Scalar tilt, Scalar rate) const noexcept {
    const Scalar magnitude = std::abs(tilt);
    const Scalar rate_away = tilt >= Scalar(0) ? rate : -rate;
    return magnitude >= params_.tilt_fall_rad ||
           (magnitude >= params_.tilt_gate_rad && rate_away >= params_.tilt_rate_fall_rad_s);
  }

  Params params_{};
  bool valid_ = true;
  FallUpdate state_{};
};

/// Roll and pitch of the torso from the accelerometer alone (gravity
/// direction), for IMUs without an attitude estimate. Valid only while the
/// torso is not accelerating much; returns (0, 0) for a non-finite or zero reading.
template <class Scalar_>
[[nodiscard]] Eigen::Matrix<Scalar_, 2, 1> tilt_from_accelerometer(const Eigen::Matrix<Scalar_, 3, 1>& accel_m_s2) noexcept {
  const Scalar_ fx = accel_m_s2.x(), fy = accel_m_s2.y(), fz = accel_m_s2.z();
  if (!accel_m_s2.allFinite() || accel_m_s2.squaredNorm() == Scalar_(0)) return Eigen::Matrix<Scalar_, 2, 1>::Zero();
  const Scalar_ roll = std::atan2(fy, fz);
  const Scalar_ pitch = std::atan2(-fx, std::sqrt(fy * fy + fz * fz));
  return Eigen::Matrix<Scalar_, 2, 1>(roll, pitch);
}

}  // namespace legkit
