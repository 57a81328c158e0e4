// LegIk<Chain, S> (ik/leg_ik.hpp): the closed-form leg IK generated from the
// chain type. Round trips on seeded random chains of every six-revolute family
// (hip orders Z-X-Y, Y-X-Z, X-Y-Z; ankle Y-X and X-Y; random axis signs; up to
// 4 cm between the hip axes and 2 cm between the ankle axes, tilted
// placements, asymmetric masses), on the OP3, the G1 and the FUmanoid (both
// sides): success on reachable targets, no wrong answer ever reported ok, and
// the refusals (out of reach, non-rotations, NaN, unusable geometry); warm
// starts from a nearby answer stay on its branch and fall back when they miss.
// LEGKIT_LEG_IK_ROUND_TRIPS=N sets the round trips per family (default 10^4;
// the README's figures: 10^5).
#include "legkit/ik/leg_ik.hpp"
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

using legkit::testing::random_leg;

int round_trips() {
  const char* n = std::getenv("LEGKIT_LEG_IK_ROUND_TRIPS");
  return n ? std::max(1, std::atoi(n)) : 10000;
}

template <Axis A0, Axis A1, Axis A2, Axis A4, Axis A5, int S0, int S1, int S2, int S3, int S4, int S5>
using Leg = Chain<Revolute<A0, S0>, Revolute<A1, S1>, Revolute<A2, S2>, Revolute<Axis::Y, S3>, Revolute<A4, S4>,
                  Revolute<A5, S5>, Fixed>;
constexpr Axis X = Axis::X, Y = Axis::Y, Z = Axis::Z;
using YawRollPitch = Leg<Z, X, Y, Y, X, 1, 1, 1, 1, 1, 1>;
using PitchRollYaw = Leg<Y, X, Z, Y, X, 1, -1, 1, -1, 1, 1>;
using RollPitchYaw = Leg<X, Y, Z, Y, X, -1, 1, -1, 1, -1, 1>;
using YawRollPitchRP = Leg<Z, X, Y, X, Y, -1, -1, 1, 1, 1, -1>;  // ankle roll then pitch
using PitchRollYawRP = Leg<Y, X, Z, X, Y, 1, 1, 1, 1, -1, -1>;

static_assert(detail::leg_ik_family<YawRollPitch>() == LegIkFamily::six_dof);
static_assert(detail::leg_ik_family<PitchRollYaw>() == LegIkFamily::six_dof);
static_assert(detail::leg_ik_family<RollPitchYaw>() == LegIkFamily::six_dof);
static_assert(detail::leg_ik_family<YawRollPitchRP>() == LegIkFamily::six_dof);
static_assert(detail::leg_ik_family<PitchRollYawRP>() == LegIkFamily::six_dof);
static_assert(detail::leg_ik_family<fumanoid::LegChain>() == LegIkFamily::fumanoid);
static_assert(detail::leg_ik_family<op3::LegChain>() == LegIkFamily::six_dof);
static_assert(detail::leg_ik_family<unitree_g1::LegChain>() == LegIkFamily::six_dof);
// Outside every family (a chain LegIk refuses to compile; solve_ik takes it):
static_assert(detail::leg_ik_family<Leg<Z, Z, Y, Y, X, 1, 1, 1, 1, 1, 1>>() == LegIkFamily::none);
static_assert(detail::leg_ik_family<Chain<Revolute<Z>, Revolute<X>, Revolute<Y>, Revolute<Y>, Revolute<Y>>>() ==
              LegIkFamily::none);
static_assert(detail::leg_ik_family<Chain<Revolute<Z>, Revolute<X>, Prismatic<Y>, Revolute<Y>, Revolute<Y>,
                                          Revolute<X>>>() == LegIkFamily::none);


template <class S> struct Expect;
template <> struct Expect<double> { static constexpr double rate = 0.9999, err = 1e-9; };
template <> struct Expect<float> { static constexpr double rate = 0.999, err = 1e-4; };

