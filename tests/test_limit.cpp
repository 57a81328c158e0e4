// Properties of the speed limiters (limit/*.hpp) on 10^5 random commands each:
// inside unchanged, outside on the boundary, direction preserved, idempotent,
// monotone along a ray, per-axis maxima reached exactly; NaN/inf rule.
#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>

#include "legkit/limit/box_limiter.hpp"
#include "legkit/limit/half_ellipsoids_limiter.hpp"
#include "legkit/limit/octahedron_limiter.hpp"
#include "legkit/limit/ray_limiter.hpp"
#include "legkit/limit/speed_limiter.hpp"

template class legkit::RayLimiter<float, legkit::detail::BoxGauge>;
template class legkit::RayLimiter<double, legkit::detail::BoxGauge>;
template class legkit::RayLimiter<float, legkit::detail::OctahedronGauge>;
template class legkit::RayLimiter<double, legkit::detail::OctahedronGauge>;
template class legkit::RayLimiter<float, legkit::detail::HalfEllipsoidsGauge>;
template class legkit::RayLimiter<double, legkit::detail::HalfEllipsoidsGauge>;
template struct legkit::SpeedLimits<float>;
template struct legkit::SpeedLimits<double>;
template struct legkit::LimitedCommand<float>;
template struct legkit::LimitedCommand<double>;

namespace {
using legkit::PolicyStatus;

template <class S> double shape_tol() { return std::is_same_v<S, float> ? 1e-5 : 1e-12; }
template <class S> double angle_tol() { return std::is_same_v<S, float> ? 1e-5 : 1e-12; }

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

template <class S> legkit::SpeedLimits<S> random_limits(std::mt19937& rng) {
  std::uniform_real_distribution<double> v(0.05, 0.6), w(0.3, 2.5);
  legkit::SpeedLimits<S> l;
  l.forward_max_m_s = S(v(rng));
  l.backward_max_m_s = S(v(rng));
  l.sideways_max_m_s = S(v(rng));
  l.turn_max_rad_s = S(w(rng));
  return l;
}

/// A random command: a random direction in normalised space, a radius in
/// [0, 3] (about a third inside); some components zeroed, some on an axis.
template <class S> legkit::WalkCommand<S> random_command(std::mt19937& rng, const legkit::SpeedLimits<S>& l) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> radius(0.0, 3.0);
  std::uniform_int_distribution<int> pattern(0, 9);
  Eigen::Vector3d u(n(rng), n(rng), n(rng));
  const int p = pattern(rng);
  if (p < 3) u(p) = 0.0;                        // one component zero
  if (p == 3) u = Eigen::Vector3d::Unit(n(rng) > 0 ? 0 : 2) * (n(rng) > 0 ? 1 : -1);  // on an axis
  u *= radius(rng) / u.lpNorm<Eigen::Infinity>();
  const double ax = u(0) >= 0 ? double(l.forward_max_m_s) : double(l.backward_max_m_s);
  return legkit::WalkCommand<S>(S(u(0) * ax), S(u(1) * double(l.sideways_max_m_s)), S(u(2) * double(l.turn_max_rad_s)));
}
}  // namespace

#define LEGKIT_LIMITERS                                                                        \
  legkit::BoxLimiter<float>, legkit::BoxLimiter<double>, legkit::OctahedronLimiter<float>,     \
      legkit::OctahedronLimiter<double>, legkit::HalfEllipsoidsLimiter<float>,                 \
      legkit::HalfEllipsoidsLimiter<double>

TEST_CASE_TEMPLATE("limiters on 1e5 random commands: inside unchanged, outside on the boundary, direction kept, idempotent",
                   L, LEGKIT_LIMITERS) {
  using S = typename L::Scalar;
  static_assert(legkit::SpeedLimiter<L>);
  std::mt19937 rng(51);
  int inside = 0, outside = 0;
  double worst_shape = 0.0, worst_angle = 0.0;
  for (int batch = 0; batch < 100; ++batch) {
    const auto limits = batch == 0 ? legkit::SpeedLimits<S>{} : random_limits<S>(rng);
    const L limiter(limits);
    for (int k = 0; k < 1000; ++k) {
      const legkit::WalkCommand<S> c = random_command<S>(rng, limits);
      const auto r = limiter.limit(c);
      REQUIRE(r.status == PolicyStatus::ok);
      REQUIRE(r.command.allFinite());
      const S g = limiter.shape(c);
      if (g <= S(1)) {
        ++inside;
        CHECK(r.command == c);
        CHECK(r.scale == S(1));
      } else {
        ++outside;
        const double shape_error = std::abs(double(limiter.shape(r.command)) - 1.0);
        const double angle = angle_between(c.template cast<double>(), r.command.template cast<double>());
        worst_shape = std::max(worst_shape, shape_error);
        worst_angle = std::max(worst_angle, angle);
        CHECK(shape_error < shape_tol<S>());
        CHECK(angle < angle_tol<S>());
        CHECK(r.scale < S(1));
        CHECK(r.scale > S(0));
        CHECK(r.clipped());
      }
      const auto again = limiter.limit(r.command);
      CHECK(again.command == r.command);  // idempotent, bit for bit
    }
  }
  MESSAGE(inside << " inside, " << outside << " outside; worst |shape-1| " << worst_shape << ", worst angle "
                 << worst_angle << " rad");
  CHECK(inside > 10000);
  CHECK(outside > 10000);
}

