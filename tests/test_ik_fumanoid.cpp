// Geometric IK of the FUmanoid leg (thesis §5.1): round trips against the
// chain's FK, agreement with the numeric IK, failure as a value, the exact
// nearest-point mode against a brute-force search, and edge cases.
#include "legkit/chain/numeric_ik.hpp"
#include "legkit/ik/fumanoid_leg_ik.hpp"

#include "support/ik_checks.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace legkit;
using namespace legkit::fumanoid;

template class legkit::fumanoid::LegIk<float>;
template class legkit::fumanoid::LegIk<double>;
template struct legkit::LegIkResult<float, 7>;
template struct legkit::LegIkResult<double, 7>;

namespace {

using legkit::testing::rot_err;
using legkit::testing::RoundTripTol;

template <class S> struct Tol;
template <> struct Tol<double> {
  static constexpr double q = 1e-7;  // angles; positions: RoundTripTol
};
template <> struct Tol<float> {
  static constexpr float q = 1e-4f;
};

template <class S> bool finite(const Vec<S, LEG_DOF>& q) { return legkit::detail::all_finite(q); }

/// A random configuration inside the limits with the sole level (FOOT_ROLL =
/// −HIP_ROLL, FOOT_PITCH = −HIP_PITCH) on the requested knee branch.
template <class S>
Vec<S, LEG_DOF> random_level_q(std::mt19937& rng, const LegIk<S>& ik, S hip_pitch, bool forward) {
  const auto u = [&](S lo, S hi) { return std::uniform_real_distribution<S>(lo, hi)(rng); };
  Vec<S, LEG_DOF> q = Vec<S, LEG_DOF>::Zero();
  const S roll_lo = std::max(ik.lower()(HIP_ROLL), -ik.upper()(FOOT_ROLL));
  const S roll_hi = std::min(ik.upper()(HIP_ROLL), -ik.lower()(FOOT_ROLL));
  for (;;) {
    q(HIP_YAW) = u(ik.lower()(HIP_YAW), ik.upper()(HIP_YAW));
    q(HIP_ROLL) = u(roll_lo, roll_hi);
    q(KNEE_TOP) = u(ik.lower()(KNEE_TOP), ik.upper()(KNEE_TOP));
    q(KNEE_BOTTOM) = u(ik.lower()(KNEE_BOTTOM), ik.upper()(KNEE_BOTTOM));
    const S delta = q(KNEE_BOTTOM) - q(KNEE_TOP);
    if (forward ? (delta >= S(0) && delta <= pi_v<S>) : (delta <= S(0) && delta >= -pi_v<S>)) break;
  }
  q(FOOT_ROLL) = -q(HIP_ROLL);
  q(HIP_PITCH) = hip_pitch;
  q(FOOT_PITCH) = -hip_pitch;
  return q;
}

}  // namespace

TEST_CASE_TEMPLATE("FUmanoid IK: FK(IK(x)) = x and IK(FK(q)) = q on 10^5 reachable targets", S, float, double) {
  for (const Side side : {Side::left, Side::right}) {
    const LegIk<S> ik(side);
    const Model<LegChain, S> model(leg_geometry<S>(side));
    Data<LegChain, S> data;
    std::mt19937 rng(side == Side::left ? 5 : 6);
    legkit::testing::RoundTrip rt;
    const int n = 50000;  // per side: 10^5 in all
    for (int i = 0; i < n; ++i) {
      const S hp = i % 4 == 0 ? std::uniform_real_distribution<S>(S(-0.4), S(0.4))(rng) : S(0);
      const Vec<S, LEG_DOF> q = random_level_q(rng, ik, hp, true);
      const Pose<S> X = forward_kinematics(model, data, q);
      LegIkOptions<S> o;
      o.hip_pitch = hp;
      const auto r = ik.solve_torso(X.p, q(HIP_YAW), o);
      if (!r.ok()) {
        ++rt.failures;
        continue;
      }
      // Joint angles are ill-conditioned at the straight leg only (δ → 0).
      const S delta = q(KNEE_BOTTOM) - q(KNEE_TOP);
      rt.add(X, forward_kinematics(model, data, r.q), q, r.q, delta > S(0.05) && delta < pi_v<S> - S(0.05));
    }
    rt.check<S>(Tol<S>::q);
  }
}

