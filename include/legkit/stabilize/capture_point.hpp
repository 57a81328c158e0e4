// Capture-point stabiliser (beyond the thesis: its named future work, ZMP
// tracking with the pressure sensors): the divergent component of motion
// ξ = c + ċ/ω, ω = sqrt(g/h), estimated from the support foot's load-cell
// CoP and the IMU's tilt and rate, moves the swing foot's target toward it.
#pragma once

#include "legkit/stabilize/support_foot_load.hpp"

#include <algorithm>
#include <cmath>

namespace legkit::stabilize {

template <class Scalar_> struct CapturePointParams {
  SupportLoadParams<Scalar_> load{};
  /// CoM height above the soles, m (set from the walker robot's com_height(); default assumed, about the FUmanoid's).
  Scalar_ com_height_m = Scalar_(0.22);
  /// Gravity, m/s² (standard gravity).
  Scalar_ gravity_m_s2 = Scalar_(9.80665);
  /// Weight of the support foot's CoP offset in ξ (1: the LIPM's pivot; 0:
  /// IMU only). Default 0: the walking FUmanoid's CoP sweeps the whole sole
  /// every step (touchdown on the outer edge, measured in MuJoCo), which
  /// alone would pass the dead band; raise it with a learned CoP profile.
  Scalar_ cop_weight = Scalar_(0);
  /// |ξ| below this is the gait's own sway, m (assumed: 1.5 cm, tuned in the MuJoCo push test).
  Scalar_ dead_band_m = Scalar_(0.015);
  /// Foot target moved per metre of ξ beyond the dead band. Tuned in the
  /// MuJoCo push test (3.5 J, 20 pushes per gait, seeds 9000 + k, ankle
  /// strategy on): 0.4, 0.5, 0.6 survived 38, 32, 36 of 40, 0.75 made the
  /// undisturbed walk fall (1: stepping onto the estimate itself); tune on the robot.
  Scalar_ step_gain = Scalar_(0.4);
  /// Largest outward (lateral) and forward/backward move of a swing foot, m
  /// (assumed: 4 cm, about half the FUmanoid's stance width).
  Scalar_ max_step_m = Scalar_(0.04);
  /// Largest inward lateral move (toward the other foot), m (assumed: 5 mm, the feet must not collide).
  Scalar_ max_inward_m = Scalar_(0.005);
  /// How fast a swing foot's offset may change, m/s (assumed: 0.5 m/s, within the servos' speed).
  Scalar_ max_rate_m_s = Scalar_(0.5);
  /// Time constant with which a loaded foot's offset returns to 0, s (assumed: 1 s, four steps).
  Scalar_ return_tau_s = Scalar_(1);

  [[nodiscard]] ConfigCheck check() const noexcept {
    ConfigCheck r = load.check();
    if (!r.ok()) return r;
    legkit::detail::ConfigChecker c;
    c.magnitude(com_height_m, 1e-3, 100.0, "com_height_m")
        .magnitude(gravity_m_s2, 1e-3, 1e3, "gravity_m_s2")
        .bounded(cop_weight, 10.0, "cop_weight")
        .bounded(dead_band_m, 1.0, "dead_band_m")
        .require(dead_band_m >= Scalar_(0), ConfigError::negative, "dead_band_m")
        .bounded(step_gain, 100.0, "step_gain")
        .require(step_gain >= Scalar_(0), ConfigError::negative, "step_gain")
        .bounded(max_step_m, 1.0, "max_step_m")
        .require(max_step_m >= Scalar_(0), ConfigError::negative, "max_step_m")
        .bounded(max_inward_m, 1.0, "max_inward_m")
        .require(max_inward_m >= Scalar_(0), ConfigError::negative, "max_inward_m")
        .magnitude(max_rate_m_s, 1e-6, 1e3, "max_rate_m_s")
        .magnitude(return_tau_s, 1e-3, 1e3, "return_tau_s");
    return c.result();
  }
};

/// Per frame while walking: ξ (torso frame, x forward, y left) =
/// cop_weight·CoP (of the support foot, foot frame; 0 without support load) +
/// h·(−roll − ω̇ₓ/ω, pitch + ω̇ᵧ/ω), roll/pitch from StabilizerInput::tilt_rad
/// (roll > 0 leaning right), rates from the gyro. The swing foot's offset
/// moves (rate-limited) toward step_gain·(ξ beyond the dead band), laterally
/// clamped to [−max_inward, max_step] outward, sagittally to ±max_step; the
/// stance foot's offset returns to 0 with return_tau_s. Adds the offsets to
/// each leg's p_sole_m. Non-finite IMU values, or values so large that ξ
/// overflows: offsets held, nonfinite_input.
template <class Scalar_> class CapturePointStepping {
 public:
  using Scalar = Scalar_;
  using Params = CapturePointParams<Scalar_>;
  using Vec2 = Eigen::Matrix<Scalar_, 2, 1>;
  CapturePointStepping() noexcept = default;
  explicit CapturePointStepping(const Params& p) noexcept : params_(p), config_(p.check()) {}

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    if (!config_.ok()) {
      status_ = StabilizerStatus::invalid_config;
      return;
    }
    if (!stabilising_state(in.state)) {
      decay(in.dt_s);
      status_ = StabilizerStatus::inactive;
      add(out);
      return;
    }
    const Scalar roll = in.tilt_rad(0), pitch = in.tilt_rad(1);
    const Scalar wx = in.sensors ? in.sensors->imu.gyro_rad_s(0) : Scalar(0);
    const Scalar wy = in.sensors ? in.sensors->imu.gyro_rad_s(1) : Scalar(0);
    if (!std::isfinite(roll) || !std::isfinite(pitch) || !std::isfinite(wx) || !std::isfinite(wy) ||
        !std::isfinite(in.dt_s)) {
      status_ = StabilizerStatus::nonfinite_input;
      add(out);
      return;
    }
    const SupportLoad<Scalar> load = support_foot_load(in, params_.load);
    const Scalar h = params_.com_height_m;
    const Scalar omega = std::sqrt(params_.gravity_m_s2 / h);
    xi_ = Vec2(h * (pitch + wy / omega), -h * (roll + wx / omega));
    if (load.ok()) xi_ += params_.cop_weight * load.p_Foot_cop_m;
    if (!xi_.allFinite()) {  // finite but absurd tilt or rates overflowed (found by fuzz_stabilizers)
      xi_.setZero();
      status_ = StabilizerStatus::nonfinite_input;
      add(out);
      return;
    }
    // No foot reaches a capture point a kilometre away: bounded, so the norm cannot overflow.
    xi_ = legkit::detail::clamp_abs(xi_, Scalar(1e3));
    const Scalar n = xi_.norm();
    const Vec2 beyond = n > params_.dead_band_m ? Vec2(xi_ * ((n - params_.dead_band_m) / n)) : Vec2::Zero();
    const std::size_t sw = side_index(in.swing);
    const Scalar out_sign = side_sign<Scalar>(in.swing);
    Vec2 target = params_.step_gain * beyond;
    target.x() = std::clamp(target.x(), -params_.max_step_m, params_.max_step_m);
    const Scalar outward = std::clamp(out_sign * target.y(), -params_.max_inward_m, params_.max_step_m);
    target.y() = out_sign * outward;
    const Scalar dt = std::max(in.dt_s, Scalar(0));
    const Scalar step = params_.max_rate_m_s * dt;
    Vec2& o = offset_[sw];
    for (int i = 0; i < 2; ++i) o(i) = legkit::detail::flush_subnormal(o(i) + std::clamp(target(i) - o(i), -step, step));
    const Scalar keep = std::exp(-dt / params_.return_tau_s);
    Vec2& s = offset_[1 - sw];
    s *= keep;
    legkit::detail::flush_subnormals(s);
    status_ = load.ok() ? StabilizerStatus::ok : load.status;
    add(out);
  }
  void reset() noexcept {
    offset_ = {Vec2::Zero(), Vec2::Zero()};
    xi_.setZero();
    status_ = StabilizerStatus::inactive;
  }
  /// The last estimate of ξ relative to the support foot, m (torso frame).
  [[nodiscard]] const Vec2& capture_point_m() const noexcept { return xi_; }
  [[nodiscard]] const Vec2& offset_m(Side s) const noexcept { return offset_[side_index(s)]; }
  [[nodiscard]] StabilizerStatus status() const noexcept { return status_; }
  [[nodiscard]] ConfigCheck config() const noexcept { return config_; }

 private:
  void decay(Scalar dt) noexcept {
    if (!std::isfinite(dt) || !(dt > Scalar(0))) return;
    const Scalar keep = std::exp(-dt / params_.return_tau_s);
    for (Vec2& o : offset_) {
      o *= keep;
      legkit::detail::flush_subnormals(o);
    }
  }
  void add(gait::StabilizerOutput<Scalar>& out) const noexcept {
    for (std::size_t k = 0; k < 2; ++k) {
      out.leg[k].p_sole_m.x() += offset_[k].x();
      out.leg[k].p_sole_m.y() += offset_[k].y();
    }
  }

  Params params_{};
  ConfigCheck config_ = Params{}.check();
  std::array<Vec2, 2> offset_{Vec2::Zero(), Vec2::Zero()};
  Vec2 xi_ = Vec2::Zero();
  StabilizerStatus status_ = StabilizerStatus::inactive;
};

static_assert(gait::Stabilizer<CapturePointStepping<double>>);

}  // namespace legkit::stabilize
