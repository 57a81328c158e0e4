// Properties of the motions from walking (thesis §7): the footstep interface
// (served in order, one step_completed event per step with its placement,
// the placement reached by the feet, the legs never crossing, an empty queue
// standing), the positioning step (nearer foot, clamped to the reach, then
// standing still), the kick (two exact steps, the kicking foot meeting the
// ball near mid-swing, the walk going on) and every refusal's reason value.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "legkit/gait/preview_sway.hpp"
#include "legkit/gait/walker.hpp"
#include "legkit/robots/fumanoid_walk.hpp"

using namespace legkit;
using namespace legkit::gait;

template struct legkit::gait::Footstep<float>;
template struct legkit::gait::FootstepParams<double>;
template class legkit::gait::FootstepQueue<float, 4>;
template struct legkit::gait::KickParams<float>;
template struct legkit::gait::KickResult<double>;
template struct legkit::gait::KickRequest<float>;
template struct legkit::gait::QueuedStep<double>;
template struct legkit::gait::PositioningResult<float>;
template struct legkit::gait::DribbleParams<float>;
template struct legkit::gait::DribbleParams<double>;
template class legkit::gait::Dribbling<float>;
template class legkit::gait::Dribbling<double>;
template class legkit::gait::MotionQueue<float, 4>;
template class legkit::gait::MotionQueue<double>;
template struct legkit::gait::KickGeometry<float>;
template struct legkit::gait::ServedStep<double>;
template class legkit::gait::Walker<fumanoid::WalkAdaptor<float>, legkit::gait::DefaultPolicies<float>, 4, 4>;

namespace {

template <class S> struct OpenLoop : DefaultPolicies<S> {
  using Contact = NoContactSensing<S>;
};

template <class S> using FuWalker = Walker<fumanoid::WalkAdaptor<S>, OpenLoop<S>>;

template <class S> FuWalker<S> make(WalkerParams<S> wp = {}) {
  WalkerParts<OpenLoop<S>> parts;
  ExponentialSmoothingParams<S> fp;
  fp.alpha.setZero();  // commands pass straight through
  parts.filter = ExponentialSmoothing<S>(fp);
  return FuWalker<S>(fumanoid::WalkAdaptor<S>{}, wp, parts);
}

template <class S> SensorReadings<S> upright(double t) {
  SensorReadings<S> s;
  s.time_s = t;
  s.imu.accel_m_s2 = Vec3<S>(S(0), S(0), gravity_v<S>);
  return s;
}

/// 1/128 s: 32 frames a step at 4 steps/s, exact in binary, so a step ends
/// exactly on a frame and the boundary frame's targets are the step's end.
constexpr double frame_s = 1.0 / 128.0;

template <class S> constexpr S tol() { return std::is_same_v<S, float> ? S(2e-4) : S(1e-7); }

/// The swing foot's placement measured on the frame's IK targets (the feet
/// relative to each other, minus their neutral spacing), footstep.hpp.
template <class S> Footstep<S> measured(const WalkerFrame<S, fumanoid::BODY_DOF>& f, Side swing,
                                        const fumanoid::WalkAdaptor<S>& robot) {
  const std::size_t a = swing == Side::left ? 0 : 1, b = 1 - a;
  const Vec3<S>& pa = f.feet[a].p_TorsoSole;
  const Vec3<S>& pb = f.feet[b].p_TorsoSole;
  const S ya = f.feet[a].yaw_rad, yb = f.feet[b].yaw_rad;
  const S m = (ya + yb) / S(2), c = std::cos(m), sn = std::sin(m);  // the frame midway between the soles
  const S dx = pa.x() - pb.x(), dy = pa.y() - pb.y();
  const Vec3<S> n = robot.neutral_sole(swing) - robot.neutral_sole(swing == Side::left ? Side::right : Side::left);
  return {swing, c * dx + sn * dy - n.x(), -sn * dx + c * dy - n.y(), ya - yb};
}

/// The left sole's y in the right sole's frame.
template <class S> S spacing(const WalkerFrame<S, fumanoid::BODY_DOF>& f) {
  const Vec3<S>& l = f.feet[0].p_TorsoSole;
  const Vec3<S>& r = f.feet[1].p_TorsoSole;
  const S yr = f.feet[1].yaw_rad;
  return -std::sin(yr) * (l.x() - r.x()) + std::cos(yr) * (l.y() - r.y());
}

template <class S, int N> bool inside(const Vec<S, N>& q, const Vec<S, N>& lo, const Vec<S, N>& hi) {
  for (int j = 0; j < N; ++j)
    if (!std::isfinite(q(j)) || q(j) < lo(j) || q(j) > hi(j)) return false;
  return true;
}

}  // namespace

