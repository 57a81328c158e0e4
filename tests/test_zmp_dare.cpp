// Discrete Riccati solver (zmp/dare.hpp) and preview gains (zmp/preview_controller.hpp):
// residual, symmetry, definiteness, and Kajita 2003's gains confirmed by an independent
// plain fixed-point Riccati iteration written out in this file.
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <Eigen/Eigenvalues>
#include <doctest/doctest.h>

#include "legkit/zmp/dare.hpp"
#include "legkit/zmp/preview_controller.hpp"

template class legkit::zmp::PreviewController<float>;
template class legkit::zmp::PreviewController<double>;
template struct legkit::zmp::PreviewAxisState<float>;
template struct legkit::zmp::PreviewAxisState<double>;
template struct legkit::zmp::PreviewStep<float>;
template struct legkit::zmp::PreviewStep<double>;
template struct legkit::zmp::PreviewConfig<float>;
template struct legkit::zmp::PreviewConfig<double>;
template struct legkit::zmp::DareSolution<double, 4>;
template struct legkit::zmp::DareSolution<float, 4>;
template struct legkit::zmp::DareOptions<float>;
template struct legkit::zmp::DareOptions<double>;
template class legkit::zmp::Result<legkit::zmp::PreviewController<float>>;
template class legkit::zmp::Result<legkit::zmp::PreviewController<double>>;

namespace {
using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;

bool symmetric_positive_definite(const Mat4& P) {
  if ((P - P.transpose()).norm() > 1e-14 * P.norm()) return false;
  const Eigen::SelfAdjointEigenSolver<Mat4> es(P);
  return es.eigenvalues().minCoeff() > 0.0 && Eigen::LLT<Mat4>(P).info() == Eigen::Success;
}

// Kajita 2003's augmented system, built here from scratch (not from the library).
struct Augmented {
  Mat4 A, Q;
  Vec4 B;
  Eigen::Matrix<double, 4, 3> F;
  double R;
};
Augmented kajita_system(double dt, double zc, double qe, double r) {
  const double g = 9.80665;
  Eigen::Matrix3d A;
  A << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  const Eigen::Vector3d B(dt * dt * dt / 6, dt * dt / 2, dt);
  const Eigen::RowVector3d C(1, 0, -zc / g);
  Augmented s;
  s.A.setZero();
  s.A(0, 0) = 1;
  s.A.block<1, 3>(0, 1) = C * A;
  s.A.block<3, 3>(1, 1) = A;
  s.B << C * B, B;
  s.F << C * A, A;
  s.Q.setZero();
  s.Q(0, 0) = qe;
  s.R = r;
  return s;
}

// Plain fixed-point Riccati iteration P <- AᵀPA − AᵀPB(R+BᵀPB)⁻¹BᵀPA + Q (linear
// convergence), a different method from the library's doubling algorithm.
Mat4 fixed_point_riccati(const Augmented& s, int* iterations) {
  Mat4 P = s.Q;
  for (int k = 0; k < 2000000; ++k) {
    const double S = s.R + s.B.dot(P * s.B);
    const Eigen::RowVector4d BtPA = s.B.transpose() * P * s.A;
    Mat4 Pn = s.A.transpose() * P * s.A - BtPA.transpose() * BtPA / S + s.Q;
    Pn = 0.5 * (Pn + Pn.transpose()).eval();
    const double change = (Pn - P).norm();
    P = Pn;
    if (change <= 1e-15 * P.norm()) {
      *iterations = k + 1;
      return P;
    }
  }
  *iterations = -1;
  return P;
}
}  // namespace

