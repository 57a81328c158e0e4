// Proves that the per-frame calls of every policy (controllers, command
// filters, speed limiters, contact, CoP, fall detection) never allocate:
// both witnesses of support/alloc_counter.hpp (operator new and Eigen's heap).
#include "support/alloc_counter.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>

#include "legkit/control/pid.hpp"
#include "legkit/filter/exponential_smoothing.hpp"
#include "legkit/filter/kalman_command_filter.hpp"
#include "legkit/filter/moving_average.hpp"
#include "legkit/filter/unit_map.hpp"
#include "legkit/limit/box_limiter.hpp"
#include "legkit/limit/half_ellipsoids_limiter.hpp"
#include "legkit/limit/octahedron_limiter.hpp"
#include "legkit/sensors/center_of_pressure.hpp"
#include "legkit/sensors/fall_detector.hpp"
#include "legkit/sensors/foot_contact.hpp"


TEST_CASE_TEMPLATE("no heap allocation in any policy's per-frame call", S, float, double) {
  using C = legkit::WalkCommand<S>;
  legkit::PidParams<S> pid_params;
  pid_params.kp = S(1);
  pid_params.ki = S(0.5);
  pid_params.kd = S(0.01);
  pid_params.output_max = S(2);
  pid_params.output_min = S(-2);
  legkit::PidController<S> pid(pid_params);
  legkit::PdController<S> pd(pid_params);
  legkit::UnitMap<S> unit_map;
  legkit::MovingAverage<S, 8> moving_average;
  legkit::ExponentialSmoothing<S> exponential;
  legkit::KalmanCommandFilter<S> kalman;
  const legkit::BoxLimiter<S> box{legkit::SpeedLimits<S>{}};
  const legkit::OctahedronLimiter<S> octahedron{legkit::SpeedLimits<S>{}};
  const legkit::HalfEllipsoidsLimiter<S> ellipsoids{legkit::SpeedLimits<S>{}};
  legkit::FootContactDetector<S> contact;
  legkit::FallDetector<S> fall;
  S sink = S(0);

  const auto seen = legkit::testing::count_allocations([&] {
    for (int k = 0; k < 1000; ++k) {
      const S x = S(k % 17) * S(0.1) - S(0.8);
      const S bad = (k % 50 == 0) ? std::numeric_limits<S>::quiet_NaN() : x;
      sink += pid.update(bad, S(0.1) * x) + pd.update(x, S(0));
      const C d(x, S(0.5) * x, bad);
      sink += unit_map.update(d)(0) + moving_average.update(d)(1) + exponential.update(d)(2) + kalman.update(d)(0);
      const C big = S(3) * d;
      sink += box.limit(big).command(0) + octahedron.limit(big).command(1) + ellipsoids.limit(big).command(2);
      sink += std::min(box.shape(big) + octahedron.shape(big), S(10)) + std::min(ellipsoids.shape(big), S(10));
      const legkit::FootLoadCells<S> left{{S(10) + x, S(12), bad, S(9)}}, right{{S(1), S(0), S(2), S(1) - x}};
      const auto u = contact.update(0.01 * k, left, right);
      sink += u.loaded[0] ? S(1) : S(0);
      sink += legkit::center_of_pressure(left).p_Foot_cop_m.x() + legkit::lateral_load_difference(right).d_N;
      legkit::ImuReading<S> imu;
      imu.roll_rad = S(0.01) * x;
      imu.pitch_rad = bad;
      sink += fall.update(0.01 * k, imu).falling ? S(1) : S(0);
      sink += legkit::tilt_from_accelerometer(imu.accel_m_s2)(0);
      if (k % 300 == 0) {
        pid.reset();
        moving_average.reset();
        exponential.reset();
        kalman.reset();
        contact.reset();
        fall.reset();
      }
    }
  });
  INFO("operator new calls " << seen.new_calls << ", Eigen heap allocations " << seen.eigen_mallocs);
  CHECK(seen.none());
  CHECK(std::isfinite(sink));
}
