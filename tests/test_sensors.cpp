// Properties of the sensor interpreters (sensors/*.hpp): foot contact on
// synthetic walking load traces (tests/support/load_trace.hpp), with dead
// cells, a carried robot and a long stance on one foot; centre of pressure; fall detection on synthetic
// IMU traces (tests/support/imu_trace.hpp); NaN/inf rules.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "legkit/sensors/center_of_pressure.hpp"
#include "legkit/sensors/fall_detector.hpp"
#include "legkit/sensors/foot_contact.hpp"
#include "legkit/sensors/readings.hpp"
#include "support/imu_trace.hpp"
#include "support/load_trace.hpp"

template class legkit::FootContactDetector<float>;
template class legkit::FootContactDetector<double>;
template class legkit::FallDetector<float>;
template class legkit::FallDetector<double>;
template struct legkit::FootContactParams<float>;
template struct legkit::FootContactParams<double>;
template struct legkit::FallDetectorParams<float>;
template struct legkit::FallDetectorParams<double>;
template struct legkit::SensorReadings<float>;
template struct legkit::SensorReadings<double>;
template struct legkit::FootLoadCells<float>;
template struct legkit::FootLoadCells<double>;
template struct legkit::FootCellLayout<float>;
template struct legkit::FootCellLayout<double>;
template struct legkit::ImuReading<float>;
template struct legkit::ImuReading<double>;
template struct legkit::ContactUpdate<float>;
template struct legkit::ContactUpdate<double>;
template struct legkit::CenterOfPressure<float>;
template struct legkit::CenterOfPressure<double>;
template struct legkit::LoadDifference<float>;
template struct legkit::LoadDifference<double>;
template struct legkit::CenterOfPressureParams<float>;
template struct legkit::CenterOfPressureParams<double>;
template legkit::CenterOfPressure<float> legkit::center_of_pressure(const legkit::FootLoadCells<float>&,
                                                                    const legkit::CenterOfPressureParams<float>&) noexcept;
template legkit::CenterOfPressure<double> legkit::center_of_pressure(const legkit::FootLoadCells<double>&,
                                                                     const legkit::CenterOfPressureParams<double>&) noexcept;

