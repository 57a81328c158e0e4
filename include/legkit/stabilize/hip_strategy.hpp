// Hip strategy (thesis §6.5.3): where the ankle strategy's PD output passes
// its threshold, the support leg's HIP_ROLL moves too, opposite to the ankle,
// hip : ankle = 4 : 1, lifting the swing leg outward; the walker is asked to
// hold the next step until the strategy has let go (step synchronisation).
#pragma once

#include "legkit/stabilize/ankle_strategy.hpp"

namespace legkit::stabilize {

template <class Scalar_> struct HipStrategyParams {
  SupportLoadParams<Scalar_> load{};
  LoadPdParams<Scalar_> pd{};  ///< the same PD as the ankle strategy's (use the same values)
  /// Where the ankle strategy stops, rad (its AnkleStrategyParams::threshold_rad).
  Scalar_ threshold_rad = Scalar_(0.1);
  /// Hip angle per ankle angle beyond the threshold (thesis §6.5.3: 4 : 1).
  Scalar_ ratio = Scalar_(4);
  /// Largest hip roll correction, rad. Assumed 0.15 rad: in the MuJoCo push
  /// test (3.5 J, 20 pushes per gait, seeds 9000 + k) 0.4 rad survived 15 %
  /// in place and forward, 0.15 rad 25 % and 35 %; tune on the robot.
  Scalar_ max_hip_rad = Scalar_(0.15);
  /// Hold the next step while the hip is deflected (thesis §6.5.3: with step
  /// synchronisation the next step waits until the lifted foot is down again).
  bool hold_step = true;

  [[nodiscard]] ConfigCheck check() const noexcept {
    const ConfigCheck r = detail::check_load_pd(load, pd, threshold_rad);
    if (!r.ok()) return r;
    legkit::detail::ConfigChecker c;
    c.bounded(ratio, 100.0, "ratio")
        .require(ratio >= Scalar_(0), ConfigError::negative, "ratio")
        .bounded(max_hip_rad, 1.5, "max_hip_rad")
        .require(max_hip_rad >= Scalar_(0), ConfigError::negative, "max_hip_rad");
    return c.result();
  }
};

/// Adds to the support leg's hip_roll_rad: −clamp(ratio·(u − clamp(u, ±threshold)), ±max_hip_rad),
/// the opposite sign of the ankle's +clamp(u, ±threshold) (u: the PD of d / Σp,
/// see AnkleStrategy); sets hold_step while that is not 0. Neutral in the same
/// cases as AnkleStrategy, with the same status values.
template <class Scalar_> class HipStrategy : public detail::LoadStrategy<Scalar_, HipStrategyParams<Scalar_>> {
  using Base = detail::LoadStrategy<Scalar_, HipStrategyParams<Scalar_>>;
  using Base::params_;

 public:
  using typename Base::Scalar;
  using typename Base::Params;
  using Base::Base;

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    Side side = Side::left;
    Scalar u = Scalar(0);
    if (!this->frame(in, false, side, u)) return;
    const Scalar excess = u - std::clamp(u, -params_.threshold_rad, params_.threshold_rad);
    const Scalar hip = -std::clamp(params_.ratio * excess, -params_.max_hip_rad, params_.max_hip_rad);
    out.leg[side_index(side)].hip_roll_rad += hip;
    if (hip != Scalar(0) && params_.hold_step) out.hold_step = true;
  }
};

static_assert(gait::Stabilizer<HipStrategy<double>>);

}  // namespace legkit::stabilize
