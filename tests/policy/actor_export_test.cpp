// policy/actor_export.h and its protobuf writer: the wire format against the protobuf spec's
// worked examples, the exported function against the agent's own deterministic action, the
// ONNX bytes decoded back by an independent reader, the C header's literals read back exactly,
// and every @throws. (Running the files in onnx.checker, OpenCV and gcc: tests/export.)
#include "uavnav/policy/actor_export.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../../policy/src/protobuf_writer.h"
#include "test_files.h"
#include "test_helpers.h"
#include "uavnav/core/config_error.h"
#include "uavnav/policy/agent.h"

namespace {

using namespace uavnav::policy;
namespace fs = std::filesystem;

std::string Hex(const std::string& bytes) {
  std::string out;
  char buffer[4];
  for (const unsigned char c : bytes) {
    std::snprintf(buffer, sizeof(buffer), "%02x ", c);
    out += buffer;
  }
  if (!out.empty()) out.pop_back();
  return out;
}

// A protobuf reader written from the spec alone (not sharing code with the writer): every
// field of one message as (number, wire type, varint value or payload bytes).
struct Field {
  int number = 0;
  int wire_type = 0;
  uint64_t varint = 0;
  std::string bytes;
};

uint64_t ReadVarint(const std::string& data, size_t* pos) {
  uint64_t value = 0;
  for (int shift = 0;; shift += 7) {
    REQUIRE(*pos < data.size());
    const auto byte = static_cast<unsigned char>(data[(*pos)++]);
    value |= static_cast<uint64_t>(byte & 0x7f) << shift;
    if ((byte & 0x80) == 0) return value;
    REQUIRE(shift < 63);
  }
}

std::vector<Field> Decode(const std::string& data) {
  std::vector<Field> fields;
  for (size_t pos = 0; pos < data.size();) {
    const uint64_t key = ReadVarint(data, &pos);
    Field f;
    f.number = static_cast<int>(key >> 3);
    f.wire_type = static_cast<int>(key & 7);
    if (f.wire_type == 0) {
      f.varint = ReadVarint(data, &pos);
    } else if (f.wire_type == 2) {
      const uint64_t length = ReadVarint(data, &pos);
      REQUIRE(pos + length <= data.size());
      f.bytes = data.substr(pos, length);
      pos += length;
    } else {
      FAIL("unexpected wire type " << f.wire_type);
    }
    fields.push_back(f);
  }
  return fields;
}

std::vector<Field> All(const std::vector<Field>& fields, int number) {
  std::vector<Field> out;
  for (const Field& f : fields) {
    if (f.number == number) out.push_back(f);
  }
  return out;
}

Field One(const std::vector<Field>& fields, int number) {
  const std::vector<Field> found = All(fields, number);
  REQUIRE(found.size() == 1);
  return found.front();
}

// The deterministic action recomputed in double from the exported layers, by plain loops.
std::vector<double> Reference(const ActorNetwork& actor, const Eigen::VectorXf& observation) {
  std::vector<double> x(observation.data(), observation.data() + observation.size());
  for (size_t l = 0; l < actor.layers.size(); ++l) {
    const ActorLayer& layer = actor.layers[l];
    std::vector<double> y(layer.weight.rows());
    for (Eigen::Index i = 0; i < layer.weight.rows(); ++i) {
      double sum = layer.bias(i);
      for (Eigen::Index j = 0; j < layer.weight.cols(); ++j)
        sum += double{layer.weight(i, j)} * x[j];
      y[i] = l + 1 < actor.layers.size() ? std::max(sum, 0.0) : std::tanh(sum);
    }
    x = y;
  }
  return x;
}

AgentConfig SmallConfig(const std::string& algorithm) {
  return uavnav::policy::testing::SmallAgentConfig(algorithm, {8, 6}, {8, 6}, 4);
}

TEST_CASE("The protobuf writer encodes the spec's worked examples", "[policy][export]") {
  // protobuf.dev/programming-guides/encoding: "08 96 01" is field 1 = 150, "12 07 74 65 73 74
  // 69 6e 67" field 2 = "testing", "1a 03 08 96 01" field 3 = the first message embedded.
  protobuf::MessageWriter a;
  a.Varint(1, 150);
  CHECK(Hex(a.bytes()) == "08 96 01");
  protobuf::MessageWriter b;
  b.Bytes(2, "testing");
  CHECK(Hex(b.bytes()) == "12 07 74 65 73 74 69 6e 67");
  protobuf::MessageWriter c;
  c.Message(3, a);
  CHECK(Hex(c.bytes()) == "1a 03 08 96 01");
  // int64 -1 is ten bytes (sign-extended, not zigzag); field 20 needs a two-byte key (160 | 0).
  protobuf::MessageWriter d;
  d.Varint(1, -1);
  CHECK(Hex(d.bytes()) == "08 ff ff ff ff ff ff ff ff ff 01");
  protobuf::MessageWriter e;
  e.Varint(20, 2);
  CHECK(Hex(e.bytes()) == "a0 01 02");
  protobuf::MessageWriter empty;
  empty.Bytes(1, "");
  CHECK(Hex(empty.bytes()) == "0a 00");
  // IEEE 754: 1.0f = 0x3f800000, -2.5f = 0xc0200000, little-endian.
  const float floats[2] = {1.0f, -2.5f};
  CHECK(Hex(protobuf::LittleEndianFloats(floats, 2)) == "00 00 80 3f 00 00 20 c0");
}

TEST_CASE("DeterministicActor is the function of the agent's deterministic action",
          "[policy][export]") {
  for (const std::string algorithm : {"sac", "td3", "ddpg"}) {
    INFO(algorithm);
    Rng rng(7);
    const auto agent = MakeAgent(SmallConfig(algorithm), 5, 3, rng);
    const ActorNetwork actor = agent->DeterministicActor();
    REQUIRE(actor.layers.size() == 3);
    CHECK(actor.observation_dim() == 5);
    CHECK(actor.action_dim() == 3);  // SAC's 6-row head cut to its 3 mean rows
    CHECK(actor.layers[0].weight.rows() == 8);
    CHECK(actor.layers[1].weight.cols() == 8);
    CHECK_NOTHROW(actor.Validate());
    double worst = 0;
    for (int k = 0; k < 200; ++k) {
      Eigen::VectorXf observation(5);
      for (int i = 0; i < 5; ++i) observation(i) = static_cast<float>(rng.Uniform(-3, 3));
      const Action action = agent->Act(observation, true, rng);
      const std::vector<double> expected = Reference(actor, observation);
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(action(i) - expected[i]));
    }
    CHECK(worst < 1e-6);  // float against double rounding, 8-wide layers
    CHECK(worst > 0);     // ... and not the same arithmetic by accident
  }
}

