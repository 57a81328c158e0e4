// The Paden-Kahan subproblems and the axes' meeting point (ik/paden_kahan.hpp),
// the pieces of the six-revolute LegIk. Properties on seeded random axes and
// vectors, float and double: each returned turn does what its subproblem asks
// (checked with Eigen's AngleAxis, an independent rotation), its cosine and
// sine belong to its angle, one branch asked for alone is bit-identical to
// the same branch of both, and impossible cases are refused.
#include "legkit/ik/paden_kahan.hpp"

#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace legkit;

namespace {

template <class S> S tol() { return std::is_same_v<S, float> ? S(2e-4) : S(1e-10); }

template <class S> Vec3<S> random_unit(std::mt19937& rng) {
  std::normal_distribution<S> n(S(0), S(1));
  Vec3<S> w(n(rng), n(rng), n(rng));
  return w.normalized();
}

template <class S> Mat3<S> rot(const Vec3<S>& w, S angle) { return Eigen::AngleAxis<S>(angle, w).toRotationMatrix(); }

template <class S> S angle_gap(S a, S b) {
  using std::abs; using std::remainder;
  return abs(remainder(a - b, S(2) * pi_v<S>));
}

}  // namespace

TEST_CASE_TEMPLATE("Paden-Kahan 1: the turn about w takes u's normal part onto v's direction", S, float, double) {
  std::mt19937 rng(61);
  std::uniform_real_distribution<S> a(S(-3), S(3)), len(S(0.1), S(2));
  for (int n = 0; n < 500; ++n) {
    const Vec3<S> w = random_unit<S>(rng), u = len(rng) * random_unit<S>(rng);
    const S theta = a(rng);
    const Vec3<S> v = len(rng) * (rot(w, theta) * u) + w * a(rng);  // scaled, moved along w
    const detail::Turn<S> t = detail::pk_rotate_onto(w, u, v);
    CHECK(angle_gap(t.angle, theta) <= tol<S>() * 10);
    using std::cos; using std::sin;
    CHECK(std::abs(t.c - cos(t.angle)) <= tol<S>());
    CHECK(std::abs(t.s - sin(t.angle)) <= tol<S>());
    // The matrix of detail::axis_rotation from (c, s) equals AngleAxis.
    CHECK((detail::axis_rotation(w, t.c, t.s) - rot(w, t.angle)).norm() <= tol<S>());
  }
}

TEST_CASE_TEMPLATE("Paden-Kahan 2: both branches solve Rot(w1)·Rot(w2)·u = v; one branch alone is the same", S, float,
                   double) {
  std::mt19937 rng(62);
  std::uniform_real_distribution<S> a(S(-3), S(3)), len(S(0.1), S(2));
  int found = 0, tries = 0;
  for (int n = 0; n < 500; ++n) {
    const Vec3<S> w1 = random_unit<S>(rng), w2 = random_unit<S>(rng);
    if (w1.cross(w2).norm() < S(0.1)) continue;  // near parallel: ill-conditioned, not this test's case
    ++tries;
    const Vec3<S> u = len(rng) * random_unit<S>(rng);
    const S t1 = a(rng), t2 = a(rng);
    const Vec3<S> v = rot(w1, t1) * rot(w2, t2) * u;
    std::array<detail::Turn<S>, 2> r1{}, r2{};
    REQUIRE(detail::pk_two_rotations(w1, w2, u, v, S(1e-6), r1, r2));
    bool original = false;
    for (std::size_t b = 0; b < 2; ++b) {
      const Vec3<S> v_b = rot(w1, r1[b].angle) * rot(w2, r2[b].angle) * u;
      CHECK((v_b - v).norm() <= tol<S>() * 10 * u.norm());
      original = original || (angle_gap(r1[b].angle, t1) <= S(1e-2) && angle_gap(r2[b].angle, t2) <= S(1e-2));
      std::array<detail::Turn<S>, 2> o1{}, o2{};
      REQUIRE(detail::pk_two_rotations(w1, w2, u, v, S(1e-6), o1, o2, static_cast<int>(b)));
      CHECK(o1[b].angle == r1[b].angle);
      CHECK(o1[b].c == r1[b].c);
      CHECK(o2[b].s == r2[b].s);
      CHECK(o1[1 - b].angle == S(0));  // the branch not asked for is left as it was
    }
    found += original;  // one of the branches is the pair the vector was made with
  }
  CHECK(found >= tries - 2);  // rounding near a double root may swap which branch is found
}

TEST_CASE_TEMPLATE("Paden-Kahan 2 refuses what has no solution", S, float, double) {
  const Vec3<S> x = Vec3<S>::UnitX(), y = Vec3<S>::UnitY(), z = Vec3<S>::UnitZ();
  std::array<detail::Turn<S>, 2> t1{}, t2{};
  CHECK_FALSE(detail::pk_two_rotations(x, x, y, z, S(1e-6), t1, t2));  // parallel axes
  // v's part along w1 longer than u: no turn about w1 can bring a vector of
  // u's length there (a small length miss, by contrast, is closed: the
  // idealised chain's case).
  CHECK_FALSE(detail::pk_two_rotations(x, y, z, Vec3<S>(S(2), S(0), S(0)), S(1e-6), t1, t2));
  // Solvable: z turned about y by 0, then about x by 90°, is −y.
  REQUIRE(detail::pk_two_rotations(x, y, z, Vec3<S>(S(0), S(-1), S(0)), S(1e-6), t1, t2));
  for (std::size_t b = 0; b < 2; ++b)
    CHECK((rot(x, t1[b].angle) * rot(y, t2[b].angle) * z - Vec3<S>(S(0), S(-1), S(0))).norm() <= tol<S>());
}

TEST_CASE_TEMPLATE("nearest_point: crossing axes meet at their crossing, offset ones miss by their offset", S, float,
                   double) {
  std::mt19937 rng(63);
  std::uniform_real_distribution<S> a(S(-0.3), S(0.3));
  for (int n = 0; n < 200; ++n) {
    const Vec3<S> c(a(rng), a(rng), a(rng));
    std::array<Vec3<S>, 3> w{Vec3<S>::UnitZ(), Vec3<S>::UnitX(), Vec3<S>::UnitY()}, p{};
    for (std::size_t i = 0; i < 3; ++i) p[i] = c + w[i] * a(rng);  // points on lines through c
    S miss = S(1);
    const Vec3<S> x = detail::nearest_point(p, w, miss);
    CHECK((x - c).norm() <= tol<S>() * 10);
    CHECK(miss <= tol<S>() * 10);
    // The z axis moved 1 cm along x: the point lies between, and the largest miss is at most 1 cm.
    p[0] += Vec3<S>(S(0.01), S(0), S(0));
    const Vec3<S> x2 = detail::nearest_point(p, w, miss);
    CHECK(miss > S(0.002));
    CHECK(miss <= S(0.01) + tol<S>());
    CHECK((x2 - c).norm() <= S(0.01));
  }
}
