#include "uavnav/core/config_error.h"

#include <catch2/catch.hpp>

#include "uavnav/core/enum_names.h"

namespace uavnav::core {
namespace {

TEST_CASE("ConfigError keeps its parts and joins them into the message", "[core]") {
  const ConfigError e("paper_test.yaml", "dynamic_obstacles[3].radius", "must be > 0, got -1");
  CHECK(std::string(e.what()) == "paper_test.yaml: dynamic_obstacles[3].radius: must be > 0, got -1");
  CHECK(e.source() == "paper_test.yaml");
  CHECK(e.key() == "dynamic_obstacles[3].radius");
  CHECK(e.detail() == "must be > 0, got -1");
  CHECK(std::string(ConfigError("f.yaml", "", "missing").what()) == "f.yaml: missing");
}

TEST_CASE("ConfigError::Within puts a nested config's error under a file and an outer key", "[core]") {
  const ConfigError inner("PlannerConfig", "range_m", "must be >= 0, got -2");
  const ConfigError outer = inner.Within("RrtStarTrackerConfig", "planner");
  CHECK(std::string(outer.what()) == "RrtStarTrackerConfig: planner.range_m: must be >= 0, got -2");
  CHECK(std::string(inner.Within("a.yaml").what()) == "a.yaml: range_m: must be >= 0, got -2");
  const ConfigError whole("x", "", "bad");
  CHECK(std::string(whole.Within("b.yaml", "agent").what()) == "b.yaml: agent: bad");
}

TEST_CASE("JoinKey and IndexKey build nested key paths", "[core]") {
  CHECK(JoinKey("", "a") == "a");
  CHECK(JoinKey("a", "b") == "a.b");
  CHECK(JoinKey("a", "[2]") == "a[2]");
  CHECK(IndexKey("methods", 1) + ".controller" == "methods[1].controller");
  CHECK(FormatNumber(-1) == "-1");
  CHECK(FormatDoubleExact(0.1) == "0.1");
  CHECK(std::stod(FormatDoubleExact(1.0 / 3.0)) == 1.0 / 3.0);
}

enum class Color { kRed, kGreen, kBlue };

TEST_CASE("EnumNames gives ToString, Parse and the choices from one table", "[core]") {
  const EnumNames<Color> three{{Color::kRed, "red"}, {Color::kGreen, "green"}, {Color::kBlue, "blue"}};
  CHECK(three.ToString(Color::kGreen) == "green");
  CHECK(three.ToString(static_cast<Color>(7)) == "unknown");
  CHECK(three.Parse("blue") == Color::kBlue);
  CHECK(three.Contains("red"));
  CHECK_FALSE(three.Contains("Red"));
  CHECK(three.Choices() == "one of red, green, blue");
  CHECK(three.List() == "red, green or blue");
  CHECK(three.Joined() == "red, green, blue");
  CHECK_THROWS_WITH(three.Parse("Red", "color"), "color must be one of red, green, blue, got 'Red'");
  const EnumNames<Color> two{{Color::kRed, "red"}, {Color::kBlue, "blue"}};
  CHECK(two.Choices() == "red or blue");
  CHECK_THROWS_WITH(two.Parse("green"), "must be red or blue, got 'green'");
  for (Color c : {Color::kRed, Color::kGreen, Color::kBlue}) CHECK(three.Parse(three.ToString(c)) == c);
}

}  // namespace
}  // namespace uavnav::core