struct Tally {
  long n = 0, ok = 0, wrong_ok = 0, steps = 0;
  double worst_pos = 0, worst_rot = 0;
  /// Counts one answer r of the IK `ik` for the target X: q finite and inside
  /// the limits whatever the status; an ok one re-checked on the double model
  /// `truth` (a wrong ok if off by more than Expect's error). Returns r.ok().
  template <class IK, class R, class C, class S = typename IK::Scalar>
  bool add(const IK& ik, const R& r, const Model<C, double>& truth, Data<C, double>& d, const Pose<double>& X) {
    ++n;
    steps += r.newton_steps;
    REQUIRE(detail::all_finite(r.q));
    REQUIRE(ik.model().within_limits(r.q));
    if (!r.ok()) return false;
    ++ok;
    const Pose<double>& Xr = forward_kinematics(truth, d, Vec<double, C::dof>(r.q.template cast<double>()));
    const double ep = (Xr.p - X.p).norm(), er = legkit::testing::rot_err(Xr.R, X.R);
    worst_pos = std::max(worst_pos, ep);
    worst_rot = std::max(worst_rot, er);
    if (!(ep <= Expect<S>::err && er <= Expect<S>::err)) ++wrong_ok;
    return true;
  }
  void report(const std::string& what) const {
    MESSAGE(what, ": ", ok, "/", n, " ok (", 100.0 * double(ok) / double(n), " %), ", wrong_ok,
            " wrong ok, worst ", worst_pos, " m / ", worst_rot, " rad, ", double(steps) / double(n),
            " Newton steps per target");
  }
};

/// Round trips on one leg: q uniform in the limits, its sole pose (double FK)
/// as the target; every ok answer re-checked on a double model of the chain.
template <class C, class S>
void round_trips(const ChainGeometry<C, double>& g, int n, std::mt19937& rng, Tally& t) {
  LegIk<C, S> ik(g);
  REQUIRE(ik.fit().valid);
  const Model<C, double> truth(g);
  Data<C, double> d;
  for (int trial = 0; trial < n; ++trial) {
    Vec<double, C::dof> q;
    for (int k = 0; k < C::dof; ++k) q(k) = std::uniform_real_distribution<double>(truth.q_lower(k), truth.q_upper(k))(rng);
    const Pose<double> X = forward_kinematics(truth, d, q);
    Pose<S> Xs;
    Xs.R = X.R.template cast<S>();
    Xs.p = X.p.template cast<S>();
    t.add(ik, ik.solve(Xs), truth, d, X);
  }
}

template <class C, class S> void random_family(const char* name, unsigned seed) {
  std::mt19937 rng(seed);
  Tally t;
  const int chains = 50;
  for (int c = 0; c < chains; ++c) round_trips<C, S>(random_leg<C>(rng, c % 2 == 0), round_trips() / chains, rng, t);
  t.report(name);
  CHECK(t.wrong_ok == 0);
  CHECK(double(t.ok) >= Expect<S>::rate * double(t.n));
  CHECK(t.worst_pos <= Expect<S>::err);
  CHECK(t.worst_rot <= Expect<S>::err);
}

}  // namespace

TEST_CASE_TEMPLATE("LegIk, random hip yaw-roll-pitch legs: round trips", S, float, double) {
  random_family<YawRollPitch, S>("yaw-roll-pitch, ankle pitch-roll", 101);
}
TEST_CASE_TEMPLATE("LegIk, random hip pitch-roll-yaw legs: round trips", S, float, double) {
  random_family<PitchRollYaw, S>("pitch-roll-yaw, ankle pitch-roll", 102);
}
TEST_CASE_TEMPLATE("LegIk, random hip roll-pitch-yaw legs: round trips", S, float, double) {
  random_family<RollPitchYaw, S>("roll-pitch-yaw, ankle pitch-roll", 103);
}
TEST_CASE_TEMPLATE("LegIk, random legs with a roll-pitch ankle: round trips", S, float, double) {
  random_family<YawRollPitchRP, S>("yaw-roll-pitch, ankle roll-pitch", 104);
  random_family<PitchRollYawRP, S>("pitch-roll-yaw, ankle roll-pitch", 105);
}