TEST_CASE_TEMPLATE("FUmanoid IK: the knee-back branch round-trips too", S, float, double) {
  const LegIk<S> ik(Side::left);
  const Model<LegChain, S> model(leg_geometry<S>(Side::left));
  Data<LegChain, S> data;
  std::mt19937 rng(7);
  LegIkOptions<S> o;
  o.knee_forward = false;
  for (int i = 0; i < 2000; ++i) {
    const Vec<S, LEG_DOF> q = random_level_q(rng, ik, S(0), false);
    const Pose<S> X = forward_kinematics(model, data, q);
    const auto r = ik.solve_torso(X.p, q(HIP_YAW), o);
    REQUIRE(r.ok());
    CHECK((forward_kinematics(model, data, r.q).p - X.p).norm() <= RoundTripTol<S>::pos);
    CHECK(r.q(KNEE_BOTTOM) - r.q(KNEE_TOP) <= S(1e-6));
  }
}

TEST_CASE_TEMPLATE("FUmanoid IK equals the numeric IK on 10^4 targets", S, float, double) {
  // The numeric IK sees the same chain with HIP_PITCH and FOOT_PITCH pinned by
  // their limits, so both solve the same 5-DoF problem for the full sole pose.
  const LegIk<S> ik(Side::left);
  LegLimits<S> pinned;
  pinned.hip_pitch = {S(0), S(0)};
  pinned.foot_pitch = {S(0), S(0)};
  const Model<LegChain, S> model(leg_geometry<S>(Side::left, {}, {}, pinned));
  Data<LegChain, S> data;
  IkOptions<S> opt;
  opt.tolerance_position = std::is_same_v<S, double> ? S(1e-13) : S(1e-6);
  opt.tolerance_rotation = opt.tolerance_position;
  opt.max_iterations = 50;
  std::mt19937 rng(11);
  std::normal_distribution<S> noise(S(0), S(0.02));
  double worst = 0;
  for (int compared = 0; compared < 10000;) {
    const Vec<S, LEG_DOF> q = random_level_q(rng, ik, S(0), true);
    const S delta = q(KNEE_BOTTOM) - q(KNEE_TOP);
    // thigh == shank: the other branch is (KNEE_BOTTOM, KNEE_TOP) swapped, so keep
    // the seed noise well inside the branch and the knee well-conditioned.
    if (delta < S(0.3) || delta > pi_v<S> - S(0.3)) continue;
    const Pose<S> X = forward_kinematics(model, data, q);
    const auto geo = ik.solve_torso(X.p, q(HIP_YAW));
    REQUIRE(geo.ok());
    Vec<S, LEG_DOF> seed = q;
    for (int k = 0; k < LEG_DOF; ++k) seed(k) += noise(rng);
    const auto num = solve_ik(model, data, seed, opt, PoseTask<S>{X, S(1), S(0.1)});
    REQUIRE(num.position_error <= (std::is_same_v<S, double> ? S(1e-12) : S(1e-5)));
    ++compared;
    worst = std::max(worst, double((num.q - geo.q).template lpNorm<Eigen::Infinity>()));
  }
  CHECK(worst <= (std::is_same_v<S, double> ? 1e-9 : 2e-3));
  MESSAGE("worst |q_numeric - q_geometric| = ", worst, " rad");
}

