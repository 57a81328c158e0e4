// The part of a WalkerRobot adaptor (walker_robot.hpp) that is the same on
// every robot: the standing stance it found and the limits it answers the
// walker with. A port derives from it and writes only its leg IK call, its
// stance search and its joint roles (robots/*_walk.hpp).
#pragma once

#include "legkit/core/pose.hpp"
#include "legkit/core/rotation.hpp"
#include "legkit/core/scalar.hpp"
#include "legkit/gait/walker_robot.hpp"

#include <cstddef>

namespace legkit::gait {

template <class Scalar_, int Dof_> class AdaptorState {
 public:
  using Joints = Vec<Scalar_, Dof_>;

  [[nodiscard]] Vec3<Scalar_> neutral_sole(Side s) const noexcept { return sole_[index(s)]; }
  [[nodiscard]] Scalar_ leg_length() const noexcept { return leg_length_; }
  [[nodiscard]] Scalar_ com_height() const noexcept { return com_height_; }
  [[nodiscard]] const Joints& stance() const noexcept { return stance_; }
  [[nodiscard]] const Joints& lower() const noexcept { return lower_; }
  [[nodiscard]] const Joints& upper() const noexcept { return upper_; }

 protected:
  static constexpr std::size_t index(Side s) noexcept { return s == Side::left ? 0 : 1; }
  /// A foot target as the sole's pose in the torso frame: level, turned by its yaw.
  static Pose<Scalar_> sole_pose(const FootTarget<Scalar_>& t) noexcept {
    Pose<Scalar_> X;
    X.p = t.p_TorsoSole;
    X.R = rot_z(t.yaw_rad);
    return X;
  }

  Vec3<Scalar_> sole_[2] = {Vec3<Scalar_>::Zero(), Vec3<Scalar_>::Zero()};  ///< standing, torso frame, m
  Scalar_ leg_length_ = Scalar_(0);  ///< hip to sole standing, m (the pendulum's l)
  Scalar_ com_height_ = Scalar_(0);  ///< CoM above the soles standing, m
  Joints stance_ = Joints::Zero(), lower_ = Joints::Zero(), upper_ = Joints::Zero();  ///< rad
};

}  // namespace legkit::gait
