// The stabilisers of legkit/stabilize/ (thesis §6.5 and the capture-point
// extension) as properties: the correcting direction for a load on either
// foot edge, saturation at their limits, zero output on zero error, neutral
// output and a reason for NaN/inf sensors, dead cells and bad parameters,
// and the sum of several equal to the sum of their outputs; the sagittal
// ankle strategy likewise for a load on the toes or the heel; the gyro
// feedback's gains, bound, low-pass and leg choice.
#include "legkit/gait/walker.hpp"
#include "legkit/robots/fumanoid_walk.hpp"
#include "legkit/stabilize/ankle_strategy.hpp"
#include "legkit/stabilize/arm_swing.hpp"
#include "legkit/stabilize/capture_point.hpp"
#include "legkit/stabilize/gyro_feedback.hpp"
#include "legkit/stabilize/hip_strategy.hpp"
#include "legkit/stabilize/sagittal_ankle_strategy.hpp"
#include "legkit/stabilize/stabilizer_sum.hpp"
#include "legkit/stabilize/tilt_reduction.hpp"
#include "legkit/stabilize/v_foot_placement.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace legkit;
using namespace legkit::stabilize;

namespace {

template <class S> struct Tol;
template <> struct Tol<float> { static constexpr float v = 1e-5f; };
template <> struct Tol<double> { static constexpr double v = 1e-12; };

/// A frame on one support foot with `load` N split so that d/Σp = skew (left edge positive).
template <class S> struct Frame {
  SensorReadings<S> sensors{};
  gait::StabilizerInput<S> in{};
  Frame(Side support, S skew, S load = S(40)) {
    FootLoadCells<S>& f = support == Side::left ? sensors.left_foot : sensors.right_foot;
    const S l = load * (S(1) + skew) / S(4), r = load * (S(1) - skew) / S(4);
    f.load_N = {l, r, l, r};
    in.sensors = &sensors;
    in.state = gait::WalkerState::walking;
    in.swing = support == Side::left ? Side::right : Side::left;
    in.contact.loaded[support == Side::left ? 0 : 1] = true;
    in.dt_s = S(0.01);
  }
};

template <class St> gait::StabilizerOutput<typename St::Scalar> run(St& s, const gait::StabilizerInput<typename St::Scalar>& in) {
  gait::StabilizerOutput<typename St::Scalar> out;
  s.update(in, out);
  return out;
}

template <class S> bool zero(const gait::StabilizerOutput<S>& o) {
  bool z = o.torso_shift_m.isZero(0) && !o.hold_step;
  for (const auto& c : o.leg)
    z = z && c.p_sole_m.isZero(0) && c.yaw_rad == S(0) && c.hip_roll_rad == S(0) && c.ankle_roll_rad == S(0) &&
        c.hip_pitch_rad == S(0) && c.ankle_pitch_rad == S(0) && c.shoulder_pitch_rad == S(0) && c.shoulder_roll_rad == S(0);
  return z;
}

template <class S> bool finite(const gait::StabilizerOutput<S>& o) {
  bool f = o.torso_shift_m.allFinite();
  for (const auto& c : o.leg)
    f = f && c.p_sole_m.allFinite() && std::isfinite(c.hip_roll_rad) && std::isfinite(c.ankle_roll_rad) &&
        std::isfinite(c.shoulder_pitch_rad) && std::isfinite(c.yaw_rad) && std::isfinite(c.ankle_pitch_rad);
  return f;
}

}  // namespace

TEST_CASE_TEMPLATE("ankle strategy rolls the support ankle against the loaded edge, up to its threshold", S, float, double) {
  AnkleStrategyParams<S> p;
  p.pd.nominal_rate = S(0);  // the raw d / Σp (the learned profile: its own test)
  REQUIRE(p.check().ok());
  std::mt19937 rng(42);
  std::uniform_real_distribution<S> skew(S(-1), S(1));
  for (int i = 0; i < 200; ++i) {
    const Side side = i % 2 ? Side::left : Side::right;
    const S k = skew(rng);
    AnkleStrategy<S> a(p);
    Frame<S> f(side, k);
    const auto o = run(a, f.in);
    CHECK(a.status() == StabilizerStatus::ok);
    const std::size_t s = side == Side::left ? 0 : 1;
    const S roll = o.leg[s].ankle_roll_rad;
    CHECK(o.leg[1 - s].ankle_roll_rad == S(0));  // only the support foot
    CHECK(std::abs(roll) <= p.threshold_rad);
    if (std::abs(k) <= p.pd.dead_band) CHECK(roll == S(0));
    else CHECK(roll * k > S(0));  // load on the left edge (k > 0): positive roll, the lifted right edge pressed down
    CHECK(o.leg[s].hip_roll_rad == S(0));
  }
  // A full edge load with a large gain saturates at the threshold.
  p.pd.kp = S(100);
  AnkleStrategy<S> a(p);
  Frame<S> f(Side::left, S(1));
  CHECK(run(a, f.in).leg[0].ankle_roll_rad == doctest::Approx(p.threshold_rad).epsilon(Tol<S>::v));
}

