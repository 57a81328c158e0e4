// The ROBOTIS OP3 (robots/op3.hpp): its chain against an independent FK
// written straight from the MJCF bodies, masses, the Biped, and its IK
// (closed form + Newton on the exact chain): round trips, numeric IK, failures.
#include "legkit/chain/numeric_ik.hpp"
#include "legkit/robots/op3.hpp"

#include "support/ik_checks.hpp"

#include <doctest/doctest.h>

#include <Eigen/Geometry>

#include <random>

using namespace legkit;

template class legkit::op3::LegIk<float>;
template class legkit::op3::LegIk<double>;
template struct legkit::RefineResult<float>;
template struct legkit::RefineResult<double>;
template struct legkit::op3::LegLimits<float>;
template struct legkit::op3::LegLimits<double>;

namespace {

using legkit::testing::rot_err;
using legkit::testing::RoundTripTol;

template <class S> struct Tol;
template <> struct Tol<double> {
  static constexpr double q = 1e-7;  // angles; positions: RoundTripTol
};
template <> struct Tol<float> {
  static constexpr float q = 2e-3f;
};

/// One MJCF body of a leg: pos in the parent body, joint axis, inertial pos, mass.
struct MjBody {
  double pos[3], axis[3], ipos[3], mass;
};
// Transcribed from op3_nomesh.xml (body pos, joint axis, inertial pos, mass).
const MjBody kLeft[6] = {{{0, 0.035, 0}, {0, 0, -1}, {-0.00157, 0, -0.00774}, 0.01181},
                         {{-0.024, 0, -0.0285}, {-1, 0, 0}, {0.00388, 0.00028, -0.01214}, 0.17886},
                         {{0.0241, 0.019, 0}, {0, 1, 0}, {0.00059, -0.01901, -0.08408}, 0.11543},
                         {{0, 0, -0.11015}, {0, 1, 0}, {0, -0.02151, -0.055}, 0.04015},
                         {{0, 0, -0.11}, {0, -1, 0}, {-0.02022, -0.01872, 0.01214}, 0.17886},
                         {{-0.0241, -0.019, 0}, {1, 0, 0}, {0.02373, 0.01037, -0.0276}, 0.06934}};
const MjBody kRight[6] = {{{0, -0.035, 0}, {0, 0, -1}, {-0.00157, 0, -0.00774}, 0.01181},
                          {{-0.024, 0, -0.0285}, {-1, 0, 0}, {0.00388, -0.00028, -0.01214}, 0.17886},
                          {{0.0241, -0.019, 0}, {0, -1, 0}, {0.00059, 0.01901, -0.08408}, 0.11543},
                          {{0, 0, -0.11015}, {0, -1, 0}, {0, 0.02151, -0.055}, 0.04015},
                          {{0, 0, -0.11}, {0, 1, 0}, {-0.02022, 0.01872, 0.01214}, 0.17886},
                          {{-0.0241, 0.019, 0}, {1, 0, 0}, {0.02373, -0.01037, -0.0276}, 0.06934}};

/// MuJoCo's own kinematics for a hinge chain: X_child = X_parent·T(pos)·Rot(axis, q).
/// Returns the sole pose (0.0241, 0, −0.0305 in the ankle roll body) and the leg's CoM.
std::pair<Eigen::Isometry3d, Eigen::Vector3d> mj_fk(const MjBody* b, const Vec<double, 6>& q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double mass = 0;
  for (int i = 0; i < 6; ++i) {
    X.translate(Eigen::Vector3d(b[i].pos[0], b[i].pos[1], b[i].pos[2]));
    X.rotate(Eigen::AngleAxisd(q(i), Eigen::Vector3d(b[i].axis[0], b[i].axis[1], b[i].axis[2])));
    moment += b[i].mass * (X * Eigen::Vector3d(b[i].ipos[0], b[i].ipos[1], b[i].ipos[2]));
    mass += b[i].mass;
  }
  X.translate(Eigen::Vector3d(0.0241, 0, -0.0305));
  return {X, moment / mass};
}

/// A random in-limit configuration on the closed-form branch (hip 2 cm above
/// the ankle along the rolled foot's z).
template <class S> Vec<S, 6> random_q(std::mt19937& rng, op3::LegIk<S>& ik) {
  const auto& g = ik.closed_form().geometry();
  for (;;) {
    Vec<S, 6> q;
    for (int k = 0; k < 6; ++k)
      q(k) = std::uniform_real_distribution<S>(ik.model().q_lower(k), ik.model().q_upper(k))(rng);
    const S knee = S(g.axis_sign[3]) * q(op3::KNEE), ankle = S(g.axis_sign[4]) * q(op3::ANK_PITCH);
    if (g.thigh * std::cos(knee + ankle) + g.shank * std::cos(ankle) > S(0.02)) return q;
  }
}

}  // namespace

