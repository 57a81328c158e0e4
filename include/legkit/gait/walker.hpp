// The walker (thesis §6): one call per frame turns the frame's time and
// sensor readings into all joint targets — fall check, foot contact, the
// filtered and limited command taken only at step boundaries, the
// oscillators, the stabiliser slot, the leg IK — with slow start, stop after
// a full step and step synchronisation from foot contact (§6.1.3, §6.2, §7).
#pragma once

#include "legkit/filter/command_filter.hpp"
#include "legkit/gait/dribble.hpp"
#include "legkit/gait/frame_clock.hpp"
#include "legkit/gait/motion_queue.hpp"
#include "legkit/gait/walker_params.hpp"
#include "legkit/gait/odometry.hpp"
#include "legkit/gait/step_sync.hpp"
#include "legkit/gait/walker_policies.hpp"
#include "legkit/limit/speed_limiter.hpp"

#include <array>
#include <cmath>

namespace legkit::gait {

/// Walker over a robot adaptor R (WalkerRobot) and a bundle of policy types P
/// (DefaultPolicies and what derives from it). Nothing in update() allocates,
/// throws or calls virtually; every joint target is finite and inside the
/// robot's limits whatever the input (bad input is reported in the frame's
/// WalkerReport). Holds state: one instance per robot, not shared between threads.
template <WalkerRobot R, class P = DefaultPolicies<typename R::Scalar>, std::size_t Listeners = 8,
          std::size_t Queue = 16>
  requires CommandFilter<typename P::Filter> && SpeedLimiter<typename P::Limiter> &&
           SagittalOscillator<typename P::Sagittal> && LiftOscillator<typename P::Lift> &&
           HeightPolicy<typename P::Height> && LateralOscillator<typename P::Lateral> &&
           TurnOscillator<typename P::Turn> && WeightShift<typename P::WeightShift> &&
           Stabilizer<typename P::Stabilizer> && ContactSensing<typename P::Contact> &&
           AttitudeSource<typename P::Attitude>
class Walker {
 public:
  using Scalar = typename R::Scalar;
  using Robot = R;
  using Policies = P;
  using Parts = WalkerParts<P>;
  using Params = WalkerParams<Scalar>;
  using Joints = Vec<Scalar, R::dof>;
  using Frame = WalkerFrame<Scalar, R::dof>;
  using Event = WalkerEvent<Scalar>;
  using Command = WalkCommand<Scalar>;

  explicit Walker(const R& robot, const Params& params = {}, const Parts& parts = {}) noexcept
      : robot_(robot), params_(params), parts_(parts), valid_(params.valid()) {
    reset();
  }

  // ---- inputs between frames ------------------------------------------------

  /// A behaviour command (vx m/s, vy m/s, ωz rad/s): filtered now, taken at the
  /// next step boundary (thesis §6.4: the filter sees every command).
  void set_command(const Command& c) noexcept {
    parts_.filter.update(c);
    report_command_ = parts_.filter.status();
  }
  /// Start walking from the stance (slow start). Ignored unless standing.
  void start() noexcept {
    if (state_ != WalkerState::standing || !valid_) return;
    state_ = WalkerState::starting;
    ramp_step_ = 0;
    stop_requested_ = false;
    start_pending_ = true;
  }
  /// Finish the current step, then one closing step to the stance (thesis §6.1.3).
  void stop() noexcept {
    if (state_ == WalkerState::starting || state_ == WalkerState::walking) stop_requested_ = true;
    motions_.clear();
  }

  // ---- motions from walking (thesis §7) --------------------------------------

  /// Footstep interface: queues one exact step (footstep.hpp) and enters
  /// footstep mode, starting the walk if the walker stands. Steps are served
  /// in order, one per step, bypassing the filter and the limiter; a step for
  /// the foot that is not next is preceded by a step in place; an empty queue
  /// at a step boundary means FootstepParams::empty_queue. Refused (reason
  /// returned, nothing queued): non-finite, closing the feet, beyond the reach,
  /// queue full, fallen, invalid parameters.
  FootstepStatus push_footstep(const Footstep<Scalar>& step) noexcept {
    const FootstepStatus s = motions_.push(step, gate(), params_.footsteps);
    if (s == FootstepStatus::ok && state_ == WalkerState::standing) start();
    return s;
  }

