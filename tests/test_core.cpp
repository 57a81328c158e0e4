// Core rotations and poses (thesis §2.2, with the Ry erratum): elementary
// rotations, roll-pitch-yaw, the cheap axis post-rotation, the SO(3) log map
// against Eigen's AngleAxis, pose composition and inverse; the clamp_abs bound.
#include "legkit/core/pose.hpp"
#include "legkit/core/rotation.hpp"
#include "legkit/core/scalar.hpp"

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace legkit;

namespace {
template <class S> double tol() { return std::is_same_v<S, double> ? 1e-12 : 2e-5; }
template <class S> Mat3<S> random_rotation(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-pi_v<double>, pi_v<double>);
  return rpy(S(u(rng)), S(u(rng) / 2), S(u(rng)));
}
}  // namespace

TEST_CASE_TEMPLATE("Elementary rotations are rotations about their axis; Ry has 0 at row 3, column 2", S, float, double) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int n = 0; n < 1000; ++n) {
    const S a = S(u(rng));
    for (const Mat3<S>& R : {rot_x(a), rot_y(a), rot_z(a)}) {
      CHECK((R * R.transpose() - Mat3<S>::Identity()).norm() < tol<S>());
      CHECK(std::abs(static_cast<double>(R.determinant()) - 1.0) < tol<S>());
    }
    CHECK((rot_x(a) * Vec3<S>::UnitX() - Vec3<S>::UnitX()).norm() < tol<S>());
    CHECK((rot_y(a) * Vec3<S>::UnitY() - Vec3<S>::UnitY()).norm() < tol<S>());
    CHECK((rot_z(a) * Vec3<S>::UnitZ() - Vec3<S>::UnitZ()).norm() < tol<S>());
    CHECK(rot_y(a)(2, 1) == S(0));  // the thesis' erratum
    const Mat3<S> Ey = Eigen::AngleAxis<S>(a, Vec3<S>::UnitY()).toRotationMatrix();
    CHECK((rot_y(a) - Ey).norm() < tol<S>());
  }
}

TEST_CASE_TEMPLATE("post_rotate and rotate_vector equal the 3x3 products", S, float, double) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int n = 0; n < 1000; ++n) {
    const Mat3<S> R0 = random_rotation<S>(rng);
    const S a = S(u(rng));
    const Vec3<S> v(S(u(rng)), S(u(rng)), S(u(rng)));
    const S c = std::cos(a), s = std::sin(a);
    Mat3<S> R = R0;
    detail::post_rotate<Axis::X>(R, c, s);
    CHECK((R - R0 * rot_x(a)).norm() < tol<S>());
    R = R0;
    detail::post_rotate<Axis::Y>(R, c, s);
    CHECK((R - R0 * rot_y(a)).norm() < tol<S>());
    R = R0;
    detail::post_rotate<Axis::Z>(R, c, s);
    CHECK((R - R0 * rot_z(a)).norm() < tol<S>());
    CHECK((detail::rotate_vector<Axis::X>(v, c, s) - rot_x(a) * v).norm() < 4 * tol<S>());
    CHECK((detail::rotate_vector<Axis::Y>(v, c, s) - rot_y(a) * v).norm() < 4 * tol<S>());
    CHECK((detail::rotate_vector<Axis::Z>(v, c, s) - rot_z(a) * v).norm() < 4 * tol<S>());
  }
}

TEST_CASE_TEMPLATE("rotation_error is the SO(3) log map: exp(w)·R_current = R_target, also near 0 and pi", S, float, double) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int n = 0; n < 20000; ++n) {
    const Mat3<S> Rc = random_rotation<S>(rng);
    Vec3<double> axis(u(rng), u(rng), u(rng));
    axis.normalize();
    // Angles spread over (0, pi], with many close to 0 and to pi.
    const double pick = (u(rng) + 1) / 2;
    const double angle = n % 3 == 0 ? pi_v<double> * (1 - 1e-7 * pick) : n % 3 == 1 ? 1e-6 * pick : pi_v<double> * pick;
    const Mat3<S> Re = Eigen::AngleAxis<S>(S(angle), axis.cast<S>()).toRotationMatrix();
    const Mat3<S> Rt = Re * Rc;
    const Vec3<S> w = rotation_error(Rt, Rc);
    CHECK(static_cast<double>(w.norm()) <= pi_v<double> + tol<S>());
    const S a = w.norm();
    const Mat3<S> Rw = a > S(0) ? Mat3<S>(Eigen::AngleAxis<S>(a, w / a).toRotationMatrix()) : Mat3<S>::Identity();
    worst = std::max(worst, static_cast<double>((Rw * Rc - Rt).norm()));
  }
  INFO("largest |exp(w) R_current - R_target| " << worst);
  CHECK(worst < (std::is_same_v<S, double> ? 1e-9 : 2e-3));
  CHECK(rotation_error<S>(Mat3<S>::Identity(), Mat3<S>::Identity()).norm() == S(0));
}

TEST_CASE_TEMPLATE("Pose: composition, action on points, inverse", S, float, double) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 1000; ++n) {
    const Pose<S> A{random_rotation<S>(rng), Vec3<S>(S(u(rng)), S(u(rng)), S(u(rng)))};
    const Pose<S> B{random_rotation<S>(rng), Vec3<S>(S(u(rng)), S(u(rng)), S(u(rng)))};
    const Vec3<S> p(S(u(rng)), S(u(rng)), S(u(rng)));
    CHECK(((A * B) * p - A * (B * p)).norm() < 10 * tol<S>());
    const Pose<S> I = A * A.inverse();
    CHECK((I.R - Mat3<S>::Identity()).norm() < 10 * tol<S>());
    CHECK(I.p.norm() < 10 * tol<S>());
    CHECK((A.template cast<double>().p - A.p.template cast<double>()).norm() == 0.0);
  }
}

template struct legkit::Pose<float>;
template struct legkit::Pose<double>;

TEST_CASE_TEMPLATE("clamp_abs: inside ±bound, unchanged where already inside, sign kept, idempotent, huge values", S, float,
                   double) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0), b(0.0, 2.0);
  for (int i = 0; i < 1000; ++i) {
    const Vec<S, 3> v(S(u(rng)), S(u(rng)), S(u(rng)));
    const S bound = S(b(rng));
    const Vec<S, 3> c = detail::clamp_abs(v, bound);
    for (int k = 0; k < 3; ++k) {
      CHECK(std::abs(c(k)) <= bound);
      if (std::abs(v(k)) <= bound) CHECK(c(k) == v(k));
      else CHECK(c(k) == (v(k) > S(0) ? bound : -bound));
    }
    CHECK(detail::clamp_abs(c, bound) == c);
  }
  const S big = std::numeric_limits<S>::max();
  const Vec<S, 2> c = detail::clamp_abs(Vec<S, 2>(big, -std::numeric_limits<S>::infinity()), S(1e3));
  CHECK(c(0) == S(1e3));
  CHECK(c(1) == S(-1e3));
}
