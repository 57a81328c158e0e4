// Tasks for the numeric IK (thesis §5.2): each gives an error (target minus
// current) and its Jacobian at the frames of the last forward kinematics.
// A task type models IkTask; several are stacked by solve_ik().
#pragma once

#include "legkit/chain/center_of_mass.hpp"
#include "legkit/chain/jacobian.hpp"

#include <concepts>

namespace legkit {

/// Error split for the convergence test: metres and radians.
template <class Scalar_> struct TaskError {
  Scalar_ position{};
  Scalar_ rotation{};
};

/// A task: `rows` error rows; evaluate() writes the weighted error e and the
/// weighted Jacobian J (so that J·dq ≈ e) and returns the unweighted error.
template <class T, class Model_, class Data_>
concept IkTask = requires(const T& t, const Model_& m, Data_& d,
                          Mat<typename Model_::Scalar, T::rows, 1>& e,
                          Mat<typename Model_::Scalar, T::rows, Model_::dof>& J) {
  { T::rows } -> std::convertible_to<int>;
  { t.evaluate(m, d, e, J) } -> std::same_as<TaskError<typename Model_::Scalar>>;
};

/// The tip frame's pose X_BaseTip (position and orientation).
template <class Scalar_> struct PoseTask {
  static constexpr int rows = 6;
  Pose<Scalar_> X_target{};
  Scalar_ weight_position = Scalar_(1);
  Scalar_ weight_rotation = Scalar_(0.1);  ///< m/rad: 1 rad counts like 10 cm; assumed, leg-sized

  template <class M, class D, class E, class J>
  TaskError<Scalar_> evaluate(const M&, D& data, E& e, J& Jt) const noexcept {
    const Pose<Scalar_>& X = data.X_BaseTip();
    Mat<Scalar_, 6, M::dof> J6;
    tip_jacobian(data, J6);
    const Vec3<Scalar_> e_p = X_target.p - X.p;
    const Vec3<Scalar_> e_r = rotation_error(X_target.R, X.R);
    for (int r = 0; r < 3; ++r) {  // weighted rows (element by element: cheap to compile)
      e(r) = weight_position * e_p(r);
      e(3 + r) = weight_rotation * e_r(r);
      for (int k = 0; k < M::dof; ++k) {
        Jt(r, k) = weight_position * J6(r, k);
        Jt(3 + r, k) = weight_rotation * J6(3 + r, k);
      }
    }
    return {e_p.norm(), e_r.norm()};
  }
};

/// The tip frame's origin only.
template <class Scalar_> struct PositionTask {
  static constexpr int rows = 3;
  Vec3<Scalar_> p_target = Vec3<Scalar_>::Zero();
  Scalar_ weight = Scalar_(1);

  template <class M, class D, class E, class J>
  TaskError<Scalar_> evaluate(const M&, D& data, E& e, J& Jt) const noexcept {
    Mat<Scalar_, 6, M::dof> J6;
    tip_jacobian(data, J6);
    const Vec3<Scalar_> e_p = p_target - data.X_BaseTip().p;
    for (int r = 0; r < 3; ++r) {
      e(r) = weight * e_p(r);
      for (int k = 0; k < M::dof; ++k) Jt(r, k) = weight * J6(r, k);
    }
    return {e_p.norm(), Scalar_(0)};
  }
};

/// The chain's centre of mass (base body included), in the base frame.
template <class Scalar_> struct ComTask {
  static constexpr int rows = 3;
  Vec3<Scalar_> p_target = Vec3<Scalar_>::Zero();
  Scalar_ weight = Scalar_(1);

  template <class M, class D, class E, class J>
  TaskError<Scalar_> evaluate(const M& model, D& data, E& e, J& Jt) const noexcept {
    center_of_mass(model, data);
    com_jacobian(model, data, Jt);
    const Vec3<Scalar_> e_p = p_target - data.p_com;
    e = weight * e_p;
    Jt *= weight;
    return {e_p.norm(), Scalar_(0)};
  }
};

}  // namespace legkit
