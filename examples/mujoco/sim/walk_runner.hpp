// Walking in MuJoCo with the library's walker (legkit/gait/walker.hpp): one
// run of the FUmanoid, the OP3 or the Unitree G1 — a behaviour sending commands at 20 Hz
// (thesis §6.4.1), the walker once per frame on the robot's sensors, seeded
// perturbations — measured the way the thesis measured its robot (§8):
// distance until a fall or the field's edge, time, speed, drift, step timing.
#pragma once

#include "harness.hpp"
#include "recorder.hpp"
#include "world.hpp"

#include "legkit/gait/dribble.hpp"
#include "legkit/gait/walker_params.hpp"
#include "legkit/stabilize/ankle_strategy.hpp"
#include "legkit/stabilize/arm_swing.hpp"
#include "legkit/stabilize/capture_point.hpp"
#include "legkit/stabilize/gyro_feedback.hpp"
#include "legkit/stabilize/hip_strategy.hpp"
#include "legkit/stabilize/sagittal_ankle_strategy.hpp"
#include "legkit/stabilize/tilt_reduction.hpp"
#include "legkit/stabilize/v_foot_placement.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace legkit::sim {

enum class WalkRobot { fumanoid, op3, g1 };
const char* to_string(WalkRobot r);

/// The weight-shift policy of the run (gait/weight_shift.hpp).
enum class WeightShiftKind { lipm, sine, preview };  ///< preview: gait/preview_sway.hpp
const char* to_string(WeightShiftKind k);

/// Seeded perturbations of a run (the straight-walk test): each servo's zero
/// off by a whole number of ticks in [−n, n], the friction scaled by a
/// factor in [1 − r, 1 + r], the start yaw in [−a, a].
struct Perturbations {
  bool enabled = false;
  std::uint32_t seed = 1;
  int zero_offset_ticks = 1;
  double friction_rel = 0.1;
  double yaw_deg = 2.0;
  std::vector<int> offset_joints{};  ///< joints whose servos are off (empty: all)
  double fixed_offset_rad = 0.0;     ///< if not 0: offset_joints' zeros off by exactly this (a calibration error)
};

/// The stabilisers of a run (legkit/stabilize/), summed in the walker's slot;
/// a member switched off contributes nothing. The runner fills in what it
/// knows of the robot: the cells' offsets and layout, the leg length and CoM height.
struct StabilizerSetup {
  bool ankle = false, hip = false, tilt = false, arms = false, v_feet = false, capture = false;
  bool sagittal_ankle = false;
  bool gyro = false;  ///< gyro feedback (off: its gains 0)
  stabilize::AnkleStrategyParams<double> ankle_params{};
  stabilize::SagittalAnkleParams<double> sagittal_params{};
  stabilize::HipStrategyParams<double> hip_params{};
  stabilize::TiltReductionParams<double> tilt_params{};
  stabilize::ArmSwingParams<double> arm_params{};
  stabilize::VFootPlacementParams<double> v_params{};
  stabilize::CapturePointParams<double> capture_params{};
  stabilize::GyroFeedbackParams<double> gyro_params{};
};

/// One push of the pendulum (thesis §8.3): the model gets the pendulum, held
/// at its release angle until release_time_s.
struct PushSetup {
  PendulumParams pendulum{};
  double release_angle_rad = 0.0;
  double release_time_s = 0.0;
};

/// What a behaviour sees and sends (no ground truth: a robot's behaviour has none).
struct WalkControl {
  double time_s = 0.0;
  gait::WalkerState state = gait::WalkerState::standing;
  std::uint32_t steps = 0;
  gait::Odometry<double> odometry{};
  std::optional<WalkCommand<double>> command{};  ///< set: sent to the walker's filter
  bool start = false;                            ///< set: walker.start()
  bool stop = false;                             ///< set: walker.stop()
  bool end_run = false;                          ///< set: the run ends after this frame
  // Motions from walking (thesis §7; legkit/gait/footstep.hpp, kick.hpp).
  /// The ball's centre in the torso frame (x, y), when the world has one:
  /// ground truth standing in for the robot's vision.
  std::optional<Eigen::Vector2d> ball_torso{};
  std::size_t footsteps_queued = 0;                  ///< in the walker's queue
  std::vector<gait::Footstep<double>> footsteps{};   ///< set: pushed in order (push_footstep)
  std::optional<Eigen::Vector3d> positioning{};      ///< set: positioning_step(x, y, yaw)
  std::optional<gait::KickRequest<double>> kick{};   ///< set: kick(request)
  std::optional<gait::DribbleParams<double>> dribble{};  ///< set: dribble(params)
  bool stop_dribble = false;                             ///< set: stop_dribble()
  // The answers to this call's requests.
  std::vector<gait::FootstepStatus> footstep_status{};
  gait::PositioningResult<double> positioning_result{};
  gait::KickResult<double> kick_result{};
  gait::DribbleStatus dribble_status = gait::DribbleStatus::ok;
};
using Behaviour = std::function<void(WalkControl&)>;

/// The walker's parameters for a robot (each robot at its own: README table).
gait::WalkerParams<double> walk_params(WalkRobot r);
/// A robot's gyro feedback (the G1's stabiliser, robots/unitree_g1_walk.hpp); none for the others.
std::optional<stabilize::GyroFeedbackParams<double>> gyro_feedback(WalkRobot r);

