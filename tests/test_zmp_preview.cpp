// Preview control in use: ZMP reference from footsteps (zmp/zmp_reference.hpp), CoM
// trajectory (zmp/com_trajectory.hpp), tracking of a 10-step walk, bad input in the
// per-step call, and proof that the per-step call does not allocate.

// Allocation witnesses (operator new and Eigen's heap): support/alloc_counter.hpp, first.
#include "support/alloc_counter.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include <doctest/doctest.h>

#include "legkit/chain/biped.hpp"
#include "legkit/robots/fumanoid.hpp"
#include "legkit/zmp/com_trajectory.hpp"
#include "legkit/zmp/lipm.hpp"
#include "legkit/zmp/preview_controller.hpp"
#include "legkit/zmp/zmp_reference.hpp"


template struct legkit::zmp::Footstep<float>;
template struct legkit::zmp::Footstep<double>;
template struct legkit::zmp::ZmpPhase<float>;
template struct legkit::zmp::ZmpPhase<double>;
template struct legkit::zmp::ComTrajectory<float>;
template struct legkit::zmp::ComTrajectory<double>;

namespace {
using legkit::zmp::ZmpError;

// The FUmanoid's numbers from robots/fumanoid.hpp: CoM height in the nominal stance
// (torso height above the sole plus the whole-body CoM in the torso frame, ≈ 0.35 m,
// thesis §4), the sole rectangle and the hip spacing.
double fumanoid_com_height() {
  const auto robot = legkit::fumanoid::make_robot<double>();
  legkit::BipedData<legkit::fumanoid::LegChain, double> data;
  const auto q = legkit::fumanoid::nominal_stance<double>();
  return legkit::fumanoid::stance_height<double>() +
         legkit::center_of_mass(robot, data, q, q).z();
}
const double kFumanoidComHeight_m = fumanoid_com_height();
const double kFootLength_m = legkit::fumanoid::LegDimensions<double>{}.foot_length;
const double kFootWidth_m = legkit::fumanoid::LegDimensions<double>{}.foot_width;
const double kHipHalfWidth_m = legkit::fumanoid::LegDimensions<double>{}.hip_offset_y;

template <class T>
struct Walk {
  std::vector<legkit::zmp::Footstep<T>> steps;
  std::vector<bool> is_foot;  // false for the start/end stance mid-points
};

// A 10-step walk on a gentle left curve (5° yaw per step), 5 cm steps, feet at the
// hip spacing; single support 0.3 s, double support 0.1 s (2.5 steps/s), 1 s standing
// before and after. Every footstep is a real foot except the stance mid-points.
template <class T>
Walk<T> ten_step_walk(double step_m = 0.05,
                      double yaw_per_step_rad = 5.0 * legkit::pi_v<double> / 180.0,
                      double t_ss = 0.3, double t_ds = 0.1) {
  Walk<T> w;
  const double half_width = kHipHalfWidth_m;
  double x = 0, y = 0, yaw = 0;
  auto push = [&](double px, double py, double pyaw, double ss, double ds, bool foot) {
    legkit::zmp::Footstep<T> f;
    f.p_W_foot_m << T(px), T(py);
    f.yaw_rad = T(pyaw);
    f.single_support_s = T(ss);
    f.double_support_s = T(ds);
    w.steps.push_back(f);
    w.is_foot.push_back(foot);
  };
  push(0, 0, 0, 1.0, t_ds, false);
  for (int i = 0; i < 10; ++i) {
    const double side = (i % 2 == 0) ? -1.0 : 1.0;  // right foot first
    if (i > 0) {
      yaw += yaw_per_step_rad;
      x += step_m * std::cos(yaw);
      y += step_m * std::sin(yaw);
    }
    push(x - side * half_width * std::sin(yaw), y + side * half_width * std::cos(yaw), yaw, t_ss,
         t_ds, true);
  }
  push(x, y, yaw, 1.0, 0.0, false);
  return w;
}

template <class T>
bool inside_foot(const legkit::zmp::Footstep<T>& f, double px, double py, double margin) {
  const double c = std::cos(double(f.yaw_rad)), s = std::sin(double(f.yaw_rad));
  const double dx = px - double(f.p_W_foot_m.x()), dy = py - double(f.p_W_foot_m.y());
  const double u = c * dx + s * dy, v = -s * dx + c * dy;
  return std::abs(u) <= kFootLength_m / 2 - margin && std::abs(v) <= kFootWidth_m / 2 - margin;
}

template <class T>
legkit::zmp::PreviewController<T> fumanoid_controller(double preview_s = 1.6) {
  legkit::zmp::PreviewConfig<T> c;
  c.com_height_m = T(kFumanoidComHeight_m);
  c.preview_s = T(preview_s);
  auto r = legkit::zmp::PreviewController<T>::create(c);
  REQUIRE(r.ok());
  return *r;
}

template <class T>
double rms_tol();
template <>
double rms_tol<double>() { return 5e-3; }
template <>
double rms_tol<float>() { return 5e-3; }
}  // namespace