TEST_CASE_TEMPLATE("FUmanoid IK: 10^5 targets outside the workspace report a reason, never NaN", S, float, double) {
  const LegIk<S> ik(Side::right);
  const LegDimensions<S> d{};
  std::mt19937 rng(13);
  std::uniform_real_distribution<S> unit(S(-1), S(1));
  const S reach = d.thigh + d.knee + d.shank;  // hip to ankle, at most
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  int counts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 100000; ++i) {
    Vec3<S> p;
    S yaw = S(0.5) * unit(rng);
    const int kind = i % 5;
    LegIkStatus expected = LegIkStatus::too_far;
    if (kind <= 1) {  // beyond the reach, any direction
      Vec3<S> dir(unit(rng), unit(rng), unit(rng));
      if (dir.norm() < S(1e-3)) dir = Vec3<S>(0, 0, -1);
      p = dir.normalized() * (reach * (S(1.001) + S(2) * std::abs(unit(rng)))) - Vec3<S>(0, 0, d.ankle_to_sole);
    } else if (kind == 2) {  // reachable length, hip roll beyond its limit
      const S roll = (unit(rng) < 0 ? S(-1) : S(1)) * (S(0.61) + S(0.5) * std::abs(unit(rng)));
      p = Vec3<S>(S(0), S(0.2) * std::sin(roll), S(-0.2) * std::cos(roll) - d.ankle_to_sole);
      yaw = S(0);
      expected = LegIkStatus::joint_limit;
    } else if (kind == 3) {  // yaw beyond its limit
      p = Vec3<S>(S(0.02) * unit(rng), S(0.02) * unit(rng), -S(0.25));
      yaw = (unit(rng) < 0 ? S(-1) : S(1)) * (S(1.01) + S(2) * std::abs(unit(rng)));
      expected = LegIkStatus::joint_limit;
    } else {  // NaN and infinity
      p = Vec3<S>(unit(rng), unit(rng), unit(rng));
      p(i % 3) = (i / 5) % 2 ? nan : inf;
      if ((i / 5) % 3 == 0) yaw = nan;
      expected = LegIkStatus::invalid_input;
    }
    const auto r = ik.solve(p, yaw);
    LegIkOptions<S> o;
    o.mode = LegIkMode::nearest;
    const auto n = ik.solve(p, yaw, o);
    counts[kind] += r.status == expected && n.status == expected;
    REQUIRE(!r.ok());
    REQUIRE(!r.clamped);
    REQUIRE(finite(r.q));
    REQUIRE(finite(n.q));
    REQUIRE(n.clamped);
    REQUIRE(((n.q - ik.lower()).minCoeff() >= 0 && (ik.upper() - n.q).minCoeff() >= 0));
    if (expected == LegIkStatus::joint_limit) CHECK(r.joint == (kind == 2 ? HIP_ROLL : HIP_YAW));
  }
  for (int c : counts) CHECK(c == 20000);
}

namespace {
/// The smallest distance from p to the sole positions of level configurations
/// on the knee-forward branch, by a grid over (roll, KNEE_TOP, KNEE_BOTTOM) and
/// a pattern-search polish of the best grid point (chain FK only).
double brute_force_distance(const Model<LegChain, double>& model, const LegIk<double>& ik,
                            const Vec3<double>& p_TorsoSole, double yaw) {
  Data<LegChain, double> data;
  const double r_lo = std::max(ik.lower()(HIP_ROLL), -ik.upper()(FOOT_ROLL));
  const double r_hi = std::min(ik.upper()(HIP_ROLL), -ik.lower()(FOOT_ROLL));
  const Vec3<double> lo(r_lo, ik.lower()(KNEE_TOP), ik.lower()(KNEE_BOTTOM));
  const Vec3<double> hi(r_hi, ik.upper()(KNEE_TOP), ik.upper()(KNEE_BOTTOM));
  const auto dist = [&](Vec3<double> x) {
    x = x.cwiseMax(lo).cwiseMin(hi);
    x(2) = std::clamp(x(2), x(1), x(1) + pi_v<double>);  // stay on the branch
    x(2) = std::clamp(x(2), lo(2), hi(2));
    if (x(2) < x(1)) return 1e9;
    Vec<double, LEG_DOF> q = Vec<double, LEG_DOF>::Zero();
    q << yaw, x(0), 0, x(1), x(2), 0, -x(0);
    return (forward_kinematics(model, data, q).p - p_TorsoSole).norm();
  };
  const int n = 40;
  double best = 1e9;
  Vec3<double> x_best = Vec3<double>::Zero();
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      for (int c = 0; c <= n; ++c) {
        const Vec3<double> x = lo + (hi - lo).cwiseProduct(Vec3<double>(a, b, c) / n);
        const double dd = dist(x);
        if (dd < best) best = dd, x_best = x;
      }
  for (double step = 0.05; step > 1e-12; step *= 0.5)
    for (bool improved = true; improved;) {
      improved = false;
      for (int k = 0; k < 3; ++k)
        for (double s : {-step, step}) {
          Vec3<double> x = x_best;
          x(k) += s;
          x = x.cwiseMax(lo).cwiseMin(hi);
          const double dd = dist(x);
          if (dd < best - 1e-15) best = dd, x_best = x, improved = true;
        }
    }
  return best;
}
}  // namespace