struct WalkSetup {
  WalkRobot robot = WalkRobot::fumanoid;
  gait::WalkerParams<double> params = walk_params(WalkRobot::fumanoid);
  WeightShiftKind weight_shift = WeightShiftKind::lipm;
  double sine_sway_m = 0.01;   ///< amplitude of WeightShiftKind::sine
  double lipm_gain = 1.0;      ///< LipmSway::gain
  Behaviour behaviour{};       ///< called at behaviour_rate_hz from the first walker frame on
  double behaviour_rate_hz = 20.0;  ///< thesis §6.4.1: about 20 commands a second
  double duration_s = 30.0;    ///< at most
  double start_x_m = 0.0, start_y_m = 0.0, start_yaw_rad = 0.0;
  std::optional<double> finish_x_m{};  ///< end the run when the torso passes this x
  bool stop_at_field_edge = true;      ///< end the run when the torso leaves the field
  Perturbations perturb{};
  std::optional<StabilizerSetup> stabilizer{};  ///< none: the DefaultPolicies' NoStabilizer
  /// The gyro feedback as the only stabiliser (G1 only, LIPM sway, `stabilizer` unset; run_walk throws otherwise).
  std::optional<stabilize::GyroFeedbackParams<double>> gyro{};
  std::optional<PushSetup> push{};              ///< the pendulum pusher (FUmanoid only)
  double servo_speed_scale = 1.0;
  bool command_delay = false;  ///< every command one frame late (bus latency)
  double frame_rate_hz = 100.0;
  double settle_s = 0.2;       ///< the robot settles on its stance before the walker's first frame
  std::optional<BallParams> ball{};  ///< a ball on the field (world.hpp), FUmanoid only
  bool keep_log = false;
  std::string csv_path{};      ///< the harness' per-frame CSV (empty: none)
  /// Offscreen recording (recorder.hpp): set render.dir (and a render.name
  /// per run) to get PNG frames, an MP4 and an animation; off by default.
  RenderOptions render{};
};

/// One frame of a run, for plots (world frame, ground truth and the walker's view).
struct WalkLogRow {
  double t = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), torso = Eigen::Vector3d::Zero();
  Eigen::Matrix3d torso_R = Eigen::Matrix3d::Identity();
  std::array<Eigen::Vector3d, 2> sole{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<bool, 2> contact{false, false};
  std::array<double, 2> load_N{0.0, 0.0};
  std::array<std::optional<Eigen::Vector2d>, 2> cop_world{};  ///< from the load cells, where the foot is loaded
  gait::WalkerState state = gait::WalkerState::standing;
  int swing = 0;
  double step_progress = 0.0;
  std::vector<double> q_target, q;
  std::optional<Eigen::Vector3d> ball{};
};

/// One completed step: the placement the walker planned (its event) and the
/// one the feet reached (ground truth at the event, footstep.hpp's convention).
struct StepRecord {
  double t = 0.0;
  Side side = Side::left;
  gait::StepSource source = gait::StepSource::command;
  std::uint32_t footstep_id = 0;
  gait::Footstep<double> planned{}, placed{};
  Eigen::Vector3d swing_world = Eigen::Vector3d::Zero(), support_world = Eigen::Vector3d::Zero();  ///< soles: x, y, yaw
  Eigen::Vector2d neutral = Eigen::Vector2d::Zero();  ///< the neutral spacing (swing − support), torso frame
};

struct WalkResult {
  bool fell = false;
  double fall_time_s = 0.0;
  bool left_field = false;
  bool finished = false;        ///< passed finish_x_m
  double end_time_s = 0.0;      ///< simulated time when the run ended
  double walk_start_s = -1.0;   ///< when the behaviour's first start() reached the walker
  Eigen::Vector3d p_start = Eigen::Vector3d::Zero(), p_end = Eigen::Vector3d::Zero();  ///< torso
  double yaw_start = 0.0, yaw_end = 0.0;
  double distance_m = 0.0;       ///< along the start heading
  double lateral_drift_m = 0.0;  ///< across it
  double yaw_drift_rad = 0.0;
  double mean_speed_m_s = 0.0;   ///< distance over the time from start() to the end
  double cruise_speed_m_s = 0.0; ///< over the part after the first metre
  int steps = 0;
  std::array<int, 5> timing{};   ///< completed steps by gait::ImpactTiming
  double impact_error_mean_abs_s = 0.0;  ///< over on-time, early and late impacts
  double impact_error_max_abs_s = 0.0;
  /// Signed mean (late > 0) over the same impacts, by the landing foot (Side):
  /// a crooked robot lands one foot late (thesis §6.5.4).
  std::array<double, 2> impact_error_mean_s{};
  int ik_clamped_frames = 0, rejected_targets = 0, degraded_frames = 0;
  double real_time_factor = 0.0;
  bool walker_fallen = false;    ///< the walker's fall detector fired
  double walker_fallen_s = 0.0;
  bool push_hit = false;         ///< the pendulum touched the robot (PushSetup)
  double push_energy_J = 0.0, push_time_s = 0.0;
  gait::Odometry<double> odometry{};
  std::vector<WalkLogRow> log{};
  RenderResult render{};         ///< status off unless WalkSetup::render.dir was set
  std::vector<StepRecord> step_log{};  ///< every completed step
  // The ball (WalkSetup::ball).
  Eigen::Vector3d ball_start = Eigen::Vector3d::Zero(), ball_end = Eigen::Vector3d::Zero();
  double ball_max_speed_m_s = 0.0;
  std::array<int, 2> ball_foot_frames{0, 0};  ///< frames the ball touched each foot (by Side)
  double ball_first_touch_s = -1.0;
  int ball_first_touch_side = -1;              ///< 0 left, 1 right
};

WalkResult run_walk(const WalkSetup& setup);

/// A behaviour that starts the walk at once and sends one command.
Behaviour constant_walk(const WalkCommand<double>& c);

}  // namespace legkit::sim