TEST_CASE_TEMPLATE("ankle output low-pass: moves toward the correction, never past it, decays without load", S, float, double) {
  AnkleStrategyParams<S> p;
  p.pd.nominal_rate = S(0);
  AnkleStrategy<S> raw(p);
  p.output_tau_s = S(0.05);
  AnkleStrategy<S> smooth(p);
  Frame<S> f(Side::left, S(0.8));
  const S target = run(raw, f.in).leg[0].ankle_roll_rad;
  REQUIRE(target > S(0));
  S prev = S(0);
  for (int k = 0; k < 100; ++k) {
    const S y = run(smooth, f.in).leg[0].ankle_roll_rad;
    CHECK(y >= prev);
    if (k < 20) CHECK(y > prev);
    CHECK(y <= target + Tol<S>::v);
    prev = y;
  }
  CHECK(prev == doctest::Approx(target).epsilon(S(1e-3)));
  Frame<S> lifted(Side::left, S(0.8), S(0));  // no support load: the correction decays to 0
  for (int k = 0; k < 100; ++k) {
    const S y = run(smooth, lifted.in).leg[0].ankle_roll_rad;
    CHECK(y <= prev);
    if (k < 20) CHECK(y < prev);
    CHECK(y >= S(0));
    prev = y;
  }
  CHECK(smooth.status() == StabilizerStatus::no_support_load);
  p.output_tau_s = S(-1);
  CHECK(p.check().error == ConfigError::negative);
}

TEST_CASE_TEMPLATE("ankle and hip strategies: zero error, NaN cells, dead foot, standing, bad parameters", S, float, double) {
  AnkleStrategy<S> a;
  HipStrategy<S> h;
  Frame<S> even(Side::right, S(0));
  CHECK(zero(run(a, even.in)));
  CHECK(zero(run(h, even.in)));
  CHECK(a.status() == StabilizerStatus::ok);
  Frame<S> nan(Side::left, S(0.9));
  nan.sensors.left_foot.load_N[1] = std::numeric_limits<S>::quiet_NaN();
  CHECK(zero(run(a, nan.in)));
  CHECK(a.status() == StabilizerStatus::nonfinite_input);
  CHECK(zero(run(h, nan.in)));
  CHECK(h.status() == StabilizerStatus::nonfinite_input);
  Frame<S> inf(Side::left, S(0.9));
  inf.sensors.left_foot.load_N[0] = std::numeric_limits<S>::infinity();
  CHECK(zero(run(a, inf.in)));
  CHECK(a.status() == StabilizerStatus::nonfinite_input);
  Frame<S> dead(Side::left, S(0.9), S(0));  // every cell of the support foot reads 0
  CHECK(zero(run(a, dead.in)));
  CHECK(a.status() == StabilizerStatus::no_support_load);
  Frame<S> standing(Side::left, S(0.9));
  standing.in.state = gait::WalkerState::standing;
  CHECK(zero(run(a, standing.in)));
  CHECK(a.status() == StabilizerStatus::inactive);
  AnkleStrategyParams<S> bad;
  bad.pd.kp = std::numeric_limits<S>::quiet_NaN();
  CHECK(!bad.check().ok());
  AnkleStrategy<S> b(bad);
  Frame<S> f(Side::left, S(0.9));
  CHECK(zero(run(b, f.in)));
  CHECK(b.status() == StabilizerStatus::invalid_config);
  HipStrategyParams<S> hb;
  hb.ratio = S(-1);
  CHECK(hb.check().error == ConfigError::negative);
}

/// A frame on one support foot with `load` N split so that (front − back)/Σp = skew.
template <class S> Frame<S> toe_frame(Side support, S skew, S load = S(40)) {
  Frame<S> f(support, S(0), load);
  FootLoadCells<S>& c = support == Side::left ? f.sensors.left_foot : f.sensors.right_foot;
  const S front = load * (S(1) + skew) / S(4), back = load * (S(1) - skew) / S(4);
  c.load_N = {back, back, front, front};  // cell order: back_left, back_right, front_left, front_right
  return f;
}

TEST_CASE_TEMPLATE("a subnormal or tiny dt: every load strategy's output finite and within its bound (fuzz_stabilizers)",
                   S, float, double) {
  AnkleStrategyParams<S> ap;
  ap.pd.kd = S(0);  // kd 0 turned an infinite rate into 0·inf = NaN
  ap.pd.nominal_rate = S(0);
  HipStrategyParams<S> hp;
  hp.pd = ap.pd;
  hp.ratio = S(0);
  SagittalAnkleParams<S> sp;
  sp.pd = ap.pd;
  sp.pd.kd = S(0.1);
  for (const S dt : {std::numeric_limits<S>::denorm_min(), S(4) * std::numeric_limits<S>::denorm_min(), S(1e-30)}) {
    AnkleStrategy<S> a(ap);
    HipStrategy<S> h(hp);
    SagittalAnkleStrategy<S> g(sp);
    for (int k = 0; k < 6; ++k) {
      const S skew = k % 2 ? S(0.9) : S(-0.9);  // the largest error steps between frames
      Frame<S> f(Side::left, skew);
      f.in.dt_s = dt;
      const Frame<S> t = toe_frame(Side::left, skew);
      gait::StabilizerInput<S> ti = t.in;
      ti.sensors = &t.sensors;
      ti.dt_s = dt;
      const auto oa = run(a, f.in), oh = run(h, f.in), og = run(g, ti);
      REQUIRE(finite(oa));
      REQUIRE(finite(oh));
      REQUIRE(finite(og));
      CHECK(std::abs(oa.leg[0].ankle_roll_rad) <= ap.threshold_rad);
      CHECK(std::abs(oh.leg[0].hip_roll_rad) <= hp.max_hip_rad);
      CHECK(std::abs(og.leg[0].ankle_pitch_rad) <= sp.threshold_rad);
    }
  }
}

