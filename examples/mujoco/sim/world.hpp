// The world around a robot in the simulation: a RoboCup KidSize-like field
// (6 × 4 m, thesis §8.1 walks over a 6 m field) with carpet friction, a
// light, and optionally the pendulum pusher of thesis §8.3.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>

namespace legkit::sim {

/// The carpet. Values assumed (the thesis does not measure them): sliding
/// friction 0.9, a typical static value for rubber-like soles on needle-felt
/// carpet; torsional 0.01 m and rolling 1e-4 m small; contact time constant
/// 10 ms (critically damped), softer than MuJoCo's hard default, for the pile.
struct FloorParams {
  double length_m = 6.0;  ///< along x
  double width_m = 4.0;   ///< along y
  double friction_slide = 0.9;
  double friction_torsion_m = 0.01;
  double friction_roll_m = 1e-4;
  double solref_time_s = 0.01;
  double solref_damping_ratio = 1.0;
};

/// The pendulum of thesis §8.3: a rod of length_m (pivot to bob centre, its
/// own mass neglected) with a bob of bob_mass_kg. It hangs so that, vertical,
/// the bob's surface touches p_World_impact; it swings along push_dir (unit,
/// horizontal). Released from angle θ its energy at the bottom is
/// m·g·L·(1 − cos θ).
struct PendulumParams {
  double length_m = 1.5;        ///< thesis §8.3
  double bob_mass_kg = 0.25;    ///< thesis §8.3
  double bob_radius_m = 0.03;   ///< assumed (a 250 g steel-and-plastic bob)
  Eigen::Vector3d p_World_impact = Eigen::Vector3d(0.0, 0.07, 0.3);
  Eigen::Vector3d push_dir = Eigen::Vector3d(0.0, -1.0, 0.0);

  [[nodiscard]] Eigen::Vector3d pivot() const;
  /// Hinge axis: positive angles lift the bob against push_dir.
  [[nodiscard]] Eigen::Vector3d axis() const;
};

/// The ball (thesis §7's motions): 60 mm across (thesis §6.5) with the mass
/// of a tennis ball, 57 g (ITF Rules of Tennis, Appendix I: 56.0–59.4 g),
/// hollow (a thin shell: I = ⅔·m·r²). Rolling friction on the carpet assumed
/// (not measured): 2 mm of rolling resistance arm, the order of a ball on
/// needle-felt carpet; sliding friction 0.5 against the carpet and the feet
/// (assumed). Free to roll; placed by the run at (x, y) on the floor.
struct BallParams {
  double radius_m = 0.03;
  double mass_kg = 0.057;
  double friction_slide = 0.5;
  double friction_torsion_m = 0.002;
  double friction_roll_m = 0.002;
  Eigen::Vector2d p_World_xy = Eigen::Vector2d(0.3, 0.0);
};

struct WorldOptions {
  FloorParams floor{};
  std::optional<PendulumParams> pendulum{};
  std::optional<BallParams> ball{};
};

/// Names the harness looks up.
inline constexpr const char* floor_geom_name = "field";
inline constexpr const char* pendulum_joint_name = "pendulum";
inline constexpr const char* pendulum_bob_geom_name = "pendulum_bob";
inline constexpr const char* pendulum_body_name = "pendulum";
inline constexpr const char* ball_body_name = "ball";
inline constexpr const char* ball_geom_name = "ball";

/// Geoms of the robot collide with the floor (and the pendulum) but not with
/// each other: robot geoms use contype 2, conaffinity 1; world geoms 1, 1.
inline constexpr int robot_contype = 2;
inline constexpr int robot_conaffinity = 1;

/// The MJCF elements to put inside <worldbody> (floor, light, pendulum).
std::string world_body_mjcf(const WorldOptions& options);
/// The <asset> children the world uses (field texture and material).
std::string world_asset_mjcf();

}  // namespace legkit::sim
