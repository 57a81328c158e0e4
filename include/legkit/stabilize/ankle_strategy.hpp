// Ankle strategy (thesis §6.5.3): the support foot's normalised lateral load
// difference into a PD controller that rolls that foot's ankle (FOOT_ROLL)
// against the tipping, up to a threshold (beyond it: hip_strategy.hpp).
#pragma once

#include "legkit/stabilize/support_foot_load.hpp"

#include <algorithm>
#include <cmath>

namespace legkit::stabilize {

/// The PD law both coronal strategies share: u = kp·e + kd·ė on e = d / Σp
/// beyond a dead band, ė low-passed; reset when the support foot changes.
template <class Scalar_> struct LoadPdParams {
  /// rad per unit of d / Σp (1: all load on one edge). Assumed: 0.3 rad at the
  /// edge, tuned in the MuJoCo push test (examples/mujoco/push_experiments); tune on the robot.
  Scalar_ kp = Scalar_(0.3);
  /// rad·s per unit of d / Σp per second. Assumed, tuned as kp.
  Scalar_ kd = Scalar_(0.01);
  /// |d / Σp| below this is the normal gait's own load shift, not a push (assumed: 0.2).
  Scalar_ dead_band = Scalar_(0.2);
  /// Time constant of the derivative's low-pass, s (assumed: two 100 Hz frames).
  Scalar_ derivative_tau_s = Scalar_(0.02);

  [[nodiscard]] ConfigCheck check() const noexcept {
    legkit::detail::ConfigChecker c;
    c.bounded(kp, 1e3, "kp").bounded(kd, 1e3, "kd").bounded(dead_band, 1.0, "dead_band")
        .require(kp >= Scalar_(0) && kd >= Scalar_(0), ConfigError::negative, "kp/kd")
        .require(dead_band >= Scalar_(0) && dead_band < Scalar_(1), ConfigError::out_of_range, "dead_band")
        .magnitude(derivative_tau_s, 1e-6, 1e3, "derivative_tau_s");
    return c.result();
  }
};

namespace detail {
template <class Scalar_> class LoadPd {
 public:
  /// u for this frame's error e (finite) after dt_s (0: no derivative this frame).
  Scalar_ update(const LoadPdParams<Scalar_>& p, Side support, Scalar_ d_norm, Scalar_ dt_s) noexcept {
    const Scalar_ a = std::abs(d_norm);
    const Scalar_ e = a <= p.dead_band ? Scalar_(0) : std::copysign(a - p.dead_band, d_norm);
    if (!have_ || support != side_ || !(dt_s > Scalar_(0))) {
      rate_ = have_ && support == side_ ? rate_ : Scalar_(0);
    } else {
      const Scalar_ raw = (e - e_prev_) / dt_s;
      const Scalar_ k = dt_s / (p.derivative_tau_s + dt_s);
      rate_ = legkit::detail::flush_subnormal(rate_ + k * (raw - rate_));
    }
    have_ = true;
    side_ = support;
    e_prev_ = e;
    return p.kp * e + p.kd * rate_;
  }
  void reset() noexcept { *this = LoadPd{}; }

 private:
  bool have_ = false;
  Side side_ = Side::left;
  Scalar_ e_prev_ = Scalar_(0), rate_ = Scalar_(0);
};
}  // namespace detail

template <class Scalar_> struct AnkleStrategyParams {
  SupportLoadParams<Scalar_> load{};
  LoadPdParams<Scalar_> pd{};
  /// Largest ankle roll correction, rad; beyond it the hip strategy takes over
  /// (thesis §6.5.3 names the threshold without a value; assumed 0.1 rad, tune on the robot).
  Scalar_ threshold_rad = Scalar_(0.1);

  [[nodiscard]] ConfigCheck check() const noexcept {
    ConfigCheck r = load.check();
    if (r.ok()) r = pd.check();
    if (!r.ok()) return r;
    legkit::detail::ConfigChecker c;
    c.bounded(threshold_rad, 1.0, "threshold_rad").require(threshold_rad >= Scalar_(0), ConfigError::negative, "threshold_rad");
    return c.result();
  }
};

/// Adds to the support leg's ankle_roll_rad: −clamp(u, ±threshold), u the PD
/// of d / Σp. Sign: load on the foot's left edge (d > 0, the robot tips to
/// its left) gives a negative roll about the torso's +x, which turns the
/// shank and the body above it back to the right over the planted foot.
/// Neutral (nothing added) while not walking, without support load, on
/// non-finite cells (PD state reset) and with invalid parameters; status() says why.
template <class Scalar_> class AnkleStrategy {
 public:
  using Scalar = Scalar_;
  using Params = AnkleStrategyParams<Scalar_>;
  AnkleStrategy() noexcept = default;
  explicit AnkleStrategy(const Params& p) noexcept : params_(p), config_(p.check()) {}

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    if (!config_.ok()) {
      status_ = StabilizerStatus::invalid_config;
      return;
    }
    if (!stabilising_state(in.state)) {
      pd_.reset();
      status_ = StabilizerStatus::inactive;
      return;
    }
    const SupportLoad<Scalar> load = support_foot_load(in, params_.load);
    if (!load.ok() || !std::isfinite(in.dt_s)) {
      pd_.reset();
      status_ = load.ok() ? StabilizerStatus::nonfinite_input : load.status;
      return;
    }
    const Scalar u = pd_.update(params_.pd, load.side, load.d_norm, in.dt_s);
    out.leg[side_index(load.side)].ankle_roll_rad -= std::clamp(u, -params_.threshold_rad, params_.threshold_rad);
    status_ = StabilizerStatus::ok;
  }
  void reset() noexcept {
    pd_.reset();
    status_ = StabilizerStatus::inactive;
  }
  [[nodiscard]] StabilizerStatus status() const noexcept { return status_; }
  [[nodiscard]] ConfigCheck config() const noexcept { return config_; }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

 private:
  Params params_{};
  ConfigCheck config_ = Params{}.check();
  detail::LoadPd<Scalar> pd_{};
  StabilizerStatus status_ = StabilizerStatus::inactive;
};

static_assert(gait::Stabilizer<AnkleStrategy<double>>);

}  // namespace legkit::stabilize
