// Discrete-time P, I, D, PD, PI and PID controllers with explicit sample time,
// output clamp, integral anti-windup and optional derivative on measurement.
// Thesis §2.1: u = Kp·e + Ki·Σe·dt + Kd·Δe/dt.
#pragma once

#include <cmath>
#include <limits>

#include "legkit/control/controller.hpp"
#include "legkit/core/policy_status.hpp"

namespace legkit {

/// Which terms a BasicPid has; combine with |.
namespace pid_terms {
inline constexpr unsigned p = 1U;
inline constexpr unsigned i = 2U;
inline constexpr unsigned d = 4U;
}  // namespace pid_terms

/// Parameters of a BasicPid. Plain aggregate; check with valid().
///
/// Units: with the error e in [E] and the output in [U], kp is [U/E], ki is
/// [U/(E·s)] (thesis: Ki = 1/T_N, the reset time) and kd is [U·s/E] (thesis:
/// Kd = T_D, the rate time). The thesis' per-sample gains K'_I (per summed
/// sample) and K'_D (per sample difference) are ki = K'_I/dt_s, kd = K'_D·dt_s.
/// All gain defaults are 0: the thesis hand-tuned every gain on the robot.
template <class Scalar_>
struct PidParams {
  Scalar_ kp = Scalar_(0);
  Scalar_ ki = Scalar_(0);
  Scalar_ kd = Scalar_(0);
  /// Sample time, s. Default: one walker frame at 100 frames/s (assumed; the
  /// thesis §6.1.3 asks for at least 80 frames/s).
  Scalar_ dt_s = Scalar_(0.01);
  /// Output clamp. Default: no clamp (the largest finite values).
  Scalar_ output_min = -std::numeric_limits<Scalar_>::max();
  Scalar_ output_max = std::numeric_limits<Scalar_>::max();
  /// Bound of the integral term ki·Σe·dt, in output units (anti-windup).
  /// Default: unbounded; the output clamp still stops integration (see update()).
  Scalar_ integral_min = -std::numeric_limits<Scalar_>::max();
  Scalar_ integral_max = std::numeric_limits<Scalar_>::max();
  /// Differentiate −measurement instead of the error: a setpoint step then
  /// gives no derivative kick. Default off (the thesis differentiates the error).
  bool derivative_on_measurement = false;

  /// Finite gains, dt_s > 0, ordered limits, and 0 inside the integral bounds.
  [[nodiscard]] bool valid() const noexcept {
    using std::isfinite;
    return isfinite(kp) && isfinite(ki) && isfinite(kd) && isfinite(dt_s) && dt_s > Scalar_(0) &&
           output_min <= output_max && integral_min <= Scalar_(0) && Scalar_(0) <= integral_max;
  }
};

/// A discrete controller with the terms in Terms_ (a pid_terms mask).
///
/// One update(setpoint, measurement) is one sample of dt_s seconds, e = setpoint − measurement:
///   P_k = kp·e_k
///   I_k = clamp(I_{k−1} + ki·e_k·dt_s, integral_min, integral_max)    (rectangle rule, e_k included)
///   D_k = kd·(e_k − e_{k−1})/dt_s   or, on measurement, −kd·(y_k − y_{k−1})/dt_s;  D_0 = 0 (no previous sample)
///   u_k = clamp(P_k + I_k + D_k, output_min, output_max)
/// Anti-windup: the integral is bounded, and it is not moved further in the
/// direction of an active output saturation (conditional integration), so it
/// recovers at once when the error changes sign.
/// Non-finite setpoint, measurement or sum: state unchanged, last output held,
/// status() == nonfinite_input. Invalid parameters: output 0, status invalid_config.
template <class Scalar_, unsigned Terms_>
class BasicPid {
  static_assert(Terms_ != 0U && (Terms_ & ~7U) == 0U, "Terms_ is a non-empty pid_terms mask");

