// Ankle strategy (thesis §6.5.3): the support foot's normalised lateral load
// difference into a PD controller that rolls that foot's ankle (FOOT_ROLL)
// against the tipping, up to a threshold (beyond it: hip_strategy.hpp).
#pragma once

#include "legkit/stabilize/support_foot_load.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace legkit::stabilize {

/// The PD law both coronal strategies share: u = kp·e + kd·ė, e the support
/// foot's d / Σp minus its nominal value at this point of the step, beyond a
/// dead band; ė low-passed. The nominal profile is learned while walking: the
/// gait itself rolls the load across the sole every step (in the MuJoCo
/// FUmanoid from the outer edge at touchdown, d / Σp ≈ ±0.95, to the inner
/// one), so only the deviation from it is a disturbance.
template <class Scalar_> struct LoadPdParams {
  /// rad per unit of d / Σp (1: all load on one edge). Assumed; 0.5 survived
  /// fewer pushes in the MuJoCo push test (examples/mujoco/push_experiments); tune on the robot.
  Scalar_ kp = Scalar_(0.3);
  /// rad·s per unit of d / Σp per second. Default 0: in the MuJoCo push test
  /// (20 pushes at 3.5 J, seeds 9000 + k) kd = 0.01 survived 45 % of the
  /// pushes in place against 85 % with 0 — the cells' derivative is mostly
  /// the gait's load roll; tune on the robot.
  Scalar_ kd = Scalar_(0);
  /// |e| below this is the gait's own step-to-step variation, not a push (assumed: 0.15).
  Scalar_ dead_band = Scalar_(0.15);
  /// Time constant of the derivative's low-pass, s (assumed: two 100 Hz frames).
  Scalar_ derivative_tau_s = Scalar_(0.02);
  /// How fast the nominal profile follows the measured one, per frame in a
  /// bin, [0, 1] (assumed: 0.2, about 90 % learned after the slow start; 0: no
  /// nominal, e = d / Σp).
  Scalar_ nominal_rate = Scalar_(0.2);
  /// Frames a bin of the profile must have seen before it is trusted (assumed:
  /// 10, about four steps at 4 steps/s and 100 frames/s); until then e = 0.
  std::uint32_t nominal_min_frames = 10;

  [[nodiscard]] ConfigCheck check() const noexcept {
    legkit::detail::ConfigChecker c;
    c.bounded(kp, 1e3, "kp").bounded(kd, 1e3, "kd").bounded(dead_band, 1.0, "dead_band")
        .require(kp >= Scalar_(0) && kd >= Scalar_(0), ConfigError::negative, "kp/kd")
        .require(dead_band >= Scalar_(0) && dead_band < Scalar_(2), ConfigError::out_of_range, "dead_band")
        .magnitude(derivative_tau_s, 1e-6, 1e3, "derivative_tau_s")
        .bounded(nominal_rate, 1.0, "nominal_rate")
        .require(nominal_rate >= Scalar_(0) && nominal_rate <= Scalar_(1), ConfigError::out_of_range, "nominal_rate");
    return c.result();
  }
};

