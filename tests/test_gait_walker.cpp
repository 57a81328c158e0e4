// Properties of the walker (gait/walker.hpp, thesis §6.1–6.2, §7) on the
// FUmanoid and the OP3: slow start, the command only at step boundaries,
// stop after a full step, the same trajectories at 80, 100 and 200 frames/s,
// step synchronisation (on time, early, late, missed, a dead foot), events and
// listeners, odometry, the stabiliser slot, and bad input of every kind:
// every joint target finite and inside its limits.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "legkit/gait/walker.hpp"
#include "legkit/robots/fumanoid_walk.hpp"
#include "legkit/robots/op3_walk.hpp"

using namespace legkit;
using namespace legkit::gait;

// The adaptors model the walker's robot concept (checked here, not in their
// headers, so that units which include them pay no instantiation for it).
static_assert(WalkerRobot<fumanoid::WalkAdaptor<double>>);
static_assert(WalkerRobot<fumanoid::WalkAdaptor<float>>);
static_assert(WalkerRobot<op3::WalkAdaptor<double>>);
static_assert(WalkerRobot<op3::WalkAdaptor<float>>);

template class legkit::gait::Walker<fumanoid::WalkAdaptor<float>>;
template class legkit::gait::Walker<fumanoid::WalkAdaptor<double>>;
template class legkit::gait::Walker<op3::WalkAdaptor<double>>;
template class legkit::fumanoid::WalkAdaptor<float>;
template class legkit::op3::WalkAdaptor<float>;
template class legkit::gait::EventListeners<double, 4>;
template struct legkit::gait::WalkerParams<float>;
template struct legkit::gait::WalkerFrame<double, 21>;
template struct legkit::gait::WalkerParts<legkit::gait::DefaultPolicies<float>>;
template struct legkit::gait::NoContactSensing<float>;
template struct legkit::gait::SensedContact<float>;
template struct legkit::gait::NoStabilizer<float>;
template struct legkit::gait::StabilizerOutput<float>;
template struct legkit::gait::StabilizerInput<double>;
template class legkit::gait::StepSync<float>;
template class legkit::gait::StepSync<double>;
template class legkit::gait::FrameClock<float>;
template class legkit::gait::FrameClock<double>;

namespace {

template <class S> struct OpenLoop : DefaultPolicies<S> {
  using Contact = NoContactSensing<S>;
};

/// A filter that passes commands through (α = 0), so tests set plans exactly.
template <class S> ExponentialSmoothing<S> pass_through() {
  ExponentialSmoothingParams<S> p;
  p.alpha.setZero();
  return ExponentialSmoothing<S>(p);
}

template <class R, class P = OpenLoop<typename R::Scalar>>
Walker<R, P> make_walker(const R& robot, WalkerParams<typename R::Scalar> wp = {}) {
  WalkerParts<P> parts;
  parts.filter = pass_through<typename R::Scalar>();
  return Walker<R, P>(robot, wp, parts);
}

template <class S, int N> bool inside(const Vec<S, N>& q, const Vec<S, N>& lo, const Vec<S, N>& hi) {
  for (int j = 0; j < N; ++j)
    if (!std::isfinite(q(j)) || q(j) < lo(j) || q(j) > hi(j)) return false;
  return true;
}

/// The loads of a foot: `weight` spread over its four cells.
template <class S> FootLoadCells<S> cells(S weight) {
  FootLoadCells<S> c;
  c.load_N.fill(weight / S(4));
  return c;
}

template <class S> constexpr S tol() { return std::is_same_v<S, float> ? S(1e-4) : S(1e-9); }

struct Counter {
  std::array<int, 6> by_kind{};
  void on_event(const WalkerEvent<double>& e) noexcept { ++by_kind[static_cast<std::size_t>(e.kind)]; }
};

}  // namespace

