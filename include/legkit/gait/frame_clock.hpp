// The walker's frame time (thesis §6.1.3: the time is sampled once a frame):
// dt since the last good frame time, at most the longest frame; a first,
// non-finite, repeated or backward time advances nothing and is reported.
#pragma once

#include "legkit/gait/walker_params.hpp"

#include <cmath>

namespace legkit::gait {

template <class Scalar_> class FrameClock {
 public:
  /// dt to frame time t (s), at most max_dt_s; why is in report.
  Scalar_ dt(double t, const Scalar_& max_dt_s, FrameTime& report) noexcept {
    if (!std::isfinite(t)) {
      report = FrameTime::nonfinite;
      return Scalar_(0);
    }
    if (!have_time_) {
      have_time_ = true;
      t_prev_ = t;
      report = FrameTime::first;
      return Scalar_(0);
    }
    const double dt = t - t_prev_;
    if (!(dt > 0.0)) {
      report = FrameTime::not_increasing;
      return Scalar_(0);
    }
    t_prev_ = t;
    const double max_dt = static_cast<double>(max_dt_s);
    report = dt > max_dt ? FrameTime::too_large : FrameTime::ok;
    return static_cast<Scalar_>(dt > max_dt ? max_dt : dt);
  }
  /// The last good frame time, s (0 before the first).
  [[nodiscard]] double time_s() const noexcept { return t_prev_; }
  /// No frame seen yet.
  void reset() noexcept {
    have_time_ = false;
    t_prev_ = 0.0;
  }

 private:
  bool have_time_ = false;
  double t_prev_ = 0.0;
};

}  // namespace legkit::gait