TEST_CASE("OP3 chain: FK and leg CoM equal the MJCF's kinematics, both legs") {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (const op3::Side side : {op3::Side::left, op3::Side::right}) {
    const Model<op3::LegChain, double> model(op3::leg_geometry<double>(side));
    Data<op3::LegChain, double> data;
    for (int i = 0; i < 200; ++i) {
      Vec<double, 6> q;
      for (int k = 0; k < 6; ++k) q(k) = i == 0 ? 0.0 : u(rng);
      const auto [X_mj, com_mj] = mj_fk(side == op3::Side::left ? kLeft : kRight, q);
      const Pose<double>& X = forward_kinematics(model, data, q);
      CHECK((X.p - X_mj.translation()).norm() <= 1e-12);
      CHECK(rot_err<double>(X.R, X_mj.rotation()) <= 1e-12);
      CHECK((center_of_mass(model, data) - com_mj).norm() <= 1e-12);
    }
  }
  // Zero pose: the sole 0.27915 m below the torso origin, 0.1 mm ahead (the hip axes' miss).
  const Model<op3::LegChain, double> left(op3::leg_geometry<double>(op3::Side::left));
  Data<op3::LegChain, double> data;
  const Vec3<double> p0 = forward_kinematics(left, data, Vec<double, 6>::Zero()).p;
  CHECK((p0 - Vec3<double>(0.0001, 0.035, -0.27915)).norm() <= 1e-12);
}

TEST_CASE_TEMPLATE("OP3 Biped: total mass 3.15 kg as modelled, whole-robot CoM", S, float, double) {
  const Biped<op3::LegChain, S> robot = op3::make_robot<S>();
  // Sum of the model's 20 body masses (op3_nomesh.xml), README: 3.15 kg.
  CHECK(double(robot.total_mass) == doctest::Approx(3.14747).epsilon(1e-6));
  CHECK(std::abs(double(robot.total_mass) - 3.15) < 0.005);
  BipedData<op3::LegChain, S> data;
  const Vec3<S> c = center_of_mass(robot, data, Vec<S, 6>::Zero(), Vec<S, 6>::Zero());
  // The upper body alone by hand: torso + head + arms in the torso frame.
  const Inertial<double> ub = op3::upper_body<double>();
  CHECK(ub.mass == doctest::Approx(1.95857).epsilon(1e-9));
  CHECK(legkit::detail::all_finite(c));
  CHECK(std::abs(double(c.y())) < 1e-3);          // left-right symmetric but for a few 0.1 mm
  CHECK(double(c.z()) == doctest::Approx(-0.0106).epsilon(0.05));  // CoM just below the torso origin
}

TEST_CASE_TEMPLATE("OP3 IK: FK(IK(x)) = x and IK(FK(q)) = q on 10^5 reachable targets", S, float, double) {
  for (const op3::Side side : {op3::Side::left, op3::Side::right}) {
    op3::LegIk<S> ik(side);
    Data<op3::LegChain, S> data;
    std::mt19937 rng(side == op3::Side::left ? 43 : 44);
    legkit::testing::RoundTrip rt;
    for (int i = 0; i < 50000; ++i) {
      const Vec<S, 6> q = random_q(rng, ik);
      const Pose<S> X = forward_kinematics(ik.model(), data, q);
      const auto r = ik.solve(X);
      if (!r.ok()) {
        ++rt.failures;
        continue;
      }
      rt.add(X, forward_kinematics(ik.model(), data, r.q), q, r.q, std::abs(q(op3::KNEE)) > S(0.05));
    }
    rt.check<S>(Tol<S>::q);
  }
}

