// Closed-form leg IK generated from the chain type. LegIk<Chain, S> picks its
// solver family at compile time from the chain's joint kinds and axes, takes
// every number from the chain's own ChainGeometry, measures at construction
// how far the real chain departs from the family's assumptions (LegIkFit),
// and checks every answer on the real chain's FK before calling it ok.
//
// Families:
//  - six_dof: six revolute joints (fixed placements anywhere): hip yaw-roll-
//    pitch (Z X Y), pitch-roll-yaw (Y X Z) or roll-pitch-yaw (X Y Z), knee
//    pitch (Y), ankle pitch-roll (Y X) or roll-pitch (X Y); any axis signs,
//    placement rotations and mirrored legs (the numbers are the geometry's).
//    Solved in product-of-exponentials form with the Paden-Kahan subproblems
//    on the chain's axes at q = 0 (Murray, Li, Sastry, "A Mathematical
//    Introduction to Robotic Manipulation", 1994, §3.3): knee by the distance
//    hip-ankle (subproblem 3), ankle by two rotations about their crossing
//    (subproblem 2), hip by the remaining rotation (subproblems 2 and 1); up to
//    8 branches. Exact where the hip axes meet in one point and the ankle axes
//    cross; otherwise that is the seed of bounded Newton steps on the exact
//    chain (newton_refine.hpp).
//  - fumanoid: the FUmanoid parallelogram leg (thesis §5.1), the existing
//    fumanoid::LegIk, its dimensions read from the geometry; where the
//    geometry departs from that leg's parametrisation, the closed form seeds
//    solve_ik on the exact chain with HIP_PITCH locked.
// Any other chain fails to compile with a message that names solve_ik.
// solve(X, mode, q_warm) starts from a nearby answer (the last frame's):
// Newton steps on the exact chain first (six_dof), the cold solve where they
// miss; the FUmanoid family answers it with its closed form.
#pragma once

#include "legkit/ik/leg_ik_family.hpp"
#include "legkit/ik/leg_ik_fumanoid.hpp"
#include "legkit/ik/leg_ik_six_dof.hpp"