TEST_CASE_TEMPLATE("slow start: the step height ramps up, no direction until the ramp is done", S, float, double) {
  const fumanoid::WalkAdaptor<S> robot;
  WalkerParams<S> wp;
  wp.slow_start_steps = 4;
  auto w = make_walker(robot, wp);
  w.set_command({S(0.2), S(0.05), S(0.3)});
  w.start();
  SensorReadings<S> s;
  std::vector<S> max_lift(12, S(0));
  std::vector<StepPlan<S>> plans(12);
  std::vector<S> max_dx(12, S(0));
  const Vec3<S> neutral = robot.neutral_sole(Side::left);
  for (int k = 0; k < 300; ++k) {
    s.time_s = 0.01 * k;
    const auto f = w.update(s);
    if (f.step >= 12) break;
    const std::size_t i = f.step;
    plans[i] = f.plan;
    for (std::size_t side = 0; side < 2; ++side) {
      const Vec3<S> n = robot.neutral_sole(side == 0 ? Side::left : Side::right);
      max_lift[i] = std::max(max_lift[i], f.feet[side].p_TorsoSole.z() - n.z());
      max_dx[i] = std::max(max_dx[i], std::abs(f.feet[side].p_TorsoSole.x() - n.x()));
    }
    if (i < 4) CHECK(f.state == WalkerState::starting);
  }
  (void)neutral;
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(!plans[i].moves());
    CHECK(plans[i].lift_m == doctest::Approx(double(wp.lift_m * S(i + 1) / S(4))));
    CHECK(max_lift[i] <= plans[i].lift_m + S(1e-6));
    CHECK(max_lift[i] > S(0.9) * plans[i].lift_m);
    CHECK(max_dx[i] < S(1e-6));  // in place
  }
  CHECK(plans[4].length_m == doctest::Approx(0.05));  // 0.2 m/s at 4 steps/s
  CHECK(plans[4].turn_rad == doctest::Approx(0.075));
  CHECK(plans[4].lift_m == doctest::Approx(double(wp.lift_m)));
}

TEST_CASE_TEMPLATE("the command is taken only at step boundaries; every change is continuous", S, float, double) {
  const fumanoid::WalkAdaptor<S> robot;
  WalkerParams<S> wp;
  wp.slow_start_steps = 0;
  auto w = make_walker(robot, wp);
  w.start();
  SensorReadings<S> s;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> v(-1.0, 1.0);
  const LimitedCommand<S> none{};
  (void)none;
  StepPlan<S> plan_in_step{};
  std::uint32_t step = 0;
  WalkCommand<S> last_cmd = WalkCommand<S>::Zero();
  std::array<Vec3<S>, 2> prev{};
  bool have_prev = false;
  S max_jump = S(0);
  for (int k = 0; k < 3000; ++k) {
    s.time_s = 0.01 * k;
    if (k % 7 == 0) {
      last_cmd = WalkCommand<S>(S(0.3 * v(rng)), S(0.12 * v(rng)), S(0.8 * v(rng)));
      w.set_command(last_cmd);
    }
    const auto f = w.update(s);
    bool boundary = false;
    for (std::size_t e = 0; e < f.n_events; ++e)
      if (f.events[e].kind == WalkerEventKind::step_completed) {
        boundary = true;
        // the plan is that of the limited command at the boundary
        const auto lc = w.parts().limiter.limit(last_cmd);
        const StepPlan<S> expect = StepPlan<S>::from_command(lc.command, wp.steps_per_s);
        CHECK(f.events[e].plan.length_m == doctest::Approx(double(expect.length_m)).epsilon(1e-5));
        CHECK(f.events[e].plan.width_m == doctest::Approx(double(expect.width_m)).epsilon(1e-5));
        CHECK(f.events[e].plan.turn_rad == doctest::Approx(double(expect.turn_rad)).epsilon(1e-5));
      }
    if (k == 0 || f.step != step) {
      CHECK((k == 0 || boundary));
      step = f.step;
      plan_in_step = f.plan;
    } else {
      CHECK(f.plan.length_m == plan_in_step.length_m);  // unchanged within a step
      CHECK(f.plan.width_m == plan_in_step.width_m);
      CHECK(f.plan.turn_rad == plan_in_step.turn_rad);
    }
    if (have_prev)
      for (std::size_t i = 0; i < 2; ++i) max_jump = std::max(max_jump, (f.feet[i].p_TorsoSole - prev[i]).norm());
    prev = {f.feet[0].p_TorsoSole, f.feet[1].p_TorsoSole};
    have_prev = true;
    CHECK(inside(f.q, robot.lower(), robot.upper()));
  }
  CHECK(step > 100);
  MESSAGE("largest foot-target change in one 10 ms frame: " << max_jump << " m");
  CHECK(max_jump < S(0.012));  // no jump at any boundary (the swing at 0.4 m/s moves ~6 mm a frame)
}

