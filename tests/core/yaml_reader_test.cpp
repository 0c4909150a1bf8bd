#include "uavnav/core/yaml_reader.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <string>

namespace uavnav::core {
namespace {

struct Config {
  int count = 0;
  int64_t offset = 0;
  uint64_t seed = 0;
  double rate = 0;
  bool on = false;
  std::string name;
  std::vector<int> sizes;
};

const YamlFields<Config>& Fields() {
  static const auto fields = YamlFields<Config>()
                                 .Int("count", &Config::count)
                                 .Integer("offset", &Config::offset)
                                 .Integer("seed", &Config::seed)
                                 .Double("rate", &Config::rate)
                                 .Bool("on", &Config::on)
                                 .String("name", &Config::name)
                                 .PositiveIntList("sizes", &Config::sizes);
  return fields;
}

Config Read(const std::string& text) {
  Config c;
  Fields().ReadText(text, "c.yaml", &c);
  return c;
}

TEST_CASE("One integer rule: a number with no fractional part, in the field's range", "[core]") {
  CHECK(Read("count: 2").count == 2);
  CHECK(Read("count: 2.0").count == 2);
  CHECK(Read("count: 2e3").count == 2000);
  CHECK(Read("count: -4").count == -4);
  CHECK_THROWS_WITH(Read("count: 2.5"), "c.yaml: count: expected an integer, got '2.5'");
  CHECK_THROWS_WITH(Read("count: 3000000000"), "c.yaml: count: expected an integer, got '3000000000'");
  CHECK_THROWS_WITH(Read("count: two"), "c.yaml: count: expected an integer, got 'two'");
  CHECK_THROWS_WITH(Read("count: [1]"), "c.yaml: count: expected an integer, got a list");
  CHECK_THROWS_WITH(Read("count: .inf"), "c.yaml: count: expected an integer, got '.inf'");
  // 64-bit literals stay exact above 2^53; negative values are not unsigned.
  CHECK(Read("seed: 18446744073709551615").seed == UINT64_MAX);
  CHECK(Read("offset: -9223372036854775808").offset == INT64_MIN);
  CHECK(Read("seed: 1.0e6").seed == 1000000u);
  CHECK_THROWS_WITH(Read("seed: -1"), "c.yaml: seed: expected an integer, got '-1'");
  CHECK_THROWS_WITH(Read("seed: 18446744073709551616"),
                    "c.yaml: seed: expected an integer, got '18446744073709551616'");
  CHECK_THROWS_WITH(Read("seed: 1e300"), "c.yaml: seed: expected an integer, got '1e300'");
  CHECK(Read("sizes: [256, 256.0]").sizes == std::vector<int>{256, 256});
  CHECK_THROWS_WITH(Read("sizes: [256, 0]"), "c.yaml: sizes: expected a list of positive integers, got a list");
  // The scenario reader (YamlReader::Integer) follows the same rule, in [-1e9, 1e9].
  const YamlReader reader("s.yaml");
  CHECK(reader.Integer(YAML::Load("2.0"), "k") == 2);
  CHECK_THROWS_WITH(reader.Integer(YAML::Load("2.5"), "k"), "s.yaml: k: expected an integer, got 2.5");
  CHECK_THROWS_WITH(reader.Integer(YAML::Load("2e9"), "k"), "s.yaml: k: expected an integer, got 2e9");
}

TEST_CASE("Numbers must be finite; huge spellings give one-line errors", "[core]") {
  CHECK(Read("rate: 0.25").rate == 0.25);
  CHECK_THROWS_WITH(Read("rate: 1e999"), "c.yaml: rate: expected a number, got '1e999'");
  CHECK_THROWS_WITH(Read("rate: .nan"), "c.yaml: rate: must be finite, got .nan");
  CHECK_THROWS_WITH(Read("rate: " + std::string(5000, '9')),
                    Catch::StartsWith("c.yaml: rate: must be finite, got 999"));
  CHECK_THROWS_WITH(Read("on: maybe"), "c.yaml: on: expected true or false, got 'maybe'");
  CHECK_THROWS_WITH(Read("name: {a: 1}"), "c.yaml: name: expected a string, got a map");
}

TEST_CASE("Unknown and non-text keys are refused with their path", "[core]") {
  Config c;
  CHECK_THROWS_WITH(Fields().Read(YAML::Load("{count: 1, colour: red}"), "c.yaml", &c, "methods[1]"),
                    "c.yaml: methods[1].colour: unknown key (allowed: count, name, offset, on, rate, "
                    "seed, sizes)");
  CHECK_THROWS_WITH(Read("[1, 2]: 3"), "c.yaml: expected a name as the key, got a list");
  CHECK_THROWS_WITH(Fields().Read(YAML::Load("[1]"), "c.yaml", &c, "agent"),
                    "c.yaml: agent: expected a map, got a list");
}

TEST_CASE("Loading refuses aliases, deep nesting, garbage and several documents", "[core]") {
  CHECK(LoadYamlText("a: &x 1\nb: 2\n", "t.yaml")["b"].as<int>() == 2);  // an anchor alone is harmless
  CHECK_THROWS_WITH(LoadYamlText("a: &x [1, 2]\nb: *x\n", "t.yaml"),
                    "t.yaml: YAML aliases (*name) are not supported, found one at line 2");
  // A "billion laughs" document: refused before any tree is built.
  std::string laughs = "a0: &a0 [x, x]\n";
  for (int i = 1; i < 40; ++i) {
    laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) +
              ", *a" + std::to_string(i - 1) + "]\n";
  }
  CHECK_THROWS_WITH(LoadYamlText(laughs, "t.yaml"), Catch::Contains("aliases"));
  const std::string nested = "a: " + std::string(65, '[') + std::string(65, ']');
  CHECK_THROWS_WITH(LoadYamlText(nested, "t.yaml"), "t.yaml: nesting deeper than 64 levels at line 1");
  const std::string very_deep = "a: " + std::string(100000, '[') + std::string(100000, ']');
  CHECK_THROWS_WITH(LoadYamlText(very_deep, "t.yaml"), Catch::StartsWith("t.yaml: "));
  CHECK_NOTHROW(LoadYamlText("a: " + std::string(60, '[') + std::string(60, ']'), "t.yaml"));
  CHECK_THROWS_WITH(LoadYamlText(std::string("a: 1\0\x01\xff", 7), "t.yaml"),
                    "t.yaml: not a YAML text file (holds a NUL byte)");
  CHECK_THROWS_WITH(LoadYamlText("a: [1, 2", "t.yaml"), Catch::StartsWith("t.yaml: YAML syntax error at line "));
  CHECK_THROWS_WITH(LoadYamlText("a: 1\n---\nb: 2\n", "t.yaml"), "t.yaml: holds more than one YAML document");
  CHECK_THROWS_WITH(LoadYamlText(std::string(kMaxYamlBytes + 1, '#'), "t.yaml"),
                    Catch::Contains("more than the 16777216 a YAML file may have"));
  CHECK_THROWS_WITH(LoadYamlMapFile("/nonexistent/x.yaml"), "/nonexistent/x.yaml: cannot read file: No such file or directory");
}

TEST_CASE("Two equal keys in one map are refused with the line of the second", "[core]") {
  CHECK_THROWS_WITH(LoadYamlText("episodes: 10\nseed: 1\nepisodes: 2000\n", "t.yaml"),
                    "t.yaml: duplicate key 'episodes' at line 3");
  CHECK_THROWS_WITH(LoadYamlText("m:\n  - {name: a, env: x, name: b}\n", "t.yaml"),
                    "t.yaml: duplicate key 'name' at line 2");
  CHECK_THROWS_WITH(LoadYamlText("a: 1\n'a': 2\n", "t.yaml"), Catch::Contains("duplicate key 'a'"));
  // The same key in different maps, values equal to keys, and nested maps as values are fine.
  const YAML::Node ok = LoadYamlText(
      "a: {x: 1, y: x}\nb: {x: 2, x2: [x, x]}\nc: a\nd: {e: {a: 1}, f: {a: 2}}\n", "t.yaml");
  CHECK(ok["b"]["x"].as<int>() == 2);
  CHECK(ok["d"]["f"]["a"].as<int>() == 2);
}

TEST_CASE("YamlScalar writes text that loads back as the same string", "[core]") {
  CHECK(YamlScalar("pillar_a") == "pillar_a");  // plain words stay readable
  CHECK(YamlScalar("paper-test.v2") == "paper-test.v2");
  for (const std::string& text : std::vector<std::string>{
           "pillar, west (tall)", "loop: xz", "say \"hi\"", "back\\slash", "tab\tand\nline", "null",
        "true", "~", "", " lead", "trail ", "1.5", "#hash", "[list]", "{map}", "- dash", "&x", "*y",
        "caf\xc3\xa9", std::string("nul\x01\x7f", 5)}) {
    INFO("text '" << text << "' written as " << YamlScalar(text));
    const YAML::Node node = LoadYamlText("k: " + YamlScalar(text) + "\n", "t.yaml")["k"];
    REQUIRE(node.IsScalar());
    CHECK(node.Scalar() == text);
    CHECK(YamlScalar(text).find('\n') == std::string::npos);
  }
}

TEST_CASE("Values is a canonical text form of the registered fields", "[core]") {
  Config c = Read("count: 3\nrate: 0.1\nsizes: [4, 5]\n");
  const auto values = Fields().Values(c);
  CHECK(values.at("count") == "3");
  CHECK(values.at("rate") == "0.1");
  CHECK(values.at("sizes") == "[4, 5]");
  CHECK(values.at("on") == "false");
}

}  // namespace
}  // namespace uavnav::core