namespace {
using legkit::ContactEventKind;
using legkit::PolicyStatus;
using legkit::test::DeadCell;
using legkit::test::LoadTrace;
using legkit::test::LoadTraceConfig;

template <class S> legkit::FootLoadCells<S> cast_cells(const legkit::FootLoadCells<double>& c) {
  legkit::FootLoadCells<S> out;
  for (std::size_t i = 0; i < 4; ++i) out.load_N[i] = S(c.load_N[i]);
  return out;
}

/// The start levels as a calibration before the match measures them (offsets in place).
template <class S> legkit::FootContactParams<S> calibrated_params(const LoadTrace& trace) {
  legkit::FootContactParams<S> params;
  for (std::size_t f = 0; f < 2; ++f) {
    params.lifted_start_N[f] = S(trace.calibrated_lifted_N(f));
    params.loaded_start_N[f] = S(trace.calibrated_loaded_N(f));
  }
  return params;
}

/// The rule as printed in thesis §4.2.1, S_n = ϑ·S_{n−1} + (1 − ϑ)·M while exactly
/// one foot is loaded, S_0 = the mean of lifted and loaded: the reference that the
/// long-stance test shows failing. Same hysteresis; events at the frame time (not
/// interpolated), so only its event count is compared.
template <class S> class PrintedRuleDetector {
 public:
  explicit PrintedRuleDetector(const legkit::FootContactParams<S>& p) : p_(p) {
    for (std::size_t f = 0; f < 2; ++f) s_[f] = S(0.5) * (p.lifted_start_N[f] + p.loaded_start_N[f]);
  }
  legkit::ContactUpdate<S> update(double t, const legkit::FootLoadCells<S>& l, const legkit::FootLoadCells<S>& r) {
    legkit::ContactUpdate<S> out;
    std::array<S, 2> m{};
    for (std::size_t c = 0; c < 4; ++c) {
      m[0] += l.load_N[c];
      m[1] += r.load_N[c];
    }
    for (std::size_t f = 0; f < 2; ++f) {
      const bool was = loaded_[f];
      loaded_[f] = was ? !(m[f] < s_[f] - p_.hysteresis_N) : m[f] > s_[f] + p_.hysteresis_N;
      if (loaded_[f] != was) out.event[f] = {loaded_[f] ? ContactEventKind::touchdown : ContactEventKind::lift_off, t};
    }
    if (loaded_[0] != loaded_[1])
      for (std::size_t f = 0; f < 2; ++f) s_[f] = p_.theta * s_[f] + (S(1) - p_.theta) * m[f];
    out.loaded = loaded_;
    return out;
  }
  S threshold(std::size_t f) const { return s_[f]; }

 private:
  legkit::FootContactParams<S> p_;
  std::array<S, 2> s_{};
  std::array<bool, 2> loaded_{false, false};
};

struct ContactScore {
  int steps = 0, within_frame = 0, by_next_frame = 0, false_touchdowns = 0, events_while_carried = 0;
  int events_in_hold = 0, steps_after_hold = 0, within_frame_after_hold = 0;  // cfg.hold_after_step >= 0
  double rate() const { return double(within_frame) / steps; }
  double frame_rate() const { return double(by_next_frame) / steps; }
  double rate_after_hold() const { return double(within_frame_after_hold) / steps_after_hold; }
};

/// Run the detector over a trace; carried_from/to: a time window with the robot held up.
/// nan_every: every n-th frame one cell reads NaN or inf (0: never). With
/// cfg.hold_after_step >= 0, events between the other foot's lift-off (plus two
/// frames) and the next touchdown count as events_in_hold.
template <class S, class Detector = legkit::FootContactDetector<S>>
ContactScore run_contact(const LoadTraceConfig& cfg, unsigned seed, double carried_from = -1, double carried_to = -1,
                         int nan_every = 0) {
  LoadTrace trace(cfg, seed);
  Detector detector(calibrated_params<S>(trace));
  const bool hold = cfg.hold_after_step >= 0;
  const std::size_t hold_index = hold ? std::size_t(cfg.hold_after_step) + 2 : 0;  // entry in touchdown_s
  const double hold_from = hold ? trace.touchdown_s[hold_index] + cfg.double_support_s + 2 * cfg.frame_dt_s : 1e300;
  const double hold_to = hold ? trace.touchdown_s[hold_index + 1] : -1e300;
  struct Event { double t, frame_t; };
  std::array<std::vector<Event>, 2> touchdowns;
  ContactScore score;
  std::mt19937 rng(seed + 1);
  const int frames = static_cast<int>(trace.end_s() / cfg.frame_dt_s);
  for (int n = 0; n < frames; ++n) {
    const double t = n * cfg.frame_dt_s;
    const bool carried = t >= carried_from && t < carried_to;
    auto frame = trace.frame(t, carried);
    bool corrupted = false;
    if (nan_every > 0 && n % nan_every == 0) {
      auto& cells = (rng() % 2U == 0U) ? frame.left : frame.right;
      cells.load_N[rng() % 4U] = (n % 2 == 0) ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
      corrupted = true;
    }
    const auto u = detector.update(t, cast_cells<S>(frame.left), cast_cells<S>(frame.right));
    if constexpr (std::is_same_v<Detector, legkit::FootContactDetector<S>>)
      CHECK(u.status == (corrupted ? PolicyStatus::nonfinite_input : PolicyStatus::ok));
    for (std::size_t f = 0; f < 2; ++f) {
      if (u.event[f].kind == ContactEventKind::none) continue;
      // After the first lifted frame, a carried robot must stay silent.
      if (carried && t >= carried_from + 2 * cfg.frame_dt_s) ++score.events_while_carried;
      if (t >= hold_from && t < hold_to) ++score.events_in_hold;
      if (u.event[f].kind == ContactEventKind::touchdown) touchdowns[f].push_back({u.event[f].time_s, t});
    }
    REQUIRE(std::isfinite(detector.threshold(0)));
    REQUIRE(std::isfinite(detector.threshold(1)));
  }
  std::array<std::size_t, 2> matched{0, 0};
  for (std::size_t i = 2; i < trace.touchdown_s.size(); ++i) {  // entries 0, 1 are the virtual steps −2, −1
    const double td = trace.touchdown_s[i];
    if (td >= carried_from - 0.5 && td < carried_to + 2.0) continue;  // carried, and re-adaptation after it
    const std::size_t f = LoadTrace::foot_of(i);
    ++score.steps;
    const auto& ev = touchdowns[f];
    const auto it = std::lower_bound(ev.begin(), ev.end(), td - 0.1, [](const Event& e, double x) { return e.t < x; });
    bool hit = false, frame_hit = false;
    for (auto j = it; j != ev.end() && j->t < td + 0.1; ++j) {
      hit = hit || std::abs(j->t - td) <= cfg.frame_dt_s;
      frame_hit = frame_hit || (j->frame_t >= td && j->frame_t < td + 2 * cfg.frame_dt_s);
    }
    score.within_frame += hit ? 1 : 0;
    if (hold && i > hold_index) {
      ++score.steps_after_hold;
      score.within_frame_after_hold += hit ? 1 : 0;
    }
    score.by_next_frame += frame_hit ? 1 : 0;
    matched[f] += hit ? 1U : 0U;
  }
  score.false_touchdowns = static_cast<int>(touchdowns[0].size() + touchdowns[1].size()) -
                           static_cast<int>(matched[0] + matched[1]);
  return score;
}
}  // namespace

