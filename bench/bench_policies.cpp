// ns per call of every walker policy of issue 3 (controllers, command
// filters, speed limiters, contact, CoP, fall detection), float and double.
// Inputs cycle through a precomputed seeded set; results go to DoNotOptimize.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <random>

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

namespace {
constexpr std::size_t kInputs = 1024;  // power of two: cheap cycling

template <class S> const std::array<legkit::WalkCommand<S>, kInputs>& commands() {
  static const auto set = [] {
    std::array<legkit::WalkCommand<S>, kInputs> a;
    std::mt19937 rng(71);
    std::normal_distribution<double> n(0.0, 0.4);
    for (auto& c : a) c = legkit::WalkCommand<S>(S(n(rng)), S(n(rng) * 0.4), S(n(rng) * 2.0));
    return a;
  }();
  return set;
}

template <class S> const std::array<legkit::FootLoadCells<S>, kInputs>& loads() {
  static const auto set = [] {
    std::array<legkit::FootLoadCells<S>, kInputs> a;
    std::mt19937 rng(72);
    std::uniform_real_distribution<double> u(0.0, 1.0), l(0.0, 15.0);
    for (std::size_t i = 0; i < kInputs; ++i) {
      const bool loaded = (i / 25) % 2 == 0;  // 25 frames per step at 100 frames/s
      for (auto& c : a[i].load_N) c = S(loaded ? l(rng) : u(rng));
    }
    return a;
  }();
  return set;
}

template <class S> const std::array<legkit::ImuReading<S>, kInputs>& imus() {
  static const auto set = [] {
    std::array<legkit::ImuReading<S>, kInputs> a;
    std::mt19937 rng(73);
    std::normal_distribution<double> tilt(0.0, 0.08), rate(0.0, 0.8);
    for (auto& m : a) {
      m.roll_rad = S(tilt(rng));
      m.pitch_rad = S(tilt(rng));
      m.gyro_rad_s = Eigen::Matrix<S, 3, 1>(S(rate(rng)), S(rate(rng)), S(0));
    }
    return a;
  }();
  return set;
}

template <class S> void BM_Policy_Pid(benchmark::State& state) {
  legkit::PidParams<S> p;
  p.kp = S(1.2);
  p.ki = S(0.4);
  p.kd = S(0.02);
  p.output_min = S(-1);
  p.output_max = S(1);
  legkit::PidController<S> pid(p);
  const auto& in = commands<S>();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& c = in[i++ & (kInputs - 1)];
    benchmark::DoNotOptimize(pid.update(c(0), c(1)));
  }
}

template <class Filter> void run_filter(benchmark::State& state, Filter filter) {
  const auto& in = commands<typename Filter::Scalar>();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(filter.update(in[i++ & (kInputs - 1)]));
}
template <class S> void BM_Policy_UnitMap(benchmark::State& s) { run_filter(s, legkit::UnitMap<S>{}); }
template <class S> void BM_Policy_MovingAverage8(benchmark::State& s) { run_filter(s, legkit::MovingAverage<S, 8>{}); }
template <class S> void BM_Policy_ExponentialSmoothing(benchmark::State& s) {
  run_filter(s, legkit::ExponentialSmoothing<S>{});
}
template <class S> void BM_Policy_KalmanCommandFilter(benchmark::State& s) {
  run_filter(s, legkit::KalmanCommandFilter<S>{});
}

template <class Limiter> void run_limiter(benchmark::State& state) {
  using S = typename Limiter::Scalar;
  const Limiter limiter{legkit::SpeedLimits<S>{}};
  const auto& in = commands<S>();  // about 60% outside the default limits
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(limiter.limit(in[i++ & (kInputs - 1)]));
}
template <class S> void BM_Policy_BoxLimiter(benchmark::State& s) { run_limiter<legkit::BoxLimiter<S>>(s); }
template <class S> void BM_Policy_OctahedronLimiter(benchmark::State& s) { run_limiter<legkit::OctahedronLimiter<S>>(s); }
template <class S> void BM_Policy_HalfEllipsoidsLimiter(benchmark::State& s) {
  run_limiter<legkit::HalfEllipsoidsLimiter<S>>(s);
}

