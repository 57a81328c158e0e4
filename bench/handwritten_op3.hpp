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

  Pose<S> fk(const Q& q) const noexcept {
    const Frames f = frames(q);
    return tip(f);
  }

  Pose<S> jacobian(const Q& q, Mat<S, 6, 6>& J) const noexcept {
    const Frames f = frames(q);
    const Vec3<S> r0 = f.tip - hip_;
    const auto lin = [&J](int k) { return J.template block<3, 1>(0, k); };
    const auto ang = [&J](int k) { return J.template block<3, 1>(3, k); };
    J(0, 0) = r0.y();  // axis −z
    J(1, 0) = -r0.x();
    J(2, 0) = S(0);
    ang(0) = -ez();
    lin(1) = (f.tip - f.p1).cross(f.x0);  // axis −x0
    ang(1) = -f.x0;
    lin(2) = f.y1.cross(f.tip - f.p2);
    ang(2) = f.y1;
    lin(3) = f.y1.cross(f.tip - f.p3);
    ang(3) = f.y1;
    lin(4) = (f.tip - f.p4).cross(f.y1);  // axis −y1
    ang(4) = -f.y1;
    lin(5) = f.x4.cross(f.tip - f.p5);
    ang(5) = f.x4;
    return tip(f);
  }

  Vec3<S> com(const Q& q) const noexcept {
    const Frames f = frames(q);
    const Vec3<S> moment = rotate(f.x0, f.y0, ez(), mc_[0]) + rotate(f.x0, f.y1, f.z1, mc_[1]) +
                           rotate(f.x2, f.y1, f.z2, mc_[2]) + rotate(f.x3, f.y1, f.z3, mc_[3]) +
                           rotate(f.x4, f.y1, f.z4, mc_[4]) + rotate(f.x4, f.y5, f.z5, mc_[5]) + mass_[0] * hip_ +
                           mass_[1] * f.p1 + mass_[2] * f.p2 + mass_[3] * f.p3 + mass_[4] * f.p4 + mass_[5] * f.p5;
    return inv_m_ * (moment + base_moment_);
  }

  Vec3<S> com_jacobian(const Q& q, Mat<S, 3, 6>& J) const noexcept {
    const Frames f = frames(q);
    const Vec3<S> s5 = rotate(f.x4, f.y5, f.z5, mc_[5]) + mass_[5] * f.p5;
    const Vec3<S> s4 = s5 + rotate(f.x4, f.y1, f.z4, mc_[4]) + mass_[4] * f.p4;
    const Vec3<S> s3 = s4 + rotate(f.x3, f.y1, f.z3, mc_[3]) + mass_[3] * f.p3;
    const Vec3<S> s2 = s3 + rotate(f.x2, f.y1, f.z2, mc_[2]) + mass_[2] * f.p2;
    const Vec3<S> s1 = s2 + rotate(f.x0, f.y1, f.z1, mc_[1]) + mass_[1] * f.p1;
    const Vec3<S> s0 = s1 + rotate(f.x0, f.y0, ez(), mc_[0]) + mass_[0] * hip_;
    const Vec3<S> r0 = s0 - sub_[0] * hip_;
    J.col(0) << inv_m_ * r0.y(), -inv_m_ * r0.x(), S(0);
    J.col(1) = inv_m_ * (s1 - sub_[1] * f.p1).cross(f.x0);
    J.col(2) = inv_m_ * f.y1.cross(s2 - sub_[2] * f.p2);
    J.col(3) = inv_m_ * f.y1.cross(s3 - sub_[3] * f.p3);
    J.col(4) = inv_m_ * (s4 - sub_[4] * f.p4).cross(f.y1);
    J.col(5) = inv_m_ * f.x4.cross(s5 - sub_[5] * f.p5);
    return inv_m_ * (s0 + base_moment_);
  }

 private:
  static Vec3<S> ez() noexcept { return Vec3<S>(S(0), S(0), S(1)); }
  static Vec3<S> rotate(const Vec3<S>& x, const Vec3<S>& y, const Vec3<S>& z, const Vec3<S>& v) noexcept {
    return v.x() * x + v.y() * y + v.z() * z;
  }
  struct Frames {
    Vec3<S> x0, y0, y1, z1, x2, z2, x3, z3, x4, z4, y5, z5, p1, p2, p3, p4, p5, tip;
  };
  static Pose<S> tip(const Frames& f) noexcept {
    Pose<S> X;
    X.R << f.x4, f.y5, f.z5;
    X.p = f.tip;
    return X;
  }

  Frames frames(const Q& q) const noexcept {
    Frames f;
    const CosSin<S> t0(-q(0)), t1(-q(1)), a2(q(2)), a3(q(2) + q(3)), a4(q(2) + q(3) - q(4)), t5(q(5));
    f.x0 = Vec3<S>(t0.c, t0.s, S(0));  // Rz(−q0)
    f.y0 = Vec3<S>(-t0.s, t0.c, S(0));
    turn(f.y0, ez(), t1, f.y1, f.z1);  // ·Rx(−q1); then pitch about the shared y1 by the summed angles
    turn(f.z1, f.x0, a2, f.z2, f.x2);
    turn(f.z1, f.x0, a3, f.z3, f.x3);
    turn(f.z1, f.x0, a4, f.z4, f.x4);
    turn(f.y1, f.z4, t5, f.y5, f.z5);  // ·Rx(q5)
    f.p1 = hip_ + t1_.x() * f.x0;
    f.p1.z() += t1_.z();
    f.p2 = f.p1 + t2_.x() * f.x0 + t2_.y() * f.y1;
    f.p3 = f.p2 + thigh_ * f.z2;
    f.p4 = f.p3 + shank_ * f.z3;
    f.p5 = f.p4 + t5_.x() * f.x4 + t5_.y() * f.y1;
    f.tip = f.p5 + t6_.x() * f.x4 + t6_.z() * f.z5;
    return f;
  }

  Vec3<S> hip_, t1_, t2_, t5_, t6_, base_moment_;
  S thigh_{}, shank_{}, inv_m_{};
  std::array<S, 6> mass_{}, sub_{};
  std::array<Vec3<S>, 6> mc_{};
  bool structure_ok_ = false;
};

}  // namespace legkit::bench
