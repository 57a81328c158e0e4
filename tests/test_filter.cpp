// Properties of the walk-command filters (filter/*.hpp): convergence to a
// constant, exact exponential step response, window mean, Kalman noise
// reduction (measured), NaN/inf rule, reset; and the README's custom filter.
#include <doctest/doctest.h>

#include <cmath>
#include <deque>
#include <limits>
#include <random>
#include <vector>

#include "legkit/filter/command_filter.hpp"
#include "legkit/filter/exponential_smoothing.hpp"
#include "legkit/filter/kalman_command_filter.hpp"
#include "legkit/filter/moving_average.hpp"
#include "legkit/filter/unit_map.hpp"
#include "legkit/filter/walk_command.hpp"

template struct legkit::UnitMapParams<float>;
template struct legkit::UnitMapParams<double>;
template struct legkit::ExponentialSmoothingParams<float>;
template struct legkit::ExponentialSmoothingParams<double>;
template struct legkit::KalmanCommandFilterParams<float>;
template struct legkit::KalmanCommandFilterParams<double>;
template class legkit::detail::CommandFilterState<float, legkit::UnitMapParams<float>>;
template class legkit::detail::CommandFilterState<double, legkit::ExponentialSmoothingParams<double>>;
template class legkit::UnitMap<float>;
template class legkit::UnitMap<double>;
template class legkit::MovingAverage<float, 8>;
template class legkit::MovingAverage<double, 8>;
template class legkit::ExponentialSmoothing<float>;
template class legkit::ExponentialSmoothing<double>;
template class legkit::KalmanCommandFilter<float>;
template class legkit::KalmanCommandFilter<double>;

// ---- README example: writing your own filter (docs/readme-policies.md) -----
// BEGIN README EXAMPLE
struct SlewLimit {  // a CommandFilter: at most 0.02 change per sample; NaN/inf samples are ignored
  using Scalar = double; using Cmd = legkit::WalkCommand<double>; Cmd x = Cmd::Zero();
  Cmd update(const Cmd& d) noexcept { if (d.allFinite()) x += (d - x).cwiseMax(-0.02).cwiseMin(0.02); return x; }
  const Cmd& value() const noexcept { return x; }
  legkit::PolicyStatus status() const noexcept { return legkit::PolicyStatus::ok; }
  void reset() noexcept { x.setZero(); }
};
static_assert(legkit::CommandFilter<SlewLimit>);
// END README EXAMPLE

static_assert(legkit::CommandFilter<legkit::UnitMap<float>>);
static_assert(legkit::CommandFilter<legkit::MovingAverage<float, 3>>);
static_assert(legkit::CommandFilter<legkit::ExponentialSmoothing<float>>);
static_assert(legkit::CommandFilter<legkit::KalmanCommandFilter<float>>);

namespace {
using legkit::PolicyStatus;
template <class S> using Cmd = legkit::WalkCommand<S>;

template <class S> S tol();
template <> float tol<float>() { return 1e-5F; }
template <> double tol<double>() { return 1e-12; }

template <class S> Cmd<S> random_cmd(std::mt19937& rng, double sd = 0.2) {
  std::normal_distribution<double> n(0.0, sd);
  return Cmd<S>(S(n(rng)), S(n(rng)), S(n(rng)));
}
}  // namespace

TEST_CASE_TEMPLATE("the README's custom filter runs", S, float, double) {
  SlewLimit f;
  for (int k = 0; k < 100; ++k) f.update(legkit::WalkCommand<double>(1.0, -1.0, 0.01));
  CHECK(f.value()(0) == doctest::Approx(1.0));
  CHECK(f.value()(2) == doctest::Approx(0.01));
  f.update(legkit::WalkCommand<double>::Constant(std::numeric_limits<double>::quiet_NaN()));
  CHECK(f.value().allFinite());
}

TEST_CASE_TEMPLATE("unit map: per-axis affine map, e.g. percent to SI", S, float, double) {
  legkit::UnitMapParams<S> params;
  params.scale = Cmd<S>(S(0.004), S(0.0015), S(0.01));  // percent of (0.4 m/s, 0.15 m/s, 1 rad/s)
  params.offset = Cmd<S>(S(0), S(0), S(0.001));
  legkit::UnitMap<S> map(params);
  const Cmd<S> y = map.update(Cmd<S>(S(50), S(-100), S(10)));
  CHECK(std::abs(y(0) - S(0.2)) <= tol<S>());
  CHECK(std::abs(y(1) + S(0.15)) <= tol<S>());
  CHECK(std::abs(y(2) - S(0.101)) <= tol<S>());
  params.scale(1) = std::numeric_limits<S>::infinity();
  CHECK_FALSE(params.valid());
}