TEST_CASE_TEMPLATE("foot contact: >= 99% of 1e4 touchdowns within one frame on a noisy walk with cell offsets", S, float,
                   double) {
  LoadTraceConfig cfg;
  const auto score = run_contact<S>(cfg, 61);
  MESSAGE(score.steps << " touchdowns: " << 100.0 * score.rate() << "% with |t_event - t_true| <= 1 frame, "
                      << 100.0 * score.frame_rate() << "% reported in the first or second frame after it; "
                      << score.false_touchdowns << " spurious touchdowns");
  CHECK(score.steps >= 9990);
  CHECK(score.rate() >= 0.99);
  CHECK(score.frame_rate() >= 0.99);
  CHECK(score.false_touchdowns <= score.steps / 100);
}

TEST_CASE_TEMPLATE("foot contact: >= 95% with one dead cell in each foot (stuck at 0 or saturated)", S, float, double) {
  for (const DeadCell kind : {DeadCell::stuck_zero, DeadCell::stuck_saturated}) {
    ContactScore total;
    for (std::size_t c = 0; c < 4; ++c) {  // every cell position once, 2500 steps each
      LoadTraceConfig cfg;
      cfg.steps = 2500;
      cfg.dead = {kind, kind};
      cfg.dead_cell = {c, 3 - c};
      const auto s = run_contact<S>(cfg, 62 + unsigned(c));
      total.steps += s.steps;
      total.within_frame += s.within_frame;
      total.by_next_frame += s.by_next_frame;
      total.false_touchdowns += s.false_touchdowns;
    }
    MESSAGE(std::string(kind == DeadCell::stuck_zero ? "stuck at 0" : "saturated") << ": " << total.steps << " touchdowns, "
            << 100.0 * total.rate() << "% within one frame, " << total.false_touchdowns << " spurious");
    CHECK(total.rate() >= 0.95);
    CHECK(total.false_touchdowns <= total.steps / 20);
  }
}

TEST_CASE_TEMPLATE("foot contact: no events while the robot is carried (both feet unloaded)", S, float, double) {
  LoadTraceConfig cfg;
  cfg.steps = 1200;
  SUBCASE("lifted in the middle of a walk, for 60 s, then put down") {
    const auto score = run_contact<S>(cfg, 63, 100.0, 160.0);
    MESSAGE("events while carried: " << score.events_while_carried << "; after: " << 100.0 * score.rate() << "%");
    CHECK(score.events_while_carried == 0);
    CHECK(score.rate() >= 0.99);
  }
  SUBCASE("carried from the start: no event at all, threshold frozen") {
    LoadTrace trace(cfg, 64);
    const auto params = calibrated_params<S>(trace);
    legkit::FootContactDetector<S> detector(params);
    int events = 0;
    for (int n = 0; n < 20000; ++n) {
      const auto frame = trace.frame(n * 0.01, true);
      const auto u = detector.update(n * 0.01, cast_cells<S>(frame.left), cast_cells<S>(frame.right));
      events += (u.event[0].kind != ContactEventKind::none) + (u.event[1].kind != ContactEventKind::none);
    }
    CHECK(events == 0);
    for (std::size_t f = 0; f < 2; ++f) {
      CHECK(detector.lifted_level(f) == params.lifted_start_N[f]);
      CHECK(detector.loaded_level(f) == params.loaded_start_N[f]);
      CHECK(detector.threshold(f) == params.lifted_start_N[f] + params.threshold_fraction * (params.loaded_start_N[f] - params.lifted_start_N[f]));
    }
  }
}

