#pragma once
/**
 * @file
 * geometry's name for core::ConfigError (the exception for bad input), kept for callers.
 */

#include "uavnav/core/config_error.h"

namespace uavnav::geometry {

/** Bad input in a file, a flag or at a public API: see core::ConfigError. */
using ConfigError = core::ConfigError;

}  // namespace uavnav::geometry