TEST_CASE("FUmanoid IK: the nearest mode reaches the nearest reachable point (brute force)") {
  const LegIk<double> ik(Side::left);
  const Model<LegChain, double> model(leg_geometry<double>(Side::left));
  Data<LegChain, double> data;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(-1, 1);
  LegIkOptions<double> o;
  o.mode = LegIkMode::nearest;
  int checked = 0;
  while (checked < 24) {
    const Vec3<double> p = ik.p_TorsoHip() + Vec3<double>(0.3 * unit(rng), 0.3 * unit(rng), -0.3 + 0.3 * unit(rng));
    const double yaw = 0.8 * unit(rng);
    const auto r = ik.solve_torso(p, yaw, o);
    if (r.ok()) continue;
    REQUIRE(r.clamped);
    const double ours = (forward_kinematics(model, data, r.q).p - p).norm();
    const double brute = brute_force_distance(model, ik, p, yaw);
    CHECK(ours <= brute + 1e-9);
    CHECK(ours >= brute - 1e-6);  // brute force is itself near-optimal
    ++checked;
  }
}

TEST_CASE_TEMPLATE("FUmanoid IK edge cases: straight leg, highest sole, reach boundary, yaw at ±π", S, float, double) {
  const LegDimensions<S> d{};
  const LegIk<S> ik(Side::left);
  const Model<LegChain, S> model(leg_geometry<S>(Side::left));
  Data<LegChain, S> data;
  const S a = d.ankle_to_sole, max_len = d.thigh + d.knee + d.shank;
  LegIkOptions<S> nearest;
  nearest.mode = LegIkMode::nearest;
  const auto sole_error = [&](const LegIkResult<S, LEG_DOF>& r, const Vec3<S>& p_HipSole) {
    return (forward_kinematics(model, data, r.q).p - ik.p_TorsoHip() - p_HipSole).norm();
  };

  SUBCASE("straight leg at maximum reach: acos/asin arguments at ±1") {
    for (const S tilt : {S(0), S(0.3), S(-0.5)}) {
      Vec<S, LEG_DOF> q = Vec<S, LEG_DOF>::Zero();
      q(KNEE_TOP) = q(KNEE_BOTTOM) = tilt;
      const Vec3<S> p = forward_kinematics(model, data, q).p - ik.p_TorsoHip();
      const auto r = ik.solve(p, S(0));
      REQUIRE(r.ok());
      CHECK(finite(r.q));
      CHECK(sole_error(r, p) <= RoundTripTol<S>::pos);
      CHECK(std::abs(r.q(KNEE_TOP) - tilt) <= Tol<S>::q);
    }
  }
  SUBCASE("±1e-7 around the reach boundary") {
    const S eps = S(1e-7);
    for (const S len : {max_len - eps, max_len, max_len + eps}) {
      const Vec3<S> p(S(0), S(0), -len - a);
      const auto r = ik.solve(p, S(0));
      const auto n = ik.solve(p, S(0), nearest);
      CHECK(finite(r.q));
      CHECK(finite(n.q));
      if (r.ok()) CHECK(sole_error(r, p) <= RoundTripTol<S>::pos);
      CHECK(sole_error(n, p) <= std::max(S(0), len - max_len) + RoundTripTol<S>::pos);
      if (std::is_same_v<S, double>) CHECK(r.ok() == (len <= max_len));
    }
  }
  SUBCASE("the highest sole straight under the hip (leg folded flat)") {
    // Fully folded (KNEE_BOTTOM − KNEE_TOP = π) the ankle meets the knee piece's
    // end: thigh == shank makes that point degenerate, so it is refused as too near.
    const Vec3<S> p_min(S(0), S(0), -d.knee - a);
    const auto r = ik.solve(p_min, S(0));
    CHECK(r.status == LegIkStatus::too_near);
    CHECK(finite(r.q));
    CHECK(finite(ik.solve(p_min, S(0), nearest).q));
    const Vec3<S> p_above(S(0), S(0), -d.knee - a - S(1e-3));
    const auto r2 = ik.solve(p_above, S(0));
    REQUIRE(r2.ok());
    CHECK(sole_error(r2, p_above) <= RoundTripTol<S>::pos);
    CHECK(r2.q(KNEE_BOTTOM) - r2.q(KNEE_TOP) <= pi_v<S>);
  }
  SUBCASE("yaw at ±π") {
    const Vec3<S> p(S(0.01), S(0.0), -S(0.3));
    for (const S yaw : {pi_v<S>, -pi_v<S>}) {
      const auto r = ik.solve(p, yaw);
      CHECK(r.status == LegIkStatus::joint_limit);
      CHECK(r.joint == HIP_YAW);
      CHECK(finite(ik.solve(p, yaw, nearest).q));
    }
    LegLimits<S> wide;
    wide.hip_yaw = {-pi_v<S>, pi_v<S>};
    const LegIk<S> ik_wide(Side::left, d, wide);
    const Model<LegChain, S> model_wide(leg_geometry<S>(Side::left, d, {}, wide));
    const auto r1 = ik_wide.solve(p, pi_v<S>), r2 = ik_wide.solve(p, -pi_v<S>);
    REQUIRE(r1.ok());
    REQUIRE(r2.ok());
    const Pose<S> X1 = forward_kinematics(model_wide, data, r1.q);
    const Pose<S> X2 = forward_kinematics(model_wide, data, r2.q);
    CHECK((X1.p - X2.p).norm() <= RoundTripTol<S>::pos);
    CHECK(rot_err(X1.R, X2.R) <= RoundTripTol<S>::rot);
    CHECK((X1.p - ik_wide.p_TorsoHip() - p).norm() <= RoundTripTol<S>::pos);
  }
}

