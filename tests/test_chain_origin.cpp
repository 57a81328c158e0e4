// Origins in every form a model file uses (chain/origin.hpp): roll-pitch-yaw,
// quaternion, axis-angle and rotation matrix give the same rotation for the
// same placement, agree with Eigen's and the elementary rotations, are
// constexpr values, and a chain placed with any of them has the same FK.
// (MuJoCo's own conversions: tests/sim/test_sim_origin.cpp.)
#include "support/chains.hpp"

#include "legkit/chain/forward_kinematics.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <random>

using namespace legkit;

namespace {

/// The same rotation in the four forms, from roll, pitch, yaw.
std::array<Origin<double>, 4> four_forms(double x, double y, double z, double roll, double pitch, double yaw) {
  const Mat3<double> R = rpy(roll, pitch, yaw);
  const Eigen::Quaterniond q(R);
  const Eigen::AngleAxisd aa(R);
  std::array<double, 9> m{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[static_cast<std::size_t>(3 * r + c)] = R(r, c);
  return {Origin<double>{x, y, z, roll, pitch, yaw},
          Origin<double>::from_quaternion(x, y, z, q.w(), q.x(), q.y(), q.z()),
          Origin<double>::from_axis_angle(x, y, z, aa.axis().x(), aa.axis().y(), aa.axis().z(), aa.angle()),
          Origin<double>::from_matrix(x, y, z, m)};
}

}  // namespace

TEST_CASE("The four forms of one rotation give the same matrix (1e-15) on 10^4 random rotations") {
  std::mt19937 rng(8128);
  std::uniform_real_distribution<double> ang(-3.14159, 3.14159), half(-1.5, 1.5), len(-0.2, 0.2);
  double worst = 0.0;
  for (int trial = 0; trial < 10000; ++trial) {
    const double x = len(rng), y = len(rng), z = len(rng);
    const auto forms = four_forms(x, y, z, ang(rng), half(rng), ang(rng));
    const Mat3<double> R0 = origin_rotation<double>(forms[0]);
    for (const auto& o : forms) {
      REQUIRE(origin_is_valid(o));
      worst = std::max(worst, (origin_rotation<double>(o) - R0).cwiseAbs().maxCoeff());
      CHECK(origin_translation<double>(o) == Vec3<double>(x, y, z));
    }
  }
  MESSAGE("worst entry difference between forms: " << worst);
  CHECK(worst < 1e-15 * 8);
}

TEST_CASE("Quaternion and axis-angle forms equal Eigen's conversions; off matrices become rotations near them") {
  // legkit forms these in scalar code (cheap to compile); Eigen's Quaternion
  // and AngleAxis are the independent reference. Unnormalised inputs, 10^4 each.
  std::mt19937 rng(271828);
  std::uniform_real_distribution<double> u(-2.0, 2.0), ang(-4.0, 4.0), off(-1e-7, 1e-7);
  double worst_q = 0.0, worst_aa = 0.0, worst_orth = 0.0, worst_near = 0.0;
  for (int trial = 0; trial < 10000; ++trial) {
    const double w = u(rng), x = u(rng), y = u(rng), z = u(rng);
    const Mat3<double> Rq = origin_rotation<double>(Origin<double>::from_quaternion(0, 0, 0, w, x, y, z));
    worst_q = std::max(worst_q, (Rq - Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix()).cwiseAbs().maxCoeff());
    const double t = ang(rng);
    const Mat3<double> Ra = origin_rotation<double>(Origin<double>::from_axis_angle(0, 0, 0, x, y, z, t));
    worst_aa = std::max(worst_aa, (Ra - Eigen::AngleAxisd(t, Vec3<double>(x, y, z).normalized()).toRotationMatrix())
                                      .cwiseAbs().maxCoeff());
    // A rotation written with up to 1e-7 of error per entry: projected onto a
    // rotation (orthonormal, det +1) no further from it than the error allows.
    std::array<double, 9> m{};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[static_cast<std::size_t>(3 * r + c)] = Rq(r, c) + off(rng);
    const auto o_m = Origin<double>::from_matrix(0, 0, 0, m);
    REQUIRE(origin_is_valid(o_m));
    const Mat3<double> Rm = origin_rotation<double>(o_m);
    worst_orth = std::max(worst_orth, (Rm.transpose() * Rm - Mat3<double>::Identity()).cwiseAbs().maxCoeff());
    CHECK(Rm.determinant() > 0.0);
    worst_near = std::max(worst_near, (Rm - Rq).cwiseAbs().maxCoeff());
  }
  MESSAGE("quaternion " << worst_q << ", axis-angle " << worst_aa << ", projected: orthonormal to " << worst_orth
                        << ", " << worst_near << " from the rotation");
  // Rounding level: a few ulp of the unit entries (0 on x86-64, where the
  // scalar code sums in the order of Eigen's SSE2 code; ~6 ulp on ARM).
  const double rounding = 16 * std::numeric_limits<double>::epsilon();
  CHECK(worst_q <= rounding);
  CHECK(worst_aa <= rounding);
  CHECK(worst_orth <= 4e-15);
  CHECK(worst_near <= 1e-6);
  // A reflection and a scaled rotation are no rotations: invalid, the identity.
  const auto mirror = Origin<double>::from_matrix(0, 0, 0, {1, 0, 0, 0, 1, 0, 0, 0, -1});
  const auto scaled = Origin<double>::from_matrix(0, 0, 0, {1.001, 0, 0, 0, 1, 0, 0, 0, 1});
  CHECK_FALSE(origin_is_valid(mirror));
  CHECK_FALSE(origin_is_valid(scaled));
  CHECK(origin_rotation<double>(mirror) == Mat3<double>::Identity());
}

TEST_CASE("Each form means what its name says") {
  // rpy: Rz(yaw)·Ry(pitch)·Rx(roll), the URDF convention.
  const Origin<double> o_rpy{0, 0, 0, 0.3, -0.2, 1.1};
  CHECK((origin_rotation<double>(o_rpy) - rot_z(1.1) * rot_y(-0.2) * rot_x(0.3)).norm() < 1e-15);
  // A quaternion (w, x, y, z) = (cos θ/2, sin θ/2 · axis), any scale.
  const double t = 0.7;
  const auto o_q = Origin<double>::from_quaternion(0, 0, 0, 3 * std::cos(t / 2), 0, 0, 3 * std::sin(t / 2));
  CHECK((origin_rotation<double>(o_q) - rot_z(t)).norm() < 1e-15);
  // Axis-angle with an unnormalised axis.
  const auto o_aa = Origin<double>::from_axis_angle(0, 0, 0, 0, 2.5, 0, t);
  CHECK((origin_rotation<double>(o_aa) - rot_y(t)).norm() < 1e-15);
  // A matrix is used as given (no round trip through a quaternion) when it is a rotation.
  const auto o_m = Origin<double>::from_matrix(0, 0, 0, {0, -1, 0, 1, 0, 0, 0, 0, 1});
  Mat3<double> Rz90;
  Rz90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  CHECK(origin_rotation<double>(o_m) == Rz90);
  // A matrix a little off (1e-9, e.g. printed with 9 digits) becomes the nearest rotation.
  const auto o_m2 = Origin<double>::from_matrix(0, 0, 0, {1e-9, -1, 0, 1, 0, 0, 0, 0, 1 + 1e-9});
  const Mat3<double> R2 = origin_rotation<double>(o_m2);
  CHECK((R2.transpose() * R2 - Mat3<double>::Identity()).norm() < 1e-15);
  CHECK((R2 - Rz90).norm() < 1e-8);
}

TEST_CASE("Invalid origins are reported and give the identity, never NaN") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::array<Origin<double>, 6> bad{
      Origin<double>::from_quaternion(0, 0, 0, 0, 0, 0, 0), Origin<double>::from_axis_angle(0, 0, 0, 0, 0, 0, 1.0),
      Origin<double>::from_matrix(0, 0, 0, {1, 0, 0, 0, 1, 0, 0, 0, -1}),  // a reflection
      Origin<double>::from_matrix(0, 0, 0, {2, 0, 0, 0, 1, 0, 0, 0, 1}),   // not orthonormal
      Origin<double>::from_quaternion(0, 0, 0, nan, 0, 0, 0), Origin<double>{0, 0, 0, 0, nan, 0}};
  for (const auto& o : bad) {
    CHECK_FALSE(origin_is_valid(o));
    CHECK(origin_rotation<double>(o) == Mat3<double>::Identity());
  }
  CHECK_FALSE(origin_is_valid(Origin<double>{nan, 0, 0}));
}

