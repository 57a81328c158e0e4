// solve_ik from a cold seed (q = 0, no previous solution) with no restarts:
// IkOptions::seed_margin moves the seed inside the limits first. On the OP3's
// leg, on seeded random six-revolute legs and on the G1's, every converged
// answer is at its target on the chain, every q inside the limits, and the
// margin converges more often than the raw seed (whose straight knee is
// singular, on the OP3 also on its limit); with restarts, seeds ranked by
// their task error (IkOptions::restart_candidates) find more targets than the
// spread seeds in turn. Figures: MESSAGE lines;
// LEGKIT_COLD_SEED_TARGETS=N sets the targets per leg (default 10^4 double, a
// fifth of it float).
#include "legkit/chain/numeric_ik.hpp"
#include "legkit/robots/op3.hpp"
#include "legkit/robots/unitree_g1.hpp"

#include "support/chains.hpp"
#include "support/ik_checks.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <random>
#include <string>

using namespace legkit;

namespace {

int targets(bool is_float) {
  const char* n = std::getenv("LEGKIT_COLD_SEED_TARGETS");
  const int all = n ? std::max(10, std::atoi(n)) : 10000;
  return is_float ? all / 5 : all;
}

template <class S> struct Tol;
template <> struct Tol<double> { static constexpr double ik = 1e-6, check = 1e-6; };
template <> struct Tol<float> { static constexpr double ik = 1e-3, check = 2e-3; };

struct Rate {
  long n = 0, ok = 0;
  double share() const { return n ? double(ok) / double(n) : 0.0; }
  void add(const Rate& r) {
    n += r.n;
    ok += r.ok;
  }
};

// Random test legs of two hip orders (support/chains.hpp's random_leg fills them).
using PitchRollYaw = Chain<Revolute<Axis::Y>, Revolute<Axis::X, -1>, Revolute<Axis::Z>, Revolute<Axis::Y, -1>,
                           Revolute<Axis::Y>, Revolute<Axis::X>, Fixed>;
using YawRollPitch = Chain<Revolute<Axis::Z>, Revolute<Axis::X>, Revolute<Axis::Y>, Revolute<Axis::Y>,
                           Revolute<Axis::Y>, Revolute<Axis::X>, Fixed>;

/// n targets (q uniform in the limits, double FK) solved from q = 0 with 0
/// restarts and the given seed margin; every ok answer re-checked in double.
template <class C, class S>
Rate cold_seed(const ChainGeometry<C, double>& g, int n, unsigned seed, S margin, int restarts = 0, int candidates = 0) {
  const Model<C, double> truth(g);
  const Model<C, S> model(g);
  Data<C, double> dd;
  Data<C, S> d;
  std::mt19937 rng(seed);
  IkOptions<S> o;
  o.restarts = restarts;
  o.restart_candidates = candidates;
  o.seed_margin = margin;
  o.tolerance_position = o.tolerance_rotation = S(Tol<S>::ik);
  Rate r;
  for (int i = 0; i < n; ++i) {
    const Vec<double, C::dof> q = legkit::testing::random_configuration(truth, rng);
    const Pose<double> X = forward_kinematics(truth, dd, q);
    PoseTask<S> task;
    task.X_target.R = X.R.template cast<S>();
    task.X_target.p = X.p.template cast<S>();
    const auto res = solve_ik(model, d, Vec<S, C::dof>::Zero(), o, task);
    REQUIRE(detail::all_finite(res.q));
    REQUIRE(model.within_limits(res.q));
    ++r.n;
    if (!res.ok()) continue;
    const Pose<double> Xr = forward_kinematics(truth, dd, Vec<double, C::dof>(res.q.template cast<double>()));
    REQUIRE((Xr.p - X.p).norm() <= Tol<S>::check);
    REQUIRE(legkit::testing::rot_err(Xr.R, X.R) <= Tol<S>::check);
    ++r.ok;
  }
  return r;
}

template <class C, class S>
void compare(const char* name, const ChainGeometry<C, double>& g, int n, unsigned seed, double required) {
  const Rate raw = cold_seed<C, S>(g, n, seed, S(0));
  const Rate inside = cold_seed<C, S>(g, n, seed, S(0.2));
  MESSAGE(std::string(name), std::string(sizeof(S) == 4 ? " (float, " : " (double, "), n, " targets, 0 restarts, seed q = 0): ",
          100.0 * raw.share(), " % as given, ", 100.0 * inside.share(), " % with seed_margin 0.2");
  CHECK(inside.share() > raw.share());
  CHECK(inside.share() >= required);
}

/// cold_seed with IkOptions' defaults for the restarts, the ranking and the margin.
template <class C, class S> Rate with_defaults(const ChainGeometry<C, double>& g, unsigned seed, int n) {
  const IkOptions<S> d;
  return cold_seed<C, S>(g, n, seed, d.seed_margin, d.restarts, d.restart_candidates);
}

}  // namespace