template <class S> void BM_Policy_FootContact(benchmark::State& state) {
  legkit::FootContactParams<S> p;
  p.lifted_start_N = {S(2), S(2)};    // the input set's mean sums: 4 cells of U(0, 1) N
  p.loaded_start_N = {S(30), S(30)};  // and of U(0, 15) N
  legkit::FootContactDetector<S> detector(p);
  const auto& in = loads<S>();
  std::size_t i = 0;
  double t = 0.0;
  for (auto _ : state) {
    const std::size_t k = i++;
    t += 0.01;
    benchmark::DoNotOptimize(detector.update(t, in[k & (kInputs - 1)], in[(k + 25) & (kInputs - 1)]));
  }
}

template <class S> void BM_Policy_CenterOfPressure(benchmark::State& state) {
  const legkit::CenterOfPressureParams<S> p{};
  const auto& in = loads<S>();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(legkit::center_of_pressure(in[i++ & (kInputs - 1)], p));
}

template <class S> void BM_Policy_LateralLoadDifference(benchmark::State& state) {
  const auto& in = loads<S>();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(legkit::lateral_load_difference(in[i++ & (kInputs - 1)]));
}

template <class S> void BM_Policy_FallDetector(benchmark::State& state) {
  legkit::FallDetector<S> detector;
  const auto& in = imus<S>();
  std::size_t i = 0;
  double t = 0.0;
  for (auto _ : state) {
    t += 0.01;
    benchmark::DoNotOptimize(detector.update(t, in[i++ & (kInputs - 1)]));
  }
}
}  // namespace

BENCHMARK_TEMPLATE(BM_Policy_Pid, float);
BENCHMARK_TEMPLATE(BM_Policy_Pid, double);
BENCHMARK_TEMPLATE(BM_Policy_UnitMap, float);
BENCHMARK_TEMPLATE(BM_Policy_UnitMap, double);
BENCHMARK_TEMPLATE(BM_Policy_MovingAverage8, float);
BENCHMARK_TEMPLATE(BM_Policy_MovingAverage8, double);
BENCHMARK_TEMPLATE(BM_Policy_ExponentialSmoothing, float);
BENCHMARK_TEMPLATE(BM_Policy_ExponentialSmoothing, double);
BENCHMARK_TEMPLATE(BM_Policy_KalmanCommandFilter, float);
BENCHMARK_TEMPLATE(BM_Policy_KalmanCommandFilter, double);
BENCHMARK_TEMPLATE(BM_Policy_BoxLimiter, float);
BENCHMARK_TEMPLATE(BM_Policy_BoxLimiter, double);
BENCHMARK_TEMPLATE(BM_Policy_OctahedronLimiter, float);
BENCHMARK_TEMPLATE(BM_Policy_OctahedronLimiter, double);
BENCHMARK_TEMPLATE(BM_Policy_HalfEllipsoidsLimiter, float);
BENCHMARK_TEMPLATE(BM_Policy_HalfEllipsoidsLimiter, double);
BENCHMARK_TEMPLATE(BM_Policy_FootContact, float);
BENCHMARK_TEMPLATE(BM_Policy_FootContact, double);
BENCHMARK_TEMPLATE(BM_Policy_CenterOfPressure, float);
BENCHMARK_TEMPLATE(BM_Policy_CenterOfPressure, double);
BENCHMARK_TEMPLATE(BM_Policy_LateralLoadDifference, float);
BENCHMARK_TEMPLATE(BM_Policy_LateralLoadDifference, double);
BENCHMARK_TEMPLATE(BM_Policy_FallDetector, float);
BENCHMARK_TEMPLATE(BM_Policy_FallDetector, double);