TEST_CASE_TEMPLATE("footsteps: served in order, one event per step with its placement, reached by the feet", S, float,
                   double) {
  const fumanoid::WalkAdaptor<S> robot;
  WalkerParams<S> wp;
  auto w = make<S>(wp);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const FootstepParams<S>& fp = wp.footsteps;
  std::vector<Footstep<S>> plan;
  Side side = Side::left;
  for (int k = 0; k < 12; ++k) {  // seeded steps inside the reach, alternating feet
    const S sg = side == Side::left ? S(1) : S(-1);
    Footstep<S> f{side, S(-fp.max_backward_m + u(rng) * (fp.max_forward_m + fp.max_backward_m)),
                  sg * S(u(rng) * fp.max_outward_m), sg * S(u(rng) * fp.max_turn_rad)};
    if (k % 3 == 1) f.y_m = f.yaw_rad = S(0);  // some straight steps
    plan.push_back(f);
    side = side == Side::left ? Side::right : Side::left;
  }
  plan.front() = {Side::right, plan.front().x_m, -plan.front().y_m, -plan.front().yaw_rad};  // the other foot first: a step in place comes first
  for (const Footstep<S>& f : plan) REQUIRE(w.push_footstep(f) == FootstepStatus::ok);
  CHECK(w.state() == WalkerState::starting);
  CHECK(w.footstep_mode());
  std::vector<WalkerEvent<S>> served;
  int in_place = 0, stopped = 0;
  S min_spacing = S(1);
  const S neutral = robot.neutral_sole(Side::left).y() - robot.neutral_sole(Side::right).y();
  for (int k = 0; k < 1600; ++k) {  // 12.5 s
    const auto f = w.update(upright<S>(frame_s * k));
    REQUIRE(inside<S, fumanoid::BODY_DOF>(f.q, robot.lower(), robot.upper()));
    min_spacing = std::min(min_spacing, spacing(f));
    for (std::size_t e = 0; e < f.n_events; ++e) {
      const WalkerEvent<S>& ev = f.events[e];
      if (ev.kind == WalkerEventKind::stopped) ++stopped;
      if (ev.kind != WalkerEventKind::step_completed) continue;
      if (ev.source == StepSource::in_place) ++in_place;
      if (ev.source != StepSource::footstep) continue;
      served.push_back(ev);
      // The feet at the boundary frame are where the step ended.
      const Footstep<S> m = measured(f, ev.side, robot);
      CHECK(std::abs(m.x_m - ev.placement.x_m) < S(10) * tol<S>());
      CHECK(std::abs(m.y_m - ev.placement.y_m) < S(10) * tol<S>());
      CHECK(std::abs(m.yaw_rad - ev.placement.yaw_rad) < S(10) * tol<S>());
    }
  }
  REQUIRE(served.size() == plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    CHECK(served[i].footstep_id == served.front().footstep_id + i);
    CHECK(served[i].side == plan[i].swing);
    CHECK(std::abs(served[i].placement.x_m - plan[i].x_m) < tol<S>());
    CHECK(std::abs(served[i].placement.y_m - plan[i].y_m) < tol<S>());
    CHECK(std::abs(served[i].placement.yaw_rad - plan[i].yaw_rad) < tol<S>());
  }
  CHECK(in_place >= 1);          // the step that put the right foot next
  CHECK(stopped == 1);           // the empty queue: stand (the default)
  CHECK(w.state() == WalkerState::standing);
  CHECK(min_spacing > neutral - S(0.002));  // the legs never cross: never much closer than neutral
}

