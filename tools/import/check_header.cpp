// legkit_import, part 3: the check of a generated header against MuJoCo,
// compiled by legkit_import with the header just written:
//   -DLEGKIT_IMPORTED_HEADER="path/robot.hpp" -DLEGKIT_IMPORTED_NS=robot
// On random configurations of every joint (inside legkit's limits) it
// compares, with the root body at its model pose, every joint's anchor and
// axis, both soles' poses, the whole-robot CoM and the total mass with
// MuJoCo's, prints the worst errors and exits 1 if one exceeds the tolerance.
// Then, if the leg is of a closed-form family (ik/leg_ik.hpp), the generated
// LegIk on both legs: round trips from random leg configurations, every ok
// answer checked on the leg chain's FK; exit 1 if one is wrong.
//   usage: check MODEL [TRIALS=1000] [SEED=1] [TOLERANCE=1e-9]
#include LEGKIT_IMPORTED_HEADER

#include "legkit/ik/leg_ik.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace robot = legkit::LEGKIT_IMPORTED_NS;
using namespace legkit;

namespace {

using H = Humanoid<robot::BodyChains, double>;
using HD = HumanoidData<robot::BodyChains, double>;

Vec3<double> v3(const mjtNum* p) { return Vec3<double>(p[0], p[1], p[2]); }
Mat3<double> m3(const mjtNum* p) { return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(p); }

struct Worst {
  double anchor = 0, axis = 0, sole_p = 0, sole_R = 0, com = 0;
};

/// Compares each DoF joint of one chain (frames given in the pelvis frame by X_PelvisBase).
template <class Chain_>
void check_chain(const mjModel* m, const mjData* d, const Pose<double>& X_RootWorld, const Data<Chain_, double>& data,
                 const Pose<double>& X_PelvisBase, int offset, const std::vector<int>& joint_id, Worst& w) {
  (void)m;
  for (int k = 0; k < Chain_::dof; ++k) {
    const std::size_t i = Chain_::joint_of_dof[static_cast<std::size_t>(k)];
    const int j = joint_id[static_cast<std::size_t>(offset + k)];
    const Vec3<double> anchor = X_RootWorld * v3(d->xanchor + 3 * j), axis = X_RootWorld.R * v3(d->xaxis + 3 * j);
    w.anchor = std::max(w.anchor, (anchor - X_PelvisBase * data.p_axis[i]).norm());
    w.axis = std::max(w.axis, (axis - X_PelvisBase.R * data.axis[i]).norm());
  }
}

struct IkTally {
  int n = 0, ok = 0, wrong_ok = 0;
  double worst_p = 0, worst_R = 0;
};

/// Round trips of the generated leg IK on one leg: q uniform in the limits,
/// its sole pose the target; an ok answer is wrong if its FK misses by more
/// than tol.
template <class LegChain_> IkTally leg_ik_round_trips(Side side, int trials, std::mt19937& rng, double tol) {
  IkTally t;
  const ChainGeometry<LegChain_, double> g = robot::leg_geometry<double>(side);
  LegIk<LegChain_, double> ik(g);  // solve() keeps its FK cache
  const Model<LegChain_, double> leg(g);
  Data<LegChain_, double> d;
  for (int i = 0; i < trials; ++i) {
    Vec<double, LegChain_::dof> q;
    for (int k = 0; k < LegChain_::dof; ++k) q(k) = std::uniform_real_distribution<double>(leg.q_lower(k), leg.q_upper(k))(rng);
    const Pose<double> X = forward_kinematics(leg, d, q);
    const auto r = ik.solve(X);
    ++t.n;
    if (!r.ok()) continue;
    ++t.ok;
    const Pose<double> Xr = forward_kinematics(leg, d, r.q);
    const double ep = (Xr.p - X.p).norm(), eR = Eigen::AngleAxisd(Mat3<double>(Xr.R.transpose() * X.R)).angle();
    t.worst_p = std::max(t.worst_p, ep);
    t.worst_R = std::max(t.worst_R, eR);
    t.wrong_ok += ep <= tol && eR <= tol ? 0 : 1;
  }
  return t;
}

/// The generated leg IK's check (see the file comment); false on a wrong ok.
/// A template, so that a leg of no family never instantiates LegIk.
template <class LegChain_> bool check_leg_ik(int trials, unsigned seed, double tol) {
  constexpr LegIkFamily family = detail::leg_ik_family<LegChain_>();
  if constexpr (family == LegIkFamily::none) {
    (void)trials, (void)seed, (void)tol;
    std::printf("leg IK: the leg chain is of no closed-form family (ik/leg_ik.hpp): use solve_ik for it\n");
    return true;
  } else {
    const LegIk<LegChain_, double> ik(robot::leg_geometry<double>(Side::left));
    const auto& fit = ik.fit();
    std::printf("leg IK, LegIk<LegChain, double>: family %s, %s (hip axes miss %.3g m, ankle axes %.3g m)\n",
                family == LegIkFamily::six_dof ? "six_dof" : "fumanoid",
                !fit.valid ? "INVALID geometry" : fit.exact ? "exact closed form" : "closed form + Newton steps",
                double(fit.hip_axes_miss), double(fit.ankle_axes_miss));
    std::mt19937 rng(seed + 1000u);
    bool pass = fit.valid;
    for (const Side side : {Side::left, Side::right}) {
      const IkTally t = leg_ik_round_trips<LegChain_>(side, trials, rng, tol);
      std::printf("  %s leg, %d round trips from random configurations: %d ok (%.2f %%), %d wrong ok, worst %.3g m / %.3g rad\n",
                  side == Side::left ? "left" : "right", t.n, t.ok, 100.0 * t.ok / std::max(1, t.n), t.wrong_ok, t.worst_p,
                  t.worst_R);
      if (t.ok < 0.999 * t.n) std::printf("  note: the leg IK met fewer than 99.9 %% of these reachable targets\n");
      pass = pass && t.wrong_ok == 0;
    }
    std::printf("  %s\n", pass ? "pass (no wrong answer reported ok)" : "FAIL");
    return pass;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s MODEL [TRIALS] [SEED] [TOLERANCE]\n", argv[0]);
    return 2;
  }
  const int trials = argc > 2 ? std::atoi(argv[2]) : 1000;
  const unsigned seed = argc > 3 ? unsigned(std::atoi(argv[3])) : 1u;
  const double tol = argc > 4 ? std::atof(argv[4]) : 1e-9;
  char err[1000] = "";
  mjModel* m = mj_loadXML(argv[1], nullptr, err, sizeof err);
  if (!m) {
    std::fprintf(stderr, "check: MuJoCo cannot load %s: %s\n", argv[1], err);
    return 2;
  }
  mjData* d = mj_makeData(m);
  const int root = mj_name2id(m, mjOBJ_BODY, robot::root_body);
  std::array<int, 2> foot{mj_name2id(m, mjOBJ_BODY, robot::foot_bodies[0]), mj_name2id(m, mjOBJ_BODY, robot::foot_bodies[1])};
  std::vector<int> joint_id, qadr;
  for (const char* n : robot::joint_names) {
    const int j = mj_name2id(m, mjOBJ_JOINT, n);
    if (j < 0) {
      std::fprintf(stderr, "check: the model has no joint %s\n", n);
      return 2;
    }
    joint_id.push_back(j);
    qadr.push_back(m->jnt_qposadr[j]);
  }
  if (root < 0 || foot[0] < 0 || foot[1] < 0) {
    std::fprintf(stderr, "check: the model lacks the root or a foot body\n");
    return 2;
  }
  const H h = robot::make_humanoid<double>();
  HD hd;
  std::mt19937 rng(seed);
  Worst w;
  for (int t = 0; t < trials; ++t) {
    mj_resetData(m, d);
    H::Configuration q;
    for (int k = 0; k < H::dof; ++k) {
      q(k) = std::uniform_real_distribution<double>(h.q_lower(k), h.q_upper(k))(rng);
      d->qpos[qadr[static_cast<std::size_t>(k)]] = q(k);
    }
    mj_kinematics(m, d);
    mj_comPos(m, d);
    Pose<double> X_WorldRoot;
    X_WorldRoot.R = m3(d->xmat + 9 * root);
    X_WorldRoot.p = v3(d->xpos + 3 * root);
    const Pose<double> X_RootWorld = X_WorldRoot.inverse();
    const Vec3<double> c = center_of_mass(h, hd, q);
    w.com = std::max(w.com, (X_RootWorld * v3(d->subtree_com + 3 * root) - c).norm());
    using C = robot::BodyChains;
    const Pose<double> I{};
    check_chain(m, d, X_RootWorld, hd.left_leg, I, C::leg_offset(Side::left), joint_id, w);
    check_chain(m, d, X_RootWorld, hd.right_leg, I, C::leg_offset(Side::right), joint_id, w);
    check_chain(m, d, X_RootWorld, hd.waist, I, C::waist_offset, joint_id, w);
    detail::static_for<C::n_limbs>([&](auto L) {
      constexpr std::size_t l = decltype(L)::value;
      check_chain(m, d, X_RootWorld, std::get<l>(hd.limbs), hd.X_PelvisTorso, C::limb_offset[l], joint_id, w);
    });
    for (std::size_t s = 0; s < 2; ++s) {
      const auto& ps = robot::p_Foot_sole[s];
      const auto& qs = robot::R_Foot_sole[s];
      const Mat3<double> R_FootSole = Eigen::Quaterniond(qs[0], qs[1], qs[2], qs[3]).toRotationMatrix();
      const Mat3<double> R_foot = m3(d->xmat + 9 * foot[s]);
      const Vec3<double> p_sole = X_RootWorld * (v3(d->xpos + 3 * foot[s]) + R_foot * Vec3<double>(ps[0], ps[1], ps[2]));
      const Mat3<double> R_sole = X_RootWorld.R * R_foot * R_FootSole;
      const Pose<double>& X = X_PelvisSole(hd, s == 0 ? Side::left : Side::right);
      w.sole_p = std::max(w.sole_p, (p_sole - X.p).norm());
      w.sole_R = std::max(w.sole_R, (R_sole - X.R).norm());
    }
  }
  const double dm = std::abs(m->body_subtreemass[root] - h.total_mass);
  std::printf("check of the header against MuJoCo, %d random configurations of all %d joints:\n", trials, H::dof);
  std::printf("  joint anchors %.3g m, joint axes %.3g, soles %.3g m / %.3g, whole-robot CoM %.3g m, mass %.3g kg (%.6g kg)\n",
              w.anchor, w.axis, w.sole_p, w.sole_R, w.com, dm, h.total_mass);
  const double worst = std::max({w.anchor, w.axis, w.sole_p, w.sole_R, w.com, dm});
  std::printf("  worst error %.3g (tolerance %.3g): %s\n", worst, tol, worst <= tol ? "pass" : "FAIL");
  mj_deleteData(d);
  mj_deleteModel(m);
  const bool ik_pass = check_leg_ik<robot::LegChain>(trials, seed, tol);
  return worst <= tol && ik_pass ? 0 : 1;
}