TEST_CASE_TEMPLATE("OP3 IK equals the numeric IK on the exact chain on 10^4 targets", S, float, double) {
  op3::LegIk<S> ik(op3::Side::right);
  Data<op3::LegChain, S> data;
  IkOptions<S> opt;
  opt.tolerance_position = std::is_same_v<S, double> ? S(1e-13) : S(1e-6);
  opt.tolerance_rotation = opt.tolerance_position;
  std::mt19937 rng(47);
  std::normal_distribution<S> noise(S(0), S(0.02));
  double worst = 0;
  for (int compared = 0; compared < 10000;) {
    const Vec<S, 6> q = random_q(rng, ik);
    if (std::abs(q(op3::KNEE)) < S(0.2)) continue;  // well-conditioned knees
    const Pose<S> X = forward_kinematics(ik.model(), data, q);
    const auto geo = ik.solve(X);
    REQUIRE(geo.ok());
    Vec<S, 6> seed = q;
    for (int k = 0; k < 6; ++k) seed(k) += noise(rng);
    const auto num = solve_ik(ik.model(), data, seed, opt, PoseTask<S>{X, S(1), S(0.1)});
    REQUIRE(num.position_error <= (std::is_same_v<S, double> ? S(1e-12) : S(1e-5)));
    worst = std::max(worst, double((num.q - geo.q).template lpNorm<Eigen::Infinity>()));
    ++compared;
  }
  CHECK(worst <= (std::is_same_v<S, double> ? 1e-9 : 2e-3));
  MESSAGE("worst |q_numeric - q_geometric| = ", worst, " rad");
}

TEST_CASE_TEMPLATE("OP3 IK: 10^5 targets outside the workspace report a reason, never NaN", S, float, double) {
  op3::LegIk<S> ik(op3::Side::left);
  const op3::LegDimensions<S> d{};
  std::mt19937 rng(53);
  std::uniform_real_distribution<S> unit(S(-1), S(1));
  const Vec3<S> hip(S(0), d.hip_offset_y, -d.hip_yaw_to_roll);
  int as_expected = 0;
  for (int i = 0; i < 100000; ++i) {
    Pose<S> X;
    X.R = rpy(S(0.3) * unit(rng), S(0.3) * unit(rng), S(0.5) * unit(rng));
    LegIkStatus expected = LegIkStatus::too_far;
    if (i % 20 == 0) {
      X.p = Vec3<S>(std::numeric_limits<S>::quiet_NaN(), S(0), S(0));
      expected = LegIkStatus::invalid_input;
    } else {
      Vec3<S> dir(unit(rng), unit(rng), -std::abs(unit(rng)) - S(0.01));
      dir.normalize();
      const S len = (d.thigh + d.shank) * (S(1.002) + std::abs(unit(rng)));  // 0.1 mm miss included
      X.p = hip + dir * len + X.R * Vec3<S>(S(0), S(0), -d.ankle_to_sole);
    }
    const auto r = ik.solve(X);
    const auto n = ik.solve(X, LegIkMode::nearest);
    as_expected += r.status == expected && n.status == expected;
    REQUIRE(!r.ok());
    REQUIRE(legkit::detail::all_finite(r.q));
    REQUIRE(legkit::detail::all_finite(n.q));
    REQUIRE(n.clamped);
    REQUIRE(ik.model().within_limits(n.q));
  }
  CHECK(as_expected == 100000);
}

TEST_CASE("OP3 IK: the nearest mode reaches the nearest reachable point (brute force)") {
  op3::LegIk<double> ik(op3::Side::left);
  Data<op3::LegChain, double> data;
  std::mt19937 rng(59);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0;
  while (checked < 8) {
    Pose<double> X;
    X.R = rpy(0.2 * unit(rng), 0.2 * unit(rng), 0.3 * unit(rng));
    X.p = Vec3<double>(0.12 * unit(rng), 0.035 + 0.08 * unit(rng), -0.29 - 0.04 * std::abs(unit(rng)));
    const auto r = ik.solve(X, LegIkMode::nearest);
    if (r.ok() || r.joint >= 0) continue;  // only while no joint limit binds
    const double ours = (forward_kinematics(ik.model(), data, r.q).p - X.p).norm(), h = (ours + 0.002) / 15;
    const double brute = testing::brute_force_nearest_distance(X, h, 15, [&](const Pose<double>& Y) { return ik.solve(Y).ok(); });
    CHECK(ours <= brute + 1e-9);
    CHECK(ours >= brute - 2 * h);
    ++checked;
  }
}