TEST_CASE_TEMPLATE("footsteps: an empty queue steps in place when asked to; stop() drops the queue", S, float, double) {
  WalkerParams<S> wp;
  wp.footsteps.empty_queue = EmptyQueue::step_in_place;
  auto w = make<S>(wp);
  REQUIRE(w.push_footstep({Side::left, S(0.05), S(0), S(0)}) == FootstepStatus::ok);
  int in_place = 0;
  double t = 0.0;
  for (int k = 0; k < 500; ++k, t += 0.01) {
    const auto f = w.update(upright<S>(t));
    for (std::size_t e = 0; e < f.n_events; ++e)
      if (f.events[e].kind == WalkerEventKind::step_completed && f.events[e].source == StepSource::in_place) ++in_place;
  }
  CHECK(w.state() == WalkerState::walking);
  CHECK(in_place > 5);
  REQUIRE(w.push_footstep({Side::left, S(0.05), S(0), S(0)}) == FootstepStatus::ok);
  w.stop();
  CHECK(w.footsteps().empty());
  for (int k = 0; k < 200; ++k, t += 0.01) w.update(upright<S>(t));
  CHECK(w.state() == WalkerState::standing);
}

TEST_CASE_TEMPLATE("footsteps and positioning steps: bad input gets a reason, nothing is queued", S, float, double) {
  WalkerParams<S> wp;
  auto w = make<S>(wp);
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  CHECK(w.push_footstep({Side::left, nan, S(0), S(0)}) == FootstepStatus::nonfinite);
  CHECK(w.push_footstep({Side::right, S(0), inf, S(0)}) == FootstepStatus::nonfinite);
  CHECK(w.push_footstep({Side::left, S(0.5), S(0), S(0)}) == FootstepStatus::out_of_reach);
  CHECK(w.push_footstep({Side::left, S(-0.5), S(0), S(0)}) == FootstepStatus::out_of_reach);
  CHECK(w.push_footstep({Side::left, S(0), S(0.5), S(0)}) == FootstepStatus::out_of_reach);
  CHECK(w.push_footstep({Side::right, S(0), S(0), S(-1)}) == FootstepStatus::out_of_reach);
  CHECK(w.push_footstep({Side::left, S(0), S(-0.02), S(0)}) == FootstepStatus::would_cross);   // left foot inward
  CHECK(w.push_footstep({Side::right, S(0), S(0), S(0.1)}) == FootstepStatus::would_cross);   // right toe inward
  CHECK(w.positioning_step(nan, S(0), S(0)).status == FootstepStatus::nonfinite);
  CHECK(w.footsteps().empty());
  CHECK(w.state() == WalkerState::standing);
  // Queue full.
  for (std::size_t k = 0; k < w.footsteps().capacity(); ++k)
    REQUIRE(w.push_footstep({k % 2 ? Side::right : Side::left, S(0.02), S(0), S(0)}) == FootstepStatus::ok);
  CHECK(w.push_footstep({Side::left, S(0.02), S(0), S(0)}) == FootstepStatus::queue_full);
  CHECK(w.footsteps().size() == w.footsteps().capacity());
  // Invalid parameters.
  WalkerParams<S> bad;
  bad.footsteps.max_forward_m = nan;
  auto wb = make<S>(bad);
  CHECK(wb.push_footstep({Side::left, S(0), S(0), S(0)}) == FootstepStatus::invalid_config);
  CHECK(wb.positioning_step(S(0), S(0), S(0)).status == FootstepStatus::invalid_config);
  CHECK(wb.kick({S(0.3), S(0.05), KickFoot::nearer}).status == KickStatus::invalid_config);
}

TEST_CASE_TEMPLATE("a fall refuses every motion with its reason", S, float, double) {
  auto w = make<S>();
  w.set_command({S(0.1), S(0), S(0)});
  w.start();
  for (int k = 0; k < 300; ++k) {
    SensorReadings<S> s = upright<S>(0.01 * k);
    if (k >= 150) {  // falling forward at 3 rad/s
      const S pitch = std::min(S(1.4), S(3) * S(0.01 * (k - 150)));
      s.imu.gyro_rad_s = Vec3<S>(S(0), pitch < S(1.4) ? S(3) : S(0), S(0));
      s.imu.accel_m_s2 = Vec3<S>(-std::sin(pitch), S(0), std::cos(pitch)) * gravity_v<S>;
    }
    w.update(s);
  }
  REQUIRE(w.state() == WalkerState::fallen);
  CHECK(w.push_footstep({Side::left, S(0), S(0), S(0)}) == FootstepStatus::fallen);
  CHECK(w.positioning_step(S(0.02), S(0), S(0)).status == FootstepStatus::fallen);
  CHECK(w.kick({S(0.3), S(0.05), KickFoot::nearer}).status == KickStatus::fallen);
}

