// legkit: kinematics and gait generation for small humanoid robots.
// The umbrella header: every public header, by area (README, "API").
#pragma once

// core
#include "legkit/core/policy_status.hpp"
#include "legkit/core/pose.hpp"
#include "legkit/core/ranked.hpp"
#include "legkit/core/rotation.hpp"
#include "legkit/core/scalar.hpp"
#include "legkit/core/small_linear.hpp"
#include "legkit/core/static_for.hpp"

// chain
#include "legkit/chain/biped.hpp"
#include "legkit/chain/center_of_mass.hpp"
#include "legkit/chain/chain.hpp"
#include "legkit/chain/forward_kinematics.hpp"
#include "legkit/chain/geometry.hpp"
#include "legkit/chain/humanoid.hpp"
#include "legkit/chain/ik_tasks.hpp"
#include "legkit/chain/jacobian.hpp"
#include "legkit/chain/joint_kinds.hpp"
#include "legkit/chain/model.hpp"
#include "legkit/chain/model_check.hpp"
#include "legkit/chain/numeric_ik.hpp"
#include "legkit/chain/origin.hpp"

// ik
#include "legkit/ik/fumanoid_leg_ik.hpp"
#include "legkit/ik/leg_ik.hpp"
#include "legkit/ik/leg_ik_family.hpp"
#include "legkit/ik/leg_ik_fumanoid.hpp"
#include "legkit/ik/leg_ik_result.hpp"
#include "legkit/ik/leg_ik_six_dof.hpp"
#include "legkit/ik/newton_refine.hpp"
#include "legkit/ik/paden_kahan.hpp"
#include "legkit/ik/six_dof_leg_ik.hpp"

// control
#include "legkit/control/controller.hpp"
#include "legkit/control/pid.hpp"

// filter
#include "legkit/filter/command_filter.hpp"
#include "legkit/filter/exponential_smoothing.hpp"
#include "legkit/filter/kalman_command_filter.hpp"
#include "legkit/filter/moving_average.hpp"
#include "legkit/filter/unit_map.hpp"
#include "legkit/filter/walk_command.hpp"

// limit
#include "legkit/limit/box_limiter.hpp"
#include "legkit/limit/half_ellipsoids_limiter.hpp"
#include "legkit/limit/octahedron_limiter.hpp"
#include "legkit/limit/ray_limiter.hpp"
#include "legkit/limit/speed_limiter.hpp"

// sensors
#include "legkit/sensors/center_of_pressure.hpp"
#include "legkit/sensors/fall_detector.hpp"
#include "legkit/sensors/foot_contact.hpp"
#include "legkit/sensors/readings.hpp"
#include "legkit/sensors/tilt_estimator.hpp"

// zmp
#include "legkit/zmp/com_trajectory.hpp"
#include "legkit/zmp/dare.hpp"
#include "legkit/zmp/lipm.hpp"
#include "legkit/zmp/preview_controller.hpp"
#include "legkit/zmp/zmp_error.hpp"
#include "legkit/zmp/zmp_reference.hpp"

// gait
#include "legkit/gait/adaptor_state.hpp"
#include "legkit/gait/attitude.hpp"
#include "legkit/gait/contact_sensing.hpp"
#include "legkit/gait/dribble.hpp"
#include "legkit/gait/events.hpp"
#include "legkit/gait/footstep.hpp"
#include "legkit/gait/frame_clock.hpp"
#include "legkit/gait/height.hpp"
#include "legkit/gait/kick.hpp"
#include "legkit/gait/lateral.hpp"
#include "legkit/gait/lift.hpp"
#include "legkit/gait/motion_queue.hpp"
#include "legkit/gait/odometry.hpp"
#include "legkit/gait/phase_clock.hpp"
#include "legkit/gait/preview_sway.hpp"
#include "legkit/gait/sagittal.hpp"
#include "legkit/gait/stance.hpp"
#include "legkit/gait/stabilizer.hpp"
#include "legkit/gait/step_plan.hpp"
#include "legkit/gait/step_sync.hpp"
#include "legkit/gait/turn.hpp"
#include "legkit/gait/walker.hpp"
#include "legkit/gait/walker_params.hpp"
#include "legkit/gait/walker_policies.hpp"
#include "legkit/gait/walker_robot.hpp"
#include "legkit/gait/weight_shift.hpp"

// stabilize
#include "legkit/stabilize/ankle_strategy.hpp"
#include "legkit/stabilize/arm_swing.hpp"
#include "legkit/stabilize/capture_point.hpp"
#include "legkit/stabilize/gyro_feedback.hpp"
#include "legkit/stabilize/hip_strategy.hpp"
#include "legkit/stabilize/sagittal_ankle_strategy.hpp"
#include "legkit/stabilize/stabilizer_status.hpp"
#include "legkit/stabilize/stabilizer_sum.hpp"
#include "legkit/stabilize/support_foot_load.hpp"
#include "legkit/stabilize/tilt_reduction.hpp"
#include "legkit/stabilize/v_foot_placement.hpp"

// robots
#include "legkit/robots/fumanoid.hpp"
#include "legkit/robots/fumanoid_walk.hpp"
#include "legkit/robots/op3.hpp"
#include "legkit/robots/op3_walk.hpp"
#include "legkit/robots/servo_units.hpp"
#include "legkit/robots/unitree_g1.hpp"
#include "legkit/robots/unitree_g1_walk.hpp"