  /// Positioning step: one exact step (the swing foot's placement relative to
  /// the support foot, footstep.hpp) with the foot nearer the target (y, then
  /// yaw, decide; else the foot that swings next), clamped to the reach
  /// (status clamped, the step says where), then the speed is zero and the
  /// walker stands. Replaces queued footsteps; starts the walk if standing.
  PositioningResult<Scalar> positioning_step(const Scalar& x_m, const Scalar& y_m, const Scalar& yaw_rad) noexcept {
    const PositioningResult<Scalar> r =
        motions_.positioning(x_m, y_m, yaw_rad, next_swing(), gate(), params_.footsteps);
    if (!r.accepted()) return r;
    parts_.filter.reset();  // the speed is zero after the step
    stop_requested_ = false;
    if (state_ == WalkerState::standing) start();
    return r;
  }

  /// Kick while walking (thesis §7, kick.hpp): queues the approach step of the
  /// non-kicking foot (its length puts the kicking foot's mid-swing at the
  /// ball) and the kick step at the maximum step length (FootstepParams::
  /// max_forward_m); if the kicking foot swings next, one step at the running
  /// step's length comes first. The walk goes on with the command afterwards.
  KickResult<Scalar> kick(const KickRequest<Scalar>& req) noexcept {
    const Side sw = clock_.swing_side(), sup = sw == Side::left ? Side::right : Side::left;
    const KickGeometry<Scalar> now{sw, plan_.length_m, offset(clock_.leg(sup), clock_.step_progress()).x,
                                   {sole(Side::left, Offset{}), sole(Side::right, Offset{})}};
    return motions_.kick(req, gate(), params_.footsteps, params_.kick, now);
  }

  /// Ortho-dribbling (thesis §7, dribble.hpp): from now on the feet move to
  /// their staggered, narrowed places while they swing, the torso leans over
  /// the front foot, and the commands are limited to the dribbling speeds
  /// (from the next step). Calling it again changes the parameters.
  DribbleStatus dribble(const DribbleParams<Scalar>& p) noexcept {
    return dribbling_.start(p, state_ == WalkerState::fallen);
  }
  /// Back to the normal stance: the offsets blend out over the next swings.
  void stop_dribble() noexcept { dribbling_.stop(); }
  [[nodiscard]] bool dribbling() const noexcept { return dribbling_.active(); }

  /// Drops every queued step and leaves footstep mode (the command walks again).
  void clear_footsteps() noexcept { motions_.clear(); }
  [[nodiscard]] const FootstepQueue<Scalar, Queue>& footsteps() const noexcept { return motions_.footsteps(); }
  [[nodiscard]] bool footstep_mode() const noexcept { return motions_.footstep_mode(); }