TEST_CASE_TEMPLATE("positioning step: the nearer foot, clamped and reported, exact, then standing still", S, float,
                   double) {
  const fumanoid::WalkAdaptor<S> robot;
  WalkerParams<S> wp;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int run = 0; run < 6; ++run) {
    auto w = make<S>(wp);
    w.set_command({S(0.2), S(0), S(0)});  // the speed is zero after the positioning step
    const S x = S(0.12 * u(rng)), y = S(0.07 * u(rng)), yaw = S(0.5 * u(rng));
    const PositioningResult<S> r = w.positioning_step(x, y, yaw);
    REQUIRE(r.accepted());
    const Side expect = y > S(0) ? Side::left : Side::right;
    CHECK(r.step.swing == expect);
    const FootstepParams<S>& fp = wp.footsteps;
    const bool out = x > fp.max_forward_m || x < -fp.max_backward_m || std::abs(y) > fp.max_outward_m ||
                     std::abs(yaw) > fp.max_turn_rad || (yaw > S(0)) != (y > S(0));
    CHECK((r.status == FootstepStatus::clamped) == out);
    CHECK(fp.reachable(r.step));
    CHECK(!fp.crosses(r.step));
    int positioning = 0, stopped = 0, after = 0;
    Vec<S, fumanoid::BODY_DOF> q_stand = Vec<S, fumanoid::BODY_DOF>::Zero();
    for (int k = 0; k < 500; ++k) {
      const auto f = w.update(upright<S>(frame_s * k));
      for (std::size_t e = 0; e < f.n_events; ++e) {
        const WalkerEvent<S>& ev = f.events[e];
        if (ev.kind == WalkerEventKind::stopped) {
          ++stopped;
          q_stand = f.q;
        }
        if (ev.kind != WalkerEventKind::step_completed || ev.source != StepSource::positioning) continue;
        ++positioning;
        CHECK(ev.side == expect);
        const Footstep<S> m = measured(f, ev.side, robot);
        CHECK(std::abs(m.x_m - r.step.x_m) < S(10) * tol<S>());
        CHECK(std::abs(m.y_m - r.step.y_m) < S(10) * tol<S>());
        CHECK(std::abs(m.yaw_rad - r.step.yaw_rad) < S(10) * tol<S>());
      }
      if (stopped == 1 && f.n_events == 0) {  // standing still afterwards
        ++after;
        CHECK((f.q - q_stand).norm() == S(0));
        CHECK(f.state == WalkerState::standing);
      }
    }
    CHECK(positioning == 1);
    CHECK(stopped == 1);
    CHECK(after > 50);
    CHECK(w.parts().filter.value().norm() == S(0));
  }
}

TEST_CASE_TEMPLATE("kick: refused with a reason when it cannot be served", S, float, double) {
  auto w = make<S>();
  const S nan = std::numeric_limits<S>::quiet_NaN();
  CHECK(w.kick({S(0.3), S(0.05), KickFoot::nearer}).status == KickStatus::not_walking);  // standing
  w.set_command({S(0.1), S(0), S(0)});
  w.start();
  double t = 0.0;
  w.update(upright<S>(t));
  CHECK(w.kick({S(0.3), S(0.05), KickFoot::nearer}).status == KickStatus::not_walking);  // slow start
  for (int k = 0; k < 200; ++k) w.update(upright<S>(t += 0.01));
  REQUIRE(w.state() == WalkerState::walking);
  CHECK(w.kick({nan, S(0.05), KickFoot::nearer}).status == KickStatus::nonfinite);
  CHECK(w.kick({S(2.0), S(0.05), KickFoot::nearer}).status == KickStatus::too_far);
  CHECK(w.kick({S(0.0), S(0.05), KickFoot::nearer}).status == KickStatus::too_close);
  CHECK(w.kick({S(0.3), S(0.3), KickFoot::nearer}).status == KickStatus::lateral);
  CHECK(w.kick({S(0.3), S(-0.05), KickFoot::left}).status == KickStatus::lateral);  // ball in front of the right foot
  const KickResult<S> near = w.kick({S(0.3), S(-0.05), KickFoot::nearer});
  CHECK(near.foot == Side::right);
  // Between too close and too far there is a distance it serves.
  KickResult<S> ok;
  for (S bx = S(0.05); bx < S(0.6) && !ok.accepted(); bx += S(0.005)) ok = w.kick({bx, S(0.05), KickFoot::nearer});
  REQUIRE(ok.accepted());
  CHECK(ok.foot == Side::left);
  CHECK(w.kick({S(0.3), S(0.05), KickFoot::nearer}).status == KickStatus::busy);
  CHECK(w.push_footstep({Side::left, S(0), S(0), S(0)}) == FootstepStatus::ok);  // the planner may still add steps
  w.stop();
  CHECK(w.kick({S(0.3), S(0.05), KickFoot::nearer}).status == KickStatus::not_walking);  // stopping
}

