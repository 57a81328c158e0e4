// The Controller concept: a discrete-time feedback controller (P, I, D, PD,
// PID of thesis §2.1) as a small value
// type that a walker or stabiliser is templated over.
#pragma once

#include <concepts>

#include "legkit/core/policy_status.hpp"

namespace legkit {

/// A type C models Controller if one sample of it is
///   `u = c.update(setpoint, measurement)`   (noexcept, one sample of dt seconds)
/// and it can be `reset()` to its initial state. `output()` is the last output
/// (0 after reset), `status()` the outcome of the last update. Contract: the
/// output is always finite; a non-finite setpoint or measurement leaves the state
/// unchanged and holds the last output (PolicyStatus::nonfinite_input).
template <class C>
concept Controller = requires(C c, const C cc, typename C::Scalar s) {
  typename C::Scalar;
  { c.update(s, s) } noexcept -> std::same_as<typename C::Scalar>;
  { c.reset() } noexcept;
  { cc.output() } noexcept -> std::same_as<typename C::Scalar>;
  { cc.status() } noexcept -> std::same_as<PolicyStatus>;
};

}  // namespace legkit