TEST_CASE_TEMPLATE("one dead cell: the ankle output stays finite and within its threshold", S, float, double) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<S> skew(S(-1), S(1));
  AnkleStrategy<S> a;
  HipStrategy<S> h;
  for (int i = 0; i < 100; ++i) {
    Frame<S> f(Side::left, skew(rng));
    f.sensors.left_foot.load_N[static_cast<std::size_t>(i % 4)] = S(0);
    const auto oa = run(a, f.in);
    const auto oh = run(h, f.in);
    CHECK(finite(oa));
    CHECK(std::abs(oa.leg[0].ankle_roll_rad) <= a.params().threshold_rad);
    CHECK(std::abs(oh.leg[0].hip_roll_rad) <= h.params().max_hip_rad);
  }
}

TEST_CASE_TEMPLATE("sagittal load difference: front minus back, offsets removed, NaN refused", S, float, double) {
  FootLoadCells<S> c;
  c.load_N = {S(1), S(2), S(5), S(7)};
  const std::array<S, load_cell::count> off{S(0.5), S(0.5), S(1), S(1)};
  const auto d = sagittal_load_difference(c, off);
  CHECK(d.status == PolicyStatus::ok);
  CHECK(d.d_N == doctest::Approx((S(4) + S(6)) - (S(0.5) + S(1.5))));
  CHECK(lateral_load_difference(c, off).d_N == doctest::Approx((S(0.5) + S(4)) - (S(1.5) + S(6))));
  c.load_N[2] = std::numeric_limits<S>::quiet_NaN();
  const auto n = sagittal_load_difference(c, off);
  CHECK(n.status == PolicyStatus::nonfinite_input);
  CHECK(n.d_N == S(0));
}

TEST_CASE_TEMPLATE("sagittal ankle strategy pitches the support ankle against the loaded toes or heel, up to its threshold",
                   S, float, double) {
  SagittalAnkleParams<S> p;
  p.pd.nominal_rate = S(0);  // the raw dx / Σp
  REQUIRE(p.check().ok());
  std::mt19937 rng(43);
  std::uniform_real_distribution<S> skew(S(-1), S(1));
  for (int i = 0; i < 200; ++i) {
    const Side side = i % 2 ? Side::left : Side::right;
    const S k = skew(rng);
    SagittalAnkleStrategy<S> a(p);
    const Frame<S> f = toe_frame(side, k);
    gait::StabilizerInput<S> in = f.in;
    in.sensors = &f.sensors;
    const auto o = run(a, in);
    CHECK(a.status() == StabilizerStatus::ok);
    const std::size_t s = side == Side::left ? 0 : 1;
    const S pitch = o.leg[s].ankle_pitch_rad;
    CHECK(o.leg[1 - s].ankle_pitch_rad == S(0));  // only the support foot
    CHECK(std::abs(pitch) <= p.threshold_rad);
    if (std::abs(k) <= p.pd.dead_band) CHECK(pitch == S(0));
    else CHECK(pitch * k < S(0));  // load on the toes (k > 0): negative pitch, the toes up, the heel pressed down
    CHECK(o.leg[s].ankle_roll_rad == S(0));  // the lateral split is even
  }
  p.pd.kp = S(100);
  SagittalAnkleStrategy<S> a(p);
  const Frame<S> f = toe_frame(Side::left, S(-1));
  gait::StabilizerInput<S> in = f.in;
  in.sensors = &f.sensors;
  CHECK(run(a, in).leg[0].ankle_pitch_rad == doctest::Approx(p.threshold_rad).epsilon(Tol<S>::v));
}

