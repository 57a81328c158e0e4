// Synthetic IMU traces for the fall-detection tests: normal walking sway and
// falls shaped like a toppling inverted pendulum (CoM height 0.35 m, digest §1).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "legkit/sensors/fall_detector.hpp"
#include "legkit/sensors/readings.hpp"

namespace legkit::test {

/// Walking sway at 4 steps/s: roll 0.08 rad at 2 Hz (lateral rocking, one
/// period per two steps), pitch 0.03 ± 0.03 rad at 4 Hz; tilt noise 0.005 rad,
/// gyro noise 0.05 rad/s (all assumed, typical of a KidSize walk).
struct SwayModel {
  double roll_amp_rad = 0.08, roll_hz = 2.0, pitch_mean_rad = 0.03, pitch_amp_rad = 0.03, pitch_hz = 4.0;
  double tilt_noise_rad = 0.005, gyro_noise_rad_s = 0.05;
};

struct ImuFrame {
  double t_s = 0.0;
  ImuReading<double> imu;
};

class ImuTrace {
 public:
  explicit ImuTrace(unsigned seed, SwayModel sway = {}) : rng_(seed), sway_(sway) {}

  /// Append `seconds` of walking sway.
  void walk(double seconds) {
    for (double end = t_ + seconds; t_ < end; t_ += dt) push(0.0, 0.0, 0.0, 0.0);
  }
  /// Append a fall in direction d: the tilt grows as θ0·cosh(t/τ), τ = sqrt(0.35/9.81),
  /// until the robot lies at 1.5 rad; then `lie_s` seconds lying still; then a
  /// 2 s stand-up back to upright. The other axis keeps swaying while falling.
  void fall(FallDirection d, double lie_s = 1.0) {
    const double tau = std::sqrt(0.35 / 9.81), theta0 = 0.05, lying = 1.5;
    const double sign = (d == FallDirection::forward || d == FallDirection::right) ? 1.0 : -1.0;
    const bool pitch_axis = d == FallDirection::forward || d == FallDirection::backward;
    auto put = [&](double tilt, double rate) {
      if (pitch_axis) push(0.0, 0.0, sign * tilt, sign * rate);
      else push(sign * tilt, sign * rate, 0.0, 0.0);
    };
    for (double s = 0.0;; s += dt, t_ += dt) {
      const double tilt = theta0 * std::cosh(s / tau);
      if (tilt >= lying) break;
      put(tilt, theta0 / tau * std::sinh(s / tau));
    }
    for (double s = 0.0; s < lie_s; s += dt, t_ += dt) put(lying, 0.0);
    for (double s = 0.0; s < 2.0; s += dt, t_ += dt) put(lying * (1.0 - s / 2.0), -lying / 2.0);
  }

  double dt = 0.01;  // 100 frames/s
  std::vector<ImuFrame> frames;

 private:
  /// One frame: walking sway plus an offset (roll, roll rate, pitch, pitch rate)
  /// that replaces the sway on the falling axis.
  void push(double roll_fall, double roll_rate_fall, double pitch_fall, double pitch_rate_fall) {
    std::normal_distribution<double> tilt_noise(0.0, sway_.tilt_noise_rad), gyro_noise(0.0, sway_.gyro_noise_rad_s);
    const double wr = 2.0 * std::numbers::pi * sway_.roll_hz, wp = 2.0 * std::numbers::pi * sway_.pitch_hz;
    ImuFrame f;
    f.t_s = t_;
    const bool roll_falls = roll_fall != 0.0, pitch_falls = pitch_fall != 0.0;
    f.imu.roll_rad = (roll_falls ? roll_fall : sway_.roll_amp_rad * std::sin(wr * t_)) + tilt_noise(rng_);
    f.imu.pitch_rad = (pitch_falls ? pitch_fall : sway_.pitch_mean_rad + sway_.pitch_amp_rad * std::sin(wp * t_)) +
                      tilt_noise(rng_);
    f.imu.gyro_rad_s.x() = (roll_falls ? roll_rate_fall : sway_.roll_amp_rad * wr * std::cos(wr * t_)) + gyro_noise(rng_);
    f.imu.gyro_rad_s.y() =
        (pitch_falls ? pitch_rate_fall : sway_.pitch_amp_rad * wp * std::cos(wp * t_)) + gyro_noise(rng_);
    f.imu.gyro_rad_s.z() = gyro_noise(rng_);
    frames.push_back(f);
  }

  double t_ = 0.0;
  std::mt19937 rng_;
  SwayModel sway_;
};

}  // namespace legkit::test