TEST_CASE_TEMPLATE("foot contact: 30 s on one foot, then walking: no events while standing, >= 99% after", S, float,
                   double) {
  // The printed rule pulls the stance foot's S up to its own load and the lifted
  // foot's S down to its offsets; after a few seconds noise crosses the
  // hysteresis band and contact flickers. The two-level rule must not.
  for (const int k : {1000, 1001}) {  // an even step: standing on the left foot, odd: on the right
    CAPTURE(k);
    LoadTraceConfig cfg;
    cfg.steps = 3000;
    cfg.hold_after_step = k;
    cfg.hold_s = 30.0;
    const auto score = run_contact<S>(cfg, 70 + unsigned(k));
    const auto printed = run_contact<S, PrintedRuleDetector<S>>(cfg, 70 + unsigned(k));
    MESSAGE("two-level rule: " << score.events_in_hold << " events in the 30-s stance, " << score.steps_after_hold
            << " touchdowns after it, " << 100.0 * score.rate_after_hold() << "% within one frame; printed rule: "
            << printed.events_in_hold << " events in the stance");
    CHECK(score.events_in_hold == 0);
    CHECK(score.steps_after_hold >= 1990);
    CHECK(score.rate_after_hold() >= 0.99);
    CHECK(score.rate() >= 0.99);
    CHECK(printed.events_in_hold > 0);  // the scenario does discriminate
  }
}

TEST_CASE_TEMPLATE("foot contact: NaN/inf cells hold that cell and are reported", S, float, double) {
  LoadTraceConfig cfg;
  cfg.steps = 2000;
  const auto score = run_contact<S>(cfg, 65, -1, -1, 17);
  MESSAGE("one NaN/inf cell every 17 frames: " << 100.0 * score.rate() << "% within one frame");
  CHECK(score.rate() >= 0.99);
  legkit::FootContactParams<S> bad;
  bad.theta = S(1.5);
  legkit::FootContactDetector<S> detector(bad);
  const auto u = detector.update(0.0, {}, {});
  CHECK(u.status == PolicyStatus::invalid_config);
  CHECK_FALSE(u.loaded[0]);
  legkit::FootContactParams<S> swapped;  // loaded start not above lifted start
  swapped.loaded_start_N[1] = swapped.lifted_start_N[1];
  CHECK_FALSE(swapped.valid());
  swapped = {};
  swapped.lifted_start_N[0] = std::numeric_limits<S>::quiet_NaN();
  CHECK(legkit::FootContactDetector<S>(swapped).update(0.0, {}, {}).status == PolicyStatus::invalid_config);
}

TEST_CASE_TEMPLATE("foot contact: reset() returns to the calibrated start", S, float, double) {
  LoadTraceConfig cfg;
  cfg.steps = 200;
  LoadTrace trace(cfg, 66);
  const auto params = calibrated_params<S>(trace);
  legkit::FootContactDetector<S> used(params), fresh(params);
  for (int n = 0; n < 3000; ++n) {
    const auto f = trace.frame(n * 0.01);
    used.update(n * 0.01, cast_cells<S>(f.left), cast_cells<S>(f.right));
  }
  used.reset();
  for (int n = 0; n < 3000; ++n) {
    const auto f = trace.frame(n * 0.01);
    const auto a = used.update(n * 0.01, cast_cells<S>(f.left), cast_cells<S>(f.right));
    const auto b = fresh.update(n * 0.01, cast_cells<S>(f.left), cast_cells<S>(f.right));
    CHECK(a.loaded == b.loaded);
    CHECK(a.event[0].kind == b.event[0].kind);
  }
}

