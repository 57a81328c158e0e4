// Hand-written kinematics of the OP3's left leg (op3::LegChain): FK to the
// sole, the 6×6 Jacobian, the CoM and CoM + 3×6 CoM Jacobian in straight-line
// code for this one leg — axis-specialised products, the three parallel pitch
// axes as one rotation by their summed angle, one sincos per joint. The
// numbers stay run-time values, read once from a Model; structure() says
// whether the model has the shape this code assumes (the left leg's: no
// rotated placements, each offset only along its design axes).
#pragma once

#include "handwritten.hpp"

#include "legkit/chain/model.hpp"
#include "legkit/robots/op3.hpp"

namespace legkit::bench {

template <class S> class HandwrittenOp3Leg {
 public:
  using Q = Vec<S, 6>;

  explicit HandwrittenOp3Leg(const Model<op3::LegChain, S>& m) noexcept {
    const auto& j = m.joints;
    hip_ = j[0].p0;
    t1_ = j[1].p0;
    t2_ = j[2].p0;
    thigh_ = j[3].p0.z();
    shank_ = j[4].p0.z();
    t5_ = j[5].p0;
    t6_ = j[6].p0;
    for (int i = 0; i < 6; ++i) {
      mass_[i] = j[i].mass;
      mc_[i] = j[i].mass_com;
      sub_[i] = m.subtree_mass[i];
    }
    base_moment_ = m.base_mass * m.base_com;
    inv_m_ = m.total_mass > S(0) ? S(1) / m.total_mass : S(0);
    bool ok = !j[6].has_mass;
    for (const auto& ji : j) ok = ok && ji.R0_is_identity;
    const auto only_z = [](const Vec3<S>& v) { return v.x() == S(0) && v.y() == S(0); };
    ok = ok && t1_.y() == S(0) && t2_.z() == S(0) && only_z(j[3].p0) && only_z(j[4].p0) && t5_.z() == S(0) &&
         t6_.y() == S(0);
    structure_ok_ = ok;
  }

  bool structure() const noexcept { return structure_ok_; }

  Pose<S> fk(const Q& q) noexcept {
    frames(q);
    return tip();
  }

  Pose<S> jacobian(const Q& q, Mat<S, 6, 6>& J) noexcept {
    frames(q);
    const Vec3<S> r0 = tip_ - hip_;
    const auto lin = [&J](int k) { return J.template block<3, 1>(0, k); };
    const auto ang = [&J](int k) { return J.template block<3, 1>(3, k); };
    J(0, 0) = r0.y();  // axis −z
    J(1, 0) = -r0.x();
    J(2, 0) = S(0);
    ang(0) = -ez();
    lin(1) = (tip_ - p1_).cross(x0_);  // axis −x0
    ang(1) = -x0_;
    lin(2) = y1_.cross(tip_ - p2_);
    ang(2) = y1_;
    lin(3) = y1_.cross(tip_ - p3_);
    ang(3) = y1_;
    lin(4) = (tip_ - p4_).cross(y1_);  // axis −y1
    ang(4) = -y1_;
    lin(5) = x4_.cross(tip_ - p5_);
    ang(5) = x4_;
    return tip();
  }

  Vec3<S> com(const Q& q) noexcept {
    frames(q);
    const Vec3<S> moment = rotate(x0_, y0_, ez(), mc_[0]) + rotate(x0_, y1_, z1_, mc_[1]) +
                           rotate(x2_, y1_, z2_, mc_[2]) + rotate(x3_, y1_, z3_, mc_[3]) +
                           rotate(x4_, y1_, z4_, mc_[4]) + rotate(x4_, y5_, z5_, mc_[5]) + mass_[0] * hip_ +
                           mass_[1] * p1_ + mass_[2] * p2_ + mass_[3] * p3_ + mass_[4] * p4_ + mass_[5] * p5_;
    return inv_m_ * (moment + base_moment_);
  }

  Vec3<S> com_jacobian(const Q& q, Mat<S, 3, 6>& J) noexcept {
    frames(q);
    const Vec3<S> s5 = rotate(x4_, y5_, z5_, mc_[5]) + mass_[5] * p5_;
    const Vec3<S> s4 = s5 + rotate(x4_, y1_, z4_, mc_[4]) + mass_[4] * p4_;
    const Vec3<S> s3 = s4 + rotate(x3_, y1_, z3_, mc_[3]) + mass_[3] * p3_;
    const Vec3<S> s2 = s3 + rotate(x2_, y1_, z2_, mc_[2]) + mass_[2] * p2_;
    const Vec3<S> s1 = s2 + rotate(x0_, y1_, z1_, mc_[1]) + mass_[1] * p1_;
    const Vec3<S> s0 = s1 + rotate(x0_, y0_, ez(), mc_[0]) + mass_[0] * hip_;
    const Vec3<S> r0 = s0 - sub_[0] * hip_;
    J.col(0) << inv_m_ * r0.y(), -inv_m_ * r0.x(), S(0);
    J.col(1) = inv_m_ * (s1 - sub_[1] * p1_).cross(x0_);
    J.col(2) = inv_m_ * y1_.cross(s2 - sub_[2] * p2_);
    J.col(3) = inv_m_ * y1_.cross(s3 - sub_[3] * p3_);
    J.col(4) = inv_m_ * (s4 - sub_[4] * p4_).cross(y1_);
    J.col(5) = inv_m_ * x4_.cross(s5 - sub_[5] * p5_);
    return inv_m_ * (s0 + base_moment_);
  }

 private:
  static Vec3<S> ez() noexcept { return Vec3<S>(S(0), S(0), S(1)); }
  static Vec3<S> rotate(const Vec3<S>& x, const Vec3<S>& y, const Vec3<S>& z, const Vec3<S>& v) noexcept {
    return v.x() * x + v.y() * y + v.z() * z;
  }
  Pose<S> tip() const noexcept {
    Pose<S> X;
    X.R << x4_, y5_, z5_;
    X.p = tip_;
    return X;
  }

  void frames(const Q& q) noexcept {
    const CosSin<S> t0(-q(0)), t1(-q(1)), a2(q(2)), a3(q(2) + q(3)), a4(q(2) + q(3) - q(4)), t5(q(5));
    x0_ = Vec3<S>(t0.c, t0.s, S(0));  // Rz(−q0)
    y0_ = Vec3<S>(-t0.s, t0.c, S(0));
    turn(y0_, ez(), t1, y1_, z1_);  // ·Rx(−q1); then pitch about the shared y1 by the summed angles
    turn(z1_, x0_, a2, z2_, x2_);
    turn(z1_, x0_, a3, z3_, x3_);
    turn(z1_, x0_, a4, z4_, x4_);
    turn(y1_, z4_, t5, y5_, z5_);  // ·Rx(q5)
    p1_ = hip_ + t1_.x() * x0_;
    p1_.z() += t1_.z();
    p2_ = p1_ + t2_.x() * x0_ + t2_.y() * y1_;
    p3_ = p2_ + thigh_ * z2_;
    p4_ = p3_ + shank_ * z3_;
    p5_ = p4_ + t5_.x() * x4_ + t5_.y() * y1_;
    tip_ = p5_ + t6_.x() * x4_ + t6_.z() * z5_;
  }

  Vec3<S> hip_, t1_, t2_, t5_, t6_, base_moment_;
  S thigh_{}, shank_{}, inv_m_{};
  std::array<S, 6> mass_{}, sub_{};
  std::array<Vec3<S>, 6> mc_{};
  bool structure_ok_ = false;
  Vec3<S> x0_, y0_, y1_, z1_, x2_, z2_, x3_, z3_, x4_, z4_, y5_, z5_, p1_, p2_, p3_, p4_, p5_, tip_;
};

}  // namespace legkit::bench
