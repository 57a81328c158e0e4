// Status value shared by legkit's per-frame policies (controllers, command
// filters, speed limiters, sensor interpreters): failure as a value, never NaN
// out (house style: "Failure is a value").
#pragma once

#include <cstdint>

namespace legkit {

/// What happened in the last per-frame call of a policy.
///
/// The rule for every policy: a non-finite input (NaN or +-inf) is never
/// propagated. A stateful policy (controller, filter, detector) leaves its state
/// untouched and holds its last valid output (the neutral value after reset());
/// a stateless one (speed limiter) returns its neutral output (the zero
/// command). Both report `nonfinite_input`. Outputs are always finite.
enum class PolicyStatus : std::uint8_t {
  ok = 0,          ///< input accepted, output computed from it
  nonfinite_input, ///< input (or an intermediate) had NaN/inf: held / neutral output
  invalid_config,  ///< parameters failed their valid() check: neutral output only
};

}  // namespace legkit