TEST_CASE_TEMPLATE("LegIk on the OP3 and the G1 (both legs): round trips; the G1's tilted, offset hip is not exact", S, float,
                   double) {
  std::mt19937 rng(7);
  for (Side side : {Side::left, Side::right}) {
    Tally op3_t, g1_t;
    round_trips<op3::LegChain, S>(op3::leg_geometry<double>(side), round_trips(), rng, op3_t);
    round_trips<unitree_g1::LegChain, S>(unitree_g1::leg_geometry<double>(side), round_trips(), rng, g1_t);
    op3_t.report(side == Side::left ? "OP3 left" : "OP3 right");
    g1_t.report(side == Side::left ? "G1 left" : "G1 right");
    for (const Tally* t : {&op3_t, &g1_t}) {
      CHECK(t->wrong_ok == 0);
      CHECK(double(t->ok) >= Expect<S>::rate * double(t->n));
      CHECK(t->worst_pos <= Expect<S>::err);
      CHECK(t->worst_rot <= Expect<S>::err);
    }
    const LegIk<unitree_g1::LegChain, S> g1(unitree_g1::leg_geometry<double>(side));
    CHECK_FALSE(g1.fit().exact);
    CHECK(g1.fit().hip_axes_miss > S(0.01));  // the model's 3 cm between the pitch and roll axes
  }
}

TEST_CASE("LegIk on the OP3: the hip axes miss by 0.1 mm (the model's), the ankle axes cross") {
  const LegIk<op3::LegChain, double> ik(op3::leg_geometry<double>(Side::left));
  CHECK(ik.fit().valid);
  CHECK(ik.fit().hip_axes_miss == doctest::Approx(0.0001).epsilon(0.01));
  CHECK(ik.fit().ankle_axes_miss < 1e-12);
}

TEST_CASE("LegIk on an exact chain (axes meeting) is the closed form: no Newton step on any branch") {
  std::mt19937 rng(11);
  const auto g = random_leg<YawRollPitch>(rng, true, false);
  LegIk<YawRollPitch, double> ik(g);
  REQUIRE(ik.fit().exact);
  Tally t;
  round_trips<YawRollPitch, double>(g, 2000, rng, t);
  CHECK(t.ok == t.n);
  CHECK(t.steps <= t.n / 100);  // rounding may ask for a step now and then
}

TEST_CASE_TEMPLATE("LegIk reached from the FUmanoid chain type: level-sole round trips, both legs", S, float, double) {
  namespace fu = legkit::fumanoid;
  using fu::LEG_DOF; using fu::HIP_PITCH; using fu::HIP_ROLL; using fu::HIP_YAW; using fu::KNEE_TOP;
  using fu::KNEE_BOTTOM; using fu::FOOT_PITCH; using fu::FOOT_ROLL; using LegChain = fu::LegChain;
  std::mt19937 rng(5);
  for (Side side : {Side::left, Side::right}) {
    const auto g = fu::leg_geometry<double>(side);
    LegIk<LegChain, S> ik(g);
    REQUIRE(ik.fit().valid);
    CHECK(ik.fit().exact);
    const Model<LegChain, double> truth(g);
    Data<LegChain, double> d;
    Tally t;
    for (int trial = 0; trial < round_trips(); ++trial) {
      Vec<double, LEG_DOF> q;
      do {
        for (int k = 0; k < LEG_DOF; ++k)
          q(k) = std::uniform_real_distribution<double>(truth.q_lower(k), truth.q_upper(k))(rng);
        q(FOOT_PITCH) = -q(HIP_PITCH);  // the sole level (thesis §5.1)
        q(FOOT_ROLL) = -q(HIP_ROLL);
      } while (!truth.within_limits(q));
      const Pose<double> X = forward_kinematics(truth, d, q);
      fu::LegIkOptions<S> o;
      o.hip_pitch = S(q(HIP_PITCH));
      const auto r = ik.solve(Vec3<S>(X.p.template cast<S>()), S(q(HIP_YAW)), o);
      ++t.n;
      REQUIRE(truth.within_limits(r.q.template cast<double>(), 1e-6));
      if (!r.ok()) continue;
      ++t.ok;
      const Pose<double>& Xr = forward_kinematics(truth, d, Vec<double, LEG_DOF>(r.q.template cast<double>()));
      const double ep = (Xr.p - X.p).norm(), er = legkit::testing::rot_err(Xr.R, X.R);
      t.worst_pos = std::max(t.worst_pos, ep);
      t.worst_rot = std::max(t.worst_rot, er);
      if (!(ep <= Expect<S>::err && er <= Expect<S>::err)) ++t.wrong_ok;
    }
    t.report(side == Side::left ? "FUmanoid left" : "FUmanoid right");
    CHECK(t.wrong_ok == 0);
    CHECK(double(t.ok) >= Expect<S>::rate * double(t.n));
  }
}