TEST_CASE_TEMPLATE("ZMP reference: rests on the foot in single support, linear in between", T,
                   float, double) {
  const Walk<T> w = ten_step_walk<T>();
  REQUIRE(legkit::zmp::validate_footsteps(w.steps) == ZmpError::none);
  const double dt = 0.005;
  double t0 = 0;
  for (std::size_t i = 0; i < w.steps.size(); ++i) {
    const auto& f = w.steps[i];
    const double ss = double(f.single_support_s), ds = double(f.double_support_s);
    for (double a : {0.01, 0.5, 0.99}) {
      const auto p = legkit::zmp::zmp_reference_at(w.steps, T(t0 + a * ss));
      CHECK((p - f.p_W_foot_m).norm() < T(1e-5));
      const auto ph = legkit::zmp::zmp_phase_at(w.steps, T(t0 + a * ss));
      CHECK(ph.index == i);
      CHECK_FALSE(ph.double_support);
    }
    if (i + 1 < w.steps.size()) {
      const auto mid = legkit::zmp::zmp_reference_at(w.steps, T(t0 + ss + 0.5 * ds));
      const auto expect = (f.p_W_foot_m + w.steps[i + 1].p_W_foot_m) / T(2);
      CHECK((mid - expect).norm() < T(1e-5));
    }
    t0 += ss + ds;
  }
  // sampled, padded, continuous: no jump larger than the steepest ramp allows
  const auto ref = legkit::zmp::sample_zmp_reference(w.steps, T(dt), T(0.5));
  REQUIRE(ref.ok());
  const double total = double(legkit::zmp::sequence_duration(w.steps));
  CHECK(ref->rows() == Eigen::Index(std::lround(total / dt)) + 100 + 1);  // 6.1 s + 0.5 s at 5 ms
  double max_jump = 0;
  for (Eigen::Index k = 1; k < ref->rows(); ++k)
    max_jump = std::max(max_jump, double((ref->row(k) - ref->row(k - 1)).norm()));
  CHECK(max_jump <= 0.12 / 0.1 * dt * 1.01);  // ≤ 12 cm per 0.1 s double support
  CHECK((ref->row(ref->rows() - 1).transpose() - w.steps.back().p_W_foot_m).norm() < T(1e-6));
  // a ZMP offset in the foot frame turns with the foot
  legkit::zmp::Footstep<T> f;
  f.yaw_rad = T(legkit::pi_v<double> / 2);
  const auto q = legkit::zmp::footstep_zmp(f, Eigen::Matrix<T, 2, 1>(T(0.01), T(0)));
  CHECK(std::abs(q.x()) < T(1e-6));
  CHECK(q.y() == doctest::Approx(0.01));
}

TEST_CASE_TEMPLATE("ZMP reference: bad footsteps are an error value", T, float, double) {
  std::vector<legkit::zmp::Footstep<T>> none;
  CHECK(legkit::zmp::validate_footsteps(none) == ZmpError::bad_footsteps);
  CHECK(legkit::zmp::sample_zmp_reference(none, T(0.005)).error() == ZmpError::bad_footsteps);
  std::array<legkit::zmp::Footstep<T>, 2> s{};
  s[0].single_support_s = T(-0.1);
  CHECK(legkit::zmp::validate_footsteps(s) == ZmpError::bad_footsteps);
  s[0].single_support_s = T(0.3);
  s[1].p_W_foot_m.x() = std::numeric_limits<T>::quiet_NaN();
  CHECK(legkit::zmp::validate_footsteps(s) == ZmpError::bad_footsteps);
  s[1].p_W_foot_m.x() = T(0);
  CHECK(legkit::zmp::validate_footsteps(s) == ZmpError::none);
  CHECK(legkit::zmp::sample_zmp_reference(s, T(0)).error() == ZmpError::non_positive_sample_time);
  const auto c = fumanoid_controller<T>(0.5);
  CHECK(legkit::zmp::generate_com_trajectory(c, none).error() == ZmpError::bad_footsteps);
}

