// Raw sensor readings of one walker frame as plain aggregates: four load cells
// per foot (thesis §4.2.1) and an IMU.
// A simulation harness or the robot's driver fills one SensorReadings per frame.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>

namespace legkit {

/// Index of a load cell within a foot. The order is fixed: back-left,
/// back-right, front-left, front-right ("left" = +y of the foot frame).
namespace load_cell {
inline constexpr std::size_t back_left = 0;
inline constexpr std::size_t back_right = 1;
inline constexpr std::size_t front_left = 2;
inline constexpr std::size_t front_right = 3;
inline constexpr std::size_t count = 4;
}  // namespace load_cell

/// The four load-cell readings of one foot, in cell order (see load_cell),
/// newtons of normal load on the sole (positive = pressing on the ground).
/// Real cells carry a cell-specific offset and saturate (thesis §4.2.1); the
/// readings are as measured, offsets are removed by the consumers' parameters.
/// Any unit common to all cells works for contact detection and centre of
/// pressure, as long as the consumers' parameters use the same unit.
template <class Scalar_>
struct FootLoadCells {
  std::array<Scalar_, load_cell::count> load_N{};
};

/// Where a foot's cells sit: x, y in the foot frame, metres, per cell order.
/// Foot frame (REP-103): origin on the sole below the ankle (FOOT_ROLL) axis,
/// x forward, y left, z up, fixed to the foot.
/// Default: a rectangle of 0.10 m × 0.06 m centred on the origin (assumed;
/// the thesis gives no foot dimensions, measure on the robot).
template <class Scalar_>
struct FootCellLayout {
  std::array<Eigen::Matrix<Scalar_, 2, 1>, load_cell::count> p_Foot_cell_m{
      Eigen::Matrix<Scalar_, 2, 1>(Scalar_(-0.05), Scalar_(0.03)),
      Eigen::Matrix<Scalar_, 2, 1>(Scalar_(-0.05), Scalar_(-0.03)),
      Eigen::Matrix<Scalar_, 2, 1>(Scalar_(0.05), Scalar_(0.03)),
      Eigen::Matrix<Scalar_, 2, 1>(Scalar_(0.05), Scalar_(-0.03))};
};

/// IMU reading, torso (IMU) frame, REP-103: x forward, y left, z up.
/// roll_rad / pitch_rad: attitude of the torso with respect to gravity
/// (roll about x, then pitch about y; positive roll = leaning right, i.e. the
/// top moving towards −y; positive pitch = leaning forward). An IMU without an
/// attitude estimate (the FUmanoid's: 3 accelerations, roll and pitch rates)
/// can fill them with legkit::tilt_from_accelerometer() (fall_detector.hpp).
template <class Scalar_>
struct ImuReading {
  /// Angular velocity of the torso in the torso frame, rad/s (x: roll rate, y: pitch rate).
  Eigen::Matrix<Scalar_, 3, 1> gyro_rad_s = Eigen::Matrix<Scalar_, 3, 1>::Zero();
  /// Specific force (accelerometer) in the torso frame, m/s²; (0, 0, +9.81) upright at rest.
  Eigen::Matrix<Scalar_, 3, 1> accel_m_s2 = Eigen::Matrix<Scalar_, 3, 1>::Zero();
  Scalar_ roll_rad = Scalar_(0);
  Scalar_ pitch_rad = Scalar_(0);
};

/// Everything one walker frame reads. time_s is the frame's time, sampled once
/// (thesis §6.1.3); double so that it keeps sub-millisecond resolution over a
/// whole match even when Scalar_ is float.
template <class Scalar_>
struct SensorReadings {
  double time_s = 0.0;
  FootLoadCells<Scalar_> left_foot{};
  FootLoadCells<Scalar_> right_foot{};
  ImuReading<Scalar_> imu{};
};

}  // namespace legkit