TEST_CASE("LegIk on a FUmanoid chain off the §5.1 parametrisation: not exact, answers from the exact chain") {
  namespace fu = legkit::fumanoid;
  using fu::LEG_DOF; using fu::HIP_PITCH; using fu::HIP_ROLL; using fu::HIP_YAW; using fu::KNEE_TOP;
  using fu::KNEE_BOTTOM; using fu::FOOT_PITCH; using fu::FOOT_ROLL; using LegChain = fu::LegChain;
  auto g = fu::leg_geometry<double>(Side::left);
  g.joints[6].origin.x = 0.004;  // the ankle 4 mm ahead of the shank bar's end: no longer the thesis' leg
  LegIk<LegChain, double> ik(g);
  CHECK_FALSE(ik.fit().exact);
  CHECK(ik.fit().offsets_miss == doctest::Approx(0.004));
  const Model<LegChain, double> truth(g);
  Data<LegChain, double> d;
  std::mt19937 rng(3);
  int ok = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Vec<double, LEG_DOF> q = Vec<double, LEG_DOF>::Zero();
    q(HIP_ROLL) = std::uniform_real_distribution<double>(-0.3, 0.3)(rng);
    q(KNEE_TOP) = std::uniform_real_distribution<double>(-1.0, -0.2)(rng);
    q(KNEE_BOTTOM) = -q(KNEE_TOP);
    q(FOOT_ROLL) = -q(HIP_ROLL);
    const Pose<double> X = forward_kinematics(truth, d, q);
    const auto r = ik.solve(X.p, 0.0);
    if (!r.ok()) continue;
    ++ok;
    const Pose<double>& Xr = forward_kinematics(truth, d, r.q);
    REQUIRE((Xr.p - X.p).norm() <= 1e-9);  // ok means ok on this chain
  }
  CHECK(ok >= 495);
}

TEST_CASE_TEMPLATE("LegIk refuses with a reason: non-rotations, NaN, far targets; q finite, inside the limits", S, float, double) {
  std::mt19937 rng(9);
  const auto g = random_leg<PitchRollYaw>(rng, true);
  LegIk<PitchRollYaw, S> ik(g);
  const Model<PitchRollYaw, double> truth(g);
  Data<PitchRollYaw, double> d;
  const Pose<double> X0 = forward_kinematics(truth, d, Vec<double, 6>::Constant(0.1));
  Pose<S> X;
  X.R = X0.R.template cast<S>();
  X.p = X0.p.template cast<S>();
  REQUIRE(ik.solve(X).ok());
  for (const S f : {S(2), S(0.5), S(-1)}) {  // issue 13 finding 7: 2·R, 0.5·R, −R (det −1)
    Pose<S> Y = X;
    Y.R *= f;
    for (LegIkMode mode : {LegIkMode::exact, LegIkMode::nearest}) {
      const auto r = ik.solve(Y, mode);
      CHECK(r.status == LegIkStatus::not_a_rotation);
      CHECK(ik.model().within_limits(r.q));
    }
  }
  Pose<S> sheared = X;
  sheared.R(0, 1) += S(0.01);
  CHECK(ik.solve(sheared).status == LegIkStatus::not_a_rotation);
  Pose<S> nan = X;
  nan.p.x() = std::numeric_limits<S>::quiet_NaN();
  CHECK(ik.solve(nan).status == LegIkStatus::invalid_input);
  // Issue 13 finding 3: huge targets give no NaN, in either mode.
  for (const S big : {S(10), S(1e30), std::numeric_limits<S>::max() / S(4)}) {
    Pose<S> far = X;
    far.p = Vec3<S>(big, big, S(0));
    for (LegIkMode mode : {LegIkMode::exact, LegIkMode::nearest}) {
      const auto r = ik.solve(far, mode);
      CHECK_FALSE(r.ok());
      CHECK(detail::all_finite(r.q));
      CHECK(ik.model().within_limits(r.q));
      CHECK(r.usable() == (mode == LegIkMode::nearest));
    }
  }
}

