/*
 * Runs an exported C header on a trace of uavnav_export_trace (stdin) and prints the largest
 * absolute difference from the library's actions. Built by check_export.py with
 * gcc -std=c99 -Wall -Wextra -Werror -pedantic -DPOLICY_HEADER='"<header>"'; the header's
 * name (--name) is exported_policy.
 * Output: "observations N max_abs_diff D"; exit 1 when the trace does not fit the header or an
 * action is NaN.
 */
#include <math.h>
#include <stdio.h>

#include POLICY_HEADER

int main(void) {
  int observation_dim, action_dim, count, n, i;
  double worst = 0.0;
  float observation[EXPORTED_POLICY_OBSERVATION_DIM];
  float expected[EXPORTED_POLICY_ACTION_DIM];
  float action[EXPORTED_POLICY_ACTION_DIM];
  if (scanf("%d %d %d", &observation_dim, &action_dim, &count) != 3) return 1;
  if (observation_dim != EXPORTED_POLICY_OBSERVATION_DIM ||
      action_dim != EXPORTED_POLICY_ACTION_DIM) {
    fprintf(stderr, "trace of %d -> %d, header of %d -> %d\n", observation_dim, action_dim,
            EXPORTED_POLICY_OBSERVATION_DIM, EXPORTED_POLICY_ACTION_DIM);
    return 1;
  }
  for (n = 0; n < count; ++n) {
    for (i = 0; i < observation_dim; ++i) {
      if (scanf("%f", &observation[i]) != 1) return 1;
    }
    for (i = 0; i < action_dim; ++i) {
      if (scanf("%f", &expected[i]) != 1) return 1;
    }
    exported_policy_act(observation, action);
    for (i = 0; i < action_dim; ++i) {
      const double diff = fabs((double)action[i] - (double)expected[i]);
      if (isnan(diff)) {
        fprintf(stderr, "observation %d: action %d is NaN\n", n, i);
        return 1;
      }
      if (diff > worst) worst = diff;
    }
  }
  printf("observations %d max_abs_diff %.3g\n", count, worst);
  return 0;
}
