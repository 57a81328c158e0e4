// Linear unit map from the behaviour's command units to walker units (SI), the
// first input stage of thesis §6.4.1 (/work/shared/docs/thesis-digest.md §5.4):
// y = scale ⊙ d + offset, per axis.
#pragma once

#include "legkit/control/policy_status.hpp"
#include "legkit/filter/command_filter.hpp"
#include "legkit/filter/walk_command.hpp"

namespace legkit {

/// Per-axis affine map. Defaults: identity (assumed: the behaviour already
/// sends m/s, m/s, rad/s). A behaviour sending percent of the maximum speed
/// uses scale = (vx_max, vy_max, wz_max) / 100.
template <class Scalar_>
struct UnitMapParams {
  WalkCommand<Scalar_> scale = WalkCommand<Scalar_>::Ones();
  WalkCommand<Scalar_> offset = WalkCommand<Scalar_>::Zero();
  [[nodiscard]] bool valid() const noexcept { return scale.allFinite() && offset.allFinite(); }
};

/// Stateless except for the held output (the NaN rule of CommandFilter).
/// Invalid parameters: output zero, status invalid_config.
template <class Scalar_>
class UnitMap {
 public:
  using Scalar = Scalar_;
  using Params = UnitMapParams<Scalar_>;
  using Command = WalkCommand<Scalar_>;

  UnitMap() noexcept = default;
  explicit UnitMap(const Params& params) noexcept : params_(params), valid_(params.valid()) {}

  Command update(const Command& d) noexcept {
    if (!valid_) {
      status_ = PolicyStatus::invalid_config;
      return value_ = Command::Zero();
    }
    const Command y = params_.scale.cwiseProduct(d) + params_.offset;
    if (!y.allFinite()) {
      status_ = PolicyStatus::nonfinite_input;
      return value_;
    }
    status_ = PolicyStatus::ok;
    return value_ = y;
  }

  void reset() noexcept {
    value_.setZero();
    status_ = PolicyStatus::ok;
  }
  [[nodiscard]] const Command& value() const noexcept { return value_; }
  [[nodiscard]] PolicyStatus status() const noexcept { return valid_ ? status_ : PolicyStatus::invalid_config; }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

 private:
  Params params_{};
  bool valid_ = true;
  Command value_ = Command::Zero();
  PolicyStatus status_ = PolicyStatus::ok;
};

static_assert(CommandFilter<UnitMap<double>>);

}  // namespace legkit