TEST_CASE_TEMPLATE("a constant input converges to itself", S, float, double) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 20; ++trial) {
    const Cmd<S> c = random_cmd<S>(rng);
    legkit::UnitMap<S> map;
    legkit::MovingAverage<S, 8> ma(5);
    legkit::ExponentialSmoothing<S> ex;
    legkit::KalmanCommandFilter<S> kf;
    for (int k = 0; k < 600; ++k) {
      map.update(c);
      ma.update(c);
      ex.update(c);
      kf.update(c);
    }
    const S t = std::is_same_v<S, float> ? S(1e-5) : S(1e-10);
    CHECK((map.value() - c).cwiseAbs().maxCoeff() <= t);
    CHECK((ma.value() - c).cwiseAbs().maxCoeff() <= t);
    CHECK((ex.value() - c).cwiseAbs().maxCoeff() <= t);
    CHECK((kf.value() - c).cwiseAbs().maxCoeff() <= t);
  }
}

TEST_CASE_TEMPLATE("exponential smoothing: step response 1 − x_k = α^k exactly; larger α smooths more", S, float, double) {
  SUBCASE("dyadic α: bit-exact") {
    for (const double a : {0.5, 0.75}) {
      legkit::ExponentialSmoothingParams<S> params;
      params.alpha.setConstant(S(a));
      legkit::ExponentialSmoothing<S> ex(params);
      const int k_max = a == 0.5 ? 20 : 10;  // where 1 − α^k is representable in float
      for (int k = 1; k <= k_max; ++k) {
        const Cmd<S> x = ex.update(Cmd<S>::Ones());
        CHECK(S(1) - x(0) == S(std::pow(a, k)));
        CHECK(x(1) == x(0));
      }
    }
  }
  SUBCASE("random α per axis: within rounding") {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> alpha(0.0, 0.99);
    for (int trial = 0; trial < 50; ++trial) {
      legkit::ExponentialSmoothingParams<S> params;
      params.alpha = Cmd<S>(S(alpha(rng)), S(alpha(rng)), S(alpha(rng)));
      legkit::ExponentialSmoothing<S> ex(params);
      Cmd<S> power = Cmd<S>::Ones();
      for (int k = 1; k <= 100; ++k) {
        const Cmd<S> x = ex.update(Cmd<S>::Ones());
        power = power.cwiseProduct(params.alpha);
        const S bound = S(4 * k) * std::numeric_limits<S>::epsilon();
        CHECK(((Cmd<S>::Ones() - x) - power).cwiseAbs().maxCoeff() <= bound);
      }
    }
  }
  SUBCASE("erratum: a larger α leaves more of the step still to come") {
    legkit::ExponentialSmoothingParams<S> lo, hi;
    lo.alpha.setConstant(S(0.3));
    hi.alpha.setConstant(S(0.9));
    legkit::ExponentialSmoothing<S> a(lo), b(hi);
    for (int k = 0; k < 5; ++k) CHECK(a.update(Cmd<S>::Ones())(0) > b.update(Cmd<S>::Ones())(0));
  }
}

TEST_CASE_TEMPLATE("moving average equals the mean of the window", S, float, double) {
  std::mt19937 rng(43);
  for (const int n : {1, 2, 5, 8}) {
    legkit::MovingAverage<S, 8> ma(n);
    CHECK(ma.window() == n);
    std::deque<Cmd<double>> window;
    for (int k = 0; k < 500; ++k) {
      const Cmd<S> d = random_cmd<S>(rng, 1.0);
      window.push_back(d.template cast<double>());
      if (static_cast<int>(window.size()) > n) window.pop_front();
      Cmd<double> mean = Cmd<double>::Zero();
      for (const auto& w : window) mean += w;
      mean /= static_cast<double>(window.size());
      const Cmd<S> y = ma.update(d);
      CHECK((y.template cast<double>() - mean).cwiseAbs().maxCoeff() <= double(tol<S>()) * 4.0);
    }
  }
  CHECK(legkit::MovingAverage<S, 4>(0).window() == 1);
  CHECK(legkit::MovingAverage<S, 4>(9).window() == 4);
}