TEST_CASE("OnnxModel writes the graph docs/export.md describes", "[policy][export]") {
  Rng rng(3);
  const auto agent = MakeAgent(SmallConfig("sac"), 5, 3, rng);
  const ActorNetwork actor = agent->DeterministicActor();
  ExportDescription description;
  description.name = "tiny";
  description.source = "tiny.ckpt";
  description.metadata = {{"env.observation", "paper15"}, {"uavnav.action", "3 floats"}};
  const std::vector<Field> model = Decode(OnnxModel(actor, description));
  CHECK(One(model, 1).varint == static_cast<uint64_t>(kOnnxIrVersion));  // ir_version
  CHECK(One(model, 2).bytes == "uavnav");                                // producer_name
  const std::vector<Field> opset = Decode(One(model, 8).bytes);          // opset_import
  CHECK(All(opset, 1).empty());                                          // the default domain
  CHECK(One(opset, 2).varint == static_cast<uint64_t>(kOnnxOpsetVersion));
  std::map<std::string, std::string> props;  // metadata_props
  for (const Field& f : All(model, 14)) {
    const std::vector<Field> entry = Decode(f.bytes);
    props[One(entry, 1).bytes] = One(entry, 2).bytes;
  }
  CHECK(props == std::map<std::string, std::string>(description.metadata.begin(),
                                                    description.metadata.end()));
  CHECK(One(model, 6).bytes.find("tiny.ckpt") != std::string::npos);  // doc_string

  const std::vector<Field> graph = Decode(One(model, 7).bytes);
  CHECK(One(graph, 2).bytes == "tiny");
  std::vector<std::string> ops, wiring;
  for (const Field& f : All(graph, 1)) {
    const std::vector<Field> node = Decode(f.bytes);
    ops.push_back(One(node, 4).bytes);
    std::string line;
    for (const Field& input : All(node, 1)) line += input.bytes + " ";
    wiring.push_back(line + "-> " + One(node, 2).bytes);
    if (ops.back() == "Gemm") {
      const std::vector<Field> attribute = Decode(One(node, 5).bytes);
      CHECK(One(attribute, 1).bytes == "transB");
      CHECK(One(attribute, 3).varint == 1);
      CHECK(One(attribute, 20).varint == 2);  // AttributeType INT
    } else {
      CHECK(All(node, 5).empty());
    }
  }
  CHECK(ops == std::vector<std::string>{"Gemm", "Relu", "Gemm", "Relu", "Gemm", "Tanh"});
  CHECK(wiring.front() == "observation layer0.weight layer0.bias -> layer0.linear");
  CHECK(wiring.back() == "mean -> action");

  // Initializers: [out, in] weights and [out] biases, raw little-endian floats, row-major.
  const std::vector<Field> initializers = All(graph, 5);
  REQUIRE(initializers.size() == 6);
  for (int l = 0; l < 3; ++l) {
    const Eigen::MatrixXf& w = actor.layers[l].weight;
    const std::vector<Field> weight = Decode(initializers[2 * l].bytes);
    CHECK(One(weight, 8).bytes == "layer" + std::to_string(l) + ".weight");
    const std::vector<Field> dims = All(weight, 1);
    REQUIRE(dims.size() == 2);
    CHECK(dims[0].varint == static_cast<uint64_t>(w.rows()));
    CHECK(dims[1].varint == static_cast<uint64_t>(w.cols()));
    CHECK(One(weight, 2).varint == 1);  // FLOAT
    const std::string raw = One(weight, 9).bytes;
    REQUIRE(raw.size() == 4 * static_cast<size_t>(w.size()));
    // Element [i][j] at offset 4 (i cols + j); the bytes are little-endian on this x86 host.
    const Eigen::Index i = w.rows() - 1, j = 1;
    float value;
    std::memcpy(&value, raw.data() + 4 * (i * w.cols() + j), 4);
    CHECK(value == w(i, j));
    const std::vector<Field> bias = Decode(initializers[2 * l + 1].bytes);
    CHECK(All(bias, 1).size() == 1);
    CHECK(One(bias, 9).bytes.size() == 4 * static_cast<size_t>(actor.layers[l].bias.size()));
  }
  // Input and output: float [batch, dim] with batch symbolic.
  for (const auto& [number, name, width] :
       {std::tuple{11, "observation", 5}, std::tuple{12, "action", 3}}) {
    const std::vector<Field> value = Decode(One(graph, number).bytes);
    CHECK(One(value, 1).bytes == name);
    const std::vector<Field> tensor = Decode(One(Decode(One(value, 2).bytes), 1).bytes);
    CHECK(One(tensor, 1).varint == 1);
    const std::vector<Field> dims = All(Decode(One(tensor, 2).bytes), 1);
    REQUIRE(dims.size() == 2);
    CHECK(One(Decode(dims[0].bytes), 2).bytes == "batch");
    CHECK(One(Decode(dims[1].bytes), 1).varint == static_cast<uint64_t>(width));
  }
}

