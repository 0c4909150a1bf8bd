#pragma once
/**
 * @file
 * The explicit, seedable random generator every stochastic function of policy/ takes.
 */

#include "uavnav/core/random.h"

namespace uavnav::policy {

/** The portable generator of core (policy's name for it). */
using Rng = core::Rng;
using core::MixSeed;

}  // namespace uavnav::policy
