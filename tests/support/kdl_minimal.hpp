// The chain a KDL user would build for a legkit model: every fixed placement
// folded into the tip frame of the segment before it, so KDL gets one segment
// per moving joint (plus one fixed segment for the base placement), as
// KDL::Tree from a URDF gives. This is the peer at its best for the
// benchmarks; kdl_bridge.hpp's chain (one segment per placement) stays the
// cross-check. Same KdlChain type: expand() and contract() apply unchanged.
#pragma once

#include "support/kdl_bridge.hpp"

namespace legkit::testing {

/// The minimal KDL chain of a legkit model. segments_to_body is left empty:
/// folded placements have no segment of their own.
template <class Chain_> KdlChain make_kdl_minimal_chain(const Model<Chain_, double>& model) {
  KdlChain out;
  // The joint whose segment is still open, and that segment's tip so far.
  KDL::Joint open(KDL::Joint::None);
  int open_dof = -1;
  KDL::Frame tip = KDL::Frame::Identity();
  bool first = true;
  const auto close = [&](KDL::Joint next, int next_dof, const KDL::Frame& next_tip) {
    // A leading fixed segment that does not move anything is dropped.
    if (!(first && open.getType() == KDL::Joint::None && KDL::Equal(tip, KDL::Frame::Identity(), 0.0))) {
      out.chain.addSegment(KDL::Segment(open, tip));
      if (open.getType() != KDL::Joint::None) out.dof_of_joint.push_back(open_dof);
    }
    first = false;
    open = next;
    open_dof = next_dof;
    tip = next_tip;
  };
  legkit::detail::static_for<Chain_::n_joints>([&](auto I) {
    constexpr std::size_t i = decltype(I)::value;
    using Joint = typename Chain_::template joint<i>;
    const auto& j = model.joints[i];
    const int k = Chain_::dof_index[i];
    const KDL::Frame placement = to_kdl(Pose<double>{j.R0, j.p0});
    if constexpr (Joint::kind == JointKind::fixed) {
      tip = tip * placement;
    } else if constexpr (Joint::kind == JointKind::revolute) {
      tip = tip * placement;
      close(KDL::Joint("", detail::rot_type(Joint::axis), Joint::sign), k, KDL::Frame::Identity());
    } else if constexpr (Joint::kind == JointKind::prismatic) {
      tip = tip * placement;
      close(KDL::Joint("", detail::trans_type(Joint::axis), Joint::sign), k, KDL::Frame::Identity());
    } else if constexpr (Joint::kind == JointKind::parallelogram) {
      tip = tip * placement;
      close(KDL::Joint("", detail::rot_type(Joint::axis), Joint::sign), k,
            KDL::Frame(KDL::Vector(j.bar.x(), j.bar.y(), j.bar.z())));
      close(KDL::Joint("", detail::rot_type(Joint::axis), -Joint::sign), k, KDL::Frame::Identity());
    } else if constexpr (Joint::kind == JointKind::dh_revolute) {
      const double alpha = std::atan2(j.dh_sin_alpha, j.dh_cos_alpha);
      close(KDL::Joint("", KDL::Joint::RotZ, 1.0, j.dh_theta), k, KDL::Frame::DH(j.dh_r, alpha, j.dh_d, j.dh_theta));
    } else {  // dh_prismatic
      const double alpha = std::atan2(j.dh_sin_alpha, j.dh_cos_alpha);
      tip = tip * KDL::Frame(KDL::Rotation::RotZ(j.dh_theta));
      close(KDL::Joint("", KDL::Joint::TransZ, 1.0, j.dh_d), k, KDL::Frame::DH(j.dh_r, alpha, j.dh_d, 0.0));
    }
  });
  close(KDL::Joint(KDL::Joint::None), -1, KDL::Frame::Identity());
  return out;
}

}  // namespace legkit::testing
