#pragma once
/**
 * @file
 * The always-on check for internal invariants (STYLE tier 3: abort with a message).
 */

#include <cstdio>
#include <cstdlib>

/**
 * Aborts with file, line, the condition and `message` when `condition` is false, in every build
 * type (Drake's DRAKE_DEMAND). For broken internal invariants only; bad input throws
 * core::ConfigError instead.
 */
#define UAVNAV_DEMAND(condition, message)                                                     \
  do {                                                                                        \
    if (!(condition)) {                                                                       \
      std::fprintf(stderr, "%s:%d: uavnav invariant failed: %s (%s)\n", __FILE__, __LINE__, \
                   #condition, message);                                                      \
      std::abort();                                                                           \
    }                                                                                         \
  } while (false)