TEST_CASE_TEMPLATE("sagittal ankle strategy: even load, NaN cells, dead foot, standing, bad parameters", S, float, double) {
  SagittalAnkleStrategy<S> a;
  Frame<S> even(Side::right, S(0.7));  // all the deviation lateral: nothing sagittal to correct
  CHECK(zero(run(a, even.in)));
  CHECK(a.status() == StabilizerStatus::ok);
  Frame<S> nan(Side::left, S(0));
  nan.sensors.left_foot.load_N[3] = std::numeric_limits<S>::quiet_NaN();
  CHECK(zero(run(a, nan.in)));
  CHECK(a.status() == StabilizerStatus::nonfinite_input);
  Frame<S> dead(Side::left, S(0), S(0));
  CHECK(zero(run(a, dead.in)));
  CHECK(a.status() == StabilizerStatus::no_support_load);
  Frame<S> standing(Side::left, S(0));
  standing.in.state = gait::WalkerState::standing;
  CHECK(zero(run(a, standing.in)));
  CHECK(a.status() == StabilizerStatus::inactive);
  SagittalAnkleParams<S> bad;
  bad.threshold_rad = S(-0.1);
  CHECK(bad.check().error == ConfigError::negative);
  bad = {};
  bad.pd.dead_band = std::numeric_limits<S>::infinity();
  CHECK(!bad.check().ok());
  SagittalAnkleStrategy<S> b(bad);
  const Frame<S> f = toe_frame(Side::left, S(0.9));
  gait::StabilizerInput<S> in = f.in;
  in.sensors = &f.sensors;
  CHECK(zero(run(b, in)));
  CHECK(b.status() == StabilizerStatus::invalid_config);
}

TEST_CASE_TEMPLATE("hip strategy: only beyond the ankle's threshold, opposite, 4 : 1, holds the step", S, float, double) {
  HipStrategyParams<S> hp;
  hp.pd.nominal_rate = S(0);
  AnkleStrategyParams<S> ap;
  ap.pd = hp.pd;
  ap.threshold_rad = hp.threshold_rad;
  for (const Side side : {Side::left, Side::right}) {
    for (int i = -20; i <= 20; ++i) {
      const S k = S(i) / S(20);
      HipStrategy<S> h(hp);
      AnkleStrategy<S> a(ap);
      Frame<S> f(side, k);
      const std::size_t s = side == Side::left ? 0 : 1;
      const auto oh = run(h, f.in);
      const auto oa = run(a, f.in);
      const S hip = oh.leg[s].hip_roll_rad, ankle = oa.leg[s].ankle_roll_rad;
      // u of the PD (no derivative in the first frame)
      const S e = std::abs(k) <= hp.pd.dead_band ? S(0) : std::copysign(std::abs(k) - hp.pd.dead_band, k);
      const S u = hp.pd.kp * e;
      if (std::abs(u) <= hp.threshold_rad) {
        CHECK(hip == S(0));
        CHECK(!oh.hold_step);
      } else {
        CHECK(hip * ankle < S(0));  // opposite to the ankle
        CHECK(std::abs(ankle) == doctest::Approx(hp.threshold_rad).epsilon(Tol<S>::v));
        CHECK(std::abs(hip) == doctest::Approx(std::min(hp.max_hip_rad, hp.ratio * (std::abs(u) - hp.threshold_rad)))
                                   .epsilon(S(100) * Tol<S>::v));
        CHECK(oh.hold_step);
      }
    }
  }
}

TEST_CASE_TEMPLATE("the learned load profile: the gait's own load roll is no error, a deviation from it is", S, float, double) {
  AnkleStrategy<S> a;
  const auto gait_d = [](S u) { return S(0.95) - S(1.4) * u; };  // outer edge at touchdown, rolling inward
  for (int step = 0; step < 40; ++step) {
    const Side side = step % 2 ? Side::left : Side::right;
    for (int k = 0; k < 25; ++k) {
      const S u = S(k) / S(25);
      Frame<S> f(side, side_sign<S>(side) * gait_d(u));
      f.in.step_progress = u;
      const auto o = run(a, f.in);
      const std::size_t s = side_index(side);
      if (step < 2) CHECK(o.leg[s].ankle_roll_rad == S(0));  // not trusted yet
      if (step >= 20) CHECK(std::abs(o.leg[s].ankle_roll_rad) < S(1e-3));  // learned: no correction
    }
  }
  // The same step with the load pushed toward the left edge: a correction against it.
  for (int k = 0; k < 25; ++k) {
    const S u = S(k) / S(25);
    Frame<S> f(Side::left, std::min(S(1), gait_d(u) + S(0.6)));
    f.in.step_progress = u;
    const auto o = run(a, f.in);
    if (gait_d(u) + S(0.6) < S(0.9)) CHECK(o.leg[0].ankle_roll_rad > S(0));
  }
}

