// Closed-form 6-DoF leg IK on a made-up "other team's" leg (mixed axis signs,
// unequal thigh and shank, sole off the ankle): round trips against legkit's
// chain FK, agreement with the numeric IK, failure as a value, nearest mode.
#include "legkit/chain/numeric_ik.hpp"
#include "legkit/ik/six_dof_leg_ik.hpp"

#include "support/ik_checks.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace legkit;

template class legkit::SixDofLegIk<float>;
template class legkit::SixDofLegIk<double>;
template struct legkit::SixDofLegGeometry<float>;
template struct legkit::SixDofLegGeometry<double>;
template struct legkit::LegIkResult<float, 6>;
template struct legkit::LegIkResult<double, 6>;

namespace {

using legkit::testing::rot_err;
using legkit::testing::RoundTripTol;

template <class S> struct Tol;
template <> struct Tol<double> {
  static constexpr double q = 1e-8;  // angles; positions: RoundTripTol
};
template <> struct Tol<float> {
  static constexpr float q = 1e-3f;
};

/// The leg of a robot nobody here built: signs as a mirrored right leg would have.
template <class S> SixDofLegGeometry<S> team_leg() {
  SixDofLegGeometry<S> g;
  g.hip = {S(0.005), S(-0.05), S(-0.03)};
  g.thigh = S(0.15);
  g.shank = S(0.13);
  g.ankle_to_sole = {S(0.01), S(-0.005), S(-0.04)};
  g.axis_sign = {1, -1, -1, -1, 1, 1};
  g.hip_pitch_offset = S(0.003);  // the hip axes miss by 3 mm along the roll axis
  g.limits = {Limits<S>{S(-1.0), S(1.0)}, Limits<S>{S(-0.7), S(0.5)}, Limits<S>{S(-0.6), S(1.7)},
              Limits<S>{S(-2.4), S(0.0)}, Limits<S>{S(-1.2), S(1.2)}, Limits<S>{S(-0.7), S(0.7)}};
  return g;
}

/// The same leg as a legkit chain with positive axes (q_chain = sign ∘ q): the
/// independent FK these tests compare with.
using TeamChain = Chain<Revolute<Axis::Z>, Revolute<Axis::X>, Revolute<Axis::Y>, Revolute<Axis::Y>,
                        Revolute<Axis::Y>, Revolute<Axis::X>, Fixed>;

template <class S> ChainGeometry<TeamChain, S> team_chain(const SixDofLegGeometry<S>& g) {
  ChainGeometry<TeamChain, S> c{};
  c.joints[0].origin = {g.hip[0], g.hip[1], g.hip[2], S(0), S(0), S(0)};
  c.joints[1].origin = {g.hip_pitch_offset, S(0), S(0), S(0), S(0), S(0)};
  c.joints[3].origin = {S(0), S(0), -g.thigh, S(0), S(0), S(0)};
  c.joints[4].origin = {S(0), S(0), -g.shank, S(0), S(0), S(0)};
  c.joints[6].origin = {g.ankle_to_sole[0], g.ankle_to_sole[1], g.ankle_to_sole[2], S(0), S(0), S(0)};
  for (std::size_t k = 0; k < 6; ++k) {
    const Limits<S> l = g.limits[k];
    c.joints[k].limits = g.axis_sign[k] > 0 ? l : Limits<S>{-l.upper, -l.lower};
  }
  return c;
}

template <class S> Vec<S, 6> signs(const SixDofLegGeometry<S>& g) {
  Vec<S, 6> s;
  for (int k = 0; k < 6; ++k) s(k) = S(g.axis_sign[static_cast<std::size_t>(k)]);
  return s;
}

/// A random in-limit configuration on the solver's branch: the hip at least
/// `margin` above the ankle along the rolled foot's z (u_z of six_dof_leg_ik.hpp).
template <class S> Vec<S, 6> random_q(std::mt19937& rng, const SixDofLegIk<S>& ik, S margin = S(0.02)) {
  const auto& g = ik.geometry();
  for (;;) {
    Vec<S, 6> q;
    for (int k = 0; k < 6; ++k) q(k) = std::uniform_real_distribution<S>(ik.lower()(k), ik.upper()(k))(rng);
    const S knee = S(g.axis_sign[3]) * q(LEG_KNEE), ankle = S(g.axis_sign[4]) * q(LEG_ANKLE_PITCH);
    if (g.thigh * std::cos(knee + ankle) + g.shank * std::cos(ankle) > margin) return q;
  }
}

}  // namespace