  /// The placement (footstep.hpp) a plan gives the swing foot of a step, from
  /// the oscillators' ends of the step.
  [[nodiscard]] Footstep<Scalar> placement(const StepPlan<Scalar>& p, Side swing) const noexcept {
    const Side sup = swing == Side::left ? Side::right : Side::left;
    LegPhase<Scalar> ps, pt;
    ps.side = swing;
    ps.swing = true;
    ps.tick = ticks_per_step<Scalar>;
    ps.u = Scalar(1);
    pt.side = sup;
    pt.swing = false;
    pt.tick = ticks_per_cycle<Scalar>;
    pt.u = Scalar(1);
    const Footstep<Scalar> rel = relative(sole(swing, oscillators(ps, p)), sole(sup, oscillators(pt, p)));
    const Footstep<Scalar> rel0 = relative(sole(swing, Offset{}), sole(sup, Offset{}));
    return {swing, rel.x_m - rel0.x_m, rel.y_m - rel0.y_m, rel.yaw_rad - rel0.yaw_rad};
  }
  /// Sole a relative to sole b in the frame midway between their yaws (footstep.hpp).
  [[nodiscard]] static Footstep<Scalar> relative(const Odometry<Scalar>& a, const Odometry<Scalar>& b) noexcept {
    using std::cos;
    using std::sin;
    const Scalar m = (a.yaw + b.yaw) / Scalar(2), c = cos(m), sn = sin(m);
    const Scalar dx = a.x - b.x, dy = a.y - b.y;
    return {Side::left, c * dx + sn * dy, -sn * dx + c * dy, a.yaw - b.yaw};
  }
  /// Back to standing, every policy reset, listeners kept.
  void reset() noexcept {
    clock_.reset(Side::left);
    state_ = WalkerState::standing;
    plan_ = {};
    scale_ = Scalar(0);
    ramp_step_ = 0;
    steps_ = 0;
    stop_requested_ = start_pending_ = false;
    frames_.reset();
    sync_.reset();
    hold_step_ = false;
    start_offsets_ = {};
    odometry_ = {};
    report_command_ = PolicyStatus::ok;
    report_limiter_ = PolicyStatus::ok;
    clipped_ = false;
    parts_.filter.reset();
    parts_.weight_shift.reset();
    parts_.stabilizer.reset();
    parts_.contact.reset();
    parts_.attitude.reset();
    parts_.fall.reset();
    tilt_.setZero();
    q_ = robot_.stance();
    motions_.reset();
    source_ = StepSource::command;
    placement_ = {};
    footstep_id_ = 0;
    dribbling_.reset();
  }

  EventListeners<Scalar, Listeners>& listeners() noexcept { return listeners_; }

  // ---- the frame --------------------------------------------------------------

  Frame update(const SensorReadings<Scalar>& sensors) noexcept {
    Frame f;
    events_ = &f;
    f.report.config_valid = valid_;
    const Scalar dt = frames_.dt(sensors.time_s, params_.max_frame_dt_s, f.report.time);
    const double t = frames_.time_s();
    ImuReading<Scalar> imu = sensors.imu;
    const Vec<Scalar, 2> tilt = parts_.attitude.update(dt, sensors.imu);
    imu.roll_rad = tilt(0);
    imu.pitch_rad = tilt(1);
    tilt_ = tilt;
    const FallUpdate fall = parts_.fall.update(t, imu);
    f.report.fall = fall.status;
    f.tilt_rad = tilt;
    if (fall.fall_started && state_ != WalkerState::fallen) {
      state_ = WalkerState::fallen;
      Event e = event(WalkerEventKind::fall, t);
      e.direction = fall.direction;
      emit(e);
    }
    const ContactUpdate<Scalar> contact = parts_.contact.update(t, sensors.left_foot, sensors.right_foot);
    f.report.contact = contact.status;
    for (const Side s : {Side::left, Side::right}) {
      const ContactEvent& ce = contact.event[index(s)];
      if (ce.kind == ContactEventKind::none) continue;
      Event e = event(ce.kind == ContactEventKind::touchdown ? WalkerEventKind::touchdown : WalkerEventKind::lift_off,
                      ce.time_s);
      e.side = s;
      emit(e);
    }
    if (state_ != WalkerState::fallen && valid_) {
      if (start_pending_) begin_walk(t);
      if (moving()) step_logic(t, dt, contact);
      targets(t, dt, sensors, contact, f);
    } else {
      f.q = q_;  // fallen or invalid configuration: hold
    }
    f.state = state_;
    f.report.command = report_command_;
    f.report.limiter = report_limiter_;
    f.report.command_clipped = clipped_;
    f.swing = clock_.swing_side();
    f.step_progress = clock_.step_progress();
    f.step = steps_;
    f.plan = plan_;
    f.timing = sync_.timing();
    f.odometry = odometry_;
    f.report.contact_degraded = sync_.degraded();
    f.source = source_;
    f.footsteps_queued = motions_.footsteps().size();
    events_ = nullptr;
    return f;
  }

  // ---- observers --------------------------------------------------------------

