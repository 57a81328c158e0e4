// Dynamixel position-servo model for the simulation (thesis §4.1, Table 4.1):
// stall torque, no-load speed, P gain from the compliance slope, command
// quantisation. Part of the MuJoCo harness (examples/mujoco), not the library.
#pragma once

#include "legkit/robots/servo_units.hpp"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numbers>

namespace legkit::sim {

/// One servo type. The servo is modelled as a DC motor behind a P position
/// loop: torque = clamp(kp·(target − q), ±stall) − damping·q̇ with
/// damping = stall / no_load_speed, so the torque envelope is the motor's
/// line τ = τ_stall·(1 − ω/ω_0): the joint reaches ω_0 unloaded and no more.
/// In MJCF: a <position> actuator (kp, forcerange ±stall) plus joint damping.
struct ServoParams {
  double stall_torque_Nm;     ///< thesis Table 4.1
  double no_load_speed_rad_s; ///< thesis Table 4.1
  double compliance_slope_rad;///< error at which the P loop saturates (kp = stall / slope)
  double armature_kg_m2;      ///< reflected rotor inertia
  double frictionloss_Nm;     ///< gearbox dry friction
  double resolution_rad;      ///< command quantum

  [[nodiscard]] double kp_Nm_rad() const noexcept { return stall_torque_Nm / compliance_slope_rad; }
  [[nodiscard]] double damping_Nms_rad() const noexcept { return stall_torque_Nm / no_load_speed_rad_s; }
};

/// One tick of a position register, rad (its inverse ticks per radian).
constexpr double tick_rad(const DynamixelResolution<double>& r) noexcept { return 1.0 / r.ticks_per_radian; }
/// Dynamixel Protocol 1.0 (RX-64, RX-28): one tick of the library's
/// dynamixel::protocol1() register, 0..1023 over 300° (300°/1023, 0.29°).
inline constexpr double dynamixel_p1_resolution_rad = tick_rad(dynamixel::protocol1<double>());
/// Dynamixel Protocol 2.0 (X series, the OP3's XM430): dynamixel::protocol2(), 4096 ticks a turn.
inline constexpr double dynamixel_p2_resolution_rad = tick_rad(dynamixel::protocol2<double>());
/// RX series factory compliance slope, 32 steps (RX-28/RX-64 manuals v1.10, thesis refs [40, 41]).
inline constexpr double rx_compliance_slope_rad = 32.0 * tick_rad(dynamixel::rx28<double>());
/// Leg setting, 8 steps (2.3°): assumed, as a team stiffens its leg servos.
/// With the factory 32 the simulated robot cannot hold its CoM over one foot
/// (hip and foot roll yield under the load and it tips over the sole's edge).
inline constexpr double rx_leg_compliance_slope_rad = 8.0 * tick_rad(dynamixel::rx64<double>());

/// RX-64 (legs). Torque and speed: midpoints of thesis Table 4.1
/// (5.0–7.5 N·m, 5.5–6.6 rad/s over 12–18.5 V). Armature: assumed, order of
/// a small coreless rotor (~9e-8 kg·m²) times the 1:200 gear ratio squared.
/// Friction loss: assumed. Compliance slope: the leg setting above.
constexpr ServoParams rx64() noexcept {
  return {6.25, 6.05, rx_leg_compliance_slope_rad, 3.5e-3, 0.03, tick_rad(dynamixel::rx64<double>())};
}

/// RX-28 (arms, head). Midpoints of thesis Table 4.1 (2.8–3.7 N·m,
/// 6.2–8.3 rad/s); armature assumed as for rx64() with a smaller rotor (1:193).
constexpr ServoParams rx28() noexcept {
  return {3.25, 7.25, rx_compliance_slope_rad, 1.5e-3, 0.02, tick_rad(dynamixel::rx28<double>())};
}

/// The servo's position register for a command quantum (rad per tick), centred
/// at q = 0: the library's register with that tick (legkit/robots/servo_units.hpp:
/// Protocol 1.0 or 2.0); any other quantum gets a full-turn register (assumed).
inline ServoJoint<double> servo_joint(double resolution_rad) noexcept {
  ServoJoint<double> j;
  const auto ticks = static_cast<std::int32_t>(std::lround(2.0 * std::numbers::pi / resolution_rad));
  j.resolution = {1.0 / resolution_rad, ticks / 2, 0, ticks - 1};
  for (const DynamixelResolution<double>& r : {dynamixel::protocol1<double>(), dynamixel::protocol2<double>()})
    if (std::abs(resolution_rad * r.ticks_per_radian - 1.0) < 1e-9) j.resolution = r;
  j.lower = j.resolution.lowest;
  j.upper = j.resolution.highest;
  return j;
}

/// The commanded angle as the servo receives it: the nearest whole tick
/// (through legkit::to_position, so also clamped to the servo's range).
inline double quantise(double q_rad, double resolution_rad) noexcept {
  if (!(resolution_rad > 0.0)) return q_rad;
  const ServoJoint<double> j = servo_joint(resolution_rad);
  return to_radians(j, to_position(j, q_rad).position);
}

}  // namespace legkit::sim
