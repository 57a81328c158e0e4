// One robot in MuJoCo: loads an MJCF document from memory, places the robot
// on the field, applies servo commands (quantised, clamped to the joint
// limits, optionally one frame late) and reads the sensors into the library's
// types (legkit/sensors/readings.hpp): load cells with per-cell offset and
// 10-bit quantisation (thesis §4.2.1), IMU. Ground truth (CoM, feet,
// contacts, fall) for logs and tests.
#pragma once

#include "legkit/sensors/readings.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace legkit::sim {

/// Joint-space vectors of the harness: at most 32 joints, stored inline (no heap).
inline constexpr int max_joints = 32;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_joints, 1>;

/// The load cells' electronics (thesis §4.2.1): 10-bit ADC over the cell's
/// 5 kg range, a cell-specific offset. Offsets drawn once per Simulation from
/// a seeded RNG, uniform in [offset_min, offset_max] counts (assumed: a few
/// per cent of full scale, as after a rough zero adjustment).
struct LoadCellParams {
  double full_scale_N = 5.0 * 9.80665;  ///< thesis §4.2.1: up to 5 kg per cell
  int adc_bits = 10;                    ///< thesis §4.2.1: ATmega8 10-bit ADC
  int offset_min_counts = 5;
  int offset_max_counts = 40;
  std::uint32_t seed = 4211;            ///< fixed: runs are reproducible

  [[nodiscard]] double newton_per_count() const { return full_scale_N / double((1 << adc_bits) - 1); }
};

/// When the harness calls the robot fallen (assumed; well past anything a
/// standing or walking robot does): torso tilt from vertical or torso height
/// as a fraction of its standing height.
struct FallCriteria {
  double max_tilt_rad = 0.8;          ///< about 46°
  double min_height_fraction = 0.6;
};

/// What the harness needs to know about a robot model.
struct RobotDescription {
  std::string name;
  std::string mjcf;                          ///< the whole document, loaded from memory
  std::vector<std::string> joints;           ///< controller order; each has a position actuator
  std::string torso_body;                    ///< the free-floating root body (IMU frame)
  std::array<std::string, 2> foot_bodies;    ///< left, right: bodies whose geoms touch the ground
  std::array<Eigen::Vector3d, 2> p_Foot_sole{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< sole point in the foot body
  /// Touch sensors per foot in legkit::load_cell order; empty names: no load cells.
  std::array<std::array<std::string, 4>, 2> load_cell_sensors{};
  std::string gyro_sensor, accel_sensor;     ///< empty: no IMU sensor (ground truth is used)
  double command_resolution_rad = 0.0;       ///< servo command quantum (0: none)
  /// > 0: each joint's position actuator also damps, kv = 2ζ·√(kp·M₀), M₀ the
  /// joint's diagonal inertia at qpos0 (mjModel::dof_M0): a critically damped
  /// servo for ζ = 1. For models written for MuJoCo's later `dampratio`, which 2.2.2 lacks.
  double servo_damping_ratio = 0.0;
  /// Per joint in `joints` order, N·m: each position actuator's torque bound
  /// (forcerange ±limit); empty: the model's own. For models whose limits sit
  /// in MuJoCo's later joint `actuatorfrcrange`, which 2.2.2 lacks.
  std::vector<double> servo_torque_limits_Nm{};
  LoadCellParams load_cells{};
  FallCriteria fall{};
};

/// Ground truth, world frame (REP-103, z up): for logs and tests only, a real
/// robot has none of it.
struct Truth {
  Eigen::Vector3d p_World_com = Eigen::Vector3d::Zero();     ///< robot CoM
  Eigen::Vector3d p_World_torso = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_World_torso = Eigen::Matrix3d::Identity();
  std::array<Eigen::Vector3d, 2> p_World_sole{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<Eigen::Matrix3d, 2> R_World_sole{Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity()};
  std::array<bool, 2> contact{false, false};                ///< any foot geom touches the floor
  std::array<double, 2> normal_force_N{0.0, 0.0};           ///< summed floor normal force per foot
  double tilt_rad = 0.0;                                    ///< torso z axis from vertical
  bool fallen = false;
};

class Simulation {
 public:
  /// Loads the model; throws std::runtime_error with MuJoCo's message if the
  /// document does not load or names in the description are missing.
  explicit Simulation(RobotDescription description);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  [[nodiscard]] const mjModel* model() const { return m_; }
  [[nodiscard]] mjModel* model() { return m_; }
  [[nodiscard]] mjData* data() { return d_; }
  [[nodiscard]] const mjData* data() const { return d_; }
  [[nodiscard]] const RobotDescription& description() const { return desc_; }
  [[nodiscard]] int dof() const { return static_cast<int>(desc_.joints.size()); }
  [[nodiscard]] double time() const { return d_->time; }
  [[nodiscard]] double timestep() const { return m_->opt.timestep; }
  [[nodiscard]] int torso_body_id() const { return torso_; }

