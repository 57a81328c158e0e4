// Reference derivatives for the Jacobian tests: central finite differences of
// FK/CoM, and exact derivatives through Eigen's AutoDiffScalar.
#pragma once

#include "legkit/chain/center_of_mass.hpp"

#include <unsupported/Eigen/AutoDiff>

namespace legkit::testing {

/// Angular velocity column from dR/dq: [w]x = dR·Rᵀ.
template <class S> Vec3<S> omega_from(const Mat3<S>& dR, const Mat3<S>& R) {
  const Mat3<S> W = dR * R.transpose();
  return Vec3<S>(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / S(2);
}

/// Central differences of f(q) column by column, step h: column k is
/// column(f(q + h e_k), f(q − h e_k)), each f value a structure of the caller's.
template <int Rows, int N, class S, class F, class Column>
Mat<S, Rows, N> central_differences(const Vec<S, N>& q, S h, F f, Column column) {
  Mat<S, Rows, N> J;
  for (int k = 0; k < N; ++k) {
    Vec<S, N> qp = q, qm = q;
    qp(k) += h;
    qm(k) -= h;
    J.col(k) = column(f(qp), f(qm)) / (S(2) * h);
  }
  return J;
}

/// Central differences of the tip pose: 6×N, rows [linear; angular].
template <class Chain_, class S>
Mat<S, 6, Chain_::dof> fd_tip_jacobian(const Model<Chain_, S>& model, const Vec<S, Chain_::dof>& q, S h) {
  Data<Chain_, S> d;
  const Mat3<S> R = forward_kinematics(model, d, q).R;
  return central_differences<6>(
      q, h, [&](const Vec<S, Chain_::dof>& x) { return forward_kinematics(model, d, x); },
      [&](const Pose<S>& Xp, const Pose<S>& Xm) {
        Vec<S, 6> c;
        c.template head<3>() = Xp.p - Xm.p;
        c.template tail<3>() = omega_from<S>(Xp.R - Xm.R, R);
        return c;
      });
}

template <class Chain_, class S>
Mat<S, 3, Chain_::dof> fd_com_jacobian(const Model<Chain_, S>& model, const Vec<S, Chain_::dof>& q, S h) {
  Data<Chain_, S> d;
  return central_differences<3>(
      q, h, [&](const Vec<S, Chain_::dof>& x) { return center_of_mass(model, d, x); },
      [](const Vec3<S>& cp, const Vec3<S>& cm) { return Vec3<S>(cp - cm); });
}

template <int N> using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

/// Exact tip Jacobian and CoM Jacobian through an autodiff model.
template <class Chain_> struct AutodiffReference {
  static constexpr int N = Chain_::dof;
  Model<Chain_, AD<N>> model;
  explicit AutodiffReference(const ChainGeometry<Chain_, double>& g) : model(g) {}

  void evaluate(const Vec<double, N>& q, Mat<double, 6, N>& J_tip, Mat<double, 3, N>& J_com) {
    Data<Chain_, AD<N>> d;
    Vec<AD<N>, N> qa;
    for (int k = 0; k < N; ++k) qa(k) = AD<N>(q(k), N, k);
    const Pose<AD<N>> X = forward_kinematics(model, d, qa);
    const Vec3<AD<N>> c = center_of_mass(model, d);
    Mat3<double> R;
    for (int r = 0; r < 3; ++r)
      for (int s = 0; s < 3; ++s) R(r, s) = X.R(r, s).value();
    for (int k = 0; k < N; ++k) {
      Mat3<double> dR;
      for (int r = 0; r < 3; ++r) {
        J_tip(r, k) = X.p(r).derivatives()(k);
        J_com(r, k) = c(r).derivatives()(k);
        for (int s = 0; s < 3; ++s) dR(r, s) = X.R(r, s).derivatives()(k);
      }
      J_tip.col(k).template tail<3>() = omega_from<double>(dR, R);
    }
  }
};

}  // namespace legkit::testing
