// Kalman filter on the walk command with a constant-velocity model per axis,
// the alternative the thesis compared with exponential smoothing and found no
// better (§6.4.1).
#pragma once

#include <Eigen/Core>

#include <cmath>

#include "legkit/core/policy_status.hpp"
#include "legkit/filter/command_filter.hpp"
#include "legkit/filter/walk_command.hpp"

namespace legkit {

/// Per axis the state is (c, ċ): the command and its rate of change.
/// Model: c_{k+1} = c_k + dt·ċ_k, ċ_{k+1} = ċ_k + w, with w white (continuous
/// spectral density q, so Q = q·[dt³/3 dt²/2; dt²/2 dt]); measurement z = c + v,
/// Var v = r. Units per axis: command unit U (m/s or rad/s), q in U²/s³, r in U².
template <class Scalar_>
struct KalmanCommandFilterParams {
  /// Sample time of the behaviour commands, s: 20 commands/s (thesis §6.4.1).
  Scalar_ dt_s = Scalar_(0.05);
  /// Process noise density q per axis (assumed; tune): how fast the intended
  /// command may change. Smaller q smooths more.
  WalkCommand<Scalar_> process_noise = WalkCommand<Scalar_>::Constant(Scalar_(0.05));
  /// Measurement variance r per axis (assumed: behaviour noise of 0.05 U rms).
  WalkCommand<Scalar_> measurement_variance = WalkCommand<Scalar_>::Constant(Scalar_(0.0025));
  /// Variance of (c, ċ) after reset: the robot starts standing, so c = 0 is
  /// known as well as one measurement; ċ is unknown (assumed values).
  Scalar_ initial_command_variance = Scalar_(0.0025);
  Scalar_ initial_rate_variance = Scalar_(1);

  [[nodiscard]] bool valid() const noexcept {
    using std::isfinite;
    return isfinite(dt_s) && dt_s > Scalar_(0) && process_noise.allFinite() &&
           (process_noise.array() >= Scalar_(0)).all() && measurement_variance.allFinite() &&
           (measurement_variance.array() > Scalar_(0)).all() && isfinite(initial_command_variance) &&
           initial_command_variance >= Scalar_(0) && isfinite(initial_rate_variance) &&
           initial_rate_variance >= Scalar_(0);
  }
};

/// Three independent 2-state Kalman filters, closed-form 2×2 algebra (the
/// covariance is kept as its three distinct entries, so it stays symmetric).
/// update(d) = predict + correct with d; the output is the command estimate.
/// Non-finite d: no predict, no correct, output held. Invalid params: zero.
template <class Scalar_>
class KalmanCommandFilter {
 public:
  using Scalar = Scalar_;
  using Params = KalmanCommandFilterParams<Scalar_>;
  using Command = WalkCommand<Scalar_>;

  KalmanCommandFilter() noexcept { reset(); }
  explicit KalmanCommandFilter(const Params& params) noexcept : params_(params), valid_(params.valid()) { reset(); }

  Command update(const Command& d) noexcept {
    if (!valid_) {
      status_ = PolicyStatus::invalid_config;
      return Command::Zero();
    }
    if (!d.allFinite()) {
      status_ = PolicyStatus::nonfinite_input;
      return c_;
    }
    const Scalar dt = params_.dt_s;
    const Command& q = params_.process_noise;
    // Predict.
    Command c = c_ + dt * rate_;
    Command p00 = p00_ + dt * (Scalar(2) * p01_ + dt * p11_) + q * (dt * dt * dt / Scalar(3));
    Command p01 = p01_ + dt * p11_ + q * (dt * dt / Scalar(2));
    Command p11 = p11_ + q * dt;
    // Correct.
    const Command s = p00 + params_.measurement_variance;
    const Command k0 = p00.cwiseQuotient(s);
    const Command k1 = p01.cwiseQuotient(s);
    const Command innovation = d - c;
    c += k0.cwiseProduct(innovation);
    const Command rate = rate_ + k1.cwiseProduct(innovation);
    const Command p11_new = (p11 - k1.cwiseProduct(p01)).cwiseMax(Scalar(0));  // ≥ 0 despite rounding
    p00 = (Command::Ones() - k0).cwiseProduct(p00);
    p01 = (Command::Ones() - k0).cwiseProduct(p01);
    if (!c.allFinite() || !rate.allFinite() || !p00.allFinite() || !p01.allFinite() || !p11_new.allFinite()) {
      status_ = PolicyStatus::nonfinite_input;  // overflow with huge finite samples
      return c_;
    }
    c_ = c;
    rate_ = rate;
    p00_ = p00;
    p01_ = p01;
    p11_ = p11_new;
    status_ = PolicyStatus::ok;
    return c_;
  }

  void reset() noexcept {
    c_.setZero();
    rate_.setZero();
    p00_.setConstant(params_.initial_command_variance);
    p01_.setZero();
    p11_.setConstant(params_.initial_rate_variance);
    status_ = PolicyStatus::ok;
  }
  /// The command estimate (zero if the parameters are invalid).
  [[nodiscard]] Command value() const noexcept { return valid_ ? c_ : Command::Zero(); }
  /// The estimated rate of change of the command, U/s.
  [[nodiscard]] const Command& rate() const noexcept { return rate_; }
  /// Variance of the command estimate per axis.
  [[nodiscard]] const Command& variance() const noexcept { return p00_; }
  [[nodiscard]] PolicyStatus status() const noexcept { return valid_ ? status_ : PolicyStatus::invalid_config; }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

 private:
  Params params_{};
  bool valid_ = true;
  Command c_, rate_, p00_, p01_, p11_;
  PolicyStatus status_ = PolicyStatus::ok;
};

static_assert(CommandFilter<KalmanCommandFilter<double>>);

}  // namespace legkit
