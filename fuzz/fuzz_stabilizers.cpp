// The stabilisers (stabilize/*.hpp: ankle, hip, sagittal ankle, tilt
// reduction, arm swing, V feet, capture-point stepping, gyro feedback) on fuzzed parameters
// and fuzzed frames (load cells, contact, walker state, step timing, tilt,
// IMU rates, dt). Each runs alone on the same frames, so each bound is its own.
// Oracles: every output finite; each correction within its parameter's bound
// (ankle and sagittal ankle: threshold; hip: max_hip_rad; tilt: max_shift_m;
// arms: max_rad; capture point: max_step_m; gyro feedback: max_rad on each
// joint); invalid parameters give
// invalid_config and no output at all.
#include <cmath>

#include "fuzz_support.hpp"
#include "legkit/stabilize/ankle_strategy.hpp"
#include "legkit/stabilize/arm_swing.hpp"
#include "legkit/stabilize/capture_point.hpp"
#include "legkit/stabilize/gyro_feedback.hpp"
#include "legkit/stabilize/hip_strategy.hpp"
#include "legkit/stabilize/sagittal_ankle_strategy.hpp"
#include "legkit/stabilize/tilt_reduction.hpp"
#include "legkit/stabilize/v_foot_placement.hpp"

namespace {
namespace st = legkit::stabilize;
namespace gait = legkit::gait;

template <class S> void load_params(legkit::fuzz::Input& in, st::SupportLoadParams<S>& p) {
  if (in.flag()) p.cell_offset_N[std::size_t(in.integer(0, 1))][std::size_t(in.integer(0, 3))] = in.number<S>(-5.0, 5.0);
  if (in.flag()) p.min_load_N = in.number<S>(0.0, 20.0);
  if (in.flag()) p.layout.p_Foot_cell_m[std::size_t(in.integer(0, 3))].x() = in.number<S>(-0.1, 0.1);
}

template <class S> void pd_params(legkit::fuzz::Input& in, st::LoadPdParams<S>& p) {
  if (in.flag()) p.kp = in.number<S>(0.0, 2.0);
  if (in.flag()) p.kd = in.number<S>(0.0, 0.1);
  if (in.flag()) p.dead_band = in.number<S>(0.0, 0.5);
  if (in.flag()) p.derivative_tau_s = in.number<S>(0.0, 0.1);
  if (in.flag()) p.nominal_rate = in.number<S>(0.0, 1.0);
}

/// Every field of a correction finite, and nothing moved at all.
template <class S> bool finite(const gait::StabilizerOutput<S>& o) {
  bool f = o.torso_shift_m.allFinite();
  for (const auto& c : o.leg)
    f = f && c.p_sole_m.allFinite() && std::isfinite(c.yaw_rad) && std::isfinite(c.hip_roll_rad) &&
        std::isfinite(c.ankle_roll_rad) && std::isfinite(c.hip_pitch_rad) && std::isfinite(c.ankle_pitch_rad) &&
        std::isfinite(c.shoulder_pitch_rad) && std::isfinite(c.shoulder_roll_rad);
  return f;
}
template <class S> bool untouched(const gait::StabilizerOutput<S>& o) {
  bool z = o.torso_shift_m.isZero(0) && !o.hold_step;
  for (const auto& c : o.leg)
    z = z && c.p_sole_m.isZero(0) && c.yaw_rad == S(0) && c.hip_roll_rad == S(0) && c.ankle_roll_rad == S(0) &&
        c.hip_pitch_rad == S(0) && c.ankle_pitch_rad == S(0) && c.shoulder_pitch_rad == S(0) && c.shoulder_roll_rad == S(0);
  return z;
}

/// One stabiliser's frame: finite output, untouched when its parameters are invalid, `bound` holds otherwise.
template <class T, class Bound>
void check(const char* name, T& t, const gait::StabilizerInput<typename T::Scalar>& frame, Bound&& bound) {
  gait::StabilizerOutput<typename T::Scalar> out;
  t.update(frame, out);
  if (!finite(out) || !(t.config().ok() ? bound(out) : untouched(out))) std::fprintf(stderr, "stabiliser: %s\n", name);
  LEGKIT_FUZZ_REQUIRE(finite(out));
  if (!t.config().ok()) {
    LEGKIT_FUZZ_REQUIRE(untouched(out) && t.status() == st::StabilizerStatus::invalid_config);
    return;
  }
  LEGKIT_FUZZ_REQUIRE(bound(out));
}

template <class S> bool within(S x, S limit) { return std::abs(x) <= limit * (S(1) + S(1e-6)); }

template <class S> void stabilizers(legkit::fuzz::Input& in) {
  st::AnkleStrategyParams<S> ap;
  load_params(in, ap.load);
  pd_params(in, ap.pd);
  if (in.flag()) ap.threshold_rad = in.number<S>(0.0, 0.3);
  if (in.flag()) ap.output_tau_s = in.number<S>(0.0, 0.1);
  st::HipStrategyParams<S> hp;
  hp.load = ap.load;
  hp.pd = ap.pd;
  if (in.flag()) hp.ratio = in.number<S>(0.0, 8.0);
  if (in.flag()) hp.max_hip_rad = in.number<S>(0.0, 0.5);
  if (in.flag()) hp.hold_step = in.flag();
  st::SagittalAnkleParams<S> sp;
  sp.load = ap.load;
  pd_params(in, sp.pd);
  if (in.flag()) sp.threshold_rad = in.number<S>(0.0, 0.3);
  st::TiltReductionParams<S> tp;
  if (in.flag()) tp.ki_m_per_s = in.number<S>(0.0, 0.2);
  if (in.flag()) tp.max_shift_m = in.number<S>(0.0, 0.05);
  if (in.flag()) tp.max_error_s = in.number<S>(0.0, 0.2);
  st::ArmSwingParams<S> mp;
  if (in.flag()) mp.gain_rad_per_m = in.number<S>(0.0, 10.0);
  if (in.flag()) mp.max_rad = in.number<S>(0.0, 1.0);
  st::VFootPlacementParams<S> vp;
  if (in.flag()) vp.spread_rad = in.number<S>(0.0, 0.3);
  if (in.flag()) vp.leg_length_m = in.number<S>(0.05, 1.5);
  st::CapturePointParams<S> cp;
  cp.load = ap.load;
  if (in.flag()) cp.com_height_m = in.number<S>(0.05, 1.5);
  if (in.flag()) cp.gravity_m_s2 = in.number<S>(1.0, 20.0);
  if (in.flag()) cp.cop_weight = in.number<S>(0.0, 1.0);
  if (in.flag()) cp.dead_band_m = in.number<S>(0.0, 0.05);
  if (in.flag()) cp.step_gain = in.number<S>(0.0, 2.0);
  if (in.flag()) cp.max_step_m = in.number<S>(0.0, 0.1);
  if (in.flag()) cp.max_inward_m = in.number<S>(0.0, 0.02);
  if (in.flag()) cp.max_rate_m_s = in.number<S>(0.0, 2.0);
  if (in.flag()) cp.return_tau_s = in.number<S>(0.0, 3.0);
  st::GyroFeedbackParams<S> gp;
  if (in.flag()) gp.hip_roll_per_rad_s = in.number<S>(-2.0, 2.0);
  if (in.flag()) gp.ankle_roll_per_rad_s = in.number<S>(-2.0, 2.0);
  if (in.flag()) gp.hip_pitch_per_rad_s = in.number<S>(-2.0, 2.0);
  if (in.flag()) gp.ankle_pitch_per_rad_s = in.number<S>(-2.0, 2.0);
  if (in.flag()) gp.max_rad = in.number<S>(0.0, 0.3);
  if (in.flag()) gp.tau_s = in.number<S>(0.0, 0.1);
  if (in.flag()) gp.legs = static_cast<st::LegSet>(in.integer(0, 3));

  st::AnkleStrategy<S> ankle(ap);
  st::HipStrategy<S> hip(hp);
  st::SagittalAnkleStrategy<S> sagittal(sp);
  st::TiltReduction<S> tilt(tp);
  st::ArmSwing<S> arms(mp);
  st::VFootPlacement<S> v(vp);
  st::CapturePointStepping<S> capture(cp);
  st::GyroFeedback<S> gyro(gp);

  legkit::SensorReadings<S> sensors;
  gait::StabilizerInput<S> frame;
  frame.sensors = &sensors;
  for (int k = 0; k < 48 && !in.empty(); ++k) {
    for (auto* foot : {&sensors.left_foot, &sensors.right_foot})
      for (auto& c : foot->load_N) c = in.flag() ? in.number<S>(-2.0, 30.0) : in.plausible<S>(0.0, 20.0);
    if (in.flag()) sensors.imu.gyro_rad_s = in.vector<S, 3>(-5.0, 5.0);
    frame.time_s = in.flag() ? in.number<double>(-1e3, 1e3) : frame.time_s + 0.01;
    frame.dt_s = in.flag() ? in.number<S>(0.0, 0.05) : S(0.01);
    frame.state = static_cast<gait::WalkerState>(in.integer(0, 4));
    frame.swing = in.flag() ? legkit::Side::left : legkit::Side::right;
    frame.step_progress = in.number<S>(0.0, 1.0);
    frame.contact.loaded = {in.flag(), in.flag()};
    frame.left.u = in.number<S>(0.0, 1.0);
    frame.left.swing = frame.swing == legkit::Side::left;
    frame.right.u = in.number<S>(0.0, 1.0);
    frame.right.swing = !frame.left.swing;
    frame.plan.length_m = in.number<S>(-0.1, 0.1);
    frame.plan.width_m = in.number<S>(-0.05, 0.05);
    frame.timing.last = static_cast<gait::ImpactTiming>(in.integer(0, 4));
    frame.timing.last_error_s = in.number<S>(-0.1, 0.1);
    frame.timing.last_side = in.flag() ? legkit::Side::left : legkit::Side::right;
    frame.steps_per_s = in.number<S>(0.5, 6.0);
    frame.tilt_rad = in.vector<S, 2>(-1.0, 1.0);
    if (in.flag()) ankle.reset();

    check("ankle", ankle, frame, [&](const auto& o) {
      return within(o.leg[0].ankle_roll_rad, ap.threshold_rad) && within(o.leg[1].ankle_roll_rad, ap.threshold_rad);
    });
    check("hip", hip, frame, [&](const auto& o) {
      return within(o.leg[0].hip_roll_rad, hp.max_hip_rad) && within(o.leg[1].hip_roll_rad, hp.max_hip_rad);
    });
    check("sagittal", sagittal, frame, [&](const auto& o) {
      return within(o.leg[0].ankle_pitch_rad, sp.threshold_rad) && within(o.leg[1].ankle_pitch_rad, sp.threshold_rad);
    });
    check("tilt", tilt, frame, [&](const auto& o) { return within(o.torso_shift_m.norm(), tp.max_shift_m); });
    check("arms", arms, frame, [&](const auto& o) {
      return within(o.leg[0].shoulder_pitch_rad, mp.max_rad) && within(o.leg[1].shoulder_pitch_rad, mp.max_rad);
    });
    check("v", v, frame, [&](const auto& o) { return std::abs(o.leg[0].p_sole_m.y()) <= S(10) && o.leg[0].p_sole_m.y() >= S(0); });
    check("gyro", gyro, frame, [&](const auto& o) {
      for (const auto& c : o.leg)
        if (!within(c.hip_roll_rad, gp.max_rad) || !within(c.ankle_roll_rad, gp.max_rad) ||
            !within(c.hip_pitch_rad, gp.max_rad) || !within(c.ankle_pitch_rad, gp.max_rad))
          return false;
      return true;
    });
    check("capture", capture, frame, [&](const auto& o) {
      for (const auto& c : o.leg)
        if (!within(c.p_sole_m.x(), cp.max_step_m) || !within(c.p_sole_m.y(), cp.max_step_m + cp.max_inward_m)) return false;
      return true;
    });
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  legkit::fuzz::Input in(data, size);
  legkit::fuzz::with_scalar(in, []<class S>(legkit::fuzz::Input& i) { stabilizers<S>(i); });
  return 0;
}