TEST_CASE_TEMPLATE("stop finishes the step, takes one closing step and stands on the neutral stance", S, float, double) {
  const fumanoid::WalkAdaptor<S> robot;
  WalkerParams<S> wp;
  wp.slow_start_steps = 2;
  auto w = make_walker(robot, wp);
  Counter c;
  SensorReadings<S> s;
  for (int cycle = 0; cycle < 5; ++cycle) {
    w.set_command({S(0.15), S(0.03 * (cycle % 3 - 1)), S(0.2)});
    w.start();
    int k0 = 0;
    std::uint32_t step_at_stop = 0;
    double t_stop = 0.0, t_standing = -1.0;
    for (int k = 0; k < 2000; ++k) {
      s.time_s = 100.0 * cycle + 0.01 * k;
      const auto f = w.update(s);
      if (k == 173 + 11 * cycle) {  // mid-step
        w.stop();
        step_at_stop = f.step;
        t_stop = s.time_s;
        k0 = k;
      }
      if (k0 > 0 && f.state == WalkerState::standing) {
        t_standing = s.time_s;
        CHECK(f.step - step_at_stop == 2);  // the running step and one closing step
        for (const Side side : {Side::left, Side::right}) {
          const Vec3<S> n = robot.neutral_sole(side);
          CHECK((f.feet[side == Side::left ? 0 : 1].p_TorsoSole - n).norm() < S(1e-5));
        }
        CHECK(inside(f.q, robot.lower(), robot.upper()));
        break;
      }
    }
    REQUIRE(t_standing > 0.0);
    CHECK(t_standing - t_stop <= 2.0 / double(wp.steps_per_s) + 1e-6);
    // standing: the targets stay put
    const auto a = w.update(s);
    s.time_s += 0.5;
    const auto b = w.update(s);
    CHECK((a.q - b.q).norm() < tol<S>());
    CHECK(b.state == WalkerState::standing);
  }
}

TEST_CASE_TEMPLATE("the same trajectories at 80, 100 and 200 frames/s", S, float, double) {
  const auto run = [](double rate, const auto& robot) {
    using R = std::decay_t<decltype(robot)>;
    WalkerParams<S> wp;
    auto w = make_walker(robot, wp);
    std::vector<std::array<Vec3<S>, 2>> at;  // foot targets every 50 ms
    SensorReadings<S> s;
    w.start();
    const int n = static_cast<int>(std::lround(12.0 * rate));
    const int every = static_cast<int>(std::lround(0.05 * rate));
    for (int k = 0; k < n; ++k) {
      s.time_s = k / rate;
      if (k % every == 0) {
        const int j = k / every;  // commands every 50 ms, the same at every rate
        w.set_command({S(0.02 * (j % 13)), S(0.01 * ((j % 7) - 3)), S(0.05 * ((j % 5) - 2))});
      }
      const auto f = w.update(s);
      if (k % every == 0) at.push_back({f.feet[0].p_TorsoSole, f.feet[1].p_TorsoSole});
      (void)sizeof(R);
    }
    return at;
  };
  const fumanoid::WalkAdaptor<S> fu;
  const op3::WalkAdaptor<S> op;
  for (int robot = 0; robot < 2; ++robot) {
    const auto a = robot == 0 ? run(100.0, fu) : run(100.0, op);
    for (const double rate : {80.0, 200.0}) {
      const auto b = robot == 0 ? run(rate, fu) : run(rate, op);
      REQUIRE(a.size() == b.size());
      S worst = S(0);
      for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t k = 0; k < 2; ++k) worst = std::max(worst, (a[i][k] - b[i][k]).norm());
      MESSAGE((robot == 0 ? "FUmanoid" : "OP3") << ": 100 vs " << rate << " frames/s, largest difference " << worst << " m");
      CHECK(worst < (std::is_same_v<S, float> ? S(2e-5) : S(1e-9)));
    }
  }
}