TEST_CASE_TEMPLATE("limiters are monotone along a ray", L, LEGKIT_LIMITERS) {
  using S = typename L::Scalar;
  std::mt19937 rng(52);
  const L limiter{legkit::SpeedLimits<S>{}};
  const double slack = 4.0 * double(std::numeric_limits<S>::epsilon());  // boundary points differ by rounding
  for (int ray = 0; ray < 5000; ++ray) {
    const legkit::WalkCommand<S> d = random_command<S>(rng, legkit::SpeedLimits<S>{});
    if (d.isZero()) continue;
    double previous = 0.0;
    for (int i = 1; i <= 20; ++i) {
      const S t = S(0.15 * i);
      const double norm = limiter.limit(legkit::WalkCommand<S>(t * d)).command.template cast<double>().norm();
      CHECK(norm >= previous * (1.0 - slack));
      previous = std::max(previous, norm);
    }
  }
}

TEST_CASE_TEMPLATE("limiters reach the per-axis maxima exactly on the axes", L, LEGKIT_LIMITERS) {
  using S = typename L::Scalar;
  using C = legkit::WalkCommand<S>;
  std::mt19937 rng(53);
  for (int trial = 0; trial < 200; ++trial) {
    const auto l = trial == 0 ? legkit::SpeedLimits<S>{} : random_limits<S>(rng);
    const L limiter(l);
    std::uniform_real_distribution<double> over(1.001, 50.0);
    const S f = S(over(rng));
    CHECK(limiter.limit(C(f * l.forward_max_m_s, 0, 0)).command == C(l.forward_max_m_s, 0, 0));
    CHECK(limiter.limit(C(-f * l.backward_max_m_s, 0, 0)).command == C(-l.backward_max_m_s, 0, 0));
    CHECK(limiter.limit(C(0, f * l.sideways_max_m_s, 0)).command == C(0, l.sideways_max_m_s, 0));
    CHECK(limiter.limit(C(0, -f * l.sideways_max_m_s, 0)).command == C(0, -l.sideways_max_m_s, 0));
    CHECK(limiter.limit(C(0, 0, f * l.turn_max_rad_s)).command == C(0, 0, l.turn_max_rad_s));
    CHECK(limiter.limit(C(0, 0, -f * l.turn_max_rad_s)).command == C(0, 0, -l.turn_max_rad_s));
    CHECK(limiter.shape(C(l.forward_max_m_s, 0, 0)) == S(1));
    CHECK(limiter.shape(C(-l.backward_max_m_s, 0, 0)) == S(1));
    CHECK(limiter.shape(C(0, 0, l.turn_max_rad_s)) == S(1));
  }
}

TEST_CASE_TEMPLATE("shape functions: box = max, octahedron = sum, half-ellipsoids = norm of the normalised command",
                   S, float, double) {
  const legkit::SpeedLimits<S> l;  // 0.4 forward, 0.2 backward, 0.15 sideways, 1 rad/s
  const legkit::WalkCommand<S> fwd(S(0.2), S(0.075), S(0.5)), back(S(-0.1), S(-0.075), S(-0.5));  // u = ±(0.5, 0.5, 0.5)
  const double t = shape_tol<S>();
  for (const auto& c : {fwd, back}) {
    CHECK(std::abs(double(legkit::BoxLimiter<S>(l).shape(c)) - 0.5) < t);
    CHECK(std::abs(double(legkit::OctahedronLimiter<S>(l).shape(c)) - 1.5) < t);
    CHECK(std::abs(double(legkit::HalfEllipsoidsLimiter<S>(l).shape(c)) - std::sqrt(0.75)) < t);
  }
  // The thesis' point (§6.4.2): a diagonal command is cut less by the ellipsoids than by the octahedron.
  const legkit::WalkCommand<S> diagonal(S(0.4), S(0.15), S(0));
  CHECK(legkit::HalfEllipsoidsLimiter<S>(l).limit(diagonal).scale > legkit::OctahedronLimiter<S>(l).limit(diagonal).scale);
}

TEST_CASE_TEMPLATE("limiters: NaN/inf give the zero command, huge commands stay finite, invalid limits say so", L,
                   LEGKIT_LIMITERS) {
  using S = typename L::Scalar;
  using C = legkit::WalkCommand<S>;
  const L limiter{legkit::SpeedLimits<S>{}};
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  for (const C& bad : {C(nan, 0, 0), C(0, inf, 0), C(0, 0, -inf), C(nan, nan, nan)}) {
    const auto r = limiter.limit(bad);
    CHECK(r.command == C::Zero());
    CHECK(r.status == PolicyStatus::nonfinite_input);
    CHECK(limiter.shape(bad) == std::numeric_limits<S>::max());  // finite, "far outside"
  }
  const S big = std::numeric_limits<S>::max();
  for (const C& huge : {C(big, big, -big), C(-big, 0, big / 2), C(big, S(1e-3), 0)}) {
    const auto r = limiter.limit(huge);
    CHECK(r.status == PolicyStatus::ok);
    CHECK(r.command.allFinite());
    CHECK(std::abs(double(limiter.shape(r.command)) - 1.0) < shape_tol<S>());
    CHECK(angle_between(huge.template cast<double>() / double(big), r.command.template cast<double>()) <
          angle_tol<S>());
  }
  CHECK(limiter.limit(C::Zero()).command == C::Zero());
  legkit::SpeedLimits<S> wrong;
  wrong.sideways_max_m_s = S(0);
  CHECK_FALSE(wrong.valid());
  const auto r = L(wrong).limit(C(S(0.1), 0, 0));
  CHECK(r.command == C::Zero());
  CHECK(r.status == PolicyStatus::invalid_config);
}