TEST_CASE_TEMPLATE("centre of pressure: weighted mean of the cell positions, inside the cells' hull", S, float, double) {
  const S tol = std::is_same_v<S, float> ? S(1e-6) : S(1e-14);
  legkit::CenterOfPressureParams<S> params;
  const auto& p = params.layout.p_Foot_cell_m;
  legkit::FootLoadCells<S> equal{{S(5), S(5), S(5), S(5)}};
  CHECK(legkit::center_of_pressure(equal, params).p_Foot_cop_m.norm() <= tol);
  legkit::FootLoadCells<S> one{{S(0), S(0), S(7), S(0)}};
  CHECK((legkit::center_of_pressure(one, params).p_Foot_cop_m - p[legkit::load_cell::front_left]).norm() <= tol);
  std::mt19937 rng(67);
  std::uniform_real_distribution<double> load(-2.0, 20.0), off(-1.0, 2.0);
  for (int k = 0; k < 10000; ++k) {
    legkit::FootLoadCells<S> cells;
    for (auto& l : cells.load_N) l = S(load(rng));
    for (auto& o : params.cell_offset_N) o = S(off(rng));
    const auto cop = legkit::center_of_pressure(cells, params);
    Eigen::Matrix<double, 2, 1> m = Eigen::Matrix<double, 2, 1>::Zero();
    double total = 0.0;
    for (std::size_t c = 0; c < 4; ++c) {
      const double w = std::max(0.0, double(cells.load_N[c]) - double(params.cell_offset_N[c]));
      total += w;
      m += w * p[c].template cast<double>();
    }
    CHECK(cop.valid == (total >= double(params.min_total_load_N)));
    if (!cop.valid) continue;
    CHECK((cop.p_Foot_cop_m.template cast<double>() - m / total).norm() <= 10 * double(tol));
    CHECK(std::abs(cop.p_Foot_cop_m.x()) <= S(0.05) + tol);
    CHECK(std::abs(cop.p_Foot_cop_m.y()) <= S(0.03) + tol);
  }
  params.cell_offset_N = {};
  legkit::FootLoadCells<S> broken{{std::numeric_limits<S>::quiet_NaN(), S(4), S(4), S(0)}};
  const auto cop = legkit::center_of_pressure(broken, params);
  CHECK(cop.status == PolicyStatus::nonfinite_input);
  CHECK(cop.valid);
  CHECK(cop.p_Foot_cop_m.allFinite());
  CHECK_FALSE(legkit::center_of_pressure(legkit::FootLoadCells<S>{{S(0.1), S(0.1), S(0.1), S(0.1)}}, params).valid);
}

TEST_CASE_TEMPLATE("lateral load difference d = (p_bl + p_fl) - (p_br + p_fr)", S, float, double) {
  const legkit::FootLoadCells<S> cells{{S(1), S(2), S(4), S(8)}};  // bl, br, fl, fr
  CHECK(legkit::lateral_load_difference(cells).d_N == S(-5));
  CHECK(legkit::lateral_load_difference(cells, {S(1), S(0), S(0), S(0)}).d_N == S(-6));
  const legkit::FootLoadCells<S> bad{{S(1), std::numeric_limits<S>::infinity(), S(4), S(8)}};
  const auto r = legkit::lateral_load_difference(bad);
  CHECK(r.d_N == S(0));
  CHECK(r.status == PolicyStatus::nonfinite_input);
}

TEST_CASE_TEMPLATE("fall detection: each synthetic fall triggers once, in its direction; walking never", S, float,
                   double) {
  using legkit::FallDirection;
  legkit::test::ImuTrace trace(68);
  const FallDirection order[] = {FallDirection::forward, FallDirection::left, FallDirection::backward,
                                 FallDirection::right, FallDirection::forward};
  trace.walk(5.0);
  for (const FallDirection d : order) {
    trace.fall(d);
    trace.walk(5.0);
  }
  legkit::FallDetector<S> detector;
  std::vector<FallDirection> seen;
  for (const auto& f : trace.frames) {
    legkit::ImuReading<S> imu;
    imu.roll_rad = S(f.imu.roll_rad);
    imu.pitch_rad = S(f.imu.pitch_rad);
    imu.gyro_rad_s = f.imu.gyro_rad_s.cast<S>();
    const auto u = detector.update(f.t_s, imu);
    if (u.fall_started) seen.push_back(u.direction);
  }
  REQUIRE(seen.size() == std::size(order));
  for (std::size_t i = 0; i < seen.size(); ++i) CHECK(seen[i] == order[i]);

  legkit::test::ImuTrace walk(69);
  walk.walk(2500.0);  // the length of 1e4 steps at 4 steps/s
  legkit::FallDetector<S> quiet;
  int falls = 0;
  double max_roll = 0.0;
  for (const auto& f : walk.frames) {
    legkit::ImuReading<S> imu;
    imu.roll_rad = S(f.imu.roll_rad);
    imu.pitch_rad = S(f.imu.pitch_rad);
    imu.gyro_rad_s = f.imu.gyro_rad_s.cast<S>();
    falls += quiet.update(f.t_s, imu).fall_started ? 1 : 0;
    max_roll = std::max(max_roll, std::abs(f.imu.roll_rad));
  }
  MESSAGE("2500 s of walking sway (max |roll| " << max_roll << " rad): " << falls << " falls");
  CHECK(falls == 0);
}

