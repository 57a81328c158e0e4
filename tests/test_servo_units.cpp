// Servo units (robots/servo_units.hpp): radians <-> Dynamixel ticks for
// Protocol 1.0 and 2.0, direction and zero offset, clamping, no wrapping.
#include "legkit/robots/servo_units.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace legkit;

template struct legkit::ServoJoint<float>;
template struct legkit::ServoJoint<double>;
template struct legkit::DynamixelResolution<float>;
template struct legkit::DynamixelResolution<double>;

TEST_CASE_TEMPLATE("servo units: the e-manual's resolutions", S, float, double) {
  const auto p1 = dynamixel::protocol1<S>(), p2 = dynamixel::protocol2<S>();
  CHECK(double(p1.ticks_per_radian) * (300.0 * pi_v<double> / 180.0) == doctest::Approx(1023.0).epsilon(1e-6));
  CHECK(p1.centre == 512);
  CHECK(p1.highest == 1023);
  CHECK(double(p2.ticks_per_radian) * 2.0 * pi_v<double> == doctest::Approx(4096.0).epsilon(1e-6));
  CHECK(p2.centre == 2048);
  CHECK(p2.highest == 4095);
  CHECK(dynamixel::rx64<S>().centre == 512);
  CHECK(dynamixel::rx28<S>().highest == 1023);
}

TEST_CASE_TEMPLATE("servo units: 0 rad <-> the centre tick exactly", S, float, double) {
  for (const auto res : {dynamixel::protocol1<S>(), dynamixel::protocol2<S>()})
    for (const int dir : {1, -1}) {
      ServoJoint<S> j;
      j.resolution = res;
      j.direction = dir;
      j.lower = res.lowest;
      j.upper = res.highest;
      const ServoCommand c = to_position(j, S(0));
      CHECK(c.position == res.centre);
      CHECK(!c.clamped);
      CHECK(to_radians(j, res.centre) == S(0));
    }
}

TEST_CASE_TEMPLATE("servo units: rad -> position -> rad within half a tick", S, float, double) {
  std::mt19937 rng(61);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 20000; ++i) {
    ServoJoint<S> j;
    j.resolution = i % 2 ? dynamixel::protocol2<S>() : dynamixel::protocol1<S>();
    j.lower = j.resolution.lowest;
    j.upper = j.resolution.highest;
    j.direction = (i / 2) % 2 ? -1 : 1;
    j.zero_offset = S(0.2 * (u(rng) - 0.5));
    const double half_range = (j.resolution.highest - j.resolution.lowest) / (2.0 * double(j.resolution.ticks_per_radian));
    const S q = S((2 * u(rng) - 1) * (half_range - 0.25));  // inside the range by a margin above the offset
    const ServoCommand c = to_position(j, q);
    REQUIRE(!c.clamped);
    const double tick = 1.0 / double(j.resolution.ticks_per_radian);
    CHECK(std::abs(double(to_radians(j, c.position)) - double(q)) <= 0.5 * tick * (1 + 1e-5));
    CHECK(to_position(j, to_radians(j, c.position)).position == c.position);  // ticks round-trip exactly
  }
}

TEST_CASE_TEMPLATE("servo units: direction and offset", S, float, double) {
  ServoJoint<S> j;
  j.resolution = dynamixel::protocol2<S>();
  j.lower = 0;
  j.upper = 4095;
  const S quarter = pi_v<S> / S(2);
  CHECK(to_position(j, quarter).position == 2048 + 1024);
  j.direction = -1;
  CHECK(to_position(j, quarter).position == 2048 - 1024);
  j.zero_offset = quarter;  // the servo stands at +90° when the joint is at 0
  CHECK(to_position(j, S(0)).position == 3072);
  CHECK(to_radians(j, 3072) == doctest::Approx(0.0));
}

TEST_CASE_TEMPLATE("servo units: out-of-range angles clamp, never wrap", S, float, double) {
  for (const auto res : {dynamixel::protocol1<S>(), dynamixel::protocol2<S>()}) {
    ServoJoint<S> j;
    j.resolution = res;
    j.lower = res.lowest;
    j.upper = res.highest;
    for (const S q : {S(3.2), S(3.5), S(2) * pi_v<S> + S(0.1), S(100), std::numeric_limits<S>::infinity()}) {
      const ServoCommand hi = to_position(j, q), lo = to_position(j, -q);
      CHECK(hi.position == res.highest);
      CHECK(lo.position == res.lowest);
      CHECK(hi.clamped);
      CHECK(lo.clamped);
    }
    const ServoCommand nan = to_position(j, std::numeric_limits<S>::quiet_NaN());
    CHECK(nan.clamped);
    CHECK(nan.position == res.centre);
    // Tighter limits (e.g. the servo's Min/Max Position Limit) are respected.
    j.lower = res.centre - 100;
    j.upper = res.centre + 50;
    CHECK(to_position(j, S(1)).position == res.centre + 50);
    CHECK(to_position(j, S(-1)).position == res.centre - 100);
    // Monotone over the whole range: saturation, no jump.
    std::int32_t last = j.lower;
    for (S q = S(-7); q <= S(7); q += S(0.001)) {
      const std::int32_t p = to_position(j, q).position;
      CHECK(p >= last);
      last = p;
    }
  }
}

TEST_CASE("servo units: a whole leg at once") {
  std::array<ServoJoint<double>, 3> leg{};
  leg[1].direction = -1;
  std::array<std::int32_t, 3> pos{};
  CHECK(!to_positions(leg, Vec3<double>(0.0, 0.1, -0.1), pos));
  CHECK(pos[0] == 512);
  CHECK(pos[1] < 512);
  CHECK(pos[2] < 512);
  CHECK(to_positions(leg, Vec3<double>(0.0, 4.0, 0.0), pos));
  CHECK(pos[1] == 0);
}