  [[nodiscard]] WalkerState state() const noexcept { return state_; }
  [[nodiscard]] const PhaseClock<Scalar>& clock() const noexcept { return clock_; }
  [[nodiscard]] const StepPlan<Scalar>& plan() const noexcept { return plan_; }
  [[nodiscard]] const Params& params() const noexcept { return params_; }
  [[nodiscard]] const R& robot() const noexcept { return robot_; }
  [[nodiscard]] Parts& parts() noexcept { return parts_; }
  [[nodiscard]] const Parts& parts() const noexcept { return parts_; }
  [[nodiscard]] std::uint32_t steps() const noexcept { return steps_; }
  /// The torso's pose from the completed steps (walker odometry, no slip).
  [[nodiscard]] const Odometry<Scalar>& odometry() const noexcept { return odometry_; }
  void reset_odometry(const Odometry<Scalar>& pose = {}) noexcept { odometry_ = pose; }

 private:
  /// The oscillators' part of a foot's place: offsets from its neutral place.
  struct Offset {
    Scalar x = Scalar(0), y = Scalar(0), yaw = Scalar(0);
  };
  static constexpr std::size_t index(Side s) noexcept { return s == Side::left ? 0 : 1; }

  [[nodiscard]] bool moving() const noexcept {
    return state_ == WalkerState::starting || state_ == WalkerState::walking || state_ == WalkerState::stopping;
  }

  Event event(WalkerEventKind kind, double t) const noexcept {
    Event e;
    e.kind = kind;
    e.time_s = t;
    e.side = clock_.swing_side();
    e.step = steps_;
    return e;
  }
  void emit(const Event& e) noexcept {
    if (events_ != nullptr && events_->n_events < Frame::max_events) events_->events[events_->n_events++] = e;
    listeners_.notify(e);
  }

  void begin_walk(double t) noexcept {
    start_pending_ = false;
    clock_.reset(Side::left);
    start_offsets_ = {};
    sync_.begin();
    ramp_step_ = 0;
    next_plan();
    emit(event(WalkerEventKind::started, t));
  }

  /// The plan and scale of the step that starts now (thesis §6.1.3: the
  /// command only at step boundaries; §7: slow start without direction).
  void next_plan() noexcept {
    choose_plan();
    placement_ = placement(plan_, clock_.swing_side());
  }
  void choose_plan() noexcept {
    plan_ = {};
    source_ = StepSource::command;
    footstep_id_ = 0;
    if (state_ == WalkerState::starting) {
      const std::uint32_t n = params_.slow_start_steps;
      if (ramp_step_ < n) {  // no direction while the step height ramps up: k/n in step k
        ++ramp_step_;
        scale_ = Scalar(ramp_step_) / Scalar(n);
        plan_.lift_m = params_.lift_m * scale_;
        return;
      }
      state_ = WalkerState::walking;
    }
    if (state_ == WalkerState::stopping) {  // the closing step: back to the stance
      plan_.lift_m = params_.lift_m * scale_;
      return;
    }
    scale_ = Scalar(1);
    plan_.lift_m = params_.lift_m;
    if (const ServedStep<Scalar> queued = motions_.serve(clock_.swing_side(), params_.footsteps); queued.served) {
      plan_.length_m = queued.plan.length_m;
      plan_.width_m = queued.plan.width_m;
      plan_.turn_rad = queued.plan.turn_rad;
      source_ = queued.source;
      footstep_id_ = queued.id;
      if (queued.then_stand) stop_requested_ = true;
      if (queued.closes) {  // this step closes to the stance
        state_ = WalkerState::stopping;
        closing_step_ = true;
      }
      return;
    }
    LimitedCommand<Scalar> lc = parts_.limiter.limit(parts_.filter.value());
    report_limiter_ = lc.status;
    const bool slower = dribbling_.limit(lc.command);  // the lower speed limits of ortho-dribbling
    clipped_ = lc.clipped() || slower;
    const StepPlan<Scalar> p = StepPlan<Scalar>::from_command(lc.command, params_.steps_per_s);
    plan_.length_m = p.length_m;
    plan_.width_m = p.width_m;
    plan_.turn_rad = p.turn_rad;
  }

