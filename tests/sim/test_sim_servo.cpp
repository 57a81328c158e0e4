// The servo and sensor models: a joint never turns faster than the servo's
// no-load speed (thesis Table 4.1) and gets near it on a large step;
// commands are whole ticks of 300°/1024 and clamped to the joint limits; load
// cells read whole ADC counts with their offsets, 0..1023 (thesis §4.2.1).
#include "fumanoid_poser.hpp"
#include "robots.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace legkit;

TEST_CASE("speed limit: the head yaw (RX-28) on a 1.5 rad step stays below the no-load speed and nears it") {
  sim::Simulation s(sim::fumanoid_description());
  sim::FumanoidPoser poser;
  sim::JointVector q = poser.stance();
  s.reset(q);
  q(20) = 1.5;
  s.command(q);
  const int j = mj_name2id(s.model(), mjOBJ_JOINT, "head_yaw");
  const int dof = s.model()->jnt_dofadr[j];
  double w_max = 0.0;
  for (int i = 0; i < 500; ++i) {
    s.step();
    w_max = std::max(w_max, std::abs(s.data()->qvel[dof]));
  }
  const double w0 = sim::rx28().no_load_speed_rad_s;
  MESSAGE("head yaw peak speed " << w_max << " rad/s, no-load speed " << w0 << " rad/s");
  CHECK(w_max <= w0);
  CHECK(w_max > 0.8 * w0);
  CHECK(std::abs(s.joint_positions()(20) - 1.5) < 0.02);
}

TEST_CASE("commands: whole ticks, clamped to the joint limits; load cells: whole counts with offsets") {
  sim::Simulation s(sim::fumanoid_description());
  sim::FumanoidPoser poser;
  s.reset(poser.stance());
  sim::JointVector q = poser.stance();
  q(0) = 0.123456;  // hip yaw: not a whole tick
  q(1) = 5.0;       // hip roll: beyond its limit
  s.command(q);
  const double tick = sim::dynamixel_p1_resolution_rad;
  for (int k = 0; k < s.dof(); ++k) {
    const double ticks = s.commanded()(k) / tick;
    const bool at_limit = s.commanded()(k) == s.q_lower()(k) || s.commanded()(k) == s.q_upper()(k);
    CHECK((std::abs(ticks - std::round(ticks)) < 1e-9 || at_limit));
  }
  CHECK(std::abs(s.commanded()(0) - 0.123456) <= 0.5 * tick);
  CHECK(s.commanded()(1) == s.q_upper()(1));
  // Lifted in the air: the cells read their offsets only.
  const double npc = s.description().load_cells.newton_per_count();
  s.reset(poser.stance(), 0.0, 0.0, 0.0, 0.1);
  const auto air = s.sensors();
  for (std::size_t c = 0; c < 4; ++c) {
    CHECK(air.left_foot.load_N[c] == doctest::Approx(s.load_cell_offsets_N()[0][c]));
    CHECK(air.right_foot.load_N[c] == doctest::Approx(s.load_cell_offsets_N()[1][c]));
    CHECK(s.load_cell_offsets_N()[0][c] >= 5 * npc - 1e-12);
  }
  // Standing: whole counts, within the 10-bit range.
  s.reset(poser.stance());
  for (int i = 0; i < 300; ++i) s.step();
  const auto st = s.sensors();
  for (const auto* foot : {&st.left_foot, &st.right_foot})
    for (double v : foot->load_N) {
      const double counts = v / npc;
      CHECK(std::abs(counts - std::round(counts)) < 1e-9);
      CHECK(counts > 40.0);  // loaded: more than any offset
      CHECK(counts <= 1023.0);
    }
}
