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

  Pose<S> fk(const Q& q) noexcept {
    frames(q);
    return Pose<S>{rotation(x7_, y7_, z7_), tip_};
  }

  Pose<S> jacobian(const Q& q, Mat<S, 6, 7>& J) noexcept {
    frames(q);
    const Vec3<S> r0 = tip_ - hip_, r1 = tip_ - p1_, r5 = tip_ - p5_;
    const auto lin = [&J](int k) { return J.template block<3, 1>(0, k); };
    const auto ang = [&J](int k) { return J.template block<3, 1>(3, k); };
    J(0, 0) = -r0.y();
    J(1, 0) = r0.x();
    J(2, 0) = S(0);
    ang(0) = ez();
    lin(1) = x0_.cross(r1);
    ang(1) = x0_;
    lin(2) = y2_.cross(r1);
    ang(2) = y2_;
    lin(3) = y2_.cross(p3_ - p1_);
    ang(3).setZero();
    lin(4) = y2_.cross(p5_ - p4_);
    ang(4).setZero();
    lin(5) = y2_.cross(r5);
    ang(5) = y2_;
    lin(6) = x6_.cross(r5);
    ang(6) = x6_;
    return Pose<S>{rotation(x7_, y7_, z7_), tip_};
  }

  /// The CoM: bodies that share a rotation (hip pitch, knee piece, ankle; the
  /// bars' turned CoMs) summed in that frame first.
  Vec3<S> com(const Q& q) noexcept {
    frames(q);
    const Vec3<S> in_r2 = mc_r2_ + about_y(bmc3_, t3_) + about_y(bmc5_, t5_);
    Vec3<S> moment = rotate(x0_, y0_, ez(), mc_[0]) + rotate(x0_, y1_, z1_, mc_[1]) + rotate(x2_, y2_, z2_, in_r2) +
                     rotate(x6_, y2_, z6_, mc_[6]) + rotate(x6_, y7_, z7_, mc_[7]);
    moment += mass_[0] * hip_ + m_p1_ * p1_ + mass_[3] * p3_ + bar_mass5_ * p4_ + m_p5_ * p5_ + base_moment_;
    return inv_m_ * moment;
  }

  /// The CoM and its Jacobian: the first moment carried by each joint, from
  /// the foot up, crossed with the joint's axis.
  Vec3<S> com_jacobian(const Q& q, Mat<S, 3, 7>& J) noexcept {
    frames(q);
    const Vec3<S> s7 = rotate(x6_, y7_, z7_, mc_[7]) + mass_[7] * p5_;
    const Vec3<S> s6 = s7 + rotate(x6_, y2_, z6_, mc_[6]) + mass_[6] * p5_;
    const Vec3<S> bar5 = p4_ + rotate(x2_, y2_, z2_, about_y(bc5_, t5_));
    const Vec3<S> s5 = s6 + rotate(x2_, y2_, z2_, mc_[5]) + mass_[5] * p5_ + bar_mass5_ * bar5;
    const Vec3<S> bar3 = p1_ + rotate(x2_, y2_, z2_, about_y(bc3_, t3_));
    const Vec3<S> s3 = s5 + rotate(x2_, y2_, z2_, mc_[3]) + mass_[3] * p3_ + bar_mass3_ * bar3;
    const Vec3<S> s2 = s3 + rotate(x2_, y2_, z2_, mc_[2]) + mass_[2] * p1_;
    const Vec3<S> s1 = s2 + rotate(x0_, y1_, z1_, mc_[1]) + mass_[1] * p1_;
    const Vec3<S> s0 = s1 + rotate(x0_, y0_, ez(), mc_[0]) + mass_[0] * hip_;
    const Vec3<S> r0 = s0 - sub_[0] * hip_;
    J.col(0) << -inv_m_ * r0.y(), inv_m_ * r0.x(), S(0);
    J.col(1) = inv_m_ * x0_.cross(s1 - sub_[1] * p1_);
    J.col(2) = inv_m_ * y2_.cross(s2 - sub_[2] * p1_);
    J.col(3) = inv_m_ * y2_.cross((sub_[3] - bar_mass3_) * (p3_ - p1_) + bar_mass3_ * (bar3 - p1_));
    J.col(4) = inv_m_ * y2_.cross((sub_[5] - bar_mass5_) * (p5_ - p4_) + bar_mass5_ * (bar5 - p4_));
    J.col(5) = inv_m_ * y2_.cross(s6 - sub_[6] * p5_);
    J.col(6) = inv_m_ * x6_.cross(s7 - sub_[7] * p5_);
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

  /// Every frame column and point the four operations use.
  void frames(const Q& q) noexcept {
    const CosSin<S> t0(q(0)), t1(q(1)), t2(q(2)), t6(q(5)), t7(q(6));
    t3_ = CosSin<S>(q(3));
    t5_ = CosSin<S>(q(4));
    x0_ = Vec3<S>(t0.c, t0.s, S(0));  // Rz(q0)
    y0_ = Vec3<S>(-t0.s, t0.c, S(0));
    turn(y0_, ez(), t1, y1_, z1_);  // ·Rx(q1)
    y2_ = y1_;
    turn(z1_, x0_, t2, z2_, x2_);  // ·Ry(q2)
    turn(z2_, x2_, t6, z6_, x6_);  // ·Ry(foot pitch)
    turn(y2_, z6_, t7, y7_, z7_);  // ·Rx(foot roll)
    x7_ = x6_;
    p1_ = hip_;
    p1_.z() += yaw_to_roll_;
    p3_ = p1_ + thigh_ * (t3_.s * x2_ + t3_.c * z2_);  // the upper bars, Ry(q3)·(0, 0, thigh)
    p4_ = p3_ + knee_ * z2_;
    p5_ = p4_ + shank_ * (t5_.s * x2_ + t5_.c * z2_);
    tip_ = p5_ + sole_ * z7_;
  }

  Vec3<S> hip_ = Vec3<S>::Zero();
  S yaw_to_roll_{}, thigh_{}, knee_{}, shank_{}, sole_{};
  std::array<S, 9> mass_{}, sub_{};
  std::array<Vec3<S>, 9> mc_{};
  S bar_mass3_{}, bar_mass5_{}, m_p5_{}, m_p1_{}, inv_m_{};
  Vec3<S> bmc3_, bmc5_, bc3_, bc5_, mc_r2_, base_moment_;
  bool structure_ok_ = false;
  // Workspace of the last call.
  CosSin<S> t3_{S(0)}, t5_{S(0)};
  Vec3<S> x0_, y0_, y1_, z1_, x2_, y2_, z2_, x6_, z6_, x7_, y7_, z7_, p1_, p3_, p4_, p5_, tip_;
};

}  // namespace legkit::bench