namespace {
/// A robot whose swing foot lands at `impact` of its step (fraction; > 1: late
/// by impact − 1 steps after the step's end; < 0: never): the loads the walker
/// reads, from its last frame.
template <class S> struct SyncScript {
  S impact = S(0.9);
  S weight = S(47);
  std::array<bool, 2> down{true, true};
  Side last_swing = Side::left;
  std::uint32_t last_step = 0;
  double end_time = -1.0;
  template <class F> void react(const F& f, double t, S T, std::array<bool, 2> dead = {}) {
    const std::size_t sw = f.swing == Side::left ? 0 : 1;
    if (f.step != last_step) {
      last_step = f.step;
      end_time = -1.0;
      down = {true, true};
    }
    if (f.state != WalkerState::walking && f.state != WalkerState::starting) {
      down = {true, true};
    } else {
      const S u = f.step_progress;
      if (u >= S(1) && end_time < 0.0) end_time = t;
      const bool in_air = u > S(0.05) && !(impact >= S(0) && impact <= S(1) && u >= impact);
      const bool late_landed = impact > S(1) && end_time >= 0.0 && t >= end_time + double((impact - S(1)) * T);
      down[sw] = !in_air || late_landed;
      down[1 - sw] = true;
    }
    for (std::size_t k = 0; k < 2; ++k)
      if (dead[k]) down[k] = false;
  }
  SensorReadings<S> readings(double t) const {
    SensorReadings<S> s;
    s.time_s = t;
    s.left_foot = cells<S>(down[0] ? weight : S(0));
    s.right_foot = cells<S>(down[1] ? weight : S(0));
    return s;
  }
};

template <class S> struct SyncResult {
  std::vector<double> step_durations;
  std::vector<ImpactTiming> timings;
  std::vector<S> errors;
  std::array<bool, 2> degraded{};
};

template <class S> SyncResult<S> run_sync(S impact, int frames, std::array<bool, 2> dead = {}) {
  const fumanoid::WalkAdaptor<S> robot;
  WalkerParams<S> wp;
  wp.slow_start_steps = 0;
  WalkerParts<DefaultPolicies<S>> parts;
  parts.filter = pass_through<S>();
  Walker<fumanoid::WalkAdaptor<S>, DefaultPolicies<S>> w(robot, wp, parts);
  SyncScript<S> script;
  script.impact = impact;
  SyncResult<S> out;
  double last_boundary = 0.0;
  w.start();
  for (int k = 0; k < frames; ++k) {
    const double t = 0.01 * k;
    const auto f = w.update(script.readings(t));
    for (std::size_t e = 0; e < f.n_events; ++e)
      if (f.events[e].kind == WalkerEventKind::step_completed) {
        out.step_durations.push_back(f.events[e].time_s - last_boundary);
        last_boundary = f.events[e].time_s;
        out.timings.push_back(f.events[e].timing);
        out.errors.push_back(f.events[e].impact_error_s);
      }
    out.degraded = f.report.contact_degraded;
    script.react(f, t + 0.01, S(1) / wp.steps_per_s, dead);
  }
  return out;
}
}  // namespace