TEST_CASE_TEMPLATE("fall detection: NaN/inf hold the state; invalid params; accelerometer tilt", S, float, double) {
  legkit::FallDetector<S> detector;
  legkit::ImuReading<S> imu;
  imu.pitch_rad = S(0.7);
  CHECK(detector.update(0.0, imu).fall_started);
  imu.pitch_rad = std::numeric_limits<S>::quiet_NaN();
  const auto held = detector.update(0.01, imu);
  CHECK(held.status == PolicyStatus::nonfinite_input);
  CHECK(held.falling);
  CHECK_FALSE(held.fall_started);
  imu.pitch_rad = S(0);
  imu.gyro_rad_s.x() = std::numeric_limits<S>::infinity();
  CHECK(detector.update(0.02, imu).falling);  // still held: not re-armed by a bad reading
  imu.gyro_rad_s.setZero();
  CHECK_FALSE(detector.update(0.03, imu).falling);  // upright again: re-armed
  legkit::FallDetectorParams<S> bad;
  bad.tilt_recover_rad = S(1);
  CHECK(legkit::FallDetector<S>(bad).update(0.0, imu).status == PolicyStatus::invalid_config);
  // Accelerometer at rest, torso rolled by r and pitched by p: f = (−g sin p, g cos p sin r, g cos p cos r).
  const double r = 0.3, p = -0.2, g = 9.81;
  const Eigen::Matrix<S, 3, 1> f(S(-g * std::sin(p)), S(g * std::cos(p) * std::sin(r)), S(g * std::cos(p) * std::cos(r)));
  const auto tilt = legkit::tilt_from_accelerometer(f);
  CHECK(std::abs(double(tilt(0)) - r) < 1e-6);
  CHECK(std::abs(double(tilt(1)) - p) < 1e-6);
  CHECK(legkit::tilt_from_accelerometer(Eigen::Matrix<S, 3, 1>(Eigen::Matrix<S, 3, 1>::Zero())).isZero());
  const Eigen::Matrix<S, 3, 1> nan_accel(std::numeric_limits<S>::quiet_NaN(), S(0), S(9.81));
  CHECK(legkit::tilt_from_accelerometer(nan_accel).isZero());
}

TEST_CASE_TEMPLATE("Contact: threshold_fraction places S between the levels; 0.3 reads double stance as both loaded", S, float, double) {
  legkit::FootContactParams<S> p;
  p.lifted_start_N = {S(2), S(2)};
  p.loaded_start_N = {S(48), S(48)};
  legkit::FootLoadCells<S> half;  // each foot carries half the weight, split over its cells
  for (auto& c : half.load_N) c = S(25) / S(4);
  SUBCASE("the thesis' mean: S = 25 N, half the weight is not above S + h") {
    legkit::FootContactDetector<S> d(p);
    CHECK(d.threshold(0) == doctest::Approx(25.0));
    for (int k = 0; k < 50; ++k) d.update(0.01 * k, half, half);
    CHECK_FALSE(d.loaded(0));
    CHECK_FALSE(d.loaded(1));
  }
  SUBCASE("f = 0.3: S = 15.8 N, both feet loaded, and S frozen in double support") {
    p.threshold_fraction = S(0.3);
    legkit::FootContactDetector<S> d(p);
    CHECK(d.threshold(0) == doctest::Approx(2.0 + 0.3 * 46.0));
    for (int k = 0; k < 50; ++k) d.update(0.01 * k, half, half);
    CHECK(d.loaded(0));
    CHECK(d.loaded(1));
    CHECK(d.threshold(0) == doctest::Approx(2.0 + 0.3 * 46.0));
  }
  SUBCASE("outside (0, 1) is an invalid configuration") {
    p.threshold_fraction = S(1);
    legkit::FootContactDetector<S> d(p);
    CHECK(d.update(0.0, half, half).status == legkit::PolicyStatus::invalid_config);
  }
}
