// The push test's CI subset (thesis §8.3, examples/mujoco/push_experiments
// has the full table): the FUmanoid stepping in place is pushed sideways at
// the thesis' strongest energy, 3.5 J, eight times (alternately from the left
// and the right, seeded impact phases); with the recommended stabilisers it
// survives more of the pushes than without any, and an undisturbed walk
// with them does not fall.
#include "push_test.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace legkit;

TEST_CASE("push test: the recommended stabilisers survive more 3.5 J pushes than none") {
  const sim::PushTest none(sim::PushGait::in_place, std::nullopt);
  const sim::PushTest best(sim::PushGait::in_place, sim::recommended_stabilizer());
  REQUIRE(none.baseline_walks());
  REQUIRE(best.baseline_walks());
  int survived_none = 0, survived_best = 0;
  constexpr int pushes = 8;
  for (int k = 0; k < pushes; ++k) {
    std::mt19937 rng(8000U + static_cast<unsigned>(k));  // other seeds than the README table's
    const double phase = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    const sim::PushFrom from = k % 2 == 0 ? sim::PushFrom::left : sim::PushFrom::right;
    const sim::PushOutcome a = none.push(3.5, from, phase);
    const sim::PushOutcome b = best.push(3.5, from, phase);
    CAPTURE(k);
    REQUIRE(a.hit);
    REQUIRE(b.hit);
    CHECK(std::abs(a.energy_J - 3.5) / 3.5 <= 0.10);  // the push is the thesis' 3.5 J (Table 8.1)
    survived_none += a.survived ? 1 : 0;
    survived_best += b.survived ? 1 : 0;
  }
  MESSAGE("3.5 J, in place, " << pushes << " pushes: survived " << survived_none << " without stabilisers, "
                              << survived_best << " with the recommended ones");
  CHECK(survived_best > survived_none);
}

TEST_CASE("push test: gait_at reads the undisturbed walk's gait: one step per swing leg, progress rising through each") {
  const sim::PushTest best(sim::PushGait::forward, sim::recommended_stabilizer());
  REQUIRE(best.baseline_walks());
  // Over two gait cycles after the window's start (4 steps at 4 steps/s): the
  // swing leg changes at each step's end, the progress restarts there and
  // otherwise never falls, and stays in [0, 1].
  int changes = 0;
  std::pair<int, double> last = best.gait_at(sim::PushTest::window_start_s);
  for (double t = sim::PushTest::window_start_s + 0.005; t < sim::PushTest::window_start_s + 1.0; t += 0.005) {
    const std::pair<int, double> g = best.gait_at(t);
    CAPTURE(t);
    CHECK(g.second >= 0.0);
    CHECK(g.second <= 1.0);
    CHECK((g.first == 0 || g.first == 1));
    if (g.first != last.first) {
      ++changes;
      CHECK(g.second < 0.5);  // a new step begins near its start
    } else {
      CHECK(g.second >= last.second);
    }
    last = g;
  }
  CHECK(changes >= 3);
  CHECK(changes <= 5);
}