namespace detail {
/// The checks every load strategy's parameters share: the support load, the
/// PD, and a threshold in [0, 1] rad.
template <class Scalar_>
[[nodiscard]] ConfigCheck check_load_pd(const SupportLoadParams<Scalar_>& load, const LoadPdParams<Scalar_>& pd,
                                        Scalar_ threshold_rad) noexcept {
  ConfigCheck r = load.check();
  if (r.ok()) r = pd.check();
  if (!r.ok()) return r;
  legkit::detail::ConfigChecker c;
  c.bounded(threshold_rad, 1.0, "threshold_rad").require(threshold_rad >= Scalar_(0), ConfigError::negative, "threshold_rad");
  return c.result();
}

template <class Scalar_> class LoadPd {
 public:
  static constexpr std::size_t bins = 10;  ///< of the step's progress, per support side

  /// u for this frame: support foot, its d / Σp (finite), the step's progress
  /// u ∈ [0, 1], dt_s since the last frame (0: no derivative this frame).
  Scalar_ update(const LoadPdParams<Scalar_>& p, Side support, Scalar_ d_norm, Scalar_ progress, Scalar_ dt_s) noexcept {
    Scalar_ dev = d_norm;
    if (p.nominal_rate > Scalar_(0)) {
      const Scalar_ x = std::isfinite(progress) ? std::clamp(progress, Scalar_(0), Scalar_(1)) : Scalar_(0);
      const std::size_t b = std::min(bins - 1, static_cast<std::size_t>(x * Scalar_(bins)));
      Scalar_& n = nominal_[side_index(support)][b];
      std::uint32_t& seen = seen_[side_index(support)][b];
      const bool trusted = seen >= p.nominal_min_frames;
      dev = trusted ? d_norm - n : Scalar_(0);
      if (!trusted || std::abs(dev) <= Scalar_(2) * p.dead_band) {  // a push does not teach the profile
        n = legkit::detail::flush_subnormal(n + p.nominal_rate * (d_norm - n));
        if (seen < 0xFFFFFFFFU) ++seen;
      }
    }
    const Scalar_ a = std::abs(dev);
    const Scalar_ e = a <= p.dead_band ? Scalar_(0) : std::copysign(a - p.dead_band, dev);
    if (!have_ || support != side_ || !(dt_s > Scalar_(0))) {
      rate_ = have_ && support == side_ ? rate_ : Scalar_(0);
    } else {
      const Scalar_ raw = (e - e_prev_) / dt_s;
      const Scalar_ k = dt_s / (p.derivative_tau_s + dt_s);
      const Scalar_ next = rate_ + k * (raw - rate_);
      // A dt so small (subnormal) that the difference quotient overflows gives
      // no new derivative: an infinite rate made u NaN (found by fuzz_stabilizers).
      if (std::isfinite(next)) rate_ = legkit::detail::flush_subnormal(next);
    }
    have_ = true;
    side_ = support;
    e_prev_ = e;
    // kd·rate may still overflow for a huge finite rate: u bounded far beyond any
    // threshold, so the strategies' clamps and the hip's excess stay finite.
    return legkit::detail::clamp(p.kp * e + p.kd * rate_, Scalar_(-1e3), Scalar_(1e3));
  }
  /// One frame of a load strategy (ankle, hip, sagittal ankle): false while
  /// not walking, without support load or on non-finite input (the derivative
  /// restarted, `status` says why); else true, `side` the support foot and
  /// `u` the PD of its lateral d / Σp (or, `sagittal`, its front/back dx / Σp).
  bool frame(const gait::StabilizerInput<Scalar_>& in, const SupportLoadParams<Scalar_>& load_params,
             const LoadPdParams<Scalar_>& p, bool sagittal, StabilizerStatus& status, Side& side, Scalar_& u) noexcept {
    if (!stabilising_state(in.state)) {
      restart();
      status = StabilizerStatus::inactive;
      return false;
    }
    const SupportLoad<Scalar_> load = support_foot_load(in, load_params);
    if (!load.ok() || !std::isfinite(in.dt_s)) {
      restart();
      status = load.ok() ? StabilizerStatus::nonfinite_input : load.status;
      return false;
    }
    side = load.side;
    u = update(p, load.side, sagittal ? load.dx_norm : load.d_norm, in.step_progress, in.dt_s);
    status = StabilizerStatus::ok;
    return true;
  }
  /// Forget the derivative (a gap in the input), keep the learned profile.
  void restart() noexcept {
    have_ = false;
    rate_ = e_prev_ = Scalar_(0);
  }
  void reset() noexcept { *this = LoadPd{}; }

 private:
  bool have_ = false;
  Side side_ = Side::left;
  Scalar_ e_prev_ = Scalar_(0), rate_ = Scalar_(0);
  std::array<std::array<Scalar_, bins>, 2> nominal_{};
  std::array<std::array<std::uint32_t, bins>, 2> seen_{};
};

/// What the load strategies (ankle, hip, sagittal ankle) hold and answer:
/// their parameters, checked once, the load PD and the status of the last frame.
template <class Scalar_, class Params_> class LoadStrategy {
 public:
  using Scalar = Scalar_;
  using Params = Params_;
  LoadStrategy() noexcept = default;
  explicit LoadStrategy(const Params& p) noexcept : params_(p), config_(p.check()) {}

  void reset() noexcept {
    pd_.reset();
    status_ = StabilizerStatus::inactive;
  }
  [[nodiscard]] StabilizerStatus status() const noexcept { return status_; }
  [[nodiscard]] ConfigCheck config() const noexcept { return config_; }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

 protected:
  /// This frame's support side and PD output u (LoadPd::frame), or false:
  /// invalid parameters (invalid_config) or one of LoadPd::frame's reasons.
  bool frame(const gait::StabilizerInput<Scalar>& in, bool sagittal, Side& side, Scalar& u) noexcept {
    if (!config_.ok()) {
      status_ = StabilizerStatus::invalid_config;
      return false;
    }
    return pd_.frame(in, params_.load, params_.pd, sagittal, status_, side, u);
  }

  Params params_{};
  ConfigCheck config_ = Params{}.check();
  LoadPd<Scalar> pd_{};
  StabilizerStatus status_ = StabilizerStatus::inactive;
};
}  // namespace detail