TEST_CASE_TEMPLATE("step synchronisation: on time, early, late, missed (thesis 6.2)", S, float, double) {
  const double T = 0.25;
  SUBCASE("an impact in the window ends the step at the impact") {
    const auto r = run_sync<S>(S(0.86), 600);
    REQUIRE(r.step_durations.size() > 10);
    for (std::size_t i = 2; i < r.timings.size(); ++i) {
      CHECK(r.timings[i] == ImpactTiming::on_time);
      CHECK(r.step_durations[i] == doctest::Approx(0.86 * T).epsilon(0.05));
      CHECK(double(r.errors[i]) == doctest::Approx(-0.14 * T).epsilon(0.1));
    }
  }
  SUBCASE("an early impact: the step runs to its end") {
    const auto r = run_sync<S>(S(0.5), 600);
    for (std::size_t i = 2; i < r.timings.size(); ++i) {
      CHECK(r.timings[i] == ImpactTiming::early);
      CHECK(r.step_durations[i] == doctest::Approx(T).epsilon(0.05));
      CHECK(double(r.errors[i]) == doctest::Approx(-0.5 * T).epsilon(0.1));
    }
  }
  SUBCASE("a late impact: the walker waits for it") {
    const auto r = run_sync<S>(S(1.2), 600);
    for (std::size_t i = 2; i < r.timings.size(); ++i) {
      CHECK(r.timings[i] == ImpactTiming::late);
      CHECK(r.step_durations[i] == doctest::Approx(1.2 * T).epsilon(0.06));
      CHECK(double(r.errors[i]) == doctest::Approx(0.2 * T).epsilon(0.25));
    }
  }
  SUBCASE("no impact: the longest wait, then the next step anyway; a foot that keeps missing is degraded") {
    const auto r = run_sync<S>(S(-1), 600);
    REQUIRE(r.timings.size() > 8);
    for (std::size_t i = 1; i < 6; ++i) {
      CHECK(r.timings[i] == ImpactTiming::missed);
      CHECK(r.step_durations[i] == doctest::Approx(1.5 * T).epsilon(0.05));  // max_wait ½ step
    }
    CHECK(r.degraded[0]);
    CHECK(r.degraded[1]);
    CHECK(r.step_durations.back() == doctest::Approx(T).epsilon(0.05));  // not waited for any more
  }
  SUBCASE("a dead load cell foot: walking goes on, that foot degraded, the other synchronised") {
    const auto r = run_sync<S>(S(0.86), 900, {false, true});
    CHECK(r.degraded[1]);
    CHECK(!r.degraded[0]);
    CHECK(r.step_durations.size() > 25);
  }
}

TEST_CASE("events reach every registered listener once; the list never allocates past its capacity") {
  const fumanoid::WalkAdaptor<double> robot;
  auto w = make_walker(robot);
  Counter a, b;
  CHECK(w.listeners().add(a));
  CHECK(w.listeners().add(b));
  EventListeners<double, 2> small;
  CHECK(small.add(a));
  CHECK(small.add(b));
  CHECK(!small.add(a));  // full: refused, nothing overwritten
  CHECK(!small.add(nullptr, &a));
  CHECK(small.remove(&a) == 1);
  CHECK(small.size() == 1);
  SensorReadings<double> s;
  int steps = 0, started = 0, stopped = 0;
  w.set_command({0.1, 0.0, 0.0});
  w.start();
  for (int k = 0; k < 500; ++k) {
    s.time_s = 0.01 * k;
    if (k == 400) w.stop();
    const auto f = w.update(s);
    for (std::size_t e = 0; e < f.n_events; ++e) {
      steps += f.events[e].kind == WalkerEventKind::step_completed;
      started += f.events[e].kind == WalkerEventKind::started;
      stopped += f.events[e].kind == WalkerEventKind::stopped;
    }
  }
  CHECK(started == 1);
  CHECK(stopped == 1);
  CHECK(steps == static_cast<int>(w.steps()));
  for (const Counter* c : {&a, &b}) {
    CHECK(c->by_kind[static_cast<std::size_t>(WalkerEventKind::step_completed)] == steps);
    CHECK(c->by_kind[static_cast<std::size_t>(WalkerEventKind::started)] == 1);
    CHECK(c->by_kind[static_cast<std::size_t>(WalkerEventKind::stopped)] == 1);
  }
  CHECK(w.listeners().remove(&a) == 1);
}