TEST_CASE_TEMPLATE("6-DoF IK: FK(IK(x)) = x and IK(FK(q)) = q on 10^5 reachable targets", S, float, double) {
  const SixDofLegGeometry<S> g = team_leg<S>();
  const SixDofLegIk<S> ik(g);
  const Model<TeamChain, S> model(team_chain(g));
  Data<TeamChain, S> data;
  const Vec<S, 6> s = signs(g);
  std::mt19937 rng(21);
  legkit::testing::RoundTrip rt;
  double worst_fk = 0;
  for (int i = 0; i < 100000; ++i) {
    const Vec<S, 6> q = random_q(rng, ik);
    const Pose<S> X = forward_kinematics(model, data, s.cwiseProduct(q));
    worst_fk = std::max(worst_fk, double((six_dof_leg_fk(g, q).p - X.p).norm()));
    const auto r = ik.solve(X);
    if (!r.ok()) {
      ++rt.failures;
      continue;
    }
    rt.add(X, forward_kinematics(model, data, s.cwiseProduct(r.q)), q, r.q, std::abs(q(LEG_KNEE)) > S(0.05));
  }
  CHECK(worst_fk <= RoundTripTol<S>::pos);  // six_dof_leg_fk is the chain's FK
  rt.check<S>(Tol<S>::q);
}

TEST_CASE_TEMPLATE("6-DoF IK equals the numeric IK on 10^4 targets", S, float, double) {
  const SixDofLegGeometry<S> g = team_leg<S>();
  const SixDofLegIk<S> ik(g);
  const Model<TeamChain, S> model(team_chain(g));
  Data<TeamChain, S> data;
  const Vec<S, 6> s = signs(g);
  IkOptions<S> opt;
  opt.tolerance_position = std::is_same_v<S, double> ? S(1e-13) : S(1e-6);
  opt.tolerance_rotation = opt.tolerance_position;
  std::mt19937 rng(23);
  std::normal_distribution<S> noise(S(0), S(0.02));
  double worst = 0;
  for (int compared = 0; compared < 10000;) {
    const Vec<S, 6> q = random_q(rng, ik);
    if (std::abs(q(LEG_KNEE)) < S(0.2)) continue;  // well-conditioned knees: one solution near the seed
    const Pose<S> X = forward_kinematics(model, data, s.cwiseProduct(q));
    const auto geo = ik.solve(X);
    REQUIRE(geo.ok());
    Vec<S, 6> seed = s.cwiseProduct(q);
    for (int k = 0; k < 6; ++k) seed(k) += noise(rng);
    const auto num = solve_ik(model, data, seed, opt, PoseTask<S>{X, S(1), S(0.1)});
    REQUIRE(num.position_error <= (std::is_same_v<S, double> ? S(1e-12) : S(1e-5)));
    worst = std::max(worst, double((s.cwiseProduct(num.q) - geo.q).template lpNorm<Eigen::Infinity>()));
    ++compared;
  }
  CHECK(worst <= (std::is_same_v<S, double> ? 1e-9 : 2e-3));
  MESSAGE("worst |q_numeric - q_geometric| = ", worst, " rad");
}

TEST_CASE_TEMPLATE("6-DoF IK: 10^5 targets outside the workspace report a reason, never NaN", S, float, double) {
  SixDofLegGeometry<S> g = team_leg<S>();
  g.hip_pitch_offset = S(0);  // the targets below are built around the hip point
  const SixDofLegIk<S> ik(g);
  std::mt19937 rng(29);
  std::uniform_real_distribution<S> unit(S(-1), S(1));
  const Vec3<S> hip(g.hip[0], g.hip[1], g.hip[2]), a(g.ankle_to_sole[0], g.ankle_to_sole[1], g.ankle_to_sole[2]);
  const S nan = std::numeric_limits<S>::quiet_NaN();
  int as_expected = 0;
  for (int i = 0; i < 100000; ++i) {
    Pose<S> X;
    X.R = rpy(S(0.5) * unit(rng), S(0.5) * unit(rng), S(0.5) * unit(rng));
    LegIkStatus expected = LegIkStatus::too_far;
    Vec3<S> dir(unit(rng), unit(rng), -std::abs(unit(rng)) - S(0.01));
    dir.normalize();
    if (i % 10 == 0) {  // ankle right at the hip (closer than thigh − shank)
      X.p = hip + X.R * a + dir * (S(0.9) * (g.thigh - g.shank) * std::abs(unit(rng)));
      expected = LegIkStatus::too_near;
    } else if (i % 10 == 1) {
      X.p = Vec3<S>(unit(rng), nan, unit(rng));
      expected = LegIkStatus::invalid_input;
    } else if (i % 10 == 2) {
      X.p = Vec3<S>::Zero();
      X.R(1, 1) = std::numeric_limits<S>::infinity();
      expected = LegIkStatus::invalid_input;
    } else {
      X.p = hip + X.R * a + dir * ((g.thigh + g.shank) * (S(1.0001) + std::abs(unit(rng))));
    }
    const auto r = ik.solve(X);
    const auto n = ik.solve(X, LegIkMode::nearest);
    as_expected += r.status == expected && n.status == expected;
    REQUIRE(!r.ok());
    REQUIRE(legkit::detail::all_finite(r.q));
    REQUIRE(legkit::detail::all_finite(n.q));
    REQUIRE(n.clamped);
    REQUIRE(((n.q - ik.lower()).minCoeff() >= 0 && (ik.upper() - n.q).minCoeff() >= 0));
  }
  CHECK(as_expected == 100000);
}