TEST_CASE("LegIk built from an unusable geometry says so and answers nothing") {
  std::mt19937 rng(13);
  auto g = random_leg<YawRollPitch>(rng, true);
  g.joints[2].limits = {0.5, -0.5};  // crossed limits
  LegIk<YawRollPitch, double> crossed(g);
  CHECK_FALSE(crossed.fit().valid);
  CHECK(crossed.solve(Pose<double>{}).status == LegIkStatus::invalid_input);
  auto h = random_leg<YawRollPitch>(rng, true);
  h.joints[1].origin = {0, 0, 0, 0, -1.5707963267948966, 0};  // the roll axis turned onto the yaw axis
  LegIk<YawRollPitch, double> parallel(h);
  CHECK_FALSE(parallel.fit().valid);
}

TEST_CASE("README: the G1 leg IK example") {
  legkit::LegIk<legkit::unitree_g1::LegChain, double> ik(legkit::unitree_g1::leg_geometry<double>(legkit::Side::left));
  legkit::Pose<double> X_PelvisSole;
  X_PelvisSole.p = {0.0, 0.12, -0.70};
  const auto r = ik.solve(X_PelvisSole);
  CHECK_FALSE(ik.fit().exact);
  REQUIRE(r.ok());
  Data<unitree_g1::LegChain, double> d;
  CHECK((forward_kinematics(ik.model(), d, r.q).p - X_PelvisSole.p).norm() <= ik.tolerance);
}

TEST_CASE("LegIk on the FUmanoid chain: a huge yaw (issue 13 finding 8) is never a wrong ok; crossed limits are refused") {
  namespace fu = legkit::fumanoid;
  const auto g = fu::leg_geometry<double>(Side::left);
  LegIk<fu::LegChain, double> ik(g);
  Data<fu::LegChain, double> d;
  for (const double yaw : {1e6, 1e10, 1e17, -3e16}) {
    const auto r = ik.solve(Vec3<double>(0.01, 0.05, -0.3), yaw);
    CHECK(ik.model().within_limits(r.q));
    if (!r.ok()) continue;
    const Pose<double>& X = forward_kinematics(ik.model(), d, r.q);
    CHECK(legkit::testing::rot_err(X.R, Mat3<double>(rot_z(yaw))) <= 1e-9);
    CHECK((X.p - Vec3<double>(0.01, 0.05, -0.3)).norm() <= 1e-9);
  }
  auto crossed = g;
  crossed.joints[1].limits = {0.3, -0.3};  // issue 13 finding 12: roll limits that cannot hold together
  LegIk<fu::LegChain, double> refused(crossed);
  CHECK_FALSE(refused.fit().valid);
  const auto r = refused.solve(Vec3<double>(0.01, 0.05, -0.3), 0.0);
  CHECK(r.status == LegIkStatus::invalid_input);
  CHECK(detail::all_finite(r.q));
}