TEST_CASE_TEMPLATE("odometry: the torso's path from the support feet", S, float, double) {
  const fumanoid::WalkAdaptor<S> robot;
  WalkerParams<S> wp;
  wp.slow_start_steps = 0;
  for (const WalkCommand<S>& c : {WalkCommand<S>(S(0.2), S(0), S(0)), WalkCommand<S>(S(0), S(0.08), S(0)),
                                 WalkCommand<S>(S(0), S(0), S(0.4))}) {
    auto w = make_walker(robot, wp);
    w.set_command(c);
    w.start();
    SensorReadings<S> s;
    for (int k = 0; k <= 1000; ++k) {  // 10 s: 40 steps
      s.time_s = 0.01 * k;
      w.update(s);
    }
    const Odometry<S> o = w.odometry();
    const S n = S(w.steps());
    CHECK(n == doctest::Approx(40).epsilon(0.03));
    // the first step starts from the stance and blends in: ½ a step less
    const S steps_moving = n - S(0.5);
    CHECK(o.yaw == doctest::Approx(double(c(2) / wp.steps_per_s * steps_moving)).epsilon(0.03).scale(0.02));
    if (c(2) == S(0)) {
      CHECK(o.x == doctest::Approx(double(c(0) / wp.steps_per_s * steps_moving)).epsilon(0.03).scale(0.02));
      CHECK(o.y == doctest::Approx(double(c(1) / wp.steps_per_s * steps_moving)).epsilon(0.06).scale(0.02));
    }
  }
}

namespace {
template <class S> struct Pushy {  // a stabiliser for the slot's contract
  using Scalar = S;
  int mode = 0;
  void update(const StabilizerInput<S>& in, StabilizerOutput<S>& out) noexcept {
    if (in.sensors == nullptr) return;
    if (mode == 1) out.leg[0].hip_roll_rad = std::numeric_limits<S>::quiet_NaN();
    if (mode == 2) out.leg[0].hip_roll_rad = out.leg[1].ankle_roll_rad = S(10);  // far beyond the limits
    if (mode == 3) out.leg[0].p_sole_m.z() = S(-0.5);                          // beyond the leg's reach
    if (mode == 4) out.hold_step = true;
  }
  void reset() noexcept {}
};
template <class S> struct PushyPolicies : OpenLoop<S> {
  using Stabilizer = Pushy<S>;
};
}  // namespace

TEST_CASE_TEMPLATE("the stabiliser slot: non-finite dropped, joints clamped, unreachable targets reported", S, float, double) {
  const fumanoid::WalkAdaptor<S> robot;
  for (int mode = 1; mode <= 3; ++mode) {
    CAPTURE(mode);
    WalkerParts<PushyPolicies<S>> parts;
    parts.stabilizer.mode = mode;
    Walker<fumanoid::WalkAdaptor<S>, PushyPolicies<S>> w(robot, {}, parts);
    w.start();
    SensorReadings<S> s;
    for (int k = 0; k < 100; ++k) {
      s.time_s = 0.01 * k;
      const auto f = w.update(s);
      CHECK(inside(f.q, robot.lower(), robot.upper()));
      if (mode == 1) CHECK(f.report.stabilizer_nonfinite);
      if (mode == 2) CHECK(f.report.joints_clamped == 2);
      if (mode == 3) {
        CHECK(f.report.ik[0].clamped);
        CHECK(f.report.ik[0].status == LegIkStatus::too_far);
        CHECK(f.report.ik[1].status == LegIkStatus::ok);
      }
      CHECK(!f.report.ok());
    }
  }
}