  /// Resets the simulation and sets joint angles (coupled joints follow
  /// their equality), the torso level at (x, y) with yaw, the lowest foot
  /// geom point clearance_m above the floor; targets = q; velocities 0.
  void reset(const JointVector& q, double x = 0.0, double y = 0.0, double yaw = 0.0, double clearance_m = 0.0);

  /// Sets the actuated joints and their coupled partners in qpos only (for
  /// kinematics checks; call mj_kinematics afterwards).
  void set_joint_positions(const JointVector& q);

  /// Servo command: each target quantised to the servo resolution and
  /// clamped to its joint's limits. Non-finite entries must be filtered
  /// before (the harness does); here they keep the previous command.
  void command(const JointVector& q_target);
  [[nodiscard]] const JointVector& commanded() const { return commanded_; }

  /// Servo calibration errors (perturbation tests): each servo holds q + offset
  /// for a command q and reports its position − offset, rad per joint.
  void set_servo_zero_offsets(const JointVector& offsets_rad);
  /// Scales the sliding friction of every geom (floor and robot), e.g. 0.9..1.1.
  void scale_friction(double factor);
  /// Scales every actuated joint's no-load speed (its damping divided by factor).
  void scale_servo_speed(double factor);

  /// One physics step.
  void step();

  /// The sensors as the robot reads them.
  [[nodiscard]] SensorReadings<double> sensors() const;
  /// Per-cell offsets in newtons (legkit::FootContactParams::cell_offset_N).
  [[nodiscard]] const std::array<std::array<double, 4>, 2>& load_cell_offsets_N() const { return offsets_N_; }
  [[nodiscard]] bool has_load_cells() const { return load_adr_[0][0] >= 0; }

  /// Joint angles as the servos report them (quantised) and as they are.
  [[nodiscard]] JointVector joint_positions_measured() const;
  [[nodiscard]] JointVector joint_positions() const;

  [[nodiscard]] Truth truth() const;
  /// Torso height when reset() placed the robot (the fall criterion's reference).
  [[nodiscard]] double standing_height() const { return standing_height_; }

  /// Joint limits in controller order.
  [[nodiscard]] const JointVector& q_lower() const { return q_lower_; }
  [[nodiscard]] const JointVector& q_upper() const { return q_upper_; }

  [[nodiscard]] int body(const char* name) const;  ///< -1 if absent
  [[nodiscard]] int geom(const char* name) const;

 private:
  void lowest_foot_point(double& z) const;

  RobotDescription desc_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int torso_ = -1;
  int floor_geom_ = -1;
  std::array<int, 2> foot_{-1, -1};
  std::vector<int> qadr_, dofadr_, act_;
  struct Coupling { int qadr_dependent, qadr_master; std::array<double, 5> poly; };
  std::vector<Coupling> couplings_;
  std::array<std::array<int, 4>, 2> load_adr_{};
  int gyro_adr_ = -1, accel_adr_ = -1;
  std::array<std::array<double, 4>, 2> offsets_N_{};
  JointVector commanded_, q_lower_, q_upper_, zero_offset_;
  double standing_height_ = 0.0;
};

}  // namespace legkit::sim