TEST_CASE_TEMPLATE("Cold seed: the OP3's leg, both sides", S, float, double) {
  const int n = targets(sizeof(S) == 4);
  compare<op3::LegChain, S>("OP3 left", op3::leg_geometry<double>(op3::Side::left), n, 1, 0.99);
  compare<op3::LegChain, S>("OP3 right", op3::leg_geometry<double>(op3::Side::right), n, 2, 0.99);
}

TEST_CASE_TEMPLATE("Cold seed: random six-revolute legs (hip pitch-roll-yaw and yaw-roll-pitch)", S, float, double) {
  const int n = targets(sizeof(S) == 4) / 20;
  std::mt19937 rng(31);
  Rate raw, inside;
  for (int c = 0; c < 40; ++c) {
    if (c % 2 == 0) {
      const auto g = legkit::testing::random_leg<PitchRollYaw>(rng, c % 4 == 0);
      raw.add(cold_seed<PitchRollYaw, S>(g, n, 100u + unsigned(c), S(0)));
      inside.add(cold_seed<PitchRollYaw, S>(g, n, 100u + unsigned(c), S(0.2)));
    } else {
      const auto g = legkit::testing::random_leg<YawRollPitch>(rng, c % 4 == 1);
      raw.add(cold_seed<YawRollPitch, S>(g, n, 100u + unsigned(c), S(0)));
      inside.add(cold_seed<YawRollPitch, S>(g, n, 100u + unsigned(c), S(0.2)));
    }
  }
  MESSAGE(std::string(sizeof(S) == 4 ? "40 random legs (float, " : "40 random legs (double, "), raw.n, " targets, 0 restarts, seed q = 0): ",
          100.0 * raw.share(), " % as given, ", 100.0 * inside.share(), " % with seed_margin 0.2");
  CHECK(inside.share() > raw.share());
  CHECK(inside.share() >= 0.93);
}

TEST_CASE_TEMPLATE("Cold seed: the G1's leg (wide hip ranges: a single descent is not enough, LegIk is)", S, float,
                   double) {
  const int n = targets(sizeof(S) == 4);
  compare<unitree_g1::LegChain, S>("G1 left", unitree_g1::leg_geometry<double>(unitree_g1::Side::left), n, 3, 0.6);
}

TEST_CASE("seed_margin moves only the seed: locked joints, infinite limits and NaN seeds are left as they are") {
  auto g = op3::leg_geometry<double>(op3::Side::left);
  const double inf = std::numeric_limits<double>::infinity();
  g.joints[0].limits = {-inf, inf};
  const Model<op3::LegChain, double> model(g);
  IkOptions<double> o;
  o.seed_margin = 0.2;
  o.locked = 1ull << op3::ANK_ROLL;
  Vec<double, 6> q = Vec<double, 6>::Zero();
  q(op3::ANK_ROLL) = model.q_upper(op3::ANK_ROLL);
  const Vec<double, 6> m = detail::inside_margin(model, q, o);
  CHECK(m(op3::HIP_YAW) == 0.0);                                   // unbounded: untouched
  CHECK(m(op3::ANK_ROLL) == model.q_upper(op3::ANK_ROLL));          // locked: untouched
  const double range = model.q_upper(op3::KNEE) - model.q_lower(op3::KNEE);
  CHECK(m(op3::KNEE) == doctest::Approx(model.q_lower(op3::KNEE) + 0.2 * range));  // on its limit: moved in
  CHECK(m(op3::HIP_ROLL) == 0.0);  // already 20 % inside: untouched
  o.seed_margin = 5.0;             // more than half: the middle
  CHECK(detail::inside_margin(model, q, o)(op3::KNEE) ==
        doctest::Approx(0.5 * (model.q_lower(op3::KNEE) + model.q_upper(op3::KNEE))));
  q(op3::KNEE) = std::numeric_limits<double>::quiet_NaN();
  o.seed_margin = 0.2;
  CHECK(std::isnan(detail::inside_margin(model, q, o)(op3::KNEE)));
  Data<op3::LegChain, double> d;
  PoseTask<double> task;
  task.X_target = forward_kinematics(model, d, Vec<double, 6>::Zero());
  const auto r = solve_ik(model, d, q, o, task);  // a NaN seed is refused, margin or not
  CHECK(r.status == IkStatus::invalid_input);
  CHECK(detail::all_finite(r.q));
}