TEST_CASE_TEMPLATE("Kalman filter: lower output variance than the raw noisy constant command", S, float, double) {
  std::mt19937 rng(44);
  std::normal_distribution<double> noise(0.0, 0.05);  // the default measurement noise
  const Cmd<double> c(0.2, -0.05, 0.3);
  legkit::KalmanCommandFilter<S> kf;
  legkit::ExponentialSmoothing<S> ex;
  const int n = 4000, skip = 200;
  Cmd<double> sum_in = Cmd<double>::Zero(), sq_in = sum_in, sum_kf = sum_in, sq_kf = sum_in, sum_ex = sum_in,
              sq_ex = sum_in;
  for (int k = 0; k < n; ++k) {
    const Cmd<double> z = c + Cmd<double>(noise(rng), noise(rng), noise(rng));
    const Cmd<double> y = kf.update(z.cast<S>()).template cast<double>();
    const Cmd<double> e = ex.update(z.cast<S>()).template cast<double>();
    if (k < skip) continue;
    sum_in += z;
    sq_in += z.cwiseAbs2();
    sum_kf += y;
    sq_kf += y.cwiseAbs2();
    sum_ex += e;
    sq_ex += e.cwiseAbs2();
  }
  const double m = n - skip;
  const Cmd<double> var_in = sq_in / m - (sum_in / m).cwiseAbs2();
  const Cmd<double> var_kf = sq_kf / m - (sum_kf / m).cwiseAbs2();
  const Cmd<double> var_ex = sq_ex / m - (sum_ex / m).cwiseAbs2();
  MESSAGE("raw input variance " << var_in.transpose() << ", Kalman " << var_kf.transpose()
                                << ", exponential (alpha 0.8) " << var_ex.transpose()
                                << "; Kalman/raw = " << (var_kf.cwiseQuotient(var_in)).transpose());
  CHECK((var_kf.array() < var_in.array()).all());
  CHECK(((sum_kf / m) - c).cwiseAbs().maxCoeff() < 0.01);  // unbiased
}

TEST_CASE_TEMPLATE("NaN/inf input does not poison the state", S, float, double) {
  std::mt19937 rng(45);
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  std::vector<Cmd<S>> clean_seq;
  for (int k = 0; k < 300; ++k) clean_seq.push_back(random_cmd<S>(rng));
  auto run = [&](auto clean, auto dirty) {
    for (std::size_t k = 0; k < clean_seq.size(); ++k) {
      if (k % 5 == 2) {
        const auto held = dirty.value();
        Cmd<S> bad = clean_seq[k];
        bad(static_cast<Eigen::Index>(k % 3)) = (k % 2 == 0) ? nan : ((k % 3 == 0) ? -inf : inf);
        const Cmd<S> y = dirty.update(bad);
        CHECK(y == held);
        CHECK(y.allFinite());
        CHECK(dirty.status() == PolicyStatus::nonfinite_input);
      }
      CHECK(dirty.update(clean_seq[k]) == clean.update(clean_seq[k]));
      CHECK(dirty.status() == PolicyStatus::ok);
    }
  };
  run(legkit::UnitMap<S>{}, legkit::UnitMap<S>{});
  run(legkit::MovingAverage<S, 6>{}, legkit::MovingAverage<S, 6>{});
  run(legkit::ExponentialSmoothing<S>{}, legkit::ExponentialSmoothing<S>{});
  run(legkit::KalmanCommandFilter<S>{}, legkit::KalmanCommandFilter<S>{});
  SUBCASE("huge finite samples overflow: held, never inf out") {
    const Cmd<S> huge = Cmd<S>::Constant(std::numeric_limits<S>::max());
    legkit::MovingAverage<S, 4> ma;
    ma.update(huge);
    ma.update(huge);
    CHECK(ma.value().allFinite());
    legkit::KalmanCommandFilter<S> kf;
    for (int k = 0; k < 3; ++k) CHECK(kf.update(k % 2 == 0 ? huge : Cmd<S>(-huge)).allFinite());
  }
}

TEST_CASE_TEMPLATE("reset() restores the freshly constructed filters", S, float, double) {
  std::mt19937 rng(46);
  auto check_reset = [&](auto filter) {
    auto fresh = filter;
    for (int k = 0; k < 50; ++k) filter.update(random_cmd<S>(rng));
    filter.reset();
    CHECK(filter.value() == Cmd<S>::Zero());
    for (int k = 0; k < 50; ++k) {
      const Cmd<S> d = random_cmd<S>(rng);
      CHECK(filter.update(d) == fresh.update(d));
    }
  };
  check_reset(legkit::UnitMap<S>{});
  check_reset(legkit::MovingAverage<S, 5>(3));
  check_reset(legkit::ExponentialSmoothing<S>{});
  check_reset(legkit::KalmanCommandFilter<S>{});
  legkit::ExponentialSmoothing<S> ex;
  ex.reset(Cmd<S>(S(0.1), S(0.2), S(0.3)));
  CHECK(ex.value() == Cmd<S>(S(0.1), S(0.2), S(0.3)));
}

TEST_CASE_TEMPLATE("invalid filter parameters: zero output, invalid_config", S, float, double) {
  legkit::ExponentialSmoothingParams<S> ep;
  ep.alpha(1) = S(1.5);
  legkit::ExponentialSmoothing<S> ex(ep);
  CHECK(ex.update(Cmd<S>::Ones()) == Cmd<S>::Zero());
  CHECK(ex.status() == PolicyStatus::invalid_config);
  legkit::KalmanCommandFilterParams<S> kp;
  kp.measurement_variance(0) = S(0);
  legkit::KalmanCommandFilter<S> kf(kp);
  CHECK(kf.update(Cmd<S>::Ones()) == Cmd<S>::Zero());
  CHECK(kf.status() == PolicyStatus::invalid_config);
}