namespace {
/// Warm starts on one leg: q inside the limits (0.05 rad in from each) and
/// within `spread` of `centre`, the target the sole pose at q + δ (|δ| ≤ 0.02
/// rad per joint, about a frame of walking), q as the warm seed. Every ok
/// answer re-checked on a double model; the warm path's answers (at most
/// warm_newton_steps) must lie on the seed's branch (within 0.1 rad of q + δ:
/// other branches lie far off); `quick_share` of the targets must take it.
template <class C, class S>
void warm_starts(const char* name, const ChainGeometry<C, double>& g, int n, unsigned seed, double quick_share,
                 const Vec<double, 6>& centre = Vec<double, 6>::Zero(), double spread = 1e9) {
  LegIk<C, S> ik(g);
  const Model<C, double> truth(g);
  Data<C, double> d;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  Tally t;
  long quick = 0, off_branch = 0;
  for (int trial = 0; trial < n; ++trial) {
    Vec<double, C::dof> q, q_target;
    for (int k = 0; k < C::dof; ++k) {
      const double lo = std::max(truth.q_lower(k) + 0.05, centre(k) - spread);
      const double hi = std::min(truth.q_upper(k) - 0.05, centre(k) + spread);
      q(k) = std::uniform_real_distribution<double>(lo, hi)(rng);
      q_target(k) = q(k) + jitter(rng);
    }
    const Pose<double> X = forward_kinematics(truth, d, q_target);
    const Pose<S> Xs{X.R.template cast<S>(), X.p.template cast<S>()};
    const auto r = ik.solve(Xs, LegIkMode::exact, Vec<S, 6>(q.template cast<S>()));
    if (!t.add(ik, r, truth, d, X) || !r.warm) continue;
    ++quick;
    CHECK(r.newton_steps <= ik.warm_newton_steps);
    off_branch += (r.q.template cast<double>() - q_target).template lpNorm<Eigen::Infinity>() > 0.1;
  }
  t.report(std::string(name) + " warm");
  MESSAGE(std::string(name), ": ", quick, " of ", t.n, " answered by the warm Newton steps, ", off_branch,
          " of those off the seed's branch");
  CHECK(t.wrong_ok == 0);
  CHECK(double(t.ok) >= Expect<S>::rate * double(t.n));
  CHECK(t.worst_pos <= Expect<S>::err);
  CHECK(t.worst_rot <= Expect<S>::err);
  CHECK(off_branch == 0);
  CHECK(double(quick) >= quick_share * double(t.n));
}
}  // namespace

TEST_CASE_TEMPLATE("LegIk warm start (solve with q_warm): the G1, the OP3, random pitch-roll-yaw legs", S, float, double) {
  const int n = round_trips() / 5;
  // Over the whole joint space (near-singular hips and knees included: there
  // Newton converges slowly and the cold solve answers).
  warm_starts<unitree_g1::LegChain, S>("G1 left", unitree_g1::leg_geometry<double>(Side::left), n, 21, 0.97);
  warm_starts<unitree_g1::LegChain, S>("G1 right", unitree_g1::leg_geometry<double>(Side::right), n, 22, 0.97);
  warm_starts<op3::LegChain, S>("OP3 left", op3::leg_geometry<double>(Side::left), n, 23, 0.97);
  std::mt19937 rng(24);
  for (int c = 0; c < 10; ++c)
    warm_starts<PitchRollYaw, S>("random pitch-roll-yaw", random_leg<PitchRollYaw>(rng, c % 2 == 0), n / 10,
                                 30u + unsigned(c), 0.97);
  // Walking: within 0.3 rad of a knees-bent stance, the warm path answers all but a few in 10^3.
  Vec<double, 6> bent;
  bent << -0.3, 0.0, 0.0, 0.6, -0.3, 0.0;
  warm_starts<unitree_g1::LegChain, S>("G1 left, walking", unitree_g1::leg_geometry<double>(Side::left), n, 25, 0.998,
                                       bent, 0.3);
}