TEST_CASE_TEMPLATE("kick: two exact steps, the kicking foot meets the ball near mid-swing, the walk goes on", S, float,
                   double) {
  WalkerParams<S> wp;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const S contact_tol = S(0.01);  // 1 cm of a 13 cm foot: the torso's sway is not in the prediction
  for (int run = 0; run < 8; ++run) {
    auto w = make<S>(wp);
    const S v = S(0.1 + 0.2 * u(rng));
    w.set_command({v, S(0), S(0)});
    w.start();
    double t = 0.0;
    auto f = w.update(upright<S>(t));
    const int warm = 150 + int(30 * u(rng));  // a seeded moment inside a step
    for (int k = 0; k < warm; ++k) f = w.update(upright<S>(t += 0.01));
    REQUIRE(w.state() == WalkerState::walking);
    const KickFoot foot = run % 2 ? KickFoot::left : KickFoot::right;
    const S by = (run % 2 ? S(1) : S(-1)) * S(0.05);
    // Ball distance: walk it in until the kick is accepted (the behaviour's pattern).
    KickResult<S> r;
    S bx = S(0.6);
    for (; bx > S(0) && !r.accepted(); bx -= S(0.002)) r = w.kick({bx, by, foot});
    REQUIRE(r.accepted());
    bx += S(0.002);
    CHECK(r.approach_m <= wp.footsteps.max_forward_m);
    CHECK(r.approach_m >= wp.kick.min_approach_m);
    const Side kf = r.foot;
    const std::size_t ki = kf == Side::left ? 0 : 1;
    // Follow the torso over the ground by the support foot (targets, no slip).
    S torso = S(0), ball_mid = S(0), foot_mid = S(0);
    Side sup_prev = f.swing == Side::left ? Side::right : Side::left;
    S sup_x_prev = f.feet[sup_prev == Side::left ? 0 : 1].p_TorsoSole.x();
    int kick_steps = 0, command_after = 0;
    bool seen_mid = false;
    for (int k = 0; k < 300; ++k) {
      f = w.update(upright<S>(t += 0.01));
      const S sx = f.feet[sup_prev == Side::left ? 0 : 1].p_TorsoSole.x();
      torso += sup_x_prev - sx;
      sup_prev = f.swing == Side::left ? Side::right : Side::left;
      sup_x_prev = f.feet[sup_prev == Side::left ? 0 : 1].p_TorsoSole.x();
      CHECK(f.state == WalkerState::walking);  // the walker never stops
      if (f.source == StepSource::kick && f.swing == kf && f.plan.length_m == wp.footsteps.max_forward_m &&
          !seen_mid && f.step_progress >= S(0.5)) {
        seen_mid = true;
        ball_mid = bx - torso;
        foot_mid = f.feet[ki].p_TorsoSole.x();
      }
      for (std::size_t e = 0; e < f.n_events; ++e) {
        const WalkerEvent<S>& ev = f.events[e];
        if (ev.kind != WalkerEventKind::step_completed) continue;
        if (ev.source == StepSource::kick) ++kick_steps;
        if (ev.source == StepSource::command && kick_steps >= 2) ++command_after;
      }
    }
    REQUIRE(seen_mid);
    CHECK(kick_steps == int(r.steps));
    CHECK(command_after > 3);
    INFO("run " << run << " ball at mid-swing " << ball_mid << " foot " << foot_mid);
    CHECK(std::abs(ball_mid - foot_mid - wp.kick.contact_x_m) < contact_tol);
  }
}

