// Whole-body poses of the FUmanoid through the library's IK: leg joint
// angles for sole poses in the torso frame, and the torso placement that puts
// the whole-robot CoM over a ground point (statically, as in thesis §6.3.2's
// CoM shift), feet fixed on the ground, torso level.
// Uses the library's geometric leg IK (ik/fumanoid_leg_ik.hpp, thesis §5.1:
// HIP_PITCH and FOOT_PITCH held at 0, the parallelograms keep the sole level).
#pragma once

#include "fumanoid_model.hpp"
#include "simulation.hpp"

#include "legkit/chain/biped.hpp"
#include "legkit/ik/fumanoid_leg_ik.hpp"
#include "legkit/robots/fumanoid.hpp"

namespace legkit::sim {

class FumanoidPoser {
 public:
  using LegQ = Vec<double, fumanoid::LEG_DOF>;

  explicit FumanoidPoser(const fumanoid::RobotGeometry<double>& geometry = {});

  /// Leg angles for a level sole at p_Torso_sole (torso frame), no yaw.
  /// Returns false (q unchanged) if the IK reports no exact solution.
  bool leg(fumanoid::Side side, const Vec3<double>& p_Torso_sole, LegQ& q);

  /// The 21-joint vector (arms and head at 0) from the two legs.
  [[nodiscard]] static JointVector whole_body(const LegQ& q_left, const LegQ& q_right);

  /// Whole-robot CoM in the torso frame (library FK, arms and head at 0).
  [[nodiscard]] Vec3<double> com_torso(const LegQ& q_left, const LegQ& q_right);

  /// A static pose: feet at p_World_sole (level), torso level at height
  /// torso_height_m above the ground; the torso's horizontal position is
  /// solved so that the CoM's ground projection is com_xy. Returns false if
  /// the IK fails. The last legs' solution is kept in q_left, q_right.
  bool pose_over(const std::array<Vec3<double>, 2>& p_World_sole, const Eigen::Vector2d& com_xy,
                 double torso_height_m, JointVector& q, Vec3<double>& p_World_torso);

  /// The sole's pose in the torso frame for leg angles q (library FK).
  [[nodiscard]] Pose<double> X_Torso_sole(fumanoid::Side side, const LegQ& q);

  /// The nominal stance through the IK: soles straight under the hips,
  /// fumanoid::stance_height() below the torso.
  [[nodiscard]] JointVector stance();
  [[nodiscard]] const fumanoid::RobotGeometry<double>& geometry() const { return geometry_; }
  /// Where the soles are in the nominal stance, torso frame.
  [[nodiscard]] Vec3<double> p_Torso_sole_nominal(fumanoid::Side side) const;

  LegQ q_left = LegQ::Zero(), q_right = LegQ::Zero();  ///< the last solution

 private:
  fumanoid::RobotGeometry<double> geometry_;
  fumanoid::LegIk<double> ik_left_, ik_right_;
  Biped<fumanoid::LegChain, double> robot_;
  BipedData<fumanoid::LegChain, double> robot_data_{};
};

}  // namespace legkit::sim