TEST_CASE("CHeader writes every weight as a literal that reads back exactly", "[policy][export]") {
  Rng rng(5);
  const auto agent = MakeAgent(SmallConfig("td3"), 5, 3, rng);
  ActorNetwork actor = agent->DeterministicActor();
  // Values whose shortest text lacks a '.' must still be float literals.
  actor.layers[0].weight(0, 0) = 0.0f;
  actor.layers[0].weight(0, 1) = -3.0f;
  actor.layers[0].weight(0, 2) = 1e-5f;
  actor.layers[0].weight(0, 3) = 1e20f;
  ExportDescription description;
  description.name = "nav_1";
  description.source = "x.ckpt";
  description.notes = "ends */ here, opens /* there\nsecond line";
  description.metadata = {{"env.observation", "rays"}};
  const std::string header = CHeader(actor, description);
  CHECK(header.find("#define NAV_1_OBSERVATION_DIM 5\n") != std::string::npos);
  CHECK(header.find("#define NAV_1_ACTION_DIM 3\n") != std::string::npos);
  CHECK(header.find("#ifndef NAV_1_H_\n#define NAV_1_H_\n") != std::string::npos);
  CHECK(
      header.find("static inline void nav_1_act(const float observation[NAV_1_OBSERVATION_DIM],") !=
      std::string::npos);
  CHECK(header.find(" *   env.observation = rays\n") != std::string::npos);
  CHECK(header.find("5 -> 8 (ReLU) -> 6 (ReLU) -> 3 (tanh)") != std::string::npos);
  // The notes cannot end the comment early: the first "*/" is the comment's own end.
  const size_t end = header.find("*/");
  CHECK(header.find("second line") < end);
  CHECK(header.substr(0, end).find("/*", 1) == std::string::npos);
  CHECK(header.find("{0.0f, -3.0f, 9.99999975e-06f, 1.00000002e+20f,") != std::string::npos);

  // Read each layer's literals back in order: every one is the float it came from.
  for (size_t l = 0; l < actor.layers.size(); ++l) {
    INFO("layer " << l);
    const ActorLayer& layer = actor.layers[l];
    for (const auto& [suffix, count] :
         {std::pair<std::string, Eigen::Index>{"_weight[", layer.weight.size()},
          std::pair<std::string, Eigen::Index>{"_bias[", layer.bias.size()}}) {
      const std::string array = "nav_1_layer" + std::to_string(l) + suffix;
      size_t pos = header.find(array);
      REQUIRE(pos != std::string::npos);
      pos = header.find("= {", pos) + 3;
      const size_t stop = header.find("};", pos);
      std::vector<float> values;
      const char* p = header.c_str() + pos;
      while (p < header.c_str() + stop) {
        char* next = nullptr;
        const float v = std::strtof(p, &next);
        if (next == p) {
          ++p;  // braces, commas, blanks
          continue;
        }
        REQUIRE(*next == 'f');
        values.push_back(v);
        p = next + 1;
      }
      REQUIRE(values.size() == static_cast<size_t>(count));
      for (Eigen::Index k = 0; k < count; ++k) {
        // weight[i][j] row-major; Eigen's (i, j).
        const float expected = suffix == "_bias["
                                   ? layer.bias(k)
                                   : layer.weight(k / layer.weight.cols(), k % layer.weight.cols());
        REQUIRE(values[k] == expected);
      }
    }
  }
}