TEST_CASE_TEMPLATE("ortho-dribbling: staggered, narrowed feet, the lean over the front foot, lower speeds", S, float,
                   double) {
  const fumanoid::WalkAdaptor<S> robot;
  DribbleParams<S> dp;
  auto plain = make<S>(), drib = make<S>();
  const WalkCommand<S> fast(S(0.3), S(0.3), S(1.0));  // beyond the dribbling limits
  for (auto* w : {&plain, &drib}) {
    w->set_command(fast);
    w->start();
  }
  REQUIRE(drib.dribble(dp) == DribbleStatus::ok);
  CHECK(drib.dribbling());
  int checked = 0;
  for (int k = 0; k < 800; ++k) {
    const auto a = plain.update(upright<S>(frame_s * k)), b = drib.update(upright<S>(frame_s * k));
    REQUIRE(inside<S, fumanoid::BODY_DOF>(b.q, robot.lower(), robot.upper()));
    if (b.state != WalkerState::walking || k < 400) continue;
    // The plan: inside the dribbling speeds.
    CHECK(std::abs(b.plan.length_m) <= dp.max_vx / S(4) + tol<S>());
    CHECK(std::abs(b.plan.width_m) <= dp.max_vy / S(4) + tol<S>());
    CHECK(std::abs(b.plan.turn_rad) <= dp.max_turn / S(4) + tol<S>());
    // The lean settled: the torso shift differs from the plain walker's by lean_fraction of the stagger.
    CHECK(std::abs((b.torso_shift_m.x() - a.torso_shift_m.x()) - dp.lean_fraction * dp.stagger_m) < S(1e-3));
    ++checked;
  }
  CHECK(checked > 100);
  // Same plan on both for the feet comparison: a slow straight walk, then compare the feet at a boundary.
  auto p2 = make<S>(), d2 = make<S>();
  for (auto* w : {&p2, &d2}) {
    w->set_command({S(0.02), S(0), S(0)});
    w->start();
  }
  d2.dribble(dp);
  int boundaries = 0;
  for (int k = 0; k < 800; ++k) {
    const auto a = p2.update(upright<S>(frame_s * k)), b = d2.update(upright<S>(frame_s * k));
    bool boundary = false;
    for (std::size_t e = 0; e < b.n_events; ++e) boundary = boundary || b.events[e].kind == WalkerEventKind::step_completed;
    if (!boundary || k < 400) continue;
    ++boundaries;
    const std::size_t fr = dp.front == Side::left ? 0 : 1, bk = 1 - fr;
    // Front foot ahead by the stagger, the back one behind (relative to the plain walker's feet, same lean-free frame).
    const S lean = b.torso_shift_m.x() - a.torso_shift_m.x();
    CHECK(std::abs((b.feet[fr].p_TorsoSole.x() - a.feet[fr].p_TorsoSole.x()) - (dp.stagger_m - lean)) < S(1e-3));
    CHECK(std::abs((b.feet[bk].p_TorsoSole.x() - a.feet[bk].p_TorsoSole.x()) - (-dp.stagger_m - lean)) < S(1e-3));
    // Narrower by 2 · narrow_m: the smaller spread angle.
    const S wa = a.feet[0].p_TorsoSole.y() - a.feet[1].p_TorsoSole.y(), wb = b.feet[0].p_TorsoSole.y() - b.feet[1].p_TorsoSole.y();
    CHECK(std::abs((wa - wb) - S(2) * dp.narrow_m) < S(1e-3));
  }
  CHECK(boundaries > 5);
  // Off again: the feet go back to the plain walker's places.
  d2.stop_dribble();
  Vec<S, fumanoid::BODY_DOF> qa, qb;
  for (int k = 800; k < 1200; ++k) {
    qa = p2.update(upright<S>(frame_s * k)).q;
    qb = d2.update(upright<S>(frame_s * k)).q;
  }
  CHECK((qa - qb).norm() < S(1e-3));
}