TEST_CASE_TEMPLATE("LegIk warm start: bad or far seeds and unreachable targets fall back to the cold solve", S, float, double) {
  const auto g = unitree_g1::leg_geometry<double>(Side::left);
  LegIk<unitree_g1::LegChain, S> ik(g);
  const Model<unitree_g1::LegChain, double> truth(g);
  Data<unitree_g1::LegChain, double> d;
  Vec<double, 6> q;
  q << -0.3, 0.05, 0.1, 0.6, -0.3, 0.02;
  const Pose<double> X = forward_kinematics(truth, d, q);
  const Pose<S> Xs{X.R.template cast<S>(), X.p.template cast<S>()};
  const auto cold = ik.solve(Xs);
  REQUIRE(cold.ok());
  // A NaN seed, a seed on another branch (knee straight, hip turned): the answer is the cold one's, checked.
  Vec<S, 6> nan_seed = Vec<S, 6>::Zero();
  nan_seed(2) = std::numeric_limits<S>::quiet_NaN();
  Vec<S, 6> far_seed;
  far_seed << S(1.5), S(0.4), S(-2), S(0), S(0.5), S(-0.2);
  for (const Vec<S, 6>& seed : {nan_seed, far_seed}) {
    const auto r = ik.solve(Xs, LegIkMode::exact, seed);
    REQUIRE(r.ok());
    CHECK_FALSE(r.warm);
    const Pose<double>& Xr = forward_kinematics(truth, d, Vec<double, 6>(r.q.template cast<double>()));
    CHECK((Xr.p - X.p).norm() <= Expect<S>::err);
    CHECK(legkit::testing::rot_err(Xr.R, X.R) <= Expect<S>::err);
  }
  // The seed itself (or a near one): the warm steps answer.
  const auto near = ik.solve(Xs, LegIkMode::exact, Vec<S, 6>(q.template cast<S>() + Vec<S, 6>::Constant(S(0.01))));
  CHECK(near.ok());
  CHECK(near.warm);
  // An exact chain's closed form costs less than Newton steps: it answers, warm seed or not.
  LegIk<YawRollPitch, S> exact(legkit::testing::six_dof_leg_geometry());
  REQUIRE(exact.fit().exact);
  const Model<YawRollPitch, S> em(legkit::testing::six_dof_leg_geometry());
  Data<YawRollPitch, S> ed;
  const Vec<S, 6> eq = Vec<S, 6>::Constant(S(0.2));
  const auto er = exact.solve(forward_kinematics(em, ed, eq), LegIkMode::exact, eq);
  CHECK(er.ok());
  CHECK_FALSE(er.warm);
  CHECK(er.newton_steps == 0);
  // The warm Newton steps' count is part of the fallback's.
  CHECK(ik.solve(Xs, LegIkMode::exact, far_seed).newton_steps >= cold.newton_steps);
  // Beyond the reach, NaN, a non-rotation: never ok, q finite and inside the limits, nearest mode usable.
  Pose<S> far = Xs, nan = Xs, bent = Xs;
  far.p.z() -= S(1);
  nan.p.y() = std::numeric_limits<S>::quiet_NaN();
  bent.R *= S(2);
  const Vec<S, 6> seed = q.template cast<S>();
  for (const Pose<S>& T : {far, nan, bent}) {
    for (LegIkMode mode : {LegIkMode::exact, LegIkMode::nearest}) {
      const auto r = ik.solve(T, mode, seed);
      CHECK_FALSE(r.ok());
      CHECK(detail::all_finite(r.q));
      CHECK(ik.model().within_limits(r.q));
      CHECK(r.status == ik.solve(T, mode).status);
    }
  }
  CHECK(ik.solve(nan, LegIkMode::exact, seed).status == LegIkStatus::invalid_input);
  CHECK(ik.solve(bent, LegIkMode::exact, seed).status == LegIkStatus::not_a_rotation);
}

TEST_CASE_TEMPLATE("LegIk of the FUmanoid family takes the warm-start call and answers with its closed form", S, float, double) {
  const auto g = fumanoid::leg_geometry<double>(Side::left);
  LegIk<fumanoid::LegChain, S> ik(g);
  const Model<fumanoid::LegChain, S> model(g);
  Data<fumanoid::LegChain, S> d;
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = 0; i < 200; ++i) {
    Vec<S, fumanoid::LEG_DOF> q = Vec<S, fumanoid::LEG_DOF>::Zero();
    for (int k = 0; k < fumanoid::LEG_DOF; ++k) q(k) = S(u(rng));
    q = model.clamp(q);
    const Pose<S> X = forward_kinematics(model, d, q);
    for (const LegIkMode mode : {LegIkMode::exact, LegIkMode::nearest}) {
      const auto cold = ik.solve(X, mode);
      const auto warm = ik.solve(X, mode, q);
      CHECK(warm.status == cold.status);
      CHECK(warm.q == cold.q);
      CHECK_FALSE(warm.warm);
    }
  }
}