TEST_CASE_TEMPLATE("Tracking: 10-step walk, LIPM ZMP of the CoM follows the reference", T, float,
                   double) {
  const Walk<T> w = ten_step_walk<T>();
  const auto c = fumanoid_controller<T>();
  const auto traj = legkit::zmp::generate_com_trajectory(c, w.steps, T(1.0));
  REQUIRE(traj.ok());
  const double dt = double(traj->dt_s);
  double sq = 0, max_err = 0, worst_margin = 1;
  long ss_samples = 0;
  for (Eigen::Index k = 0; k < traj->size(); ++k) {
    // ZMP recomputed from the CoM trajectory by the LIPM formula p = c − (z_c/g)·c̈
    const double px = double(legkit::zmp::zmp_from_com(traj->com_m(k, 0), traj->com_acc_mps2(k, 0),
                                                     T(kFumanoidComHeight_m)));
    const double py = double(legkit::zmp::zmp_from_com(traj->com_m(k, 1), traj->com_acc_mps2(k, 1),
                                                     T(kFumanoidComHeight_m)));
    const double ex = px - double(traj->zmp_ref_m(k, 0)), ey = py - double(traj->zmp_ref_m(k, 1));
    sq += ex * ex + ey * ey;
    max_err = std::max(max_err, std::hypot(ex, ey));
    const auto ph = legkit::zmp::zmp_phase_at(w.steps, T(double(k) * dt));
    if (!ph.double_support && w.is_foot[ph.index]) {
      ++ss_samples;
      const auto& f = w.steps[ph.index];
      CHECK(inside_foot(f, px, py, 0.0));
      const double cy = std::cos(double(f.yaw_rad)), sy = std::sin(double(f.yaw_rad));
      const double u = cy * (px - double(f.p_W_foot_m.x())) + sy * (py - double(f.p_W_foot_m.y()));
      const double v = -sy * (px - double(f.p_W_foot_m.x())) + cy * (py - double(f.p_W_foot_m.y()));
      worst_margin = std::min({worst_margin, kFootLength_m / 2 - std::abs(u),
                               kFootWidth_m / 2 - std::abs(v)});
    }
  }
  const double rms = std::sqrt(sq / double(traj->size()));
  std::printf("10-step walk (%s, z_c = %.2f m): ZMP RMS error %.3f mm, max %.3f mm, "
              "worst margin to the sole edge in single support %.1f mm (%ld samples)\n",
              sizeof(T) == 4 ? "float" : "double", kFumanoidComHeight_m, rms * 1e3,
              max_err * 1e3, worst_margin * 1e3, ss_samples);
  CHECK(rms < rms_tol<T>());
  CHECK(ss_samples >= 595);  // 10 single supports of 0.3 s at 5 ms
  CHECK(traj->com_m.allFinite());
  // the CoM ends at rest over the final stance point
  const Eigen::Index last = traj->size() - 1;
  CHECK(std::abs(double(traj->com_m(last, 0) - w.steps.back().p_W_foot_m.x())) < 2e-3);
  CHECK(std::abs(double(traj->com_m(last, 1) - w.steps.back().p_W_foot_m.y())) < 2e-3);
  CHECK(std::abs(double(traj->com_vel_mps(last, 0))) < 1e-2);
  // the library's own LIPM column agrees with the formula
  CHECK(double((traj->zmp_m.col(1) - (traj->com_m.col(1) - T(kFumanoidComHeight_m / 9.80665) *
                                                              traj->com_acc_mps2.col(1)))
                   .cwiseAbs()
                   .maxCoeff()) < 1e-5);
}

TEST_CASE_TEMPLATE("Tracking at the thesis' cadence (4 steps/s, 0.05 s double support)", T, float,
                   double) {
  // Thesis §8: 4 steps/s. A faster shift of the ZMP; recorded, with the same RMS bound.
  const Walk<T> w = ten_step_walk<T>(0.05, 0.0, 0.2, 0.05);
  const auto c = fumanoid_controller<T>();
  const auto traj = legkit::zmp::generate_com_trajectory(c, w.steps, T(1.0));
  REQUIRE(traj.ok());
  const double rms =
      std::sqrt(double((traj->zmp_m - traj->zmp_ref_m).squaredNorm()) / double(traj->size()));
  std::printf("10-step walk at 4 steps/s (%s): ZMP RMS error %.3f mm\n",
              sizeof(T) == 4 ? "float" : "double", rms * 1e3);
  CHECK(rms < rms_tol<T>());
}