TEST_CASE_TEMPLATE("ortho-dribbling: bad parameters and a fall are refused", S, float, double) {
  auto w = make<S>();
  DribbleParams<S> bad;
  bad.stagger_m = std::numeric_limits<S>::quiet_NaN();
  CHECK(w.dribble(bad) == DribbleStatus::invalid_config);
  bad = {};
  bad.lean_fraction = S(2);
  CHECK(w.dribble(bad) == DribbleStatus::invalid_config);
  CHECK_FALSE(w.dribbling());
  w.set_command({S(0.1), S(0), S(0)});
  w.start();
  for (int k = 0; k < 300; ++k) {
    SensorReadings<S> s = upright<S>(0.01 * k);
    if (k >= 150) {
      const S pitch = std::min(S(1.4), S(3) * S(0.01 * (k - 150)));
      s.imu.gyro_rad_s = Vec3<S>(S(0), pitch < S(1.4) ? S(3) : S(0), S(0));
      s.imu.accel_m_s2 = Vec3<S>(-std::sin(pitch), S(0), std::cos(pitch)) * gravity_v<S>;
    }
    w.update(s);
  }
  REQUIRE(w.state() == WalkerState::fallen);
  CHECK(w.dribble(DribbleParams<S>{}) == DribbleStatus::fallen);
}

TEST_CASE_TEMPLATE("hostile motion requests for thousands of frames: targets finite and inside the limits", S, float,
                   double) {
  const fumanoid::WalkAdaptor<S> robot;
  auto w = make<S>();
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(-1.0, 1.0), p(0.0, 1.0);
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  auto value = [&](double scale) -> S {  // mostly plausible, sometimes absurd or non-finite
    const double r = p(rng);
    if (r < 0.05) return nan;
    if (r < 0.08) return inf;
    if (r < 0.15) return S(1e6 * u(rng));
    return S(scale * u(rng));
  };
  std::size_t refused = 0, accepted = 0;
  for (int k = 0; k < 6000; ++k) {
    const double r = p(rng);
    if (r < 0.03) {
      const FootstepStatus st = w.push_footstep({p(rng) < 0.5 ? Side::left : Side::right, value(0.1), value(0.05), value(0.3)});
      (st == FootstepStatus::ok ? accepted : refused) += 1;
    } else if (r < 0.04) {
      const PositioningResult<S> pr = w.positioning_step(value(0.1), value(0.05), value(0.3));
      (pr.accepted() ? accepted : refused) += 1;
      if (pr.accepted()) CHECK(w.params().footsteps.reachable(pr.step));
    } else if (r < 0.07) {
      const KickResult<S> kr = w.kick({value(0.4), value(0.1), KickFoot::nearer});
      (kr.accepted() ? accepted : refused) += 1;
    } else if (r < 0.075) {
      DribbleParams<S> dp;
      dp.stagger_m = value(0.04);
      (w.dribble(dp) == DribbleStatus::ok ? accepted : refused) += 1;
    } else if (r < 0.08) {
      w.stop_dribble();
    } else if (r < 0.09) {
      w.set_command({value(0.3), value(0.1), value(0.5)});
    } else if (r < 0.095) {
      w.start();
    } else if (r < 0.097) {
      w.stop();
    }
    const auto f = w.update(upright<S>(0.01 * k));
    REQUIRE(inside<S, fumanoid::BODY_DOF>(f.q, robot.lower(), robot.upper()));
    CHECK(f.footsteps_queued <= w.footsteps().capacity());
  }
  CHECK(accepted > 20);
  CHECK(refused > 20);
}