template <class Scalar_> struct AnkleStrategyParams {
  SupportLoadParams<Scalar_> load{};
  LoadPdParams<Scalar_> pd{};
  /// Largest ankle roll correction, rad; beyond it the hip strategy takes over
  /// (thesis §6.5.3 names the threshold without a value; assumed 0.1 rad, tune on the robot).
  Scalar_ threshold_rad = Scalar_(0.1);
  /// Time constant of a low-pass on each ankle's correction, s (0: none, the
  /// push table's setting). Against the frame-rate chatter of the P loop
  /// (README, "Stabilisers and the push test"); 0.03 s measured worse in the
  /// MuJoCo push test (ankle alone, 3.5 J in place, 10 pushes, seeds 9000 + k:
  /// 0/10 against 9/20 without), so off until tuned together with kp.
  Scalar_ output_tau_s = Scalar_(0);

  [[nodiscard]] ConfigCheck check() const noexcept {
    const ConfigCheck r = detail::check_load_pd(load, pd, threshold_rad);
    if (!r.ok()) return r;
    legkit::detail::ConfigChecker c;
    c.bounded(output_tau_s, 10.0, "output_tau_s")
        .require(output_tau_s >= Scalar_(0), ConfigError::negative, "output_tau_s");
    return c.result();
  }
};

/// Adds to the support leg's ankle_roll_rad: +clamp(u, ±threshold), u the PD
/// of the deviation of d / Σp. Sign: load on the foot's left edge (d > 0, the
/// robot tipping to its left over that edge) gives a positive roll about the
/// torso's +x: the foot turns its lifted right edge down against the ground,
/// which turns the leg and the body above it back to the right (in MuJoCo the
/// opposite sign made every push worse).
/// Neutral (nothing added) while not walking, without support load, on
/// non-finite cells (derivative restarted) and with invalid parameters; status() says why.
template <class Scalar_> class AnkleStrategy : public detail::LoadStrategy<Scalar_, AnkleStrategyParams<Scalar_>> {
  using Base = detail::LoadStrategy<Scalar_, AnkleStrategyParams<Scalar_>>;
  using Base::params_, Base::config_, Base::status_;

 public:
  using typename Base::Scalar;
  using typename Base::Params;
  using Base::Base;

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    if (!config_.ok()) {
      status_ = StabilizerStatus::invalid_config;
      return;
    }
    std::array<Scalar, 2> target{};
    Side side = Side::left;
    Scalar u = Scalar(0);
    if (this->frame(in, false, side, u))
      target[side_index(side)] = std::clamp(u, -params_.threshold_rad, params_.threshold_rad);
    smooth(target, in.dt_s, out);
  }
  void reset() noexcept {
    Base::reset();
    smoothed_ = {};
  }

 private:
  /// Adds the corrections: target itself without the low-pass, else each
  /// leg's smoothed value moved toward its target (non-finite dt: held).
  void smooth(const std::array<Scalar, 2>& target, Scalar dt_s, gait::StabilizerOutput<Scalar>& out) noexcept {
    for (std::size_t k = 0; k < 2; ++k) {
      if (params_.output_tau_s > Scalar(0)) {
        if (std::isfinite(dt_s) && dt_s > Scalar(0))
          smoothed_[k] = legkit::detail::flush_subnormal(
              smoothed_[k] + (target[k] - smoothed_[k]) * (dt_s / (params_.output_tau_s + dt_s)));
      } else {
        smoothed_[k] = target[k];
      }
      out.leg[k].ankle_roll_rad += smoothed_[k];
    }
  }

  std::array<Scalar, 2> smoothed_{};
};

static_assert(gait::Stabilizer<AnkleStrategy<double>>);

}  // namespace legkit::stabilize
