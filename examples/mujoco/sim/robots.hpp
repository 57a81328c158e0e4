// The two robots the harness knows: the FUmanoid (generated from the
// library's geometry, fumanoid_model.hpp) and the ROBOTIS OP3 (MuJoCo
// Menagerie model, embedded at build time, examples/mujoco/models/).
#pragma once

#include "fumanoid_model.hpp"
#include "simulation.hpp"

namespace legkit::sim {

RobotDescription fumanoid_description(const fumanoid::RobotGeometry<double>& geometry = {},
                                      const FumanoidModelOptions& options = {});

/// Joint order of the OP3 controller vector: left leg (hip yaw, roll, pitch,
/// knee, ankle pitch, roll), right leg, then arms and head as in the MJCF.
inline constexpr int op3_dof = 20;
std::array<std::string, op3_dof> op3_joint_names();

/// The OP3 as shipped (op3_nomesh.xml, Apache-2.0, see models/README.md)
/// with the world added: floor, light, optional pendulum.
RobotDescription op3_description(const WorldOptions& world = {});
/// The embedded MJCF text, unchanged.
const char* op3_nomesh_xml();

}  // namespace legkit::sim
