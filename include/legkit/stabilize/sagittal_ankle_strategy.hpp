// Sagittal ankle strategy: the counterpart of the thesis' ankle strategy
// (§6.5.3, ankle_strategy.hpp) for pushes from the front and the back — the
// support foot's normalised front/back load difference into the same PD on
// its deviation from the learned per-step profile, pitching that foot's ankle
// (FOOT_PITCH) up to a threshold. Not in the thesis (its pushes were sideways only).
#pragma once

#include "legkit/stabilize/ankle_strategy.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace legkit::stabilize {

template <class Scalar_> struct SagittalAnkleParams {
  SupportLoadParams<Scalar_> load{};
  /// The same law as the coronal ankle strategy's (LoadPdParams: assumed
  /// values, tuned there in the MuJoCo push test); the gait rolls the load
  /// from heel to toes every step, which the learned profile removes.
  LoadPdParams<Scalar_> pd{};
  /// Largest pitch correction, rad (assumed: as the coronal threshold, 0.1 rad; tune on the robot).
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

/// Adds to the support leg's ankle_pitch_rad: −clamp(u, ±threshold), u the PD
/// of the deviation of dx / Σp (> 0: load on the toes, the robot tipping
/// forward over them). The sign follows the coronal strategy's, which MuJoCo
/// chose (ankle_strategy.hpp): the loaded edge turns up, the lifted one down —
/// here a negative pitch about the torso's +y, the lifted heel pressed down.
/// Neutral (nothing added) while not walking, without support load, on
/// non-finite cells (derivative restarted) and with invalid parameters; status() says why.
template <class Scalar_> class SagittalAnkleStrategy {
 public:
  using Scalar = Scalar_;
  using Params = SagittalAnkleParams<Scalar_>;
  SagittalAnkleStrategy() noexcept = default;
  explicit SagittalAnkleStrategy(const Params& p) noexcept : params_(p), config_(p.check()) {}

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    if (!config_.ok()) {
      status_ = StabilizerStatus::invalid_config;
      return;
    }
    if (!stabilising_state(in.state)) {
      pd_.restart();
      status_ = StabilizerStatus::inactive;
      return;
    }
    const SupportLoad<Scalar> load = support_foot_load(in, params_.load);
    if (!load.ok() || !std::isfinite(in.dt_s)) {
      pd_.restart();
      status_ = load.ok() ? StabilizerStatus::nonfinite_input : load.status;
      return;
    }
    const Scalar u = pd_.update(params_.pd, load.side, load.dx_norm, in.step_progress, in.dt_s);
    out.leg[side_index(load.side)].ankle_pitch_rad -= std::clamp(u, -params_.threshold_rad, params_.threshold_rad);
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

static_assert(gait::Stabilizer<SagittalAnkleStrategy<double>>);
static_assert(gait::Stabilizer<SagittalAnkleStrategy<float>>);

}  // namespace legkit::stabilize