TEST_CASE_TEMPLATE("Restarts from ranked spread seeds (restart_candidates) find more targets than the seeds in turn", S,
                   float, double) {
  const int n = targets(sizeof(S) == 4) / 20;
  std::mt19937 rng(41);
  Rate in_turn, ranked;
  for (int c = 0; c < 20; ++c) {
    const auto g = legkit::testing::random_leg<YawRollPitch>(rng, c % 2 == 0);
    in_turn.add(cold_seed<YawRollPitch, S>(g, n, 200u + unsigned(c), S(0), 4, 0));
    ranked.add(cold_seed<YawRollPitch, S>(g, n, 200u + unsigned(c), S(0), 4, 32));
  }
  const Rate g1_turn = cold_seed<unitree_g1::LegChain, S>(unitree_g1::leg_geometry<double>(unitree_g1::Side::left),
                                                          targets(sizeof(S) == 4), 4, S(0), 4, 0);
  const Rate g1_ranked = cold_seed<unitree_g1::LegChain, S>(unitree_g1::leg_geometry<double>(unitree_g1::Side::left),
                                                            targets(sizeof(S) == 4), 4, S(0), 4, 32);
  MESSAGE(std::string(sizeof(S) == 4 ? "4 restarts (float): " : "4 restarts (double): "), "20 random legs (", ranked.n,
          " targets) ", 100.0 * in_turn.share(), " % in turn, ", 100.0 * ranked.share(), " % ranked (32 candidates); G1 (",
          g1_ranked.n, " targets) ", 100.0 * g1_turn.share(), " % -> ", 100.0 * g1_ranked.share(), " %");
  CHECK(ranked.share() >= in_turn.share());
  CHECK(ranked.share() >= 0.998);
  CHECK(g1_ranked.share() > g1_turn.share());
}

TEST_CASE("restart_candidates out of range: negative ranks none, more than 64 ranks 64; the answer is checked either way") {
  const auto g = op3::leg_geometry<double>(op3::Side::left);
  const Model<op3::LegChain, double> model(g);
  Data<op3::LegChain, double> d;
  std::mt19937 rng(5);
  for (const int candidates : {-5, 0, 1, 200}) {
    IkOptions<double> o;
    o.restart_candidates = candidates;
    o.restarts = 3;
    for (int i = 0; i < 200; ++i) {
      PoseTask<double> task;
      task.X_target = forward_kinematics(model, d, legkit::testing::random_configuration(model, rng));
      const auto r = solve_ik(model, d, Vec<double, 6>::Zero(), o, task);
      REQUIRE(model.within_limits(r.q));
      if (r.ok()) CHECK((forward_kinematics(model, d, r.q).p - task.X_target.p).norm() <= 1e-6);
    }
  }
}

TEST_CASE_TEMPLATE("Cold seed with the default options (16 restarts from ranked seeds): the OP3, random legs, the G1", S,
                   float, double) {
  const IkOptions<S> defaults;
  const int n = targets(sizeof(S) == 4);
  Rate op3_legs;
  op3_legs.add(with_defaults<op3::LegChain, S>(op3::leg_geometry<double>(op3::Side::left), 1, n));
  op3_legs.add(with_defaults<op3::LegChain, S>(op3::leg_geometry<double>(op3::Side::right), 2, n));
  std::mt19937 rng(31);
  Rate random_legs;
  for (int c = 0; c < 40; ++c) {
    if (c % 2 == 0)
      random_legs.add(with_defaults<PitchRollYaw, S>(legkit::testing::random_leg<PitchRollYaw>(rng, c % 4 == 0),
                                                     100u + unsigned(c), n / 20));
    else
      random_legs.add(with_defaults<YawRollPitch, S>(legkit::testing::random_leg<YawRollPitch>(rng, c % 4 == 1),
                                                     100u + unsigned(c), n / 20));
  }
  const Rate g1 = with_defaults<unitree_g1::LegChain, S>(unitree_g1::leg_geometry<double>(unitree_g1::Side::left), 3, n);
  MESSAGE(std::string(sizeof(S) == 4 ? "default options (float, " : "default options (double, "), defaults.restarts,
          " restarts, seed q = 0): OP3 both legs ", 100.0 * op3_legs.share(), " % of ", op3_legs.n, ", 40 random legs ",
          100.0 * random_legs.share(), " % of ", random_legs.n, ", G1 ", 100.0 * g1.share(), " % of ", g1.n);
  CHECK(op3_legs.share() >= 0.999);
  CHECK(random_legs.share() >= 0.999);
  CHECK(g1.share() >= 0.99);
}