TEST_CASE_TEMPLATE("positioning step while walking: the running step ends, the step is exact, then standing", S, float,
                   double) {
  const fumanoid::WalkAdaptor<S> robot;
  for (const Side expect : {Side::left, Side::right}) {
    auto w = make<S>();
    w.set_command({S(0.2), S(0), S(0.3)});
    w.start();
    int k = 0;
    for (; k < 250; ++k) w.update(upright<S>(frame_s * k));
    REQUIRE(w.state() == WalkerState::walking);
    const S sg = expect == Side::left ? S(1) : S(-1);
    const PositioningResult<S> r = w.positioning_step(S(0.05), sg * S(0.02), sg * S(0.1));
    REQUIRE(r.status == FootstepStatus::ok);
    CHECK(r.step.swing == expect);
    int served = 0, stopped = 0;
    for (; k < 700; ++k) {
      const auto f = w.update(upright<S>(frame_s * k));
      for (std::size_t e = 0; e < f.n_events; ++e) {
        const WalkerEvent<S>& ev = f.events[e];
        stopped += ev.kind == WalkerEventKind::stopped;
        if (ev.kind != WalkerEventKind::step_completed || ev.source != StepSource::positioning) continue;
        ++served;
        const Footstep<S> m = measured(f, ev.side, robot);
        CHECK(std::abs(m.x_m - r.step.x_m) < S(10) * tol<S>());
        CHECK(std::abs(m.y_m - r.step.y_m) < S(10) * tol<S>());
        CHECK(std::abs(m.yaw_rad - r.step.yaw_rad) < S(10) * tol<S>());
      }
    }
    CHECK(served == 1);
    CHECK(stopped == 1);
    CHECK(w.state() == WalkerState::standing);
    CHECK(w.parts().filter.value().norm() == S(0));
  }
}

namespace {
template <class S> struct PreviewPolicies : OpenLoop<S> {
  using WeightShift = PreviewSway<S>;
};
}  // namespace

template class legkit::gait::PreviewSway<float>;
template class legkit::gait::PreviewSway<double, 128>;

TEST_CASE_TEMPLATE("preview sway: toward the support foot, continuous, centred when the walk stops", S, float, double) {
  const fumanoid::WalkAdaptor<S> robot;
  WalkerParts<PreviewPolicies<S>> parts;
  ExponentialSmoothingParams<S> fp;
  fp.alpha.setZero();
  parts.filter = ExponentialSmoothing<S>(fp);
  parts.weight_shift = PreviewSway<S>(robot.com_height(), S(frame_s));
  REQUIRE(parts.weight_shift.ok());
  CHECK_FALSE(PreviewSway<S>{}.ok());  // no design: no shift
  Walker<fumanoid::WalkAdaptor<S>, PreviewPolicies<S>> w(robot, {}, parts);
  const S half = std::abs(robot.neutral_sole(Side::left).y() - robot.neutral_sole(Side::right).y()) / S(2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 16; ++i) {  // seeded footsteps (a full queue), forward and sideways-outward
    const Side side = i % 2 ? Side::right : Side::left;
    const S sg = side == Side::left ? S(1) : S(-1);
    REQUIRE(w.push_footstep({side, S(0.06 * u(rng)), sg * S(0.02 * u(rng)), S(0)}) == FootstepStatus::ok);
  }
  Vec<S, 2> prev = Vec<S, 2>::Zero();
  S max_jump = S(0), shift_at_stop = S(1);
  int toward = 0, mid = 0, stopped = 0;
  for (int k = 0; k < 1600; ++k) {
    const auto f = w.update(upright<S>(frame_s * k));
    REQUIRE(inside<S, fumanoid::BODY_DOF>(f.q, robot.lower(), robot.upper()));
    max_jump = std::max(max_jump, (f.torso_shift_m - prev).norm());
    if (f.state == WalkerState::stopping) shift_at_stop = f.torso_shift_m.norm();  // the closing step's last frame wins
    prev = f.torso_shift_m;
    for (std::size_t e = 0; e < f.n_events; ++e)
      if (f.events[e].kind == WalkerEventKind::stopped) ++stopped;
    if (f.state == WalkerState::walking && std::abs(f.step_progress - S(0.5)) < S(0.02)) {
      ++mid;
      const S sup_y = f.swing == Side::left ? S(-1) : S(1);  // the support foot's side
      if (f.torso_shift_m.y() * sup_y > S(0)) ++toward;
      CHECK(std::abs(f.torso_shift_m.y()) < half);
    }
  }
  CHECK(mid > 15);
  CHECK(toward == mid);            // at mid-step the torso is over the support foot's side
  CHECK(max_jump < S(0.004));      // no jump: under 4 mm a frame, across step boundaries too
  CHECK(stopped == 1);
  CHECK(shift_at_stop < S(0.002));  // centred when the walker stands
}
