// legkit: kinematics and gait generation for small humanoid robots.
// The umbrella header; each area also has its own headers (README, "API").
#pragma once

// core
#include "legkit/core/pose.hpp"
#include "legkit/core/rotation.hpp"
#include "legkit/core/scalar.hpp"

// chain: compile-time joint chains and their algorithms
#include "legkit/chain/biped.hpp"
#include "legkit/chain/center_of_mass.hpp"
#include "legkit/chain/chain.hpp"
#include "legkit/chain/forward_kinematics.hpp"
#include "legkit/chain/geometry.hpp"
#include "legkit/chain/ik_tasks.hpp"
#include "legkit/chain/jacobian.hpp"
#include "legkit/chain/joint_kinds.hpp"
#include "legkit/chain/model.hpp"
#include "legkit/chain/numeric_ik.hpp"

// ik: closed-form leg solvers
#include "legkit/ik/fumanoid_leg_ik.hpp"
#include "legkit/ik/leg_ik_result.hpp"

// robots
#include "legkit/robots/fumanoid.hpp"
