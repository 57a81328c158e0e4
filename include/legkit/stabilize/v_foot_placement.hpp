// Foot placement in a slight V (thesis §6.5.1): the legs spread by an angle α
// in the coronal plane, leg/ground angle β = (π − α)/2, so that the robot
// rocks sideways over its feet by itself; wider is steadier but costs energy.
#pragma once

#include "legkit/stabilize/support_foot_load.hpp"

#include <cmath>

namespace legkit::stabilize {

template <class Scalar_> struct VFootPlacementParams {
  /// Spread angle α between the legs, rad (assumed: 0.06 rad, about 3.4°; the
  /// thesis gives no value and warns that the ball must not roll through).
  Scalar_ spread_rad = Scalar_(0.06);
  /// Hip-to-sole length of the robot's stance leg, m (set from the walker
  /// robot's leg_length(); default assumed, about the FUmanoid's).
  Scalar_ leg_length_m = Scalar_(0.25);

  [[nodiscard]] ConfigCheck check() const noexcept {
    legkit::detail::ConfigChecker c;
    c.bounded(spread_rad, 1.0, "spread_rad")
        .require(spread_rad >= Scalar_(0), ConfigError::negative, "spread_rad")
        .magnitude(leg_length_m, 1e-3, 10.0, "leg_length_m");
    return c.result();
  }
  /// β = (π − α)/2, the leg/ground angle.
  [[nodiscard]] Scalar_ leg_ground_angle_rad() const noexcept { return (pi_v<Scalar_> - spread_rad) / Scalar_(2); }
};

/// Adds ±l·tan(α/2) to each sole's y (outward: + left, − right) in every state
/// but fallen (so standing and walking share the stance). Constant output.
template <class Scalar_> class VFootPlacement {
 public:
  using Scalar = Scalar_;
  using Params = VFootPlacementParams<Scalar_>;
  VFootPlacement() noexcept = default;
  explicit VFootPlacement(const Params& p) noexcept : params_(p), config_(p.check()) {
    if (config_.ok()) spread_m_ = params_.leg_length_m * std::tan(params_.spread_rad / Scalar(2));
  }

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    if (!config_.ok()) {
      status_ = StabilizerStatus::invalid_config;
      return;
    }
    if (in.state == gait::WalkerState::fallen) {
      status_ = StabilizerStatus::inactive;
      return;
    }
    out.leg[0].p_sole_m.y() += spread_m_;
    out.leg[1].p_sole_m.y() -= spread_m_;
    status_ = StabilizerStatus::ok;
  }
  void reset() noexcept { status_ = StabilizerStatus::inactive; }
  [[nodiscard]] Scalar outward_m() const noexcept { return spread_m_; }
  [[nodiscard]] StabilizerStatus status() const noexcept { return status_; }
  [[nodiscard]] ConfigCheck config() const noexcept { return config_; }

 private:
  Params params_{};
  ConfigCheck config_ = Params{}.check();
  Scalar spread_m_ = Params{}.leg_length_m * std::tan(Params{}.spread_rad / Scalar(2));
  StabilizerStatus status_ = StabilizerStatus::inactive;
};

static_assert(gait::Stabilizer<VFootPlacement<double>>);

}  // namespace legkit::stabilize
