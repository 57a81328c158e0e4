// Hand-written kinematics of the FUmanoid leg (fumanoid::LegChain): FK to the
// sole, the 6×7 Jacobian, the CoM and CoM + 3×7 CoM Jacobian in straight-line
// code for this one leg — axis-specialised products, one sincos per joint,
// bodies that share a rotation summed before it is applied. The numbers stay
// run-time values, read once from a Model (any calibration of the same leg);
// structure() says whether the model has the shape this code assumes
// (placements only along their design axes, no rotated placements).
#pragma once

#include "handwritten.hpp"

#include "legkit/chain/model.hpp"
#include "legkit/robots/fumanoid.hpp"

namespace legkit::bench {

template <class S> class HandwrittenFumanoidLeg {
 public:
  using Q = Vec<S, 7>;

  explicit HandwrittenFumanoidLeg(const Model<fumanoid::LegChain, S>& m) noexcept {
    const auto& j = m.joints;
    hip_ = j[0].p0;
    yaw_to_roll_ = j[1].p0.z();
    thigh_ = j[3].bar.z();
    knee_ = j[4].p0.z();
    shank_ = j[5].bar.z();
    sole_ = j[8].p0.z();
    for (int i = 0; i < 9; ++i) {
      mass_[i] = j[i].mass;
      mc_[i] = j[i].mass_com;
      sub_[i] = m.subtree_mass[i];
    }
    bar_mass3_ = j[3].bar_mass;
    bar_mass5_ = j[5].bar_mass;
    bmc3_ = j[3].bar_mass * j[3].bar_com;
    bmc5_ = j[5].bar_mass * j[5].bar_com;
    bc3_ = j[3].bar_com;
    bc5_ = j[5].bar_com;
    mc_r2_ = mc_[2] + mc_[3] + mc_[5];
    m_p5_ = mass_[5] + mass_[6] + mass_[7];
    m_p1_ = mass_[1] + mass_[2] + bar_mass3_;
    base_moment_ = m.base_mass * m.base_com;
    inv_m_ = m.total_mass > S(0) ? S(1) / m.total_mass : S(0);
    bool ok = true;
    for (const auto& ji : j) ok = ok && ji.R0_is_identity;
    const auto only_z = [](const Vec3<S>& v) { return v.x() == S(0) && v.y() == S(0); };
    ok = ok && only_z(j[1].p0) && j[2].p0_is_zero && j[3].p0_is_zero && only_z(j[3].bar) && only_z(j[4].p0) &&
         j[5].p0_is_zero && only_z(j[5].bar) && j[6].p0_is_zero && j[7].p0_is_zero && only_z(j[8].p0) &&
         !j[4].has_mass && !j[8].has_mass;
    structure_ok_ = ok;
  }

  /// Whether the model has the structure this code is written for.
  bool structure() const noexcept { return structure_ok_; }

  Pose<S> fk(const Q& q) const noexcept {
    const Frames f = frames(q);
    return Pose<S>{rotation(f.x7, f.y7, f.z7), f.tip};
  }

  Pose<S> jacobian(const Q& q, Mat<S, 6, 7>& J) const noexcept {
    const Frames f = frames(q);
    const Vec3<S> r0 = f.tip - hip_, r1 = f.tip - f.p1, r5 = f.tip - f.p5;
    const auto lin = [&J](int k) { return J.template block<3, 1>(0, k); };
    const auto ang = [&J](int k) { return J.template block<3, 1>(3, k); };
    J(0, 0) = -r0.y();
    J(1, 0) = r0.x();
    J(2, 0) = S(0);
    ang(0) = ez();
    lin(1) = f.x0.cross(r1);
    ang(1) = f.x0;
    lin(2) = f.y2.cross(r1);
    ang(2) = f.y2;
    lin(3) = f.y2.cross(f.p3 - f.p1);
    ang(3).setZero();
    lin(4) = f.y2.cross(f.p5 - f.p4);
    ang(4).setZero();
    lin(5) = f.y2.cross(r5);
    ang(5) = f.y2;
    lin(6) = f.x6.cross(r5);
    ang(6) = f.x6;
    return Pose<S>{rotation(f.x7, f.y7, f.z7), f.tip};
  }

  /// The CoM: bodies that share a rotation (hip pitch, knee piece, ankle; the
  /// bars' turned CoMs) summed in that frame first.
  Vec3<S> com(const Q& q) const noexcept {
    const Frames f = frames(q);
    const Vec3<S> in_r2 = mc_r2_ + about_y(bmc3_, f.t3) + about_y(bmc5_, f.t5);
    Vec3<S> moment = rotate(f.x0, f.y0, ez(), mc_[0]) + rotate(f.x0, f.y1, f.z1, mc_[1]) + rotate(f.x2, f.y2, f.z2, in_r2) +
                     rotate(f.x6, f.y2, f.z6, mc_[6]) + rotate(f.x6, f.y7, f.z7, mc_[7]);
    moment += mass_[0] * hip_ + m_p1_ * f.p1 + mass_[3] * f.p3 + bar_mass5_ * f.p4 + m_p5_ * f.p5 + base_moment_;
    return inv_m_ * moment;
  }

  /// The CoM and its Jacobian: the first moment carried by each joint, from
  /// the foot up, crossed with the joint's axis.
  Vec3<S> com_jacobian(const Q& q, Mat<S, 3, 7>& J) const noexcept {
    const Frames f = frames(q);
    const Vec3<S> s7 = rotate(f.x6, f.y7, f.z7, mc_[7]) + mass_[7] * f.p5;
    const Vec3<S> s6 = s7 + rotate(f.x6, f.y2, f.z6, mc_[6]) + mass_[6] * f.p5;
    const Vec3<S> bar5 = f.p4 + rotate(f.x2, f.y2, f.z2, about_y(bc5_, f.t5));
    const Vec3<S> s5 = s6 + rotate(f.x2, f.y2, f.z2, mc_[5]) + mass_[5] * f.p5 + bar_mass5_ * bar5;
    const Vec3<S> bar3 = f.p1 + rotate(f.x2, f.y2, f.z2, about_y(bc3_, f.t3));
    const Vec3<S> s3 = s5 + rotate(f.x2, f.y2, f.z2, mc_[3]) + mass_[3] * f.p3 + bar_mass3_ * bar3;
    const Vec3<S> s2 = s3 + rotate(f.x2, f.y2, f.z2, mc_[2]) + mass_[2] * f.p1;
    const Vec3<S> s1 = s2 + rotate(f.x0, f.y1, f.z1, mc_[1]) + mass_[1] * f.p1;
    const Vec3<S> s0 = s1 + rotate(f.x0, f.y0, ez(), mc_[0]) + mass_[0] * hip_;
    const Vec3<S> r0 = s0 - sub_[0] * hip_;
    J.col(0) << -inv_m_ * r0.y(), inv_m_ * r0.x(), S(0);
    J.col(1) = inv_m_ * f.x0.cross(s1 - sub_[1] * f.p1);
    J.col(2) = inv_m_ * f.y2.cross(s2 - sub_[2] * f.p1);
    J.col(3) = inv_m_ * f.y2.cross((sub_[3] - bar_mass3_) * (f.p3 - f.p1) + bar_mass3_ * (bar3 - f.p1));
    J.col(4) = inv_m_ * f.y2.cross((sub_[5] - bar_mass5_) * (f.p5 - f.p4) + bar_mass5_ * (bar5 - f.p4));
    J.col(5) = inv_m_ * f.y2.cross(s6 - sub_[6] * f.p5);
    J.col(6) = inv_m_ * f.x6.cross(s7 - sub_[7] * f.p5);
    return inv_m_ * (s0 + base_moment_);
  }

 private:
  static Vec3<S> ez() noexcept { return Vec3<S>(S(0), S(0), S(1)); }
  static Mat3<S> rotation(const Vec3<S>& x, const Vec3<S>& y, const Vec3<S>& z) noexcept {
    Mat3<S> R;
    R << x, y, z;
    return R;
  }
  /// [x y z]·v.
  static Vec3<S> rotate(const Vec3<S>& x, const Vec3<S>& y, const Vec3<S>& z, const Vec3<S>& v) noexcept {
    return v.x() * x + v.y() * y + v.z() * z;
  }

  /// Every frame column and point the four operations use (a local value,
  /// so the compiler keeps it in registers).
  struct Frames {
    CosSin<S> t3, t5;
    Vec3<S> x0, y0, y1, z1, x2, y2, z2, x6, z6, x7, y7, z7, p1, p3, p4, p5, tip;
  };
  Frames frames(const Q& q) const noexcept {
    const CosSin<S> t0(q(0)), t1(q(1)), t2(q(2)), t6(q(5)), t7(q(6));
    Frames f;
    f.t3 = CosSin<S>(q(3));
    f.t5 = CosSin<S>(q(4));
    f.x0 = Vec3<S>(t0.c, t0.s, S(0));  // Rz(q0)
    f.y0 = Vec3<S>(-t0.s, t0.c, S(0));
    turn(f.y0, ez(), t1, f.y1, f.z1);  // ·Rx(q1)
    f.y2 = f.y1;
    turn(f.z1, f.x0, t2, f.z2, f.x2);  // ·Ry(q2)
    turn(f.z2, f.x2, t6, f.z6, f.x6);  // ·Ry(foot pitch)
    turn(f.y2, f.z6, t7, f.y7, f.z7);  // ·Rx(foot roll)
    f.x7 = f.x6;
    f.p1 = hip_;
    f.p1.z() += yaw_to_roll_;
    f.p3 = f.p1 + thigh_ * (f.t3.s * f.x2 + f.t3.c * f.z2);  // the upper bars, Ry(q3)·(0, 0, thigh)
    f.p4 = f.p3 + knee_ * f.z2;
    f.p5 = f.p4 + shank_ * (f.t5.s * f.x2 + f.t5.c * f.z2);
    f.tip = f.p5 + sole_ * f.z7;
    return f;
  }

  Vec3<S> hip_ = Vec3<S>::Zero();
  S yaw_to_roll_{}, thigh_{}, knee_{}, shank_{}, sole_{};
  std::array<S, 9> mass_{}, sub_{};
  std::array<Vec3<S>, 9> mc_{};
  S bar_mass3_{}, bar_mass5_{}, m_p5_{}, m_p1_{}, inv_m_{};
  Vec3<S> bmc3_, bmc5_, bc3_, bc5_, mc_r2_, base_moment_;
  bool structure_ok_ = false;
};

}  // namespace legkit::bench