TEST_CASE("6-DoF IK: the nearest mode reaches the nearest reachable point (brute force)") {
  // Brute force: a grid of sole positions around the target with the target's
  // orientation; the nearest one the exact IK reaches must be no nearer than ours.
  const SixDofLegGeometry<double> g = team_leg<double>();
  const SixDofLegIk<double> ik(g);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0;
  while (checked < 20) {
    Pose<double> X;
    X.R = rpy(0.2 * unit(rng), 0.2 * unit(rng), 0.3 * unit(rng));
    X.p = Vec3<double>(g.hip[0], g.hip[1], g.hip[2]) + Vec3<double>(0.15 * unit(rng), 0.1 * unit(rng), -0.3 - 0.05 * std::abs(unit(rng)));
    const auto r = ik.solve(X, LegIkMode::nearest);
    if (r.ok() || r.joint >= 0) continue;  // the claim holds while no joint limit binds
    const Vec3<double> p_ours = six_dof_leg_fk(g, r.q).p;
    CHECK(rot_err(six_dof_leg_fk(g, r.q).R, X.R) <= 1e-9);
    Pose<double> X_ours{X.R, p_ours};
    CHECK(ik.solve(X_ours).ok());
    const double ours = (p_ours - X.p).norm(), h = (ours + 0.002) / 25;
    const double brute = testing::brute_force_nearest_distance(X, h, 25, [&](const Pose<double>& Y) { return ik.solve(Y).ok(); });
    CHECK(ours <= brute + 1e-9);
    CHECK(ours >= brute - 2 * h);
    ++checked;
  }
}

