// Standing in closed loop: from the nominal stance through the library's IK
// the FUmanoid stands 10 s, CoM projection inside the support polygon, the
// load cells weigh the robot within 5%; a controller that returns NaN is
// rejected (last valid targets held) and reported; the CSV log is written.
#include "fumanoid_poser.hpp"
#include "harness.hpp"
#include "robots.hpp"
#include "servo.hpp"
#include "support.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <vector>

using namespace legkit;
using legkit::sim::JointVector;

namespace {

struct StandStats {
  double worst_margin_m = 1e9;
  double worst_load_error = 0.0;  ///< |Σ cells − m g| / m g after the first second
  int frames = 0;
};

}  // namespace

TEST_CASE("the FUmanoid stands 10 s on the IK stance; CoM over the support polygon; load cells weigh it") {
  const fumanoid::RobotGeometry<double> g{};
  sim::Simulation s(sim::fumanoid_description(g));
  sim::FumanoidPoser poser(g);
  const JointVector stance = poser.stance();
  CHECK((stance.segment<7>(0) - fumanoid::nominal_stance(g.dimensions)).norm() < 1e-9);
  s.reset(stance);
  const double weight_N = fumanoid::total_mass(g) * -s.model()->opt.gravity[2];
  StandStats st;
  auto controller = [&](const sim::Frame& f) -> JointVector {
    if (f.time_s >= 0.1) {  // the feet start exactly on the carpet, touching from the first steps on
      const auto poly = sim::support_polygon(f.truth, g.dimensions.foot_length, g.dimensions.foot_width);
      st.worst_margin_m = std::min(st.worst_margin_m, sim::inside_margin(poly, f.truth.p_World_com.head<2>()));
    }
    if (f.time_s >= 1.0) {
      const double load = sim::foot_load_N(f.sensors.left_foot, s.load_cell_offsets_N()[0]) +
                          sim::foot_load_N(f.sensors.right_foot, s.load_cell_offsets_N()[1]);
      st.worst_load_error = std::max(st.worst_load_error, std::abs(load - weight_N) / weight_N);
    }
    ++st.frames;
    return stance;
  };
  sim::RunOptions opt;
  opt.duration_s = 10.0;
  opt.csv_path = "test_sim_stand.csv";
  const sim::RunReport r = sim::run(s, controller, opt);
  MESSAGE("stand: fell " << r.fell << ", worst CoM margin " << st.worst_margin_m << " m, worst load error "
                         << 100 * st.worst_load_error << " %, RTF " << r.real_time_factor);
  CHECK_FALSE(r.fell);
  CHECK(r.sim_time_s == doctest::Approx(10.0).epsilon(1e-6));
  CHECK(r.frames == 1000);
  CHECK(r.rejected_frames == 0);
  CHECK(st.worst_margin_m > 0.0);
  CHECK(st.worst_load_error < 0.05);
  CHECK(s.truth().contact[0]);
  CHECK(s.truth().contact[1]);
  // The log: a header and one row per frame.
  std::ifstream log("test_sim_stand.csv");
  int lines = 0;
  for (std::string line; std::getline(log, line);) ++lines;
  CHECK(lines == 1 + r.frames);
}

TEST_CASE("a controller returning NaN/inf: targets rejected, last valid held, counted in the report") {
  sim::Simulation s(sim::fumanoid_description());
  sim::FumanoidPoser poser;
  const JointVector stance = poser.stance();
  s.reset(stance);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto controller = [&](const sim::Frame& f) -> JointVector {
    JointVector q = stance;
    if (f.index >= 50 && f.index < 60) q.setConstant(nan);         // ten whole frames of NaN
    if (f.index == 100) q(3) = std::numeric_limits<double>::infinity();  // one entry
    if (f.index == 120) return JointVector::Zero(5);              // wrong size: all rejected
    return q;
  };
  sim::RunOptions opt;
  opt.duration_s = 2.0;
  const sim::RunReport r = sim::run(s, controller, opt);
  CHECK(r.rejected_frames == 12);
  CHECK(r.rejected_targets == 10 * s.dof() + 1 + s.dof());
  CHECK_FALSE(r.fell);
  CHECK(s.commanded().allFinite());
  for (int k = 0; k < s.dof(); ++k)
    CHECK(std::abs(s.commanded()(k) - stance(k)) <= 0.5 * sim::dynamixel_p1_resolution_rad + 1e-12);
  for (int i = 0; i < s.model()->nq; ++i) CHECK(std::isfinite(s.data()->qpos[i]));
}

TEST_CASE("one-frame command delay and a settable frame rate") {
  sim::Simulation s(sim::fumanoid_description());
  sim::FumanoidPoser poser;
  const JointVector stance = poser.stance();
  s.reset(stance);
  int calls = 0;
  JointVector seen_at_second_frame;
  auto controller = [&](const sim::Frame&) -> JointVector {
    ++calls;
    if (calls == 2) seen_at_second_frame = s.commanded();
    JointVector q = stance;
    q(20) = 0.01 * calls;  // head yaw: a new target every frame
    return q;
  };
  sim::RunOptions opt;
  opt.duration_s = 0.5;
  opt.frame_rate_hz = 200.0;
  opt.command_delay_frame = true;
  const sim::RunReport r = sim::run(s, controller, opt);
  CHECK(calls == 100);
  CHECK(r.physics_steps == 500);
  // With the delay, after frame 1 the servos still hold the initial command.
  CHECK(seen_at_second_frame(20) == doctest::Approx(stance(20)));
  CHECK(s.commanded()(20) == doctest::Approx(sim::quantise(0.01 * 99, sim::dynamixel_p1_resolution_rad)).epsilon(1e-9));
}

TEST_CASE("a frame period that is not a whole number of physics steps keeps the frame rate on average") {
  sim::Simulation s(sim::fumanoid_description());
  sim::FumanoidPoser poser;
  const JointVector stance = poser.stance();
  s.reset(stance);
  std::vector<double> times;
  auto controller = [&](const sim::Frame& f) -> JointVector {
    times.push_back(f.time_s);
    return stance;
  };
  sim::RunOptions opt;
  opt.duration_s = 1.0;
  opt.frame_rate_hz = 80.0;  // 12.5 steps of 1 ms
  const sim::RunReport r = sim::run(s, controller, opt);
  CHECK(r.frames == 80);
  CHECK(r.physics_steps == 1000);
  for (std::size_t k = 0; k < times.size(); ++k) CHECK(std::abs(times[k] - k / 80.0) <= 0.5e-3 + 1e-9);
}