  /// Step synchronisation (thesis §6.2, step_sync.hpp), then the step boundary.
  void step_logic(double t, Scalar dt, const ContactUpdate<Scalar>& contact) noexcept {
    const bool sync = P::Contact::senses && params_.synchronise;
    const typename StepSync<Scalar>::Advance a = sync_.advance(clock_, t, dt, contact, sync, hold_step_, params_);
    if (!a.step_over) return;
    boundary(t);
    if (moving() && a.carry > Scalar(0)) clock_.advance(a.carry, params_.steps_per_s);
  }

  void boundary(double t) noexcept {
    const Side swung = clock_.swing_side();
    const std::size_t sup = index(clock_.support_side());
    const Odometry<Scalar> F0 = sole(clock_.support_side(), start_offsets_[sup]);
    for (const Side s : {Side::left, Side::right}) start_offsets_[index(s)] = offset(clock_.leg(s), Scalar(1));
    odometry_ = odometry_.then(torso_motion(F0, sole(clock_.support_side(), start_offsets_[sup])));
    sync_.complete(swung, params_.missed_impacts_to_degrade);
    Event done = event(WalkerEventKind::step_completed, t);
    done.side = swung;
    done.source = source_;
    done.placement = placement_;
    done.footstep_id = footstep_id_;
    done.timing = sync_.timing().last;
    done.impact_error_s = sync_.timing().last_error_s;
    ++steps_;
    const bool stand = closing_step_ || (stop_requested_ && at_neutral());
    if (stop_requested_ && !stand) {
      state_ = WalkerState::stopping;
      closing_step_ = true;
    }
    stop_requested_ = false;
    if (stand) {
      state_ = WalkerState::standing;
      plan_ = {};
      scale_ = Scalar(0);
      closing_step_ = false;
      start_offsets_ = {};
      motions_.end_footstep_mode();
      emit(done);
      emit(event(WalkerEventKind::stopped, t));
      if (!motions_.footsteps().empty()) start();  // a positioning step asked for while stopping
      return;
    }
    clock_.next_step();
    next_plan();
    done.plan = plan_;
    emit(done);
  }

  /// A sole's planar pose in the torso frame for an oscillator offset.
  Odometry<Scalar> sole(Side s, const Offset& o) const noexcept {
    const Vec3<Scalar> n = robot_.neutral_sole(s);
    return {n.x() - params_.torso_offset_x_m + o.x, n.y() + (s == Side::left ? Scalar(1) : Scalar(-1)) * params_.stance_widening_m + o.y,
            o.yaw};
  }

  [[nodiscard]] bool at_neutral() const noexcept {
    const Scalar eps = Scalar(1e-4);
    for (const Offset& o : start_offsets_)
      if (std::abs(o.x) > eps || std::abs(o.y) > eps || std::abs(o.yaw) > eps) return false;
    return true;
  }

  /// The oscillators' steady-gait offsets for a leg at phase p of the current plan.
  Offset oscillators(const LegPhase<Scalar>& p) const noexcept { return oscillators(p, plan_); }
  Offset oscillators(const LegPhase<Scalar>& p, const StepPlan<Scalar>& plan) const noexcept {
    const Scalar l = robot_.leg_length();
    return {parts_.sagittal.x(p, plan.length_m, l), parts_.lateral.y(p, plan.width_m), parts_.turn.yaw(p, plan.turn_rad)};
  }

  /// The side that swings in the next step that can take a footstep.
  [[nodiscard]] Side next_swing() const noexcept {
    if (moving()) return clock_.swing_side() == Side::left ? Side::right : Side::left;
    return params_.slow_start_steps % 2 == 0 ? Side::left : Side::right;  // after the slow start from the left
  }

  /// What the motion requests check (motion_queue.hpp).
  [[nodiscard]] MotionGate gate() const noexcept { return {state_, valid_, stop_requested_}; }

