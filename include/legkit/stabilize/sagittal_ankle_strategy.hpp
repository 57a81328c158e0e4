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

  [[nodiscard]] ConfigCheck check() const noexcept { return detail::check_load_pd(load, pd, threshold_rad); }
};

/// Adds to the support leg's ankle_pitch_rad: −clamp(u, ±threshold), u the PD
/// of the deviation of dx / Σp (> 0: load on the toes, the robot tipping
/// forward over them). The sign follows the coronal strategy's, which MuJoCo
/// chose (ankle_strategy.hpp): the loaded edge turns up, the lifted one down —
/// here a negative pitch about the torso's +y, the lifted heel pressed down.
/// Neutral (nothing added) while not walking, without support load, on
/// non-finite cells (derivative restarted) and with invalid parameters; status() says why.
template <class Scalar_>
class SagittalAnkleStrategy : public detail::LoadStrategy<Scalar_, SagittalAnkleParams<Scalar_>> {
  using Base = detail::LoadStrategy<Scalar_, SagittalAnkleParams<Scalar_>>;
  using Base::params_;

 public:
  using typename Base::Scalar;
  using typename Base::Params;
  using Base::Base;

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    Side side = Side::left;
    Scalar u = Scalar(0);
    if (!this->frame(in, true, side, u)) return;
    out.leg[side_index(side)].ankle_pitch_rad -= std::clamp(u, -params_.threshold_rad, params_.threshold_rad);
  }
};

static_assert(gait::Stabilizer<SagittalAnkleStrategy<double>>);
static_assert(gait::Stabilizer<SagittalAnkleStrategy<float>>);

}  // namespace legkit::stabilize
