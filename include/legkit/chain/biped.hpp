// Two legs and an upper body on one torso frame: the whole-robot CoM and its
// Jacobians with respect to each leg (thesis §5.2, CoM of the whole robot as
// used for the offline CoM trajectories of §6.3.2).
#pragma once

#include "legkit/chain/center_of_mass.hpp"

namespace legkit {

/// The mass-weighted combination of bodies given in one frame.
template <class Scalar_, std::size_t N>
constexpr Inertial<Scalar_> combine(const std::array<Inertial<Scalar_>, N>& bodies) noexcept {
  Inertial<Scalar_> out{};
  for (const auto& b : bodies) out.mass += b.mass;
  if (out.mass > Scalar_(0))
    for (int a = 0; a < 3; ++a) {
      Scalar_ m{};
      for (const auto& b : bodies) m += b.mass * b.com[static_cast<std::size_t>(a)];
      out.com[static_cast<std::size_t>(a)] = m / out.mass;
    }
  return out;
}

/// Both legs rooted in the torso frame, plus the upper body (torso, arms,
/// head: everything not in a leg chain) as one rigid body in the torso frame.
/// Invariant: total_mass = upper_mass + left.total_mass + right.total_mass.
template <class LegChain_, class Scalar_> struct Biped {
  using Leg = Model<LegChain_, Scalar_>;
  template <class G>
  Biped(const ChainGeometry<LegChain_, G>& left_leg, const ChainGeometry<LegChain_, G>& right_leg,
        const Inertial<G>& upper_body)
      : left(left_leg),
        right(right_leg),
        upper_mass(Scalar_(upper_body.mass)),
        upper_com(Scalar_(upper_body.com[0]), Scalar_(upper_body.com[1]), Scalar_(upper_body.com[2])),
        total_mass(upper_mass + left.total_mass + right.total_mass) {}

  Leg left;
  Leg right;
  Scalar_ upper_mass;
  Vec3<Scalar_> upper_com;
  Scalar_ total_mass;
};

template <class LegChain_, class Scalar_> struct BipedData {
  Data<LegChain_, Scalar_> left{};
  Data<LegChain_, Scalar_> right{};
  Vec3<Scalar_> p_com = Vec3<Scalar_>::Zero();  ///< whole-robot CoM in the torso frame
};

/// Forward kinematics of both legs and the whole-robot CoM in the torso frame.
template <class LegChain_, class Scalar_, class DL, class DR>
const Vec3<Scalar_>& center_of_mass(const Biped<LegChain_, Scalar_>& robot,
                                    BipedData<LegChain_, Scalar_>& data,
                                    const Eigen::MatrixBase<DL>& q_left,
                                    const Eigen::MatrixBase<DR>& q_right) noexcept {
  const Vec3<Scalar_> c_l = center_of_mass(robot.left, data.left, q_left);
  const Vec3<Scalar_> c_r = center_of_mass(robot.right, data.right, q_right);
  // A massless (or invalid, see check() in model_check.hpp) robot gives the torso origin, not NaN.
  const Scalar_ inv_m = robot.total_mass > Scalar_(0) ? Scalar_(1) / robot.total_mass : Scalar_(0);
  data.p_com = (robot.upper_mass * robot.upper_com + robot.left.total_mass * c_l +
                robot.right.total_mass * c_r) * inv_m;
  return data.p_com;
}

/// Jacobians of the whole-robot CoM (torso frame) with respect to each leg's
/// q, from the last center_of_mass(robot, ...) call: each leg's own CoM
/// Jacobian weighted by its share of the total mass.
template <class LegChain_, class Scalar_, class JL, class JR>
void com_jacobian(const Biped<LegChain_, Scalar_>& robot, const BipedData<LegChain_, Scalar_>& data,
                  Eigen::MatrixBase<JL>& Jl, Eigen::MatrixBase<JR>& Jr) noexcept {
  com_jacobian(robot.left, data.left, Jl);
  com_jacobian(robot.right, data.right, Jr);
  const Scalar_ inv_m = robot.total_mass > Scalar_(0) ? Scalar_(1) / robot.total_mass : Scalar_(0);
  Jl *= robot.left.total_mass * inv_m;
  Jr *= robot.right.total_mass * inv_m;
}

}  // namespace legkit