TEST_CASE_TEMPLATE("tilt reduction shifts the torso toward the late foot and stops at its limit", S, float, double) {
  TiltReductionParams<S> p;
  TiltReduction<S> t(p);
  Frame<S> f(Side::left, S(0));
  CHECK(zero(run(t, f.in)));  // no step yet: no shift
  S prev = S(0);
  for (int step = 0; step < 400; ++step) {
    f.in.timing.last = gait::ImpactTiming::late;
    f.in.timing.last_side = step % 2 ? Side::left : Side::right;
    f.in.timing.last_error_s = step % 2 ? S(0.02) : S(0);  // the left foot lands late, the right on time
    const auto o = run(t, f.in);
    CHECK(o.torso_shift_m.y() >= prev);  // toward +y, the left (late) foot
    CHECK(o.torso_shift_m.y() <= p.max_shift_m);
    prev = o.torso_shift_m.y();
  }
  CHECK(prev == doctest::Approx(p.max_shift_m).epsilon(Tol<S>::v));
  // The same steps mirrored: toward −y.
  t.reset();
  run(t, f.in);
  f.in.timing.last_side = Side::right;
  f.in.timing.last_error_s = S(0.02);
  CHECK(run(t, f.in).torso_shift_m.y() < S(0));
  // NaN error: unchanged, reason given.
  const S before = t.shift_m();
  f.in.timing.last_side = Side::left;
  f.in.timing.last_error_s = std::numeric_limits<S>::quiet_NaN();
  const auto o = run(t, f.in);
  CHECK(t.status() == StabilizerStatus::nonfinite_input);
  CHECK(o.torso_shift_m.y() == before);
  // On-time impacts (error 0) change nothing.
  TiltReduction<S> z(p);
  for (int step = 0; step < 10; ++step) {
    f.in.timing.last = gait::ImpactTiming::on_time;
    f.in.timing.last_side = step % 2 ? Side::left : Side::right;
    f.in.timing.last_error_s = S(0);
    CHECK(zero(run(z, f.in)));
  }
}

TEST_CASE_TEMPLATE("arm swing: each arm opposite to its leg, zero without a step, bounded", S, float, double) {
  ArmSwing<S> a;
  Frame<S> f(Side::left, S(0));
  f.in.plan.length_m = S(0.05);
  for (int tick = 0; tick < 360; tick += 5) {
    f.in.left.tick = S(tick);
    f.in.right.tick = S((tick + 180) % 360);
    const auto o = run(a, f.in);
    const S xl = -std::cos(S(tick) * pi_v<S> / S(180));  // the left foot's forward offset's sign
    if (std::abs(xl) > S(1e-3)) CHECK(o.leg[0].shoulder_pitch_rad * xl > S(0));  // leg forward: arm back (+pitch)
    CHECK(o.leg[0].shoulder_pitch_rad == doctest::Approx(-o.leg[1].shoulder_pitch_rad).epsilon(Tol<S>::v * 10));
    CHECK(std::abs(o.leg[0].shoulder_pitch_rad) <= ArmSwingParams<S>{}.max_rad);
  }
  f.in.plan.length_m = S(0);
  CHECK(zero(run(a, f.in)));
  f.in.plan.length_m = std::numeric_limits<S>::quiet_NaN();
  CHECK(zero(run(a, f.in)));
  CHECK(a.status() == StabilizerStatus::nonfinite_input);
}

TEST_CASE_TEMPLATE("V foot placement: feet outward by l·tan(α/2), β = (π − α)/2", S, float, double) {
  VFootPlacementParams<S> p;
  VFootPlacement<S> v(p);
  Frame<S> f(Side::left, S(0));
  const auto o = run(v, f.in);
  CHECK(o.leg[0].p_sole_m.y() > S(0));
  CHECK(o.leg[1].p_sole_m.y() == -o.leg[0].p_sole_m.y());
  CHECK(o.leg[0].p_sole_m.y() == doctest::Approx(p.leg_length_m * std::tan(p.spread_rad / 2)).epsilon(Tol<S>::v));
  CHECK(p.leg_ground_angle_rad() * 2 + p.spread_rad == doctest::Approx(pi_v<S>).epsilon(Tol<S>::v));
  p.spread_rad = S(0);
  VFootPlacement<S> none(p);
  CHECK(zero(run(none, f.in)));
  p.spread_rad = S(-0.1);
  VFootPlacement<S> bad(p);
  CHECK(zero(run(bad, f.in)));
  CHECK(bad.status() == StabilizerStatus::invalid_config);
}

