#pragma once
/** @file Always-on internal invariant checks (tier 3 of STYLE.md: abort with a message). */

#include <cstdio>
#include <cstdlib>

/**
 * Aborts with file, line and message when `condition` is false, in every build type.
 * For broken internal invariants only; bad user input throws instead.
 */
#define UAVNAV_POLICY_DEMAND(condition, message)                                                 \
  do {                                                                                           \
    if (!(condition)) {                                                                          \
      std::fprintf(stderr, "%s:%d: invariant failed: %s (%s)\n", __FILE__, __LINE__, #condition, \
                   message);                                                                     \
      std::abort();                                                                              \
    }                                                                                            \
  } while (false)