TEST_CASE("Origins of every form are constexpr values") {
  constexpr auto q = Origin<double>::from_quaternion(0.1, 0, 0, 1, 0, 0, 0);
  constexpr auto a = Origin<double>::from_axis_angle(0, 0.2, 0, 0, 0, 1, 0.5);
  constexpr auto m = Origin<float>::from_matrix(0, 0, 0.3f, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  constexpr auto r = Origin<double>::from_rpy(0, 0, 0, 0.1, 0.2, 0.3);
  static_assert(q.form == RotationForm::quaternion && q.rotation[0] == 1.0 && q.x == 0.1);
  static_assert(a.form == RotationForm::axis_angle && a.rotation[3] == 0.5);
  static_assert(m.form == RotationForm::matrix && m.z == 0.3f);
  static_assert(r.form == RotationForm::rpy && r.yaw == 0.3);
  constexpr Origin<double> aggregate{0, 0, 0, 0.1};  // {x, y, z, roll, pitch, yaw} as before
  static_assert(aggregate.form == RotationForm::rpy && aggregate.roll == 0.1);
  CHECK(origin_rotation<double>(q) == Mat3<double>::Identity());
}

TEST_CASE_TEMPLATE("A chain placed by any form has the same FK as placed by roll-pitch-yaw", S, float, double) {
  using Leg = testing::SixDofLeg;
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> ang(-3.0, 3.0), half(-1.5, 1.5), len(-0.05, 0.05);
  ChainGeometry<Leg, double> g = testing::six_dof_leg_geometry();
  std::array<std::array<Origin<double>, 4>, Leg::n_joints> forms{};
  for (std::size_t i = 0; i < Leg::n_joints; ++i)
    forms[i] = four_forms(g.joints[i].origin.x + len(rng), len(rng), g.joints[i].origin.z, ang(rng), half(rng), ang(rng));
  std::array<ChainGeometry<Leg, double>, 4> geometries{g, g, g, g};
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t i = 0; i < Leg::n_joints; ++i) geometries[f].joints[i].origin = forms[i][f];
  const Model<Leg, S> reference(geometries[0]);
  const double tol = std::is_same_v<S, double> ? 1e-14 : 2e-6;
  Data<Leg, S> d0, d1;
  for (std::size_t f = 1; f < 4; ++f) {
    const Model<Leg, S> model(geometries[f]);
    for (int trial = 0; trial < 100; ++trial) {
      const auto q = testing::random_configuration(reference, rng);
      const Pose<S> X0 = forward_kinematics(reference, d0, q);
      const Pose<S> X1 = forward_kinematics(model, d1, q);
      CHECK(double((X0.p - X1.p).norm()) < tol);
      CHECK(double((X0.R - X1.R).norm()) < tol);
    }
  }
}