// ---- The README example (docs/readme-ik.md), compiled here ----------------
namespace readme {
struct Servos {
  Vec<double, 7> last{};
  void send(const Vec<double, 7>& q) { last = q; }
};
inline int fumanoid_example(Servos& servos) {
  using namespace legkit::fumanoid;
  const LegIk<double> left_ik(Side::left);               // default LegDimensions, LegLimits
  const Vec3<double> p_HipSole(0.01, 0.0, -0.26);        // sole 1 cm ahead, 26 cm below the hip
  LegIkOptions<double> options;
  options.mode = legkit::LegIkMode::nearest;             // always get a safe target
  const auto r = left_ik.solve(p_HipSole, /*yaw=*/0.1, options);
  if (r.ok()) {
    servos.send(r.q);                                    // HIP_YAW .. FOOT_ROLL, inside the limits
  } else if (r.clamped) {
    servos.send(r.q);                                    // nearest reachable; to_string(r.status) says why
    return 1;
  }
  return 0;
}
}  // namespace readme

TEST_CASE("README example: FUmanoid") {
  readme::Servos servos;
  CHECK(readme::fumanoid_example(servos) == 0);
  CHECK(servos.last(HIP_YAW) == doctest::Approx(0.1));
  CHECK(servos.last(FOOT_ROLL) == doctest::Approx(-servos.last(HIP_ROLL)));
}