 public:
  using Scalar = Scalar_;
  using Params = PidParams<Scalar_>;
  static constexpr bool has_p = (Terms_ & pid_terms::p) != 0U;
  static constexpr bool has_i = (Terms_ & pid_terms::i) != 0U;
  static constexpr bool has_d = (Terms_ & pid_terms::d) != 0U;

  BasicPid() noexcept = default;
  explicit BasicPid(const Params& params) noexcept : params_(params), valid_(params.valid()) {}

  /// Replace the parameters, keeping the state (the integral is stored in
  /// output units, so changing ki causes no bump).
  void set_params(const Params& params) noexcept {
    params_ = params;
    valid_ = params.valid();
  }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

  Scalar update(Scalar setpoint, Scalar measurement) noexcept {
    using std::isfinite;
    if (!valid_) {
      status_ = PolicyStatus::invalid_config;
      return output_ = Scalar(0);
    }
    if (!isfinite(setpoint) || !isfinite(measurement)) {
      status_ = PolicyStatus::nonfinite_input;
      return output_;
    }
    const Scalar e = setpoint - measurement;
    const Scalar p = has_p ? params_.kp * e : Scalar(0);
    Scalar d = Scalar(0);
    if (has_d && have_previous_) {
      d = params_.derivative_on_measurement
              ? -params_.kd * (measurement - previous_measurement_) / params_.dt_s
              : params_.kd * (e - previous_error_) / params_.dt_s;
    }
    Scalar integral = integral_;
    if (has_i) {
      integral = clamp(integral_ + params_.ki * e * params_.dt_s, params_.integral_min, params_.integral_max);
      const Scalar u_trial = p + integral + d;
      const bool deeper_high = u_trial > params_.output_max && integral > integral_;
      const bool deeper_low = u_trial < params_.output_min && integral < integral_;
      if (deeper_high || deeper_low) integral = integral_;
    }
    const Scalar u = p + integral + d;
    if (!isfinite(u)) {
      status_ = PolicyStatus::nonfinite_input;
      return output_;
    }
    integral_ = integral;
    previous_error_ = e;
    previous_measurement_ = measurement;
    have_previous_ = true;
    status_ = PolicyStatus::ok;
    return output_ = clamp(u, params_.output_min, params_.output_max);
  }

  /// Back to the state after construction: integral 0, no previous sample, output 0.
  void reset() noexcept {
    integral_ = previous_error_ = previous_measurement_ = output_ = Scalar(0);
    have_previous_ = false;
    status_ = PolicyStatus::ok;
  }

  [[nodiscard]] Scalar output() const noexcept { return output_; }
  /// The integral term ki·Σe·dt in output units (0 for controllers without I).
  [[nodiscard]] Scalar integral() const noexcept { return integral_; }
  [[nodiscard]] PolicyStatus status() const noexcept { return valid_ ? status_ : PolicyStatus::invalid_config; }

 private:
  static constexpr Scalar clamp(Scalar x, Scalar lo, Scalar hi) noexcept { return x < lo ? lo : (hi < x ? hi : x); }

  Params params_{};
  bool valid_ = true;
  Scalar integral_ = Scalar(0);
  Scalar previous_error_ = Scalar(0);
  Scalar previous_measurement_ = Scalar(0);
  Scalar output_ = Scalar(0);
  bool have_previous_ = false;
  PolicyStatus status_ = PolicyStatus::ok;
};

template <class Scalar_> using PController = BasicPid<Scalar_, pid_terms::p>;
template <class Scalar_> using IController = BasicPid<Scalar_, pid_terms::i>;
template <class Scalar_> using DController = BasicPid<Scalar_, pid_terms::d>;
template <class Scalar_> using PdController = BasicPid<Scalar_, pid_terms::p | pid_terms::d>;
template <class Scalar_> using PiController = BasicPid<Scalar_, pid_terms::p | pid_terms::i>;
template <class Scalar_> using PidController = BasicPid<Scalar_, pid_terms::p | pid_terms::i | pid_terms::d>;

static_assert(Controller<PidController<double>> && Controller<PController<float>>);

}  // namespace legkit
