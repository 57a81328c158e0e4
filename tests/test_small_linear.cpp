// The normal-equation loops of core/small_linear.hpp (solve_ik and
// newton_refine): Jᵀe and JᵀJ equal Eigen's products, the Cholesky solve
// satisfies A·x = b on random positive definite matrices, and a matrix that
// is not positive definite is refused, never solved into NaN.
#include "legkit/core/small_linear.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <random>

using namespace legkit;

namespace {

template <class S> constexpr double tol() { return std::is_same_v<S, float> ? 2e-4 : 1e-11; }

template <class S, int R, int N> Mat<S, R, N> random_matrix(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat<S, R, N> M;
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < N; ++c) M(r, c) = S(u(rng));
  return M;
}

}  // namespace

TEST_CASE_TEMPLATE("small linear: transpose_times and gram equal Eigen's Jᵀe and JᵀJ, H symmetric", S, float, double) {
  std::mt19937 rng(31);
  for (int n = 0; n < 200; ++n) {
    const Mat<S, 9, 7> J = random_matrix<S, 9, 7>(rng);
    const Mat<S, 9, 1> e = random_matrix<S, 9, 1>(rng);
    Vec<S, 7> g;
    Mat<S, 7, 7> H;
    detail::transpose_times(J, e, g);
    detail::gram(J, H);
    const Vec<S, 7> g_ref = J.transpose() * e;
    const Mat<S, 7, 7> H_ref = J.transpose() * J;
    CHECK((g - g_ref).template lpNorm<Eigen::Infinity>() <= tol<S>());
    CHECK((H - H_ref).template lpNorm<Eigen::Infinity>() <= tol<S>());
    CHECK(H == H.transpose());  // mirrored, not recomputed: exactly symmetric
  }
}

TEST_CASE_TEMPLATE("small linear: cholesky_solve solves A·x = b for positive definite A", S, float, double) {
  std::mt19937 rng(32);
  for (int n = 0; n < 200; ++n) {
    const Mat<S, 8, 6> J = random_matrix<S, 8, 6>(rng);
    Mat<S, 6, 6> A;
    detail::gram(J, A);
    for (int k = 0; k < 6; ++k) A(k, k) += S(0.1);  // well conditioned: the check measures the solve, not A
    const Vec<S, 6> b = random_matrix<S, 6, 1>(rng);
    Mat<S, 6, 6> L = A;
    Vec<S, 6> x = b;
    REQUIRE(detail::cholesky_solve(L, x));
    CHECK((A * x - b).template lpNorm<Eigen::Infinity>() <= tol<S>() * 10);
    // The lower triangle now holds the factor: L·Lᵀ = A.
    const Mat<S, 6, 6> Lf = L.template triangularView<Eigen::Lower>();
    CHECK((Lf * Lf.transpose() - A).template lpNorm<Eigen::Infinity>() <= tol<S>() * 10);
  }
}

TEST_CASE_TEMPLATE("small linear: a matrix that is not positive definite is refused", S, float, double) {
  Mat<S, 3, 3> A = Mat<S, 3, 3>::Identity();
  A(2, 2) = S(-1);  // indefinite
  Vec<S, 3> b(S(1), S(2), S(3));
  CHECK_FALSE(detail::cholesky_solve(A, b));
  Mat<S, 3, 3> Z = Mat<S, 3, 3>::Zero();  // semidefinite: a singular Jacobian without damping
  Vec<S, 3> c(S(1), S(0), S(0));
  CHECK_FALSE(detail::cholesky_solve(Z, c));
  Mat<S, 3, 3> N = Mat<S, 3, 3>::Identity();
  N(1, 1) = std::numeric_limits<S>::quiet_NaN();
  Vec<S, 3> d(S(1), S(1), S(1));
  CHECK_FALSE(detail::cholesky_solve(N, d));
}