TEST_CASE_TEMPLATE("6-DoF IK edge cases: straight leg, folded leg, reach boundary, yaw at ±π", S, float, double) {
  SixDofLegGeometry<S> g = team_leg<S>();
  g.limits[0] = {-pi_v<S>, pi_v<S>};
  g.hip_pitch_offset = S(0);  // the targets below are built around the hip point
  const SixDofLegIk<S> ik(g);
  const Vec3<S> hip(g.hip[0], g.hip[1], g.hip[2]), a(g.ankle_to_sole[0], g.ankle_to_sole[1], g.ankle_to_sole[2]);
  const auto pose_error = [&](const Vec<S, 6>& q, const Pose<S>& X) {
    const Pose<S> Y = six_dof_leg_fk(g, q);
    return std::max(double((Y.p - X.p).norm()), rot_err(Y.R, X.R));
  };
  SUBCASE("straight leg: the knee's and ankle's arguments at ±1") {
    for (const S pitch : {S(0), S(0.4), S(-0.3)}) {
      Vec<S, 6> q = Vec<S, 6>::Zero();
      q(LEG_HIP_PITCH) = pitch;
      q(LEG_ANKLE_PITCH) = pitch;  // the signs of this leg make the sole level
      const Pose<S> X = six_dof_leg_fk(g, q);
      const auto r = ik.solve(X);
      REQUIRE(r.ok());
      CHECK(pose_error(r.q, X) <= RoundTripTol<S>::pos);
      CHECK(std::abs(r.q(LEG_KNEE)) <= S(100) * std::sqrt(std::numeric_limits<S>::epsilon()));  // sqrt-conditioned
    }
  }
  SUBCASE("±1e-7 around the reach boundary") {
    for (const S dl : {S(-1e-7), S(0), S(1e-7)}) {
      const Pose<S> X{Mat3<S>::Identity(), hip + a - Vec3<S>(0, 0, g.thigh + g.shank + dl)};
      const auto r = ik.solve(X), n = ik.solve(X, LegIkMode::nearest);
      CHECK(legkit::detail::all_finite(r.q));
      CHECK(legkit::detail::all_finite(n.q));
      if (r.ok()) CHECK(pose_error(r.q, X) <= RoundTripTol<S>::pos);
      CHECK(pose_error(n.q, X) <= double(std::max(dl, S(0))) + RoundTripTol<S>::pos);
      if (std::is_same_v<S, double>) CHECK(r.ok() == (dl <= S(0)));
    }
  }
  SUBCASE("the ankle as high as it gets (knee at its limit) and beyond") {
    Vec<S, 6> q = Vec<S, 6>::Zero();
    q(LEG_KNEE) = ik.lower()(LEG_KNEE);
    q(LEG_HIP_PITCH) = S(1.2);
    const Pose<S> X = six_dof_leg_fk(g, q);
    const auto r = ik.solve(X);
    REQUIRE(r.ok());
    CHECK(pose_error(r.q, X) <= RoundTripTol<S>::pos);
    const Vec3<S> to_hip = (hip - (X.p - X.R * a)).normalized();  // shorter: the knee must bend further
    const Pose<S> X_higher{X.R, X.p + S(0.01) * to_hip};
    const auto r2 = ik.solve(X_higher);
    CHECK(r2.status == LegIkStatus::joint_limit);
    CHECK(r2.joint == LEG_KNEE);
    CHECK(legkit::detail::all_finite(ik.solve(X_higher, LegIkMode::nearest).q));
  }
  SUBCASE("yaw at ±π") {
    for (const S yaw : {pi_v<S>, -pi_v<S>}) {
      Vec<S, 6> q = Vec<S, 6>::Zero();
      q(LEG_HIP_YAW) = yaw;
      q(LEG_KNEE) = S(-0.8);
      q(LEG_HIP_PITCH) = S(0.4);
      q(LEG_ANKLE_PITCH) = S(-0.4);
      const Pose<S> X = six_dof_leg_fk(g, q);
      const auto r = ik.solve(X);
      REQUIRE(r.ok());
      CHECK(pose_error(r.q, X) <= RoundTripTol<S>::pos);
      CHECK(std::abs(std::abs(r.q(LEG_HIP_YAW)) - pi_v<S>) <= Tol<S>::q);
    }
  }
}

TEST_CASE_TEMPLATE("6-DoF IK refuses non-rotation targets (issue 13 finding 7) and never NaNs on huge ones (finding 3)", S,
                   float, double) {
  const SixDofLegIk<S> ik(team_leg<S>());
  Pose<S> X;
  X.R = rot_z(S(0.2)) * rot_x(S(0.1));
  X.p = Vec3<S>(S(0.01), S(-0.05), S(-0.28));
  REQUIRE(ik.solve(X).ok());
  for (const S f : {S(2), S(0.5), S(-1)}) {
    Pose<S> Y = X;
    Y.R *= f;
    for (LegIkMode mode : {LegIkMode::exact, LegIkMode::nearest}) {
      const auto r = ik.solve(Y, mode);
      CHECK(r.status == LegIkStatus::not_a_rotation);
      CHECK_FALSE(r.ok());
      CHECK((r.q.array() >= ik.lower().array() && r.q.array() <= ik.upper().array()).all());
    }
  }
  Pose<S> sheared = X;
  sheared.R(0, 1) += S(0.05);
  CHECK(ik.solve(sheared).status == LegIkStatus::not_a_rotation);
  const S top = std::numeric_limits<S>::max();
  for (const S big : {S(1e3), S(1e30), top / S(1.2), -top}) {
    for (const Vec3<S>& p : {Vec3<S>(big, big, S(0)), Vec3<S>(big, -big, big), Vec3<S>(S(0), S(0), big)}) {
      Pose<S> far = X;
      far.p = p;
      for (LegIkMode mode : {LegIkMode::exact, LegIkMode::nearest}) {
        const auto r = ik.solve(far, mode);
        CHECK(r.status == LegIkStatus::too_far);
        REQUIRE(detail::all_finite(r.q));
        CHECK((r.q.array() >= ik.lower().array() && r.q.array() <= ik.upper().array()).all());
        CHECK(r.usable() == (mode == LegIkMode::nearest));
      }
    }
  }
}
