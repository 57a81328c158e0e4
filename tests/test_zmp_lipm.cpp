// LIPM and cart-table model (include/legkit/zmp/lipm.hpp): properties of the ZMP
// formula (digest §5.3, corrected axes) and of the exact jerk discretisation.
#include <cmath>
#include <limits>
#include <random>

#include <doctest/doctest.h>

#include "legkit/zmp/lipm.hpp"

template struct legkit::zmp::CartTableModel<float>;
template struct legkit::zmp::CartTableModel<double>;

namespace {
template <class T>
T tol();
template <>
double tol<double>() { return 1e-12; }
template <>
float tol<float>() { return 2e-5f; }
}  // namespace

TEST_CASE_TEMPLATE("LIPM: free pendulum motion c = a·cosh(ωt) has its ZMP at the origin", T, float,
                   double) {
  using legkit::zmp::zmp_from_com;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> height(0.2, 1.0), amp(-0.2, 0.2), time(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const double z_c = height(rng), a = amp(rng), t = time(rng);
    const double w = std::sqrt(9.80665 / z_c);
    const double c = a * std::cosh(w * t), cdd = a * w * w * std::cosh(w * t);
    const T p = zmp_from_com<T>(T(c), T(cdd), T(z_c));
    CHECK(std::abs(p) <= tol<T>() * T(100) * (T(1) + std::abs(T(c))));
  }
}

TEST_CASE_TEMPLATE("LIPM: per-axis formula keeps x and y apart (digest erratum: no swap)", T,
                   float, double) {
  using V2 = Eigen::Matrix<T, 2, 1>;
  const V2 c(T(0.1), T(-0.05)), cdd(T(1.0), T(0.0));
  const V2 p = legkit::zmp::zmp_from_com(c, cdd, T(0.35));
  CHECK(p.x() == doctest::Approx(0.1 - 0.35 / 9.80665).epsilon(1e-6));
  CHECK(p.y() == doctest::Approx(-0.05).epsilon(1e-6));  // ÿ = 0 leaves p_y = y
}

TEST_CASE_TEMPLATE("cart-table: one step equals exact constant-jerk integration", T, float,
                   double) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double dt : {0.001, 0.005, 0.01, 0.04}) {
    const auto m = legkit::zmp::CartTableModel<T>::create(T(dt), T(0.35));
    REQUIRE(m.ok());
    for (int i = 0; i < 200; ++i) {
      const double c = u(rng), v = u(rng), a = 5 * u(rng), j = 50 * u(rng);
      typename legkit::zmp::CartTableModel<T>::State x{T(c), T(v), T(a)};
      const auto n = m->step(x, T(j));
      const double c1 = c + v * dt + a * dt * dt / 2 + j * dt * dt * dt / 6;
      const double v1 = v + a * dt + j * dt * dt / 2;
      const double a1 = a + j * dt;
      CHECK(double(n(0)) == doctest::Approx(c1).epsilon(double(tol<T>())).scale(1.0));
      CHECK(double(n(1)) == doctest::Approx(v1).epsilon(double(tol<T>())).scale(1.0));
      CHECK(double(n(2)) == doctest::Approx(a1).epsilon(double(tol<T>()) * 10).scale(1.0));
      // C·x is the LIPM formula
      CHECK(m->zmp(n) == doctest::Approx(legkit::zmp::zmp_from_com(n(0), n(2), T(0.35))));
    }
  }
}

TEST_CASE_TEMPLATE("cart-table: bad arguments give error values", T, float, double) {
  using legkit::zmp::CartTableModel;
  using legkit::zmp::ZmpError;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for (const T dt : {T(0), T(-0.005), nan, inf})
    CHECK(CartTableModel<T>::create(dt, T(0.35)).error() == ZmpError::non_positive_sample_time);
  for (const T z : {T(0), T(-0.35), nan, inf})
    CHECK(CartTableModel<T>::create(T(0.005), z).error() == ZmpError::non_positive_com_height);
  for (const T g : {T(0), T(-9.8), nan})
    CHECK(CartTableModel<T>::create(T(0.005), T(0.35), g).error() ==
          ZmpError::non_positive_gravity);
  const auto ok = CartTableModel<T>::create(T(0.005), T(0.35));
  CHECK(ok.ok());
  CHECK(ok.error() == ZmpError::none);
  const auto f = ok->template cast<double>();
  CHECK(f.A.allFinite());
}
