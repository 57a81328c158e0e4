// Why a stabiliser of legkit/stabilize/ gave the output it gave this frame
// (failure as a value): the reason values the stabilisers report next to
// their corrections (thesis §6.5 strategies and the CoP/capture extension).
#pragma once

#include <cstdint>

namespace legkit::stabilize {

enum class StabilizerStatus : std::uint8_t {
  ok = 0,           ///< corrections computed from this frame's sensors
  inactive,         ///< nothing to do in this walker state (standing, fallen): neutral output
  no_support_load,  ///< no foot carries enough load (or every cell of it is dead): neutral output
  nonfinite_input,  ///< a sensor value or the timing was NaN/inf: neutral output, state reset
  invalid_config,   ///< the parameters failed their check(): neutral output only
};

[[nodiscard]] constexpr const char* to_string(StabilizerStatus s) noexcept {
  switch (s) {
    case StabilizerStatus::ok: return "ok";
    case StabilizerStatus::inactive: return "inactive";
    case StabilizerStatus::no_support_load: return "no support load";
    case StabilizerStatus::nonfinite_input: return "non-finite input";
    case StabilizerStatus::invalid_config: return "invalid configuration";
  }
  return "unknown";
}

}  // namespace legkit::stabilize
