#include "walk_runner.hpp"

#include "pendulum.hpp"
#include "robots.hpp"

#include "legkit/gait/preview_sway.hpp"
#include "legkit/gait/walker.hpp"
#include "legkit/robots/fumanoid_walk.hpp"
#include "legkit/robots/op3_walk.hpp"
#include "legkit/gait/phase_clock.hpp"
#include "legkit/robots/unitree_g1_walk.hpp"
#include "legkit/stabilize/gyro_feedback.hpp"
#include "legkit/sensors/center_of_pressure.hpp"
#include "legkit/stabilize/stabilizer_sum.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <type_traits>

namespace legkit::sim {

const char* to_string(WalkRobot r) {
  return r == WalkRobot::fumanoid ? "FUmanoid" : r == WalkRobot::op3 ? "OP3" : "Unitree G1";
}
const char* to_string(WeightShiftKind k) {
  return k == WeightShiftKind::lipm ? "LIPM sway" : k == WeightShiftKind::sine ? "sine sway" : "preview control";
}

gait::WalkerParams<double> walk_params(WalkRobot r) {
  gait::WalkerParams<double> p;  // 4 steps/s (thesis §8), 2 cm lift, slow start of 4 steps
  if (r == WalkRobot::op3) p.lift_m = 0.02;  // assumed for the 0.28 m OP3 as for the FUmanoid
  if (r == WalkRobot::g1) p = unitree_g1::walker_params(unitree_g1::WalkAdaptor<double>());
  return p;
}

std::optional<stabilize::GyroFeedbackParams<double>> gyro_feedback(WalkRobot r) {
  if (r == WalkRobot::g1) return unitree_g1::gyro_feedback_params<double>();
  return std::nullopt;
}

Behaviour constant_walk(const WalkCommand<double>& c) {
  return [c](WalkControl& w) {
    if (w.state == gait::WalkerState::standing && w.steps == 0) w.start = true;
    w.command = c;
  };
}

namespace {

template <class S> struct LipmPolicies : gait::DefaultPolicies<S> {};
template <class S> struct StabilizedPolicies : gait::DefaultPolicies<S> {
  using Stabilizer = stabilize::StabilizerSum<stabilize::AnkleStrategy<S>, stabilize::HipStrategy<S>,
                                              stabilize::TiltReduction<S>, stabilize::ArmSwing<S>,
                                              stabilize::VFootPlacement<S>, stabilize::CapturePointStepping<S>,
                                              stabilize::SagittalAnkleStrategy<S>, stabilize::GyroFeedback<S>>;
};
template <class S> struct SinePolicies : gait::DefaultPolicies<S> {
  using WeightShift = gait::SineSway<S>;
};
/// A robot without foot load cells (the G1 model): open loop.
template <class S> struct LipmOpenLoopPolicies : gait::DefaultPolicies<S> {
  using Contact = gait::NoContactSensing<S>;
};
template <class S> struct SineOpenLoopPolicies : SinePolicies<S> {
  using Contact = gait::NoContactSensing<S>;
};
/// The stabilisers on a robot without foot load cells: those that need the
/// cells output nothing (no_support_load); the capture point runs on the IMU.
template <class S> struct StabilizedOpenLoopPolicies : StabilizedPolicies<S> {
  using Contact = gait::NoContactSensing<S>;
};
/// The G1's walker: open loop, the gyro feedback its stabiliser.
template <class S> using GyroOpenLoopPolicies = unitree_g1::WalkPolicies<S>;
template <class S> struct PreviewPolicies : gait::DefaultPolicies<S> {
  using WeightShift = gait::PreviewSway<S>;
};

/// Where the robot's four foot sensors sit relative to its sole point (foot frame).
FootCellLayout<double> cell_layout(WalkRobot r) {
  FootCellLayout<double> l;  // the FUmanoid's: the library default
  if (r == WalkRobot::op3) {  // the quadrant sites of robots.cpp, from the sole point (0.0241, 0, −0.0305)
    const double cx = 0.024 - 0.0241, cy = 0.0125, dx = 0.03175, dy = 0.0195;
    for (std::size_t c = 0; c < 4; ++c)
      l.p_Foot_cell_m[c] = Eigen::Vector2d(cx + (c >= 2 ? dx : -dx), cy + (c % 2 == 0 ? dy : -dy));
  }
  return l;
}

double yaw_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

template <class Walker, class Adaptor>
WalkResult drive(Simulation& sim, Walker& walker, const Adaptor& robot, const WalkSetup& setup) {
  WalkResult res;
  const FloorParams floor{};
  const auto stance = robot.stance();
  JointVector q_stance = JointVector::Zero(sim.dof());
  for (int j = 0; j < sim.dof(); ++j) q_stance(j) = stance(j);
  sim.reset(q_stance, setup.start_x_m, setup.start_y_m, setup.start_yaw_rad);
  const int ball_body = sim.body(ball_body_name);
  const int ball_geom = sim.geom(ball_geom_name);
  std::array<int, 2> foot_body{sim.body(sim.description().foot_bodies[0].c_str()),
                               sim.body(sim.description().foot_bodies[1].c_str())};
  auto ball_pos = [&]() -> Eigen::Vector3d {
    const double* p = sim.data()->xpos + 3 * ball_body;
    return {p[0], p[1], p[2]};
  };
  if (ball_body >= 0 && setup.ball) {
    const int q = sim.model()->jnt_qposadr[sim.model()->body_jntadr[ball_body]];
    double* qp = sim.data()->qpos + q;
    qp[0] = setup.ball->p_World_xy.x();
    qp[1] = setup.ball->p_World_xy.y();
    qp[2] = setup.ball->radius_m;
    qp[3] = 1.0;
    qp[4] = qp[5] = qp[6] = 0.0;
    mj_forward(sim.model(), sim.data());
    res.ball_start = ball_pos();
  }
  const Vec3<double> n_left = robot.neutral_sole(Side::left), n_right = robot.neutral_sole(Side::right);
  std::optional<PendulumPusher> pusher;
  if (setup.push) pusher.emplace(sim, setup.push->release_angle_rad, setup.push->release_time_s);
  const Truth t0 = sim.truth();
  res.p_start = t0.p_World_torso;
  res.yaw_start = yaw_of(t0.R_World_torso);
  const Eigen::Vector2d heading(std::cos(res.yaw_start), std::sin(res.yaw_start));
  CenterOfPressureParams<double> cop_params;
  cop_params.layout = cell_layout(setup.robot);
  const double behaviour_period = 1.0 / setup.behaviour_rate_hz;
  double next_behaviour = setup.settle_s;
  double errors = 0.0;
  int n_errors = 0;
  std::array<double, 2> side_errors{};
  std::array<int, 2> side_n{};
  double cruise_t0 = -1.0, cruise_d0 = 0.0;
  WalkControl control;
  std::optional<Recorder> recorder;  // reads the simulation, never writes to it
  if (!setup.render.dir.empty()) recorder.emplace(sim, setup.render);
  auto controller = [&](const Frame& f) -> JointVector {
    if (recorder) recorder->frame(sim);
    if (f.time_s < setup.settle_s - 1e-9) return q_stance;
    if (f.time_s >= next_behaviour - 1e-9 && setup.behaviour) {
      next_behaviour += behaviour_period;
      control.time_s = f.time_s;
      control.state = walker.state();
      control.steps = walker.steps();
      control.odometry = walker.odometry();
      control.command.reset();
      control.start = control.stop = false;
      control.end_run = false;
      control.footsteps_queued = walker.footsteps().size();
      control.footsteps.clear();
      control.positioning.reset();
      control.kick.reset();
      control.dribble.reset();
      control.stop_dribble = false;
      control.ball_torso.reset();
      if (ball_body >= 0) {
        const Truth tr = sim.truth();
        const Eigen::Vector3d d = tr.R_World_torso.transpose() * (ball_pos() - tr.p_World_torso);
        control.ball_torso = Eigen::Vector2d(d.x(), d.y());
      }
      setup.behaviour(control);
      if (control.command) walker.set_command(*control.command);
      control.footstep_status.clear();
      for (const gait::Footstep<double>& fs : control.footsteps) {
        gait::Footstep<typename Walker::Scalar> c{fs.swing, static_cast<typename Walker::Scalar>(fs.x_m),
                                                   static_cast<typename Walker::Scalar>(fs.y_m),
                                                   static_cast<typename Walker::Scalar>(fs.yaw_rad)};
        control.footstep_status.push_back(walker.push_footstep(c));
      }
      if (control.positioning) {
        using S = typename Walker::Scalar;
        const auto r = walker.positioning_step(S(control.positioning->x()), S(control.positioning->y()), S(control.positioning->z()));
        control.positioning_result.status = r.status;
        control.positioning_result.step = {r.step.swing, double(r.step.x_m), double(r.step.y_m), double(r.step.yaw_rad)};
      }
      if (control.dribble) {
        using S = typename Walker::Scalar;
        const gait::DribbleParams<double>& d = *control.dribble;
        gait::DribbleParams<S> p;
        p.front = d.front;
        p.stagger_m = S(d.stagger_m);
        p.narrow_m = S(d.narrow_m);
        p.lean_fraction = S(d.lean_fraction);
        p.lean_gain_per_s = S(d.lean_gain_per_s);
        p.offset_rate_m_s = S(d.offset_rate_m_s);
        p.max_vx = S(d.max_vx);
        p.max_vy = S(d.max_vy);
        p.max_turn = S(d.max_turn);
        control.dribble_status = walker.dribble(p);
      }
      if (control.stop_dribble) walker.stop_dribble();
      if (control.kick) {
        using S = typename Walker::Scalar;
        const auto r = walker.kick({S(control.kick->ball_x_m), S(control.kick->ball_y_m), control.kick->foot});
        control.kick_result.status = r.status;
        control.kick_result.foot = r.foot;
        control.kick_result.approach_m = double(r.approach_m);
        control.kick_result.steps = r.steps;
      }
      if (control.start) {
        if (res.walk_start_s < 0.0 && walker.state() == gait::WalkerState::standing) res.walk_start_s = f.time_s;
        walker.start();
      }
      if (control.stop) walker.stop();
    }
    SensorReadings<typename Walker::Scalar> s;
    s.time_s = f.time_s;
    for (std::size_t c = 0; c < 4; ++c) {
      s.left_foot.load_N[c] = static_cast<typename Walker::Scalar>(f.sensors.left_foot.load_N[c]);
      s.right_foot.load_N[c] = static_cast<typename Walker::Scalar>(f.sensors.right_foot.load_N[c]);
    }
    s.imu.gyro_rad_s = f.sensors.imu.gyro_rad_s.template cast<typename Walker::Scalar>();
    s.imu.accel_m_s2 = f.sensors.imu.accel_m_s2.template cast<typename Walker::Scalar>();
    s.imu.roll_rad = static_cast<typename Walker::Scalar>(f.sensors.imu.roll_rad);
    s.imu.pitch_rad = static_cast<typename Walker::Scalar>(f.sensors.imu.pitch_rad);
    const auto out = walker.update(s);
    if (out.state == gait::WalkerState::fallen && !res.walker_fallen) {
      res.walker_fallen = true;
      res.walker_fallen_s = f.time_s;
    }
    for (std::size_t e = 0; e < out.n_events; ++e) {
      const auto& ev = out.events[e];
      if (std::getenv("LEGKIT_WALK_DEBUG") && ev.kind != gait::WalkerEventKind::touchdown && ev.kind != gait::WalkerEventKind::lift_off)
        std::fprintf(stderr, "t %.3f %s step %u timing %d err %.3f roll %.3f pitch %.3f\n", f.time_s, gait::to_string(ev.kind), ev.step, int(ev.timing), double(ev.impact_error_s), f.sensors.imu.roll_rad, f.sensors.imu.pitch_rad);
      if (ev.kind != gait::WalkerEventKind::step_completed) continue;
      {
        StepRecord rec;
        rec.t = f.time_s;
        rec.side = ev.side;
        rec.source = ev.source;
        rec.footstep_id = ev.footstep_id;
        rec.planned = {ev.placement.swing, double(ev.placement.x_m), double(ev.placement.y_m), double(ev.placement.yaw_rad)};
        const std::size_t a = ev.side == Side::left ? 0 : 1, b = 1 - a;
        const double ya = yaw_of(f.truth.R_World_sole[a]), yb = yaw_of(f.truth.R_World_sole[b]);
        const double dyaw = std::remainder(ya - yb, 2.0 * 3.14159265358979323846);
        const double m = yb + 0.5 * dyaw, c = std::cos(m), sn = std::sin(m);
        const Eigen::Vector3d d = f.truth.p_World_sole[a] - f.truth.p_World_sole[b];
        const Vec3<double> n = a == 0 ? Vec3<double>(n_left - n_right) : Vec3<double>(n_right - n_left);
        rec.placed = {ev.side, c * d.x() + sn * d.y() - n.x(), -sn * d.x() + c * d.y() - n.y(), dyaw};
        rec.swing_world = Eigen::Vector3d(f.truth.p_World_sole[a].x(), f.truth.p_World_sole[a].y(), ya);
        rec.support_world = Eigen::Vector3d(f.truth.p_World_sole[b].x(), f.truth.p_World_sole[b].y(), yb);
        rec.neutral = Eigen::Vector2d(n.x(), n.y());
        res.step_log.push_back(rec);
      }
      ++res.steps;
      ++res.timing[static_cast<std::size_t>(ev.timing)];
      if (ev.timing == gait::ImpactTiming::on_time || ev.timing == gait::ImpactTiming::early ||
          ev.timing == gait::ImpactTiming::late) {
        const double a = std::abs(static_cast<double>(ev.impact_error_s));
        errors += a;
        ++n_errors;
        const std::size_t k = ev.side == Side::left ? 0 : 1;
        side_errors[k] += static_cast<double>(ev.impact_error_s);
        ++side_n[k];
        res.impact_error_max_abs_s = std::max(res.impact_error_max_abs_s, a);
      }
    }
    res.ik_clamped_frames += (out.report.ik[0].clamped || out.report.ik[1].clamped) ? 1 : 0;
    res.degraded_frames += (out.report.contact_degraded[0] || out.report.contact_degraded[1]) ? 1 : 0;
    if (ball_body >= 0) {
      const double* v = sim.data()->cvel + 6 * ball_body;  // rotation, then translation (at the subtree CoM)
      res.ball_max_speed_m_s = std::max(res.ball_max_speed_m_s, std::hypot(v[3], v[4]));
      const mjData* dd = sim.data();
      for (int i = 0; i < dd->ncon; ++i) {
        const mjContact& c = dd->contact[i];
        const int other = c.geom1 == ball_geom ? c.geom2 : (c.geom2 == ball_geom ? c.geom1 : -1);
        if (other < 0) continue;
        for (std::size_t k = 0; k < 2; ++k)
          if (sim.model()->geom_bodyid[other] == foot_body[k]) {
            ++res.ball_foot_frames[k];
            if (res.ball_first_touch_s < 0.0) {
              res.ball_first_touch_s = f.time_s;
              res.ball_first_touch_side = int(k);
            }
          }
      }
    }
    const Eigen::Vector2d d = f.truth.p_World_torso.head<2>() - res.p_start.head<2>();
    if (cruise_t0 < 0.0 && heading.dot(d) > 1.0) {
      cruise_t0 = f.time_s;
      cruise_d0 = heading.dot(d);
    }
    if (setup.keep_log) {
      WalkLogRow row;
      row.t = f.time_s;
      row.com = f.truth.p_World_com;
      row.torso = f.truth.p_World_torso;
      row.torso_R = f.truth.R_World_torso;
      row.sole = f.truth.p_World_sole;
      row.contact = f.truth.contact;
      if (ball_body >= 0) row.ball = ball_pos();
      row.state = out.state;
      row.swing = out.swing == Side::left ? 0 : 1;
      row.step_progress = static_cast<double>(out.step_progress);
      for (std::size_t k = 0; k < 2; ++k) {
        const FootLoadCells<double>& cells = k == 0 ? f.sensors.left_foot : f.sensors.right_foot;
        cop_params.cell_offset_N = sim.load_cell_offsets_N()[k];
        const CenterOfPressure<double> cop = center_of_pressure(cells, cop_params);
        row.load_N[k] = cop.total_load_N;
        if (cop.valid && cop.total_load_N > 2.0) {
          const Eigen::Vector3d p = f.truth.p_World_sole[k] + f.truth.R_World_sole[k] *
                                                              Eigen::Vector3d(cop.p_Foot_cop_m.x(), cop.p_Foot_cop_m.y(), 0.0);
          row.cop_world[k] = p.head<2>();
        }
      }
      for (int j = 0; j < sim.dof(); ++j) {
        row.q_target.push_back(static_cast<double>(out.q(j)));
        row.q.push_back(f.q_measured(j));
      }
      res.log.push_back(std::move(row));
    }
    JointVector q = JointVector::Zero(sim.dof());
    for (int j = 0; j < sim.dof(); ++j) q(j) = static_cast<double>(out.q(j));
    return q;
  };
  RunOptions opt;
  opt.duration_s = setup.duration_s;
  opt.frame_rate_hz = setup.frame_rate_hz;
  opt.command_delay_frame = setup.command_delay;
  opt.csv_path = setup.csv_path;
  if (pusher) opt.after_step = [&](Simulation& s) { pusher->update(s); };
  opt.stop_when = [&](const Simulation& s) {
    if (control.end_run) return true;
    const Eigen::Vector3d p = s.truth().p_World_torso;
    if (setup.finish_x_m && p.x() >= *setup.finish_x_m) {
      res.finished = true;
      return true;
    }
    // Off the field: the torso beyond a side line, or 0.25 m beyond an end line
    // (a run starts on one: the thesis' robot started on its goal line, §8.1).
    if (setup.stop_at_field_edge &&
        (std::abs(p.x()) > 0.5 * floor.length_m + 0.25 || std::abs(p.y()) > 0.5 * floor.width_m)) {
      res.left_field = true;
      return true;
    }
    return false;
  };
  const RunReport report = run(sim, controller, opt);
  const Truth t1 = sim.truth();
  res.fell = report.fell;
  res.fall_time_s = report.fall_time_s;
  res.end_time_s = sim.time();
  res.rejected_targets = report.rejected_targets;
  res.real_time_factor = report.real_time_factor;
  if (pusher && pusher->hit()) {
    res.push_hit = true;
    res.push_energy_J = pusher->impact_energy_J();
    res.push_time_s = pusher->impact_time_s();
  }
  res.p_end = t1.p_World_torso;
  res.yaw_end = yaw_of(t1.R_World_torso);
  const Eigen::Vector2d d = res.p_end.head<2>() - res.p_start.head<2>();
  res.distance_m = heading.dot(d);
  res.lateral_drift_m = heading.x() * d.y() - heading.y() * d.x();
  res.yaw_drift_rad = std::remainder(res.yaw_end - res.yaw_start, 2.0 * 3.14159265358979323846);
  const double t_end = res.fell ? res.fall_time_s : res.end_time_s;
  if (res.walk_start_s >= 0.0 && t_end > res.walk_start_s) res.mean_speed_m_s = res.distance_m / (t_end - res.walk_start_s);
  if (cruise_t0 >= 0.0 && t_end > cruise_t0 + 0.5) res.cruise_speed_m_s = (res.distance_m - cruise_d0) / (t_end - cruise_t0);
  res.impact_error_mean_abs_s = n_errors > 0 ? errors / n_errors : 0.0;
  for (std::size_t k = 0; k < 2; ++k) res.impact_error_mean_s[k] = side_n[k] > 0 ? side_errors[k] / side_n[k] : 0.0;
  res.odometry = walker.odometry();
  if (ball_body >= 0) res.ball_end = ball_pos();
  if (recorder) res.render = recorder->finish();
  return res;
}

template <template <class> class Policies, class Adaptor>
WalkResult run_robot(Simulation& sim, const Adaptor& robot, const WalkSetup& setup, double weight_N) {
  using S = typename Adaptor::Scalar;
  using P = Policies<S>;
  gait::WalkerParts<P> parts;
  if constexpr (requires { parts.weight_shift.amplitude_m; }) parts.weight_shift.amplitude_m = setup.sine_sway_m;
  if constexpr (requires { parts.weight_shift.gain; }) parts.weight_shift.gain = setup.lipm_gain;
  if constexpr (requires { parts.weight_shift.ok(); })
    parts.weight_shift = gait::PreviewSway<S>(robot.com_height(), S(1.0 / setup.frame_rate_hz));
  if constexpr (std::is_same_v<typename P::Contact, gait::SensedContact<S>>) {
    FootContactParams<S> cp;  // calibrated as before a match (thesis §4.2.1): the cells' offsets, the weight
    cp.cell_offset_N = sim.load_cell_offsets_N();
    cp.loaded_start_N = {weight_N, weight_N};
    cp.cell_saturation_N = sim.description().load_cells.full_scale_N;
    parts.contact = gait::SensedContact<S>(cp);
  }
  if constexpr (requires { parts.stabilizer.template get<0>(); }) {
    const StabilizerSetup& st = *setup.stabilizer;
    stabilize::SupportLoadParams<S> load;
    load.cell_offset_N = sim.load_cell_offsets_N();
    load.layout = cell_layout(setup.robot);
    auto ankle = st.ankle_params;
    ankle.load = load;
    if (!st.ankle) ankle.pd.kp = ankle.pd.kd = 0.0;
    auto hip = st.hip_params;
    hip.load = load;
    if (!st.hip) hip.ratio = 0.0;
    auto tilt = st.tilt_params;
    if (!st.tilt) tilt.ki_m_per_s = 0.0;
    auto arms = st.arm_params;
    if (!st.arms) arms.gain_rad_per_m = 0.0;
    auto v = st.v_params;
    v.leg_length_m = robot.leg_length();
    if (!st.v_feet) v.spread_rad = 0.0;
    auto cap = st.capture_params;
    cap.load = load;
    cap.com_height_m = robot.com_height();
    if (!st.capture) cap.step_gain = 0.0;
    auto sag = st.sagittal_params;
    sag.load = load;
    if (!st.sagittal_ankle) sag.pd.kp = sag.pd.kd = 0.0;
    parts.stabilizer = typename P::Stabilizer(stabilize::AnkleStrategy<S>(ankle), stabilize::HipStrategy<S>(hip),
                                              stabilize::TiltReduction<S>(tilt), stabilize::ArmSwing<S>(arms),
                                              stabilize::VFootPlacement<S>(v), stabilize::CapturePointStepping<S>(cap),
                                              stabilize::SagittalAnkleStrategy<S>(sag),
                                              stabilize::GyroFeedback<S>(st.gyro ? st.gyro_params : stabilize::GyroFeedbackParams<S>{}));
  }
  if constexpr (std::is_same_v<typename P::Stabilizer, stabilize::GyroFeedback<S>>)
    parts.stabilizer = stabilize::GyroFeedback<S>(*setup.gyro);
  gait::Walker<Adaptor, P> walker(robot, setup.params, parts);
  return drive(sim, walker, robot, setup);
}

void perturb(Simulation& sim, const Perturbations& p, WalkSetup& setup) {
  if (!p.enabled) return;
  std::mt19937 rng(p.seed);
  std::uniform_int_distribution<int> ticks(-p.zero_offset_ticks, p.zero_offset_ticks);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  JointVector offsets = JointVector::Zero(sim.dof());
  const double tick = sim.description().command_resolution_rad;
  for (int j = 0; j < sim.dof(); ++j) offsets(j) = ticks(rng) * tick;
  if (!p.offset_joints.empty())
    for (int j = 0; j < sim.dof(); ++j)
      if (std::find(p.offset_joints.begin(), p.offset_joints.end(), j) == p.offset_joints.end()) offsets(j) = 0.0;
  if (p.fixed_offset_rad != 0.0)
    for (const int j : p.offset_joints)
      if (j >= 0 && j < sim.dof()) offsets(j) = p.fixed_offset_rad;
  sim.set_servo_zero_offsets(offsets);
  sim.scale_friction(1.0 + p.friction_rel * unit(rng));
  setup.start_yaw_rad += p.yaw_deg * unit(rng) * 3.14159265358979323846 / 180.0;
}

}  // namespace

WalkResult run_walk(const WalkSetup& setup_in) {
  WalkSetup setup = setup_in;
  if (setup.gyro && (setup.robot != WalkRobot::g1 || setup.stabilizer || setup.weight_shift != WeightShiftKind::lipm))
    throw std::invalid_argument("walk_runner: the gyro feedback runs on the G1 alone, with the LIPM sway, no other stabiliser");
  if (setup.robot == WalkRobot::fumanoid) {
    const fumanoid::RobotGeometry<double> g{};
    FumanoidModelOptions mo;
    if (setup.ball) mo.world.ball = setup.ball;
    if (setup.push) mo.world.pendulum = setup.push->pendulum;
    Simulation sim(fumanoid_description(g, mo));
    perturb(sim, setup.perturb, setup);
    if (setup.servo_speed_scale != 1.0) sim.scale_servo_speed(setup.servo_speed_scale);
    const fumanoid::WalkAdaptor<double> robot(g);
    const double weight = fumanoid::total_mass(g) * gravity_v<double>;
    if (setup.stabilizer) return run_robot<StabilizedPolicies>(sim, robot, setup, weight);  // with the LIPM sway
    if (setup.weight_shift == WeightShiftKind::preview) return run_robot<PreviewPolicies>(sim, robot, setup, weight);
    return setup.weight_shift == WeightShiftKind::lipm ? run_robot<LipmPolicies>(sim, robot, setup, weight)
                                                       : run_robot<SinePolicies>(sim, robot, setup, weight);
  }
  WorldOptions world;  // the G1 and the OP3 get the ball and the pusher too
  if (setup.ball) world.ball = setup.ball;
  if (setup.push) world.pendulum = setup.push->pendulum;
  if (setup.robot == WalkRobot::g1) {
    Simulation sim(unitree_g1_description(world));
    perturb(sim, setup.perturb, setup);
    if (setup.servo_speed_scale != 1.0) sim.scale_servo_speed(setup.servo_speed_scale);
    const unitree_g1::WalkAdaptor<double> robot;
    if (setup.stabilizer) return run_robot<StabilizedOpenLoopPolicies>(sim, robot, setup, 0.0);
    if (setup.gyro) return run_robot<GyroOpenLoopPolicies>(sim, robot, setup, 0.0);
    return setup.weight_shift == WeightShiftKind::lipm ? run_robot<LipmOpenLoopPolicies>(sim, robot, setup, 0.0)
                                                       : run_robot<SineOpenLoopPolicies>(sim, robot, setup, 0.0);
  }
  Simulation sim(op3_description(world));
  perturb(sim, setup.perturb, setup);
  if (setup.servo_speed_scale != 1.0) sim.scale_servo_speed(setup.servo_speed_scale);
  const op3::WalkAdaptor<double> robot;
  const double weight = op3::make_robot<double>().total_mass * gravity_v<double>;
  if (setup.stabilizer) return run_robot<StabilizedPolicies>(sim, robot, setup, weight);
  if (setup.weight_shift == WeightShiftKind::preview) return run_robot<PreviewPolicies>(sim, robot, setup, weight);
  return setup.weight_shift == WeightShiftKind::lipm ? run_robot<LipmPolicies>(sim, robot, setup, weight)
                                                     : run_robot<SinePolicies>(sim, robot, setup, weight);
}

}  // namespace legkit::sim