  /// The support sole now and the coming support soles (WeightShiftInput),
  /// from the running plan and the queue (footstep mode) or the running plan.
  void landings(WeightShiftInput<Scalar>& in, const Scalar& dt, const Scalar& u) const noexcept {
    in.dt_s = dt;
    const Side sw = clock_.swing_side(), sup = sw == Side::left ? Side::right : Side::left;
    const Odometry<Scalar> s = sole(sup, offset(clock_.leg(sup), u));
    in.support_sole = Vec<Scalar, 2>(s.x, s.y);
    Vec<Scalar, 2> at = Vec<Scalar, 2>::Zero();
    auto land = [&](const StepPlan<Scalar>& p, Side side) {
      const Side other = side == Side::left ? Side::right : Side::left;
      const Footstep<Scalar> pl = placement(p, side), n = relative(sole(side, Offset{}), sole(other, Offset{}));
      at += Vec<Scalar, 2>(pl.x_m + n.x_m, pl.y_m + n.y_m);
      in.landing[in.n_landing++] = at;
    };
    in.n_landing = 0;
    in.stops = false;
    land(plan_, sw);
    if (state_ == WalkerState::stopping) {  // the closing step runs: then standing
      in.stops = true;
      return;
    }
    Side side = sup;
    auto next = [&](const StepPlan<Scalar>& p) {
      land(p, side);
      side = side == Side::left ? Side::right : Side::left;
    };
    if (stop_requested_) {  // this step, the closing step, standing
      next(StepPlan<Scalar>{});
      in.stops = true;
      return;
    }
    const std::size_t room = WeightShiftInput<Scalar>::max_landings - in.n_landing;
    in.stops = motions_.coming(plan_, params_.footsteps, room, next);  // queued steps, or the running plan
  }

  /// The foot's offset at progress u of the current step: the steady gait,
  /// plus where the foot really was at the step's start, blended out over the
  /// step (linearly in stance, smoothly in swing) so every command change is
  /// continuous.
  Offset offset(LegPhase<Scalar> p, const Scalar& u) const noexcept {
    using std::cos;
    p.u = u;
    const Scalar t0 = p.swing ? Scalar(0) : ticks_per_step<Scalar>;
    p.tick = t0 + u * ticks_per_step<Scalar>;
    LegPhase<Scalar> p0 = p;
    p0.u = Scalar(0);
    p0.tick = t0;
    const Offset o = oscillators(p), o0 = oscillators(p0), s = start_offsets_[index(p.side)];
    const Scalar keep = p.swing ? (Scalar(1) + cos(pi_v<Scalar> * u)) / Scalar(2) : Scalar(1) - u;
    return {o.x + (s.x - o0.x) * keep, o.y + (s.y - o0.y) * keep, o.yaw + (s.yaw - o0.yaw) * keep};
  }