TEST_CASE("DARE: Kajita's augmented system, residual < 1e-9 relative, P SPD, stable loop") {
  const Augmented s = kajita_system(0.005, 0.814, 1.0, 1e-6);
  const Eigen::Matrix<double, 1, 1> R = Eigen::Matrix<double, 1, 1>::Constant(s.R);
  const auto sol = legkit::zmp::solve_dare<double, 4, 1>(s.A, s.B, s.Q, R);
  REQUIRE(sol.ok());
  MESSAGE("SDA iterations " << sol->iterations << ", relative residual " << sol->relative_residual);
  CHECK(sol->relative_residual < 1e-9);
  // the residual recomputed here, independently of the library's dare_residual()
  const Mat4& P = sol->P;
  const double S = s.R + s.B.dot(P * s.B);
  const Eigen::RowVector4d BtPA = s.B.transpose() * P * s.A;
  const Mat4 F = s.A.transpose() * P * s.A - BtPA.transpose() * BtPA / S + s.Q - P;
  CHECK(F.norm() / P.norm() < 1e-9);
  CHECK(symmetric_positive_definite(P));
  const Mat4 Ac = s.A - s.B * BtPA / S;
  CHECK(Ac.eigenvalues().cwiseAbs().maxCoeff() < 1.0);
}

TEST_CASE("DARE: random stabilisable systems (seeded), residual and SPD") {
  std::mt19937 rng(20240521);
  std::normal_distribution<double> n01(0.0, 1.0);
  int solved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Mat4 A, M;
    Eigen::Matrix<double, 4, 2> B;
    for (int i = 0; i < 16; ++i) A(i) = 0.6 * n01(rng), M(i) = n01(rng);
    for (int i = 0; i < 8; ++i) B(i) = n01(rng);
    const Mat4 Q = M * M.transpose() + 1e-3 * Mat4::Identity();
    Eigen::Matrix2d Rm;
    Rm << 1.0 + std::abs(n01(rng)), 0.1, 0.1, 0.5 + std::abs(n01(rng));
    const auto sol = legkit::zmp::solve_dare<double, 4, 2>(A, B, Q, Rm);
    REQUIRE_MESSAGE(sol.ok(), "trial " << trial);
    CHECK(sol->relative_residual < 1e-9);
    CHECK(legkit::zmp::dare_residual<double, 4, 2>(A, B, Q, Rm, sol->P) < 1e-9);
    CHECK(symmetric_positive_definite(sol->P));
    ++solved;
  }
  CHECK(solved == 300);
}

