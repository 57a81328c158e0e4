// Lateral CoM sway through the library's IK: 10 cycles onto each foot without
// a fall; standing on one foot the other is lifted 2 cm; the load-cell
// contact detector (legkit/sensors/foot_contact.hpp) reports the lifted foot.
#include "pose_script.hpp"
#include "robots.hpp"
#include "support.hpp"

#include "legkit/sensors/foot_contact.hpp"

#include <doctest/doctest.h>

using namespace legkit;
using legkit::sim::JointVector;

namespace {

FootContactParams<double> detector_params(const sim::Simulation& s) {
  FootContactParams<double> p;
  p.cell_offset_N = s.load_cell_offsets_N();  // start levels and ϑ: the defaults
  return p;
}

}  // namespace

TEST_CASE("10 cycles of lateral CoM sway onto each foot, no fall") {
  const fumanoid::RobotGeometry<double> g{};
  sim::Simulation s(sim::fumanoid_description(g));
  sim::FumanoidPoser poser(g);
  s.reset(poser.stance());
  const double a = g.dimensions.hip_offset_y;  // CoM over each sole's centre
  sim::PoseScript script(poser, sim::PoseScript::sway(a, 3.0, 10));
  double com_y_min = 1e9, com_y_max = -1e9, min_load_fraction = 1.0;
  const double weight_N = fumanoid::total_mass(g) * -s.model()->opt.gravity[2];
  auto controller = [&](const sim::Frame& f) {
    com_y_min = std::min(com_y_min, f.truth.p_World_com.y());
    com_y_max = std::max(com_y_max, f.truth.p_World_com.y());
    for (std::size_t k = 0; k < 2; ++k)
      if (std::abs(script.at(f.time_s).com_y_m) > 0.99 * a)  // at a sway extreme: the far foot is nearly unloaded
        min_load_fraction = std::min(min_load_fraction, f.truth.normal_force_N[k] / weight_N);
    return script(f);
  };
  sim::RunOptions opt;
  opt.duration_s = script.duration_s();
  const sim::RunReport r = sim::run(s, controller, opt);
  MESSAGE("sway: " << opt.duration_s << " s, fell " << r.fell << ", CoM y " << com_y_min << " .. " << com_y_max
                   << " m, least foot load at the extremes " << 100 * min_load_fraction << " % of weight, RTF "
                   << r.real_time_factor);
  CHECK_FALSE(r.fell);
  CHECK(script.ik_failures() == 0);
  CHECK(com_y_max > 0.8 * a);   // the CoM really goes over each foot
  CHECK(com_y_min < -0.8 * a);
  CHECK(min_load_fraction < 0.1);
}

TEST_CASE("standing on one foot the other is lifted 2 cm; the contact detector reports it") {
  const fumanoid::RobotGeometry<double> g{};
  for (const auto stance_side : {fumanoid::Side::left, fumanoid::Side::right}) {
    CAPTURE(stance_side == fumanoid::Side::left ? "on the left foot" : "on the right foot");
    sim::Simulation s(sim::fumanoid_description(g));
    sim::FumanoidPoser poser(g);
    s.reset(poser.stance());
    const double lift = 0.02;
    const auto keys = sim::PoseScript::shift_and_lift(stance_side, g.dimensions.hip_offset_y, lift);
    sim::PoseScript script(poser, keys);
    FootContactDetector<double> detector(detector_params(s));
    const std::size_t up = stance_side == fumanoid::Side::left ? 1 : 0, down = 1 - up;
    const double hold0 = keys[4].time_s, hold1 = keys[5].time_s;  // lifted and held
    double min_lift = 1e9, margin_min = 1e9;
    int hold_frames = 0, detected_lifted = 0, detected_loaded = 0, truth_lifted = 0;
    auto controller = [&](const sim::Frame& f) {
      const ContactUpdate<double> c = detector.update(f.time_s, f.sensors.left_foot, f.sensors.right_foot);
      if (f.time_s > hold0 && f.time_s < hold1) {
        ++hold_frames;
        min_lift = std::min(min_lift, f.truth.p_World_sole[up].z());
        detected_lifted += c.loaded[up] ? 0 : 1;
        detected_loaded += c.loaded[down] ? 1 : 0;
        truth_lifted += f.truth.contact[up] ? 0 : 1;
        const auto poly = sim::support_polygon(f.truth, g.dimensions.foot_length, g.dimensions.foot_width);
        margin_min = std::min(margin_min, sim::inside_margin(poly, f.truth.p_World_com.head<2>()));
      }
      return script(f);
    };
    sim::RunOptions opt;
    opt.duration_s = script.duration_s();
    const sim::RunReport r = sim::run(s, controller, opt);
    MESSAGE("lift: fell " << r.fell << ", lowest lifted sole " << 1000 * min_lift << " mm over " << hold_frames
                          << " frames, detector: lifted " << detected_lifted << ", other loaded " << detected_loaded
                          << ", CoM margin " << 1000 * margin_min << " mm");
    CHECK_FALSE(r.fell);
    CHECK(script.ik_failures() == 0);
    REQUIRE(hold_frames > 100);
    CHECK(min_lift > lift - 0.002);
    CHECK(truth_lifted == hold_frames);
    CHECK(detected_lifted == hold_frames);
    CHECK(detected_loaded == hold_frames);
    CHECK(margin_min > 0.0);
    // Both feet down and loaded again at the end.
    CHECK(s.truth().contact[0]);
    CHECK(s.truth().contact[1]);
  }
}
