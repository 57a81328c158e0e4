// Moving average of the last n walk commands, x_t = (1/n)·Σ_{i=1..n} d_{t−i+1},
// thesis §6.4.1. Fixed capacity, no allocation.
#pragma once

#include <array>

#include "legkit/core/policy_status.hpp"
#include "legkit/core/scalar.hpp"
#include "legkit/filter/command_filter.hpp"
#include "legkit/filter/walk_command.hpp"

namespace legkit {

/// Moving average over a window of n ≤ Capacity_ samples (n = 1: no filtering;
/// larger n smooths more). Until n samples have arrived, the output is the mean
/// of those received so far. The mean is recomputed over the window on every
/// update (n is small) as Σ d_i/n, so it has no drift and cannot overflow for
/// any finite samples; subnormal components are flushed to 0.
/// No parameters to refuse (the window is clamped). Cost: O(window) per update,
/// 6·window flops.
/// Invariant: 1 ≤ window() ≤ Capacity_, count() ≤ window().
template <class Scalar_, int Capacity_>
class MovingAverage {
  static_assert(Capacity_ >= 1, "MovingAverage needs a capacity of at least one sample");

 public:
  using Scalar = Scalar_;
  using Command = WalkCommand<Scalar_>;
  static constexpr int capacity = Capacity_;

  /// window: number of samples averaged, clamped to [1, Capacity_].
  /// Default: the full capacity.
  explicit MovingAverage(int window = Capacity_) noexcept
      : window_(window < 1 ? 1 : (window > Capacity_ ? Capacity_ : window)) {
    samples_.fill(Command::Zero());  // Eigen leaves storage uninitialised; keep copies defined
  }

  Command update(const Command& d) noexcept {
    if (!d.allFinite()) {
      status_ = PolicyStatus::nonfinite_input;
      return value_;
    }
    samples_[static_cast<std::size_t>(next_)] = d;
    next_ = (next_ + 1) % window_;
    if (count_ < window_) ++count_;
    const Scalar n = static_cast<Scalar>(count_);
    Command mean = Command::Zero();
    for (int i = 0; i < count_; ++i) {
      const Command& s = samples_[static_cast<std::size_t>(i)];
      mean += detail::quotient(s, n);  // scalar divisions (core/scalar.hpp: NEON)
    }
    if (!mean.allFinite()) {  // rounding of means at the largest finite values only
      status_ = PolicyStatus::nonfinite_input;
      return value_;
    }
    detail::flush_subnormals(mean);
    status_ = PolicyStatus::ok;
    return value_ = mean;
  }

  void reset() noexcept {
    next_ = count_ = 0;
    value_.setZero();
    status_ = PolicyStatus::ok;
  }
  [[nodiscard]] const Command& value() const noexcept { return value_; }
  [[nodiscard]] PolicyStatus status() const noexcept { return status_; }
  /// Always ok: a MovingAverage has no parameters to refuse.
  [[nodiscard]] ConfigCheck config() const noexcept { return {}; }
  [[nodiscard]] int window() const noexcept { return window_; }
  [[nodiscard]] int count() const noexcept { return count_; }

 private:
  std::array<Command, static_cast<std::size_t>(Capacity_)> samples_{};
  int window_ = Capacity_;
  int next_ = 0;
  int count_ = 0;
  Command value_ = Command::Zero();
  PolicyStatus status_ = PolicyStatus::ok;
};

static_assert(CommandFilter<MovingAverage<double, 4>>);

}  // namespace legkit
