// Small fixed-size linear algebra for the IK solvers (numeric_ik.hpp,
// newton_refine.hpp): the normal equations JᵀJ·x = Jᵀe formed and solved by
// plain loops. Fixed sizes, no allocation, cheap to compile.
#pragma once

#include "legkit/core/scalar.hpp"

#include <cmath>

// Full unrolling of the short fixed-trip loops: -O2 keeps them rolled, and
// their loop overhead was a third of a 6×6 normal-equations solve (130 instead
// of 183 ns, perf on the generated leg IK). Same operations in the same
// order: the results are bit-identical.
#if defined(__GNUC__) || defined(__clang__)
#define LEGKIT_UNROLL _Pragma("GCC unroll 8")
#else
#define LEGKIT_UNROLL
#endif

namespace legkit::detail {

/// Solves A x = b for a symmetric positive definite A in place (Cholesky,
/// plain loops: fixed size, no allocation, cheap to compile). Returns false
/// if A is not positive definite.
template <class S, int N> bool cholesky_solve(Mat<S, N, N>& A, Vec<S, N>& b) noexcept {
  using std::sqrt;
  LEGKIT_UNROLL for (int j = 0; j < N; ++j) {
    S d = A(j, j);
    LEGKIT_UNROLL for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > S(0))) return false;
    A(j, j) = sqrt(d);
    LEGKIT_UNROLL for (int i = j + 1; i < N; ++i) {
      S x = A(i, j);
      LEGKIT_UNROLL for (int k = 0; k < j; ++k) x -= A(i, k) * A(j, k);
      A(i, j) = x / A(j, j);
    }
  }
  LEGKIT_UNROLL for (int i = 0; i < N; ++i) {  // L y = b
    LEGKIT_UNROLL for (int k = 0; k < i; ++k) b(i) -= A(i, k) * b(k);
    b(i) /= A(i, i);
  }
  LEGKIT_UNROLL for (int i = N - 1; i >= 0; --i) {  // L^T x = y
    LEGKIT_UNROLL for (int k = i + 1; k < N; ++k) b(i) -= A(k, i) * b(k);
    b(i) /= A(i, i);
  }
  return true;
}

/// g = Jᵀe and H = JᵀJ as plain loops (H's lower triangle, mirrored). Why
/// not Eigen's products: they cost about 0.25 s of compile time in every unit
/// that uses solve_ik, and half of H's dot products are redundant; at run time
/// Eigen's LDLT of a 6×6 took about a fifth of a generated leg IK's time
/// (newton_refine.hpp, perf on the OP3 and G1 legs).
template <class S, int R, int N>
void transpose_times(const Mat<S, R, N>& J, const Mat<S, R, 1>& e, Vec<S, N>& g) noexcept {
  LEGKIT_UNROLL for (int k = 0; k < N; ++k) {
    S x(0);
    LEGKIT_UNROLL for (int r = 0; r < R; ++r) x += J(r, k) * e(r);
    g(k) = x;
  }
}
template <class S, int R, int N> void gram(const Mat<S, R, N>& J, Mat<S, N, N>& H) noexcept {
  LEGKIT_UNROLL for (int k = 0; k < N; ++k) {
    LEGKIT_UNROLL for (int m = 0; m <= k; ++m) {
      S h(0);
      LEGKIT_UNROLL for (int r = 0; r < R; ++r) h += J(r, k) * J(r, m);
      H(k, m) = h;
      H(m, k) = h;
    }
  }
}

}  // namespace legkit::detail