TEST_CASE_TEMPLATE("bad input is reported and held; the targets stay finite and inside the limits", S, float, double) {
  const fumanoid::WalkAdaptor<S> robot;
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  auto w = make_walker(robot);
  w.start();
  SensorReadings<S> s;
  for (int k = 0; k < 50; ++k) {
    s.time_s = 0.01 * k;
    w.update(s);
  }
  SUBCASE("non-finite command: the filter holds, reported") {
    w.set_command({S(0.1), S(0), S(0)});
    w.set_command({nan, S(0), S(0)});
    const auto f = w.update(s);
    CHECK(f.report.command == PolicyStatus::nonfinite_input);
    CHECK(w.parts().filter.value()(0) == doctest::Approx(0.1));
    w.set_command({S(0), inf, S(0)});
    CHECK(w.update(s).report.command == PolicyStatus::nonfinite_input);
  }
  SUBCASE("a command beyond the speed limits: clipped along its ray at the next step") {
    w.set_command({S(5), S(0), S(0)});
    bool clipped = false;
    for (int k = 50; k < 120; ++k) {
      s.time_s = 0.01 * k;
      const auto f = w.update(s);
      if (f.report.command_clipped) {
        clipped = true;
        CHECK(f.plan.length_m * w.params().steps_per_s <= SpeedLimits<S>{}.forward_max_m_s * S(1.0001));
      }
    }
    CHECK(clipped);
  }
  SUBCASE("frame times: NaN, repeated, backwards, a jump") {
    const auto base = w.update(s);
    const S ticks = w.clock().step_ticks();
    for (const double bad : {double(nan), double(inf), s.time_s, s.time_s - 1.0}) {
      SensorReadings<S> b = s;
      b.time_s = bad;
      const auto f = w.update(b);
      CHECK((f.report.time == FrameTime::nonfinite || f.report.time == FrameTime::not_increasing));
      CHECK(w.clock().step_ticks() == ticks);  // nothing advanced
      CHECK(inside(f.q, robot.lower(), robot.upper()));
      CHECK(f.step == base.step);
    }
    SensorReadings<S> jump = s;
    jump.time_s = s.time_s + 1000.0;
    const auto f = w.update(jump);
    CHECK(f.report.time == FrameTime::too_large);
    CHECK(inside(f.q, robot.lower(), robot.upper()));
  }
  SUBCASE("non-finite sensors") {
    SensorReadings<S> b = s;
    b.time_s += 0.01;
    b.left_foot.load_N[2] = nan;
    b.right_foot.load_N[0] = inf;
    b.imu.roll_rad = nan;
    b.imu.gyro_rad_s.setConstant(inf);
    const auto f = w.update(b);
    CHECK(f.report.fall == PolicyStatus::nonfinite_input);
    CHECK(f.state != WalkerState::fallen);
    CHECK(inside(f.q, robot.lower(), robot.upper()));
  }
  SUBCASE("invalid parameters: the stance, reported, no walking") {
    // 0, a subnormal (its step period overflows: found by fuzz_walker), just below the 0.1 bound, above 20.
    for (const S f_step : {S(0), std::numeric_limits<S>::denorm_min(), S(0.099), S(20.5)}) {
      CAPTURE(f_step);
      WalkerParams<S> bad;
      bad.steps_per_s = f_step;
      CHECK(!bad.valid());
      auto v = make_walker(robot, bad);
      v.start();
      SensorReadings<S> b = s;
      for (int k = 0; k < 20; ++k) {
        b.time_s += 0.01;
        const auto f = v.update(b);
        CHECK(!f.report.config_valid);
        CHECK(f.state == WalkerState::standing);
        CHECK((f.q - robot.stance()).norm() == S(0));
        CHECK((std::isfinite(f.odometry.x) && std::isfinite(f.odometry.y) && std::isfinite(f.odometry.yaw)));
      }
    }
    WalkerParams<S> slowest;
    slowest.steps_per_s = S(0.1);
    CHECK(slowest.valid());
  }
}

TEST_CASE_TEMPLATE("a fall stops the walker with an event; no further steps until reset", S, float, double) {
  const op3::WalkAdaptor<S> robot;
  auto w = make_walker(robot);
  w.set_command({S(0.1), S(0), S(0)});
  w.start();
  SensorReadings<S> s;
  int falls = 0;
  Vec<S, op3::BODY_DOF> held = Vec<S, op3::BODY_DOF>::Zero();
  std::uint32_t steps_at_fall = 0;
  for (int k = 0; k < 300; ++k) {
    s.time_s = 0.01 * k;
    if (k >= 150) {  // falling forward at 3 rad/s: gyro and gravity as the IMU measures them
      const S pitch = std::min(S(1.4), S(3) * S(0.01 * (k - 150)));
      s.imu.gyro_rad_s = Vec3<S>(S(0), pitch < S(1.4) ? S(3) : S(0), S(0));
      s.imu.accel_m_s2 = Vec3<S>(-std::sin(pitch), S(0), std::cos(pitch)) * gravity_v<S>;
    } else {
      s.imu.accel_m_s2 = Vec3<S>(S(0), S(0), gravity_v<S>);
    }
    const auto f = w.update(s);
    for (std::size_t e = 0; e < f.n_events; ++e)
      if (f.events[e].kind == WalkerEventKind::fall) {
        ++falls;
        CHECK(f.events[e].direction == FallDirection::forward);
        held = f.q;
        steps_at_fall = f.step;
      }
    if (k > 160) {
      CHECK(f.state == WalkerState::fallen);
      CHECK((f.q - held).norm() == S(0));
      CHECK(f.step == steps_at_fall);
    }
  }
  CHECK(falls == 1);
  w.reset();
  s.imu.gyro_rad_s.setZero();
  s.imu.accel_m_s2 = Vec3<S>(S(0), S(0), gravity_v<S>);
  s.time_s += 1.0;
  CHECK(w.update(s).state == WalkerState::standing);
}