TEST_CASE("Invalid networks and names are refused with the field named", "[policy][export]") {
  Rng rng(1);
  const ActorNetwork actor = MakeAgent(SmallConfig("ddpg"), 5, 3, rng)->DeterministicActor();
  ExportDescription description;
  for (const std::string bad : {"", "9lives", "my-policy", "a b"}) {
    description.name = bad;
    CHECK_THROWS_WITH(OnnxModel(actor, description),
                      "ExportDescription: name: must be a C identifier (a letter or '_', then "
                      "letters, digits or '_'), got '" +
                          bad + "'");
    CHECK_THROWS_AS(CHeader(actor, description), uavnav::core::ConfigError);
  }
  description.name = "_ok9";
  CHECK_NOTHROW(OnnxModel(actor, description));

  ActorNetwork nan = actor;
  nan.layers[1].bias(2) = std::nanf("");
  CHECK_THROWS_WITH(CHeader(nan, description),
                    "ActorNetwork: layers[1].bias: holds a value that is not finite");
  ActorNetwork inf = actor;
  inf.layers[2].weight(0, 0) = INFINITY;
  CHECK_THROWS_WITH(OnnxModel(inf, description),
                    "ActorNetwork: layers[2].weight: holds a value that is not finite");
  ActorNetwork mismatched = actor;
  mismatched.layers[1].weight = Eigen::MatrixXf::Zero(6, 7);
  CHECK_THROWS_WITH(mismatched.Validate(),
                    "ActorNetwork: layers[1].weight: takes 7 inputs, the layer before gives 8");
  ActorNetwork short_bias = actor;
  short_bias.layers[0].bias = Eigen::VectorXf::Zero(7);
  CHECK_THROWS_WITH(short_bias.Validate(),
                    "ActorNetwork: layers[0].bias: has 7 entries, the weight 8 rows");
  CHECK_THROWS_WITH(ActorNetwork{}.Validate(), "ActorNetwork: layers: must not be empty");
}