TEST_CASE_TEMPLATE("capture point: the swing foot steps toward the tipping side, bounded, NaN IMU held", S, float, double) {
  CapturePointParams<S> p;
  for (const Side support : {Side::left, Side::right}) {
    for (const S roll : {S(-0.3), S(0.3)}) {
      CapturePointStepping<S> c(p);
      Frame<S> f(support, S(0));
      f.in.tilt_rad(0) = roll;  // > 0: leaning right
      gait::StabilizerOutput<S> o;
      for (int k = 0; k < 50; ++k) o = run(c, f.in);
      const std::size_t sw = support == Side::left ? 1 : 0;
      const S y = o.leg[sw].p_sole_m.y();
      CHECK(y * roll <= S(0));  // leaning right (roll > 0): the swing foot moves toward −y (right), or not inward past the limit
      CHECK(y <= p.max_step_m + Tol<S>::v);
      CHECK(y >= -p.max_step_m - Tol<S>::v);
      const bool outward = (sw == 0 && roll < 0) || (sw == 1 && roll > 0);
      const S expected = std::min(p.max_step_m, p.step_gain * (p.com_height_m * std::abs(roll) - p.dead_band_m));
      if (outward) CHECK(std::abs(y) == doctest::Approx(expected).epsilon(S(1e-4)));
      else CHECK(std::abs(y) <= p.max_inward_m + Tol<S>::v);
      CHECK(o.leg[1 - sw].p_sole_m.isZero(0));
    }
  }
  // Upright, still, CoP in the middle: nothing.
  CapturePointStepping<S> c(p);
  Frame<S> still(Side::left, S(0));
  CHECK(zero(run(c, still.in)));
  // NaN gyro: offsets held, reason given.
  Frame<S> f(Side::left, S(0));
  f.in.tilt_rad(0) = S(0.3);
  for (int k = 0; k < 5; ++k) run(c, f.in);
  const auto held = run(c, f.in);
  f.sensors.imu.gyro_rad_s(0) = std::numeric_limits<S>::quiet_NaN();
  const auto o = run(c, f.in);
  CHECK(c.status() == StabilizerStatus::nonfinite_input);
  CHECK(finite(o));
  CHECK(std::abs(o.leg[1].p_sole_m.y()) <= std::abs(held.leg[1].p_sole_m.y()) + S(p.max_rate_m_s) * S(0.01));
  // Finite but absurd tilt and rates (found by fuzz_stabilizers: ξ overflowed, the offsets became NaN):
  // held with the same reason; a capture point near the float maximum stays bounded by max_step.
  const S top = std::numeric_limits<S>::max();
  for (const S big : {top, -top, S(1e30), S(1e20)}) {
    Frame<S> h(Side::left, S(0));
    h.in.tilt_rad = Vec<S, 2>(big, big);
    h.sensors.imu.gyro_rad_s = Vec3<S>(big, big, S(0));
    CapturePointStepping<S> cb(p);
    for (int k = 0; k < 20; ++k) {
      const auto ob = run(cb, h.in);
      REQUIRE(finite(ob));
      for (const auto& leg : ob.leg) {
        CHECK(std::abs(leg.p_sole_m.x()) <= p.max_step_m + Tol<S>::v);
        CHECK(std::abs(leg.p_sole_m.y()) <= p.max_step_m + Tol<S>::v);
      }
    }
  }
}

TEST_CASE_TEMPLATE("gyro feedback: each joint gets gain × low-passed rate, bounded, on the chosen legs", S, float, double) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<S> u(S(-1), S(1));
  for (int trial = 0; trial < 200; ++trial) {
    GyroFeedbackParams<S> p;
    p.hip_roll_per_rad_s = S(0.8) * u(rng);
    p.ankle_roll_per_rad_s = S(0.8) * u(rng);
    p.hip_pitch_per_rad_s = S(0.8) * u(rng);
    p.ankle_pitch_per_rad_s = S(0.8) * u(rng);
    p.max_rad = S(0.05) + S(0.1) * (u(rng) + S(1));
    p.legs = static_cast<LegSet>(trial % 3);
    GyroFeedback<S> g(p);
    REQUIRE(g.config().ok());
    Frame<S> f(trial % 2 ? Side::left : Side::right, S(0));
    const S wx = S(0.6) * u(rng), wy = S(0.6) * u(rng);
    f.sensors.imu.gyro_rad_s = Vec3<S>(wx, wy, S(0.5) * u(rng));  // yaw rate: unused
    gait::StabilizerOutput<S> o;
    for (int k = 0; k < 100; ++k) o = run(g, f.in);  // 1 s = 50 time constants: the filter has converged
    CHECK(g.status() == StabilizerStatus::ok);
    CHECK(g.rate_rad_s()(0) == doctest::Approx(wx).epsilon(1e-4));
    const auto bounded = [&](S k, S w) { return std::clamp(k * w, -p.max_rad, p.max_rad); };
    const std::size_t support = f.in.swing == Side::left ? 1 : 0;
    for (std::size_t k = 0; k < 2; ++k) {
      const bool on = p.legs == LegSet::both || (p.legs == LegSet::support) == (k == support);
      const auto& c = o.leg[k];
      CHECK(c.hip_roll_rad == doctest::Approx(on ? bounded(p.hip_roll_per_rad_s, wx) : S(0)).epsilon(1e-3));
      CHECK(c.ankle_roll_rad == doctest::Approx(on ? bounded(p.ankle_roll_per_rad_s, wx) : S(0)).epsilon(1e-3));
      CHECK(c.hip_pitch_rad == doctest::Approx(on ? bounded(p.hip_pitch_per_rad_s, wy) : S(0)).epsilon(1e-3));
      CHECK(c.ankle_pitch_rad == doctest::Approx(on ? bounded(p.ankle_pitch_per_rad_s, wy) : S(0)).epsilon(1e-3));
      for (const S v : {c.hip_roll_rad, c.ankle_roll_rad, c.hip_pitch_rad, c.ankle_pitch_rad})
        CHECK(std::abs(v) <= p.max_rad);
      // Nothing else moves.
      CHECK(c.p_sole_m.isZero(0));
      CHECK(c.yaw_rad == S(0));
      CHECK(c.shoulder_pitch_rad == S(0));
      CHECK(c.shoulder_roll_rad == S(0));
    }
    CHECK(o.torso_shift_m.isZero(0));
    CHECK_FALSE(o.hold_step);
  }
  // The default parameters are the do-nothing model.
  GyroFeedback<S> none;
  Frame<S> f(Side::left, S(0));
  f.sensors.imu.gyro_rad_s = Vec3<S>(S(2), S(-2), S(0));
  for (int k = 0; k < 10; ++k) CHECK(zero(run(none, f.in)));
}

