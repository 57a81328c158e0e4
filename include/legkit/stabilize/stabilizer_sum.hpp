// A stabiliser made of several (legkit/stabilize/): each adds its
// corrections into the same output in turn, hold_step if any asks for it —
// so a configuration of the thesis' strategies is one type for the walker.
#pragma once

#include "legkit/gait/stabilizer.hpp"

#include <cstddef>
#include <tuple>
#include <type_traits>

namespace legkit::stabilize {

/// Sum of the stabilisers S...: update() calls each in order with the same
/// input and output (they add, the walker zeroes the output before), reset()
/// resets each. All S must share one Scalar. Cost: the sum of the members'.
template <gait::Stabilizer S0, gait::Stabilizer... S> class StabilizerSum {
 public:
  using Scalar = typename S0::Scalar;
  static_assert((std::is_same_v<Scalar, typename S::Scalar> && ...), "one Scalar for every member");

  StabilizerSum() noexcept = default;
  explicit StabilizerSum(const S0& s0, const S&... s) noexcept : members_(s0, s...) {}

  void update(const gait::StabilizerInput<Scalar>& in, gait::StabilizerOutput<Scalar>& out) noexcept {
    std::apply([&](auto&... m) { (m.update(in, out), ...); }, members_);
  }
  void reset() noexcept {
    std::apply([](auto&... m) { (m.reset(), ...); }, members_);
  }
  template <std::size_t I> [[nodiscard]] auto& get() noexcept { return std::get<I>(members_); }
  template <std::size_t I> [[nodiscard]] const auto& get() const noexcept { return std::get<I>(members_); }

 private:
  std::tuple<S0, S...> members_{};
};

}  // namespace legkit::stabilize