TEST_CASE("ExportActor reads checkpoints and policy files and refuses bad ones",
          "[policy][export]") {
  const std::string dir = uavnav::testing::TempDir("actor_export");
  Rng rng(11);
  const auto agent = MakeAgent(SmallConfig("sac"), 5, 3, rng);
  const std::string checkpoint = dir + "/agent.ckpt";
  agent->Save(checkpoint, {{"env.observation", "paper15"}});
  agent->SavePolicy(dir + "/agent.policy", {{"env.observation", "paper15"}});

  ExportDescription description;
  description.metadata = {{"uavnav.action", "3 floats"}};
  ExportActor(checkpoint, dir + "/a.onnx", ExportFormat::kOnnx, description);
  ExportActor(dir + "/agent.policy", dir + "/b.onnx", ExportFormat::kOnnx, description);
  const auto read = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  // Same weights from either file; the metadata records the source file and its CRC.
  std::map<std::string, std::string> props;
  for (const Field& f : All(Decode(read(dir + "/a.onnx")), 14)) {
    const std::vector<Field> entry = Decode(f.bytes);
    props[One(entry, 1).bytes] = One(entry, 2).bytes;
  }
  CHECK(props.at("env.observation") == "paper15");
  CHECK(props.at("uavnav.action") == "3 floats");
  CHECK(props.at("uavnav.algorithm") == "sac");
  CHECK(props.at("uavnav.observation_dim") == "5");
  CHECK(props.at("uavnav.action_dim") == "3");
  CHECK(props.at("uavnav.update_steps") == "0");
  char crc[16];
  const std::string bytes = read(checkpoint);
  std::snprintf(crc, sizeof(crc), "%08x", static_cast<unsigned>(Crc32(bytes.data(), bytes.size())));
  CHECK(props.at("uavnav.checkpoint") == checkpoint + " (CRC-32 " + crc + ")");
  CHECK(One(Decode(read(dir + "/a.onnx")), 7).bytes == One(Decode(read(dir + "/b.onnx")), 7).bytes);

  ExportActor(checkpoint, dir + "/a.h", ExportFormat::kC, description);
  CHECK(read(dir + "/a.h") == CHeader(agent->DeterministicActor(), [&] {
          ExportDescription d = description;
          d.source = props.at("uavnav.checkpoint");
          d.metadata = {props.begin(), props.end()};
          return d;
        }()));
  ExportActor(checkpoint, dir + "/c.policy", ExportFormat::kPolicy);
  CHECK(ReadCheckpointInfo(dir + "/c.policy").policy_only);

  CHECK_THROWS_WITH(ExportActor(dir + "/none.ckpt", dir + "/x.onnx", ExportFormat::kOnnx),
                    Catch::Contains(dir + "/none.ckpt"));
  {
    std::ofstream truncated(dir + "/truncated.ckpt", std::ios::binary);
    truncated << bytes.substr(0, bytes.size() / 2);
  }
  CHECK_THROWS_AS(ExportActor(dir + "/truncated.ckpt", dir + "/x.h", ExportFormat::kC),
                  CheckpointError);
  CHECK_THROWS_WITH(ExportActor(checkpoint, dir + "/missing/x.onnx", ExportFormat::kOnnx),
                    Catch::Contains(dir + "/missing/x.onnx"));
  ExportDescription bad;
  bad.name = "no good";
  CHECK_THROWS_AS(ExportActor(checkpoint, dir + "/x.h", ExportFormat::kC, bad),
                  uavnav::core::ConfigError);
  CHECK_FALSE(fs::exists(dir + "/x.onnx"));
  CHECK_FALSE(fs::exists(dir + "/x.h"));
}

TEST_CASE("The export format names", "[policy][export]") {
  CHECK(ExportFormatNames().Parse("onnx") == ExportFormat::kOnnx);
  CHECK(ExportFormatNames().Parse("c") == ExportFormat::kC);
  CHECK(ExportFormatNames().ToString(ExportFormat::kPolicy) == "policy");
  CHECK(ExportFormatNames().Choices() == "one of policy, onnx, c");
}

}  // namespace