TEST_CASE_TEMPLATE("gyro feedback: the low-pass moves toward a rate step, never past it", S, float, double) {
  GyroFeedbackParams<S> p;
  p.hip_roll_per_rad_s = S(0.1);
  p.max_rad = S(1);
  GyroFeedback<S> g(p);
  Frame<S> f(Side::left, S(0));
  f.in.dt_s = p.tau_s;  // one frame of one time constant: half-way (the discrete first-order filter)
  f.sensors.imu.gyro_rad_s = Vec3<S>(S(1), S(0), S(0));
  S last = S(0);
  for (int k = 0; k < 20; ++k) {
    const S hip = run(g, f.in).leg[0].hip_roll_rad;
    if (k == 0) CHECK(hip == doctest::Approx(S(0.05)).epsilon(1e-5));
    CHECK(hip > last);
    CHECK(hip <= S(0.1));
    last = hip;
  }
  // dt 0 (the walker's first frame): the filter holds.
  f.in.dt_s = S(0);
  CHECK(run(g, f.in).leg[0].hip_roll_rad == last);
}

TEST_CASE_TEMPLATE("gyro feedback: standing, NaN or absurd rates, no sensors, bad parameters: neutral, with a reason", S, float, double) {
  GyroFeedbackParams<S> p;
  p.hip_roll_per_rad_s = S(-0.5);
  p.ankle_pitch_per_rad_s = S(10);
  GyroFeedback<S> g(p);
  Frame<S> f(Side::right, S(0));
  f.sensors.imu.gyro_rad_s = Vec3<S>(S(0.3), S(0.3), S(0));
  for (int k = 0; k < 10; ++k) run(g, f.in);
  for (const auto state : {gait::WalkerState::standing, gait::WalkerState::fallen}) {
    f.in.state = state;
    CHECK(zero(run(g, f.in)));
    CHECK(g.status() == StabilizerStatus::inactive);
    CHECK(g.rate_rad_s().isZero(0));  // walking again starts from rest
  }
  f.in.state = gait::WalkerState::walking;
  const S top = std::numeric_limits<S>::max(), nan = std::numeric_limits<S>::quiet_NaN();
  for (const S bad : {nan, std::numeric_limits<S>::infinity()}) {
    f.sensors.imu.gyro_rad_s(1) = bad;
    CHECK(zero(run(g, f.in)));
    CHECK(g.status() == StabilizerStatus::nonfinite_input);
  }
  f.sensors.imu.gyro_rad_s(1) = S(0.3);
  f.in.dt_s = nan;
  CHECK(zero(run(g, f.in)));
  CHECK(g.status() == StabilizerStatus::nonfinite_input);
  f.in.dt_s = S(0.01);
  f.in.sensors = nullptr;
  CHECK(zero(run(g, f.in)));
  CHECK(g.status() == StabilizerStatus::nonfinite_input);
  f.in.sensors = &f.sensors;
  // Finite but absurd rates, alternating in sign: finite and bounded (the filter's difference would overflow).
  for (int k = 0; k < 20; ++k) {
    f.sensors.imu.gyro_rad_s = Vec3<S>(k % 2 ? top : -top, k % 2 ? -top : top, S(0));
    f.in.dt_s = k % 3 ? S(0.01) : top;
    const auto o = run(g, f.in);
    REQUIRE(finite(o));
    for (const auto& c : o.leg) {
      CHECK(std::abs(c.hip_roll_rad) <= p.max_rad);
      CHECK(std::abs(c.ankle_pitch_rad) <= p.max_rad);
    }
    CHECK(g.rate_rad_s().allFinite());
  }
  // Parameters that fail their check: nothing, ever.
  for (int bad = 0; bad < 5; ++bad) {
    GyroFeedbackParams<S> q = p;
    if (bad == 0) q.hip_roll_per_rad_s = nan;
    if (bad == 1) q.max_rad = S(-0.1);
    if (bad == 2) q.tau_s = S(0);
    if (bad == 3) q.legs = static_cast<LegSet>(7);
    if (bad == 4) q.ankle_roll_per_rad_s = S(1e6);
    GyroFeedback<S> b(q);
    CHECK_FALSE(b.config().ok());
    Frame<S> h(Side::left, S(0));
    h.sensors.imu.gyro_rad_s = Vec3<S>(S(1), S(1), S(0));
    CHECK(zero(run(b, h.in)));
    CHECK(b.status() == StabilizerStatus::invalid_config);
  }
}