// Issue 13, findings 8 and 12, on fumanoid::LegIk itself.
TEST_CASE_TEMPLATE("FUmanoid IK: a huge yaw is refused, never ok with a wrong sole yaw", S, float, double) {
  const LegIk<S> ik(Side::left);
  const Vec3<S> p(S(0.01), S(0.0), S(-0.25));
  LegIkOptions<S> o;
  const auto normal = ik.solve(p, S(0.3), o);
  REQUIRE(normal.ok());
  for (const double yaw : {1e6, -1e6, 1e17, -1e17, 0.3 + 2.0 * 3.14159265358979323846 * 40.0}) {
    for (const LegIkMode mode : {LegIkMode::exact, LegIkMode::nearest}) {
      o.mode = mode;
      const auto r = ik.solve(p, S(yaw), o);
      INFO("yaw " << yaw);
      CHECK(r.status == LegIkStatus::invalid_input);
      CHECK(r.clamped == (mode == LegIkMode::nearest));
      CHECK(r.q.allFinite());
      for (int k = 0; k < LEG_DOF; ++k) CHECK((r.q(k) >= ik.lower()(k) && r.q(k) <= ik.upper()(k)));
    }
  }
  // 10 turns more is still a yaw: wrapped exactly enough, and the answer is the same leg.
  o.mode = LegIkMode::exact;
  const auto turned = ik.solve(p, S(0.3 + 2.0 * 3.14159265358979323846 * 10.0), o);
  REQUIRE(turned.ok());
  CHECK((turned.q - normal.q).cwiseAbs().maxCoeff() < S(sizeof(S) == 4 ? 1e-4 : 1e-12));
}

TEST_CASE_TEMPLATE("FUmanoid IK: roll or pitch limits that cannot hold together are refused at construction", S, float,
                   double) {
  LegLimits<S> roll;  // HIP_ROLL and FOOT_ROLL both positive only: FOOT_ROLL = −HIP_ROLL has no solution
  roll.hip_roll = {S(0.1), S(0.6)};
  roll.foot_roll = {S(0.1), S(0.6)};
  LegLimits<S> pitch;
  pitch.hip_pitch = {S(0.2), S(1.2)};
  pitch.foot_pitch = {S(0.3), S(1.0)};
  LegLimits<S> crossed;
  crossed.knee_top = {S(0.5), S(-0.5)};
  LegLimits<S> nan_limit;
  nan_limit.hip_yaw.upper = std::numeric_limits<S>::quiet_NaN();
  CHECK(LegIk<S>(Side::left).check().ok());
  CHECK(LegIk<S>(Side::left, {}, roll).check().error == ConfigError::unordered);
  CHECK(std::string(LegIk<S>(Side::left, {}, roll).check().field) == "hip_roll / foot_roll");
  CHECK(LegIk<S>(Side::left, {}, pitch).check().error == ConfigError::unordered);
  CHECK(LegIk<S>(Side::left, {}, crossed).check().error == ConfigError::unordered);
  CHECK(LegIk<S>(Side::left, {}, nan_limit).check().error == ConfigError::not_finite);
  for (const auto& l : {roll, pitch}) {
    const LegIk<S> ik(Side::left, {}, l);
    LegIkOptions<S> o;
    o.mode = LegIkMode::nearest;
    const auto r = ik.solve(Vec3<S>(S(0.0), S(0.05), S(-0.25)), S(0), o);
    CHECK(r.status == LegIkStatus::invalid_input);
    for (int k = 0; k < LEG_DOF; ++k) CHECK((r.q(k) >= ik.lower()(k) && r.q(k) <= ik.upper()(k)));
  }
}