TEST_CASE_TEMPLATE("hostile input for thousands of frames: every target finite and inside its limits", S, float, double) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto wild = [&]() -> S {
    const double r = u(rng);
    if (r < 0.05) return std::numeric_limits<S>::quiet_NaN();
    if (r < 0.08) return (u(rng) < 0.5 ? -1 : 1) * std::numeric_limits<S>::infinity();
    if (r < 0.12) return S((u(rng) - 0.5) * 1e30);
    if (r < 0.15) return std::numeric_limits<S>::denorm_min();
    return S((u(rng) - 0.5) * 2.0);
  };
  const auto hammer = [&](auto& w, const auto& robot) {
    SensorReadings<S> s;
    double t = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const double r = u(rng);
      t = r < 0.02 ? std::numeric_limits<double>::quiet_NaN() : (r < 0.05 ? t - 0.3 : (std::isfinite(t) ? t : 0.0) + (r < 0.07 ? 5.0 : 0.01));
      s.time_s = t;
      for (auto* c : {&s.left_foot, &s.right_foot})
        for (S& cell : c->load_N) cell = u(rng) < 0.3 ? wild() * S(50) : S(12);
      s.imu.roll_rad = u(rng) < 0.01 ? wild() : S(0);
      s.imu.pitch_rad = u(rng) < 0.01 ? wild() : S(0);
      s.imu.gyro_rad_s = Vec3<S>(wild(), wild(), wild()) * S(u(rng) < 0.01 ? 1 : 0);
      if (u(rng) < 0.05) w.set_command({wild(), wild(), wild()});
      if (u(rng) < 0.01) w.start();
      if (u(rng) < 0.005) w.stop();
      if (u(rng) < 0.002) w.reset();
      const auto f = w.update(s);
      REQUIRE(inside(f.q, robot.lower(), robot.upper()));
      REQUIRE(f.n_events <= f.max_events);
      REQUIRE(std::isfinite(f.step_progress));
      REQUIRE(std::isfinite(f.odometry.x));
    }
  };
  const fumanoid::WalkAdaptor<S> fu;
  WalkerParts<DefaultPolicies<S>> parts;
  Walker<fumanoid::WalkAdaptor<S>> a(fu, {}, parts);
  hammer(a, fu);
  const op3::WalkAdaptor<S> op;
  Walker<op3::WalkAdaptor<S>> b(op);
  hammer(b, op);
}

// Found while splitting the walker: reset() kept an impact measured in the
// running step, so the first step after a reset reported that stale timing.
TEST_CASE_TEMPLATE("StepSync::reset forgets the impact of the running step", S, float, double) {
  const WalkerParams<S> wp;
  PhaseClock<S> clock;
  clock.reset(Side::left);
  StepSync<S> sync;
  ContactUpdate<S> lifted;  // both feet lifted: the swing foot is up
  const S dt = S(0.01);
  sync.advance(clock, 0.01, dt, lifted, true, false, wp);
  ContactUpdate<S> down = lifted;
  const std::size_t sw = clock.swing_side() == Side::left ? 0 : 1;
  down.loaded[sw] = true;
  down.event[sw] = {ContactEventKind::touchdown, 0.02};
  sync.advance(clock, 0.02, dt, down, true, false, wp);  // early in the step
  StepSync<S> kept = sync;
  kept.complete(clock.swing_side(), 0);
  REQUIRE(kept.timing().last == ImpactTiming::early);  // the impact was measured
  sync.reset();
  sync.complete(clock.swing_side(), 0);
  CHECK(sync.timing().last == ImpactTiming::none);
  CHECK(sync.timing().last_error_s == S(0));
}