  void targets(double t, Scalar dt, const SensorReadings<Scalar>& sensors, const ContactUpdate<Scalar>& contact,
               Frame& f) noexcept {
    const bool walking = moving();
    const Scalar u = clock_.step_progress();
    // Weight shift (zero while standing).
    Vec<Scalar, 2> shift = Vec<Scalar, 2>::Zero();
    const Vec3<Scalar> nl = robot_.neutral_sole(Side::left), nr = robot_.neutral_sole(Side::right);
    if (walking) {
      WeightShiftInput<Scalar> in;
      in.left = clock_.leg(Side::left);
      in.right = clock_.leg(Side::right);
      in.swing = clock_.swing_side();
      in.step_progress = u;
      in.steps_per_s = params_.steps_per_s;
      in.half_stance_width_m = std::abs(nl.y() - nr.y()) / Scalar(2) + params_.stance_widening_m;
      in.com_height_m = robot_.com_height();
      in.scale = scale_;
      in.plan = plan_;
      if constexpr (requires { P::WeightShift::wants_footsteps; }) landings(in, dt, u);
      shift = parts_.weight_shift.shift(in);
      if (!legkit::detail::all_finite(shift)) shift.setZero();
    }
    // Stabiliser slot.
    StabilizerInput<Scalar> si;
    si.time_s = t;
    si.dt_s = dt;
    si.sensors = &sensors;
    si.contact = contact;
    si.state = state_;
    si.swing = clock_.swing_side();
    si.step_progress = u;
    si.left = clock_.leg(Side::left);
    si.right = clock_.leg(Side::right);
    si.plan = plan_;
    si.timing = sync_.timing();
    si.steps_per_s = params_.steps_per_s;
    si.tilt_rad = tilt_;
    StabilizerOutput<Scalar> so;
    parts_.stabilizer.update(si, so);
    if (!legkit::detail::all_finite(so)) {
      so = StabilizerOutput<Scalar>{};
      f.report.stabilizer_nonfinite = true;
    }
    hold_step_ = so.hold_step;
    shift += so.torso_shift_m;
    dribbling_.update(dt, walking, clock_.swing_side());
    shift.x() += dribbling_.lean();
    f.torso_shift_m = shift;
    // Feet: neutral place + oscillators + lift + height, minus the torso's shift.
    Joints q = robot_.stance();
    for (const Side s : {Side::left, Side::right}) {
      const std::size_t k = index(s);
      const Scalar out = s == Side::left ? Scalar(1) : Scalar(-1);
      FootTarget<Scalar> ft;
      ft.p_TorsoSole = (s == Side::left ? nl : nr);
      ft.p_TorsoSole.y() += out * params_.stance_widening_m;
      ft.p_TorsoSole.x() -= params_.torso_offset_x_m;
      ft.p_TorsoSole.x() += dribbling_.offset(s).x;
      ft.p_TorsoSole.y() += dribbling_.offset(s).y;
      if (walking) {
        const LegPhase<Scalar> p = clock_.leg(s);
        const Offset o = offset(p, u);
        const Scalar lift = parts_.lift.z(p, plan_.lift_m);
        const Scalar rise = parts_.height.z(o.x, o.y, robot_.leg_length());
        ft.p_TorsoSole += Vec3<Scalar>(o.x - shift.x(), o.y - shift.y(), lift + rise);
        ft.yaw_rad = o.yaw;
      } else {
        ft.p_TorsoSole += Vec3<Scalar>(-shift.x(), -shift.y(), Scalar(0));
      }
      ft.p_TorsoSole += so.leg[k].p_sole_m;
      ft.yaw_rad += so.leg[k].yaw_rad;
      f.feet[k] = ft;
      f.report.ik[k] = robot_.solve_leg(s, ft, q);
      legkit::detail::add_turns(q, robot_.roles(s), so.leg[k]);  // the stabiliser's joint turns (stabilizer.hpp)
    }
    f.report.joints_clamped = legkit::detail::clamp_joints(q, q_, robot_.lower(), robot_.upper());  // walker_robot.hpp
    q_ = q;
    f.q = q;
  }

  R robot_;
  Params params_;
  Parts parts_;
  bool valid_ = true;
  PhaseClock<Scalar> clock_{};
  WalkerState state_ = WalkerState::standing;
  StepPlan<Scalar> plan_{};
  Scalar scale_ = Scalar(0);
  std::uint32_t ramp_step_ = 0, steps_ = 0;
  bool stop_requested_ = false, start_pending_ = false, closing_step_ = false;
  FrameClock<Scalar> frames_{};  ///< the frames' times (frame_clock.hpp)
  StepSync<Scalar> sync_{};  ///< impacts, waits, failed contacts (step_sync.hpp)
  bool hold_step_ = false;
  std::array<Offset, 2> start_offsets_{};
  Odometry<Scalar> odometry_{};
  PolicyStatus report_command_ = PolicyStatus::ok, report_limiter_ = PolicyStatus::ok;
  bool clipped_ = false;
  Joints q_ = Joints::Zero();
  Vec<Scalar, 2> tilt_ = Vec<Scalar, 2>::Zero();
  EventListeners<Scalar, Listeners> listeners_{};
  Frame* events_ = nullptr;
  MotionQueue<Scalar, Queue> motions_{};  ///< footsteps, positioning step, kick (motion_queue.hpp)
  StepSource source_ = StepSource::command;
  Footstep<Scalar> placement_{};
  std::uint32_t footstep_id_ = 0;
  Dribbling<Scalar> dribbling_{};
};

}  // namespace legkit::gait