TEST_CASE_TEMPLATE("a sum of stabilisers outputs the sum of their outputs", S, float, double) {
  using Sum = StabilizerSum<AnkleStrategy<S>, HipStrategy<S>, VFootPlacement<S>, ArmSwing<S>, TiltReduction<S>,
                            CapturePointStepping<S>>;
  static_assert(gait::Stabilizer<Sum>);
  std::mt19937 rng(3);
  std::uniform_real_distribution<S> u(S(-1), S(1));
  Sum sum;
  AnkleStrategy<S> a;
  HipStrategy<S> h;
  VFootPlacement<S> v;
  ArmSwing<S> w;
  TiltReduction<S> t;
  CapturePointStepping<S> c;
  for (int i = 0; i < 100; ++i) {
    Frame<S> f(i % 7 < 3 ? Side::left : Side::right, u(rng));
    f.in.tilt_rad = Vec<S, 2>(S(0.2) * u(rng), S(0.2) * u(rng));
    f.in.plan.length_m = S(0.03);
    f.in.left.tick = S(180) * (u(rng) + S(1));
    f.in.right.tick = std::fmod(f.in.left.tick + S(180), S(360));
    const auto os = run(sum, f.in);
    gait::StabilizerOutput<S> o;
    a.update(f.in, o);
    h.update(f.in, o);
    v.update(f.in, o);
    w.update(f.in, o);
    t.update(f.in, o);
    c.update(f.in, o);
    CHECK(os.hold_step == o.hold_step);
    for (std::size_t k = 0; k < 2; ++k) {
      CHECK(os.leg[k].ankle_roll_rad == o.leg[k].ankle_roll_rad);
      CHECK(os.leg[k].hip_roll_rad == o.leg[k].hip_roll_rad);
      CHECK(os.leg[k].shoulder_pitch_rad == o.leg[k].shoulder_pitch_rad);
      CHECK((os.leg[k].p_sole_m - o.leg[k].p_sole_m).isZero(0));
    }
  }
  sum.reset();
  CHECK(sum.template get<0>().status() == StabilizerStatus::inactive);
}

// The README's calling pattern ("Stabilisers and the push test").
template <class S> struct Stabilised : legkit::gait::DefaultPolicies<S> {
  using Stabilizer = legkit::stabilize::StabilizerSum<legkit::stabilize::AnkleStrategy<S>,
                                                      legkit::stabilize::CapturePointStepping<S>>;
};

TEST_CASE_TEMPLATE("the README's recommended stabilisers in a walker: finite targets, inside the limits", S, float, double) {
  const legkit::fumanoid::WalkAdaptor<S> robot;
  legkit::stabilize::SupportLoadParams<S> load;  // load.cell_offset_N: the calibration, as for the contact detector
  legkit::stabilize::AnkleStrategyParams<S> ankle;
  ankle.load = load;
  legkit::stabilize::CapturePointParams<S> capture;
  capture.load = load;
  capture.com_height_m = robot.com_height();
  legkit::gait::WalkerParts<Stabilised<S>> parts;
  parts.stabilizer = typename Stabilised<S>::Stabilizer(legkit::stabilize::AnkleStrategy<S>(ankle),
                                                        legkit::stabilize::CapturePointStepping<S>(capture));
  legkit::gait::Walker<legkit::fumanoid::WalkAdaptor<S>, Stabilised<S>> walker(robot, {}, parts);
  walker.start();
  walker.set_command({S(0.1), S(0), S(0)});
  std::mt19937 rng(11);
  std::uniform_real_distribution<S> noise(S(-0.3), S(0.3));
  SensorReadings<S> s;
  for (int k = 0; k < 600; ++k) {
    s.time_s = 0.01 * k;
    const bool left_up = (k / 25) % 2 == 1;
    for (std::size_t c = 0; c < 4; ++c) {
      s.left_foot.load_N[c] = left_up ? S(0) : S(12) * (S(1) + noise(rng));
      s.right_foot.load_N[c] = left_up ? S(12) * (S(1) + noise(rng)) : S(0);
    }
    s.imu.accel_m_s2 = Vec3<S>(S(0), S(0), S(9.81));
    s.imu.gyro_rad_s = Vec3<S>(noise(rng), noise(rng), S(0));
    const auto f = walker.update(s);
    CHECK(f.q.allFinite());
    CHECK((f.q.array() >= robot.lower().array()).all());
    CHECK((f.q.array() <= robot.upper().array()).all());
  }
  CHECK(walker.steps() > 10);
}

template class legkit::stabilize::AnkleStrategy<float>;
template class legkit::stabilize::HipStrategy<float>;
template class legkit::stabilize::TiltReduction<float>;
template class legkit::stabilize::ArmSwing<float>;
template class legkit::stabilize::VFootPlacement<float>;
template class legkit::stabilize::CapturePointStepping<float>;
template class legkit::stabilize::SagittalAnkleStrategy<float>;
template class legkit::stabilize::SagittalAnkleStrategy<double>;
template class legkit::stabilize::GyroFeedback<float>;
template class legkit::stabilize::GyroFeedback<double>;
template class legkit::stabilize::StabilizerSum<legkit::stabilize::AnkleStrategy<double>, legkit::stabilize::HipStrategy<double>>;