TEST_CASE("DARE: bad input is an error value") {
  const Augmented s = kajita_system(0.005, 0.814, 1.0, 1e-6);
  Eigen::Matrix<double, 1, 1> R = Eigen::Matrix<double, 1, 1>::Constant(0.0);
  CHECK(legkit::zmp::solve_dare<double, 4, 1>(s.A, s.B, s.Q, R).error() ==
        legkit::zmp::ZmpError::bad_weights);
  R(0) = 1e-6;
  Mat4 A = s.A;
  A(1, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(legkit::zmp::solve_dare<double, 4, 1>(A, s.B, s.Q, R).error() ==
        legkit::zmp::ZmpError::bad_weights);
  // not stabilisable: an unstable mode the input cannot reach
  Mat4 Au = Mat4::Identity() * 1.5;
  const Vec4 Bu(1, 0, 0, 0);
  CHECK_FALSE(legkit::zmp::solve_dare<double, 4, 1>(Au, Bu, Mat4::Identity(), R).ok());
}

TEST_CASE("Preview gains, Kajita 2003 setting: G_i, G_x, G_p against fixed-point Riccati") {
  // dt = 5 ms, z_c = 0.814 m, Q_e = 1, R = 1e-6, 1.6 s preview (N = 320).
  legkit::zmp::PreviewConfig<double> cfg;
  cfg.com_height_m = 0.814;
  const auto pc = legkit::zmp::PreviewController<double>::create(cfg);
  REQUIRE(pc.ok());
  REQUIRE(pc->horizon() == 320);
  const double Gi = pc->gain_integral();
  const Eigen::RowVector3d Gx = pc->gain_state();
  const Eigen::VectorXd& Gp = pc->gain_preview();
  std::printf("Kajita setting: G_i = %.6f, G_x = [%.4f, %.4f, %.5f], G_p(1) = %.6f, "
              "G_p(N)/G_p(1) = %.3e, DARE residual %.2e (%d doublings)\n",
              Gi, Gx(0), Gx(1), Gx(2), Gp(0), Gp(319) / Gp(0), pc->riccati_residual(),
              pc->riccati_iterations());
  CHECK(pc->riccati_residual() < 1e-9);
  CHECK(symmetric_positive_definite(pc->riccati()));

  // Independent: fixed-point Riccati iteration and the gain formulas of Katayama 1985
  // written out again here.
  const Augmented s = kajita_system(0.005, 0.814, 1.0, 1e-6);
  int its = 0;
  const Mat4 P = fixed_point_riccati(s, &its);
  REQUIRE(its > 0);
  MESSAGE("fixed-point Riccati converged in " << its << " iterations");
  CHECK((P - pc->riccati()).norm() / P.norm() < 1e-8);
  const double S = s.R + s.B.dot(P * s.B);
  const double Gi_ref = s.B.dot(P * Vec4::UnitX()) / S;
  const Eigen::RowVector3d Gx_ref = s.B.transpose() * P * s.F / S;
  CHECK(Gi == doctest::Approx(Gi_ref).epsilon(1e-7));
  for (int i = 0; i < 3; ++i) CHECK(Gx(i) == doctest::Approx(Gx_ref(i)).epsilon(1e-7));
  const Mat4 Ac = s.A - s.B * (s.B.transpose() * P * s.A) / S;
  Vec4 X = -Ac.transpose() * P * Vec4::UnitX();
  CHECK(Gp(0) == doctest::Approx(-Gi_ref).epsilon(1e-7));
  double max_abs = std::abs(Gp(0));
  for (int j = 1; j < 320; ++j) {
    const double ref = s.B.dot(X) / S;
    X = Ac.transpose() * X;
    CHECK(Gp(j) == doctest::Approx(ref).epsilon(1e-6).scale(1e-3 * std::abs(Gp(0))));
    max_abs = std::max(max_abs, std::abs(Gp(j)));
  }
  // Values from this setting (stated for the record; the checks above are the proof):
  // G_i ≈ 618.65, G_x ≈ [72726, 21555, 177.04] (units: 1/(m·s³·sample) etc.).
  CHECK(Gi == doctest::Approx(618.65).epsilon(1e-3));
  CHECK(Gx(0) == doctest::Approx(72726.).epsilon(1e-3));

  // Shape (Kajita 2003, Fig. 6): the preview gain decays within the horizon.
  CHECK(std::abs(Gp(319)) < 0.01 * std::abs(Gp(0)));
  int first_below = -1;
  for (int j = 0; j < 320 && first_below < 0; ++j)
    if (std::abs(Gp(j)) < 0.01 * std::abs(Gp(0)) &&
        (Gp.tail(320 - j).cwiseAbs().maxCoeff() < 0.01 * std::abs(Gp(0))))
      first_below = j;
  MESSAGE("G_p(j) stays below 1% of G_p(1) from j = " << first_below + 1 << " (t = "
          << 0.005 * (first_below + 1) << " s); max |G_p| = " << max_abs);
  CHECK(first_below > 0);
}

TEST_CASE_TEMPLATE("Preview controller: bad configuration gives error values", T, float, double) {
  using legkit::zmp::PreviewConfig;
  using legkit::zmp::PreviewController;
  using legkit::zmp::ZmpError;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  PreviewConfig<T> c;
  c.com_height_m = T(0.35);
  CHECK(PreviewController<T>::create(c).ok());
  for (const T z : {T(0), T(-0.3), nan}) {
    PreviewConfig<T> b = c;
    b.com_height_m = z;
    CHECK(PreviewController<T>::create(b).error() == ZmpError::non_positive_com_height);
  }
  for (const T dt : {T(0), T(-0.005), nan}) {
    PreviewConfig<T> b = c;
    b.dt_s = dt;
    CHECK(PreviewController<T>::create(b).error() == ZmpError::non_positive_sample_time);
  }
  for (const T r : {T(0), T(-1), nan}) {
    PreviewConfig<T> b = c;
    b.weight_jerk = r;
    CHECK(PreviewController<T>::create(b).error() == ZmpError::bad_weights);
  }
  for (const T ps : {T(0), T(-1), nan, T(1e6)}) {
    PreviewConfig<T> b = c;
    b.preview_s = ps;
    CHECK(PreviewController<T>::create(b).error() == ZmpError::bad_horizon);
  }
}
