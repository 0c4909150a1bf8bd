// Statistics across seeds: known answers for the bootstrap interval and the IQM.
#include "uavnav/experiments/seed_statistics.h"

#include <catch2/catch.hpp>
#include <stdexcept>
#include <vector>

namespace uavnav::experiments {
namespace {

TEST_CASE("Identical seeds give a zero-width interval at their value", "[seeds]") {
  const Interval ci = BootstrapMeanInterval({0.25, 0.25, 0.25, 0.25, 0.25});
  CHECK(ci.low == 0.25);
  CHECK(ci.high == 0.25);
}

TEST_CASE("Two seeds at 0 and 1: the resampled mean is 0, 1/2 or 1, the interval [0, 1]",
          "[seeds]") {
  // P(mean = 0) = P(mean = 1) = 1/4 >> 2.5 %, so both ends are the extreme values.
  const Interval ci = BootstrapMeanInterval({0.0, 1.0});
  CHECK(ci.low == 0.0);
  CHECK(ci.high == 1.0);
  // A 40 % interval lies inside the middle mass at 1/2 (P(mean = 1/2) = 1/2).
  const Interval narrow = BootstrapMeanInterval({0.0, 1.0}, 0.4);
  CHECK(narrow.low == 0.5);
  CHECK(narrow.high == 0.5);
}

TEST_CASE("The bootstrap interval is repeatable and lies within the values", "[seeds]") {
  const std::vector<double> rates = {0.91, 0.94, 0.97, 0.88, 0.95};
  const Interval a = BootstrapMeanInterval(rates), b = BootstrapMeanInterval(rates);
  CHECK(a.low == b.low);
  CHECK(a.high == b.high);
  const double mean = (0.91 + 0.94 + 0.97 + 0.88 + 0.95) / 5;
  CHECK(a.low < mean);
  CHECK(mean < a.high);
  CHECK(a.low >= 0.88);
  CHECK(a.high <= 0.97);
  // Another generator seed moves the ends only by resampling noise.
  const Interval c = BootstrapMeanInterval(rates, 0.95, 10000, 7);
  CHECK(c.low == Approx(a.low).margin(0.005));
  CHECK(c.high == Approx(a.high).margin(0.005));
}

TEST_CASE("The IQM drops floor(n/4) values at each end", "[seeds]") {
  CHECK(InterquartileMean({100.0, 2.0, 4.0, 3.0, 1.0}) == Approx(3.0));        // mean of 2, 3, 4
  CHECK(InterquartileMean({1, 2, 3, 4, 5, 6, 7, 80}) == Approx(4.5));          // mean of 3, 4, 5, 6
  CHECK(InterquartileMean({0.2, 0.6, 0.9}) == Approx((0.2 + 0.6 + 0.9) / 3));  // n < 4: all
}

TEST_CASE("Bad arguments to the seed statistics are refused", "[seeds][errors]") {
  REQUIRE_THROWS_WITH(BootstrapMeanInterval({}), "BootstrapMeanInterval: no values");
  REQUIRE_THROWS_WITH(BootstrapMeanInterval({1.0}, 1.0),
                      Catch::Contains("confidence must be in (0, 1)"));
  REQUIRE_THROWS_WITH(BootstrapMeanInterval({1.0}, 0.95, 0),
                      Catch::Contains("resamples must be >= 1, got 0"));
  REQUIRE_THROWS_WITH(InterquartileMean({}), "InterquartileMean: no values");
}

}  // namespace
}  // namespace uavnav::experiments