TEST_CASE_TEMPLATE("Per-step call: bad input gives an error value, state unchanged, no NaN", T,
                   float, double) {
  const auto c = fumanoid_controller<T>(0.5);
  const int N = c.horizon();
  Eigen::Matrix<T, Eigen::Dynamic, 1> win = Eigen::Matrix<T, Eigen::Dynamic, 1>::Constant(N + 1, T(0.02));
  legkit::zmp::PreviewAxisState<T> st;
  st.reset(T(0.01));
  const auto before = st;
  auto same = [&] { return st.x == before.x && st.error_sum == before.error_sum; };

  auto r = c.step(win.head(N), st);  // one short
  CHECK(r.error == ZmpError::window_too_short);
  CHECK(r.jerk_mps3 == T(0));
  CHECK(std::isfinite(r.zmp_m));
  CHECK(same());

  std::mt19937 rng(11);
  std::uniform_int_distribution<int> idx(0, N);
  for (const T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity(),
                      -std::numeric_limits<T>::infinity()}) {
    for (int rep = 0; rep < 20; ++rep) {
      auto wb = win;
      wb(rep == 0 ? 0 : (rep == 1 ? N : idx(rng))) = bad;
      r = c.step(wb, st);
      CHECK(r.error == ZmpError::non_finite_reference);
      CHECK(r.jerk_mps3 == T(0));
      CHECK(r.com.allFinite());
      CHECK(same());
    }
  }
  legkit::zmp::PreviewAxisState<T> broken = st;
  broken.x(1) = std::numeric_limits<T>::quiet_NaN();
  r = c.step(win, broken);
  CHECK(r.error == ZmpError::non_finite_state);
  CHECK(r.com.allFinite());
  CHECK(std::isfinite(r.zmp_m));

  r = c.step(win, st);  // a good step afterwards works and moves towards the reference
  CHECK(r.ok());
  CHECK(r.com.allFinite());
  // generate_com_trajectory: NaN anywhere in the reference
  Eigen::Matrix<T, Eigen::Dynamic, 2> ref = Eigen::Matrix<T, Eigen::Dynamic, 2>::Zero(50, 2);
  ref(17, 1) = std::numeric_limits<T>::quiet_NaN();
  CHECK(legkit::zmp::generate_com_trajectory(c, ref).error() == ZmpError::non_finite_reference);
  CHECK(legkit::zmp::generate_com_trajectory(c, ref.topRows(0)).error() == ZmpError::window_too_short);
}

TEST_CASE_TEMPLATE("Per-step call does not allocate (operator new and Eigen malloc counted)", T,
                   float, double) {
  const auto c = fumanoid_controller<T>();  // allocation allowed here
  const Walk<T> w = ten_step_walk<T>();
  const auto ref = legkit::zmp::sample_zmp_reference(w.steps, T(0.005), T(2.0));
  REQUIRE(ref.ok());
  const Eigen::Matrix<T, Eigen::Dynamic, 2> r = *ref;  // column-major (x, y)
  const Eigen::Matrix<T, 2, Eigen::Dynamic> rt = r.transpose();  // rows (x, y): strided views
  legkit::zmp::PreviewAxisState<T> sx, sy, sz;
  sx.reset(r(0, 0));
  sy.reset(r(0, 1));
  sz.reset(r(0, 0));
  const Eigen::Index steps = r.rows() - c.horizon() - 1;
  REQUIRE(steps > 100);

  T checksum = T(0);
  const auto seen = legkit::testing::count_allocations([&] {
    for (Eigen::Index k = 0; k < steps; ++k) {
      const auto a = c.step(r.col(0).segment(k, c.horizon() + 1), sx);  // contiguous view
      const auto b = c.step(r.col(1).segment(k, c.horizon() + 1), sy);
      const auto d = c.step(rt.row(0).segment(k, c.horizon() + 1).transpose(), sz);  // strided
      checksum += a.jerk_mps3 + b.zmp_m + d.com(0);
    }
  });
  CHECK(seen.none());
  CHECK(std::isfinite(checksum));
  // strided view: same answer up to summation order
  CHECK(double((sx.x - sz.x).cwiseAbs().maxCoeff()) <= (sizeof(T) == 4 ? 1e-4 : 1e-10));
}
