// The CommandFilter concept: a stateful filter on the 3-D walk command, the
// input stage of thesis §6.4.1 (/work/shared/docs/thesis-digest.md §5.4).
// Modelled by UnitMap, MovingAverage, ExponentialSmoothing, KalmanCommandFilter.
#pragma once

#include <concepts>

#include "legkit/control/policy_status.hpp"
#include "legkit/filter/walk_command.hpp"

namespace legkit {

/// A type F models CommandFilter if
///   `F::Scalar`                       names its scalar,
///   `WalkCommand y = f.update(d)`     takes one behaviour sample d (noexcept)
///                                     and returns the filtered command,
///   `f.value()`                       is the last output (zero after reset),
///   `f.status()`                      is the outcome of the last update,
///   `f.reset()`                       restores the state after construction.
/// Contract: the output is always finite. A sample with a NaN/inf component is
/// not taken into the state; the last output is held and status() reports
/// PolicyStatus::nonfinite_input. No allocation, no exceptions.
template <class F>
concept CommandFilter = requires(F f, const F cf, const WalkCommand<typename F::Scalar>& d) {
  typename F::Scalar;
  { f.update(d) } noexcept -> std::same_as<WalkCommand<typename F::Scalar>>;
  { cf.value() } noexcept -> std::convertible_to<WalkCommand<typename F::Scalar>>;
  { cf.status() } noexcept -> std::same_as<PolicyStatus>;
  { f.reset() } noexcept;
};

}  // namespace legkit