TEST_CASE_TEMPLATE("OP3 IK edge cases: straight leg, yaw at ±π, limits", S, float, double) {
  op3::LegIk<S> ik(op3::Side::right);
  Data<op3::LegChain, S> data;
  SUBCASE("straight leg at maximum reach: finite, consistent") {
    for (const S pitch : {S(0), S(0.3), S(-0.3)}) {
      Vec<S, 6> q = Vec<S, 6>::Zero();
      q(op3::HIP_PITCH) = pitch;
      q(op3::ANK_PITCH) = pitch;  // right leg: −y then +y, the sole stays level
      const Pose<S> X = forward_kinematics(ik.model(), data, q);
      for (const LegIkMode mode : {LegIkMode::exact, LegIkMode::nearest}) {
        const auto r = ik.solve(X, mode);
        REQUIRE(r.ok());
        CHECK(ik.model().within_limits(r.q));
        CHECK((forward_kinematics(ik.model(), data, r.q).p - X.p).norm() <= RoundTripTol<S>::pos);
        CHECK(std::abs(r.q(op3::KNEE)) <= S(100) * std::sqrt(std::numeric_limits<S>::epsilon()));
      }
      const Pose<S> X_beyond{X.R, X.p + (X.p - Vec3<S>(0, S(-0.035), S(-0.0285))).normalized() * S(1e-7)};
      const auto r = ik.solve(X_beyond, LegIkMode::nearest);
      CHECK(legkit::detail::all_finite(r.q));
      if (std::is_same_v<S, double>) CHECK(r.status == LegIkStatus::too_far);
      CHECK((forward_kinematics(ik.model(), data, r.q).p - X_beyond.p).norm() <= S(1e-7) + RoundTripTol<S>::pos);
    }
  }
  SUBCASE("yaw at ±π: outside the hip yaw limit, reported as such") {
    for (const S yaw : {pi_v<S>, -pi_v<S>}) {
      const Pose<S> X{rot_z(yaw), Vec3<S>(S(0.0), S(-0.035), S(-0.25))};
      const auto r = ik.solve(X);
      CHECK(r.status == LegIkStatus::joint_limit);
      CHECK(r.joint == op3::HIP_YAW);
      CHECK(legkit::detail::all_finite(ik.solve(X, LegIkMode::nearest).q));
    }
  }
}

// ---- The README example (docs/readme-ik.md), compiled here ----------------
namespace readme {
struct Servos {
  Vec<double, 6> last{};
  void send(const Vec<double, 6>& q) { last = q; }
};
inline int op3_example(Servos& servos) {
  legkit::op3::LegIk<double> left_ik(legkit::op3::Side::left);
  legkit::Pose<double> X_TorsoSole;                     // sole pose in the torso frame
  X_TorsoSole.p = {0.0, 0.035, -0.25};                  // 3 cm of knee bend
  const auto r = left_ik.solve(X_TorsoSole, legkit::LegIkMode::nearest);
  if (r.ok()) {
    servos.send(r.q);                                   // exact, inside the limits
  } else if (r.clamped) {
    servos.send(r.q);                                   // nearest safe pose; r.status says why
    return 1;
  }
  return 0;
}
}  // namespace readme

TEST_CASE("README example: OP3") {
  readme::Servos servos;
  CHECK(readme::op3_example(servos) == 0);
  CHECK(servos.last(op3::KNEE) > 0.5);
}

TEST_CASE_TEMPLATE("OP3 with the chain check on (Newton steps on the exact chain) is exact too", S, float, double) {
  op3::LegIk<S> ik(op3::Side::left);
  ik.check_on_chain = true;  // the default (off) is covered by every other test here
  Data<op3::LegChain, S> data;
  std::mt19937 rng(67);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec<S, 6> q = random_q(rng, ik);
    const Pose<S> X = forward_kinematics(ik.model(), data, q);
    const auto r = ik.solve(X);
    REQUIRE(r.ok());
    const Pose<S> Y = forward_kinematics(ik.model(), data, r.q);
    worst = std::max({worst, double((Y.p - X.p).norm()), rot_err(Y.R, X.R)});
  }
  CHECK(worst <= RoundTripTol<S>::pos);
  MESSAGE("worst pose error without Newton steps: ", worst);
}

TEST_CASE("OP3 LegIk refuses a non-rotation target (issue 13 finding 7), with or without the chain check") {
  for (bool check : {false, true}) {
    op3::LegIk<double> ik(Side::left);
    ik.check_on_chain = check;
    Pose<double> X;
    X.p = Vec3<double>(0.0, 0.035, -0.25);
    REQUIRE(ik.solve(X).ok());
    X.R *= 2.0;
    const auto r = ik.solve(X);
    CHECK(r.status == LegIkStatus::not_a_rotation);
    CHECK(ik.model().within_limits(r.q));
  }
}
