#include "uavnav/policy/actor_export.h"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>

#include "uavnav/core/atomic_file.h"
#include "uavnav/core/config_error.h"
#include "uavnav/policy/agent.h"

namespace uavnav::policy {

const core::EnumNames<ExportFormat>& ExportFormatNames() {
  static const core::EnumNames<ExportFormat> kNames{
      {ExportFormat::kPolicy, "policy"}, {ExportFormat::kOnnx, "onnx"}, {ExportFormat::kC, "c"}};
  return kNames;
}

void ActorNetwork::Validate() const {
  if (layers.empty()) throw core::ConfigError("ActorNetwork", "layers", "must not be empty");
  for (size_t l = 0; l < layers.size(); ++l) {
    const std::string key = core::IndexKey("layers", l);
    const ActorLayer& layer = layers[l];
    if (layer.weight.rows() < 1 || layer.weight.cols() < 1) {
      throw core::ConfigError("ActorNetwork", key + ".weight", "must not be empty");
    }
    if (l > 0 && layer.weight.cols() != layers[l - 1].weight.rows()) {
      throw core::ConfigError("ActorNetwork", key + ".weight",
                              "takes " + std::to_string(layer.weight.cols()) +
                                  " inputs, the layer before gives " +
                                  std::to_string(layers[l - 1].weight.rows()));
    }
    if (layer.bias.size() != layer.weight.rows()) {
      throw core::ConfigError("ActorNetwork", key + ".bias",
                              "has " + std::to_string(layer.bias.size()) + " entries, the weight " +
                                  std::to_string(layer.weight.rows()) + " rows");
    }
    if (!layer.weight.allFinite()) {
      throw core::ConfigError("ActorNetwork", key + ".weight", "holds a value that is not finite");
    }
    if (!layer.bias.allFinite()) {
      throw core::ConfigError("ActorNetwork", key + ".bias", "holds a value that is not finite");
    }
  }
}

void ExportDescription::Validate() const {
  const bool starts_ok =
      !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
  bool rest_ok = true;
  for (const char c : name)
    rest_ok = rest_ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
  if (!starts_ok || !rest_ok) {
    throw core::ConfigError("ExportDescription", "name",
                            "must be a C identifier (a letter or '_', then letters, digits or "
                            "'_'), got '" +
                                name + "'");
  }
}

void ExportActor(const std::string& checkpoint_path, const std::string& out_path,
                 ExportFormat format, ExportDescription description) {
  if (format == ExportFormat::kPolicy) {
    ExportPolicy(checkpoint_path, out_path);
    return;
  }
  description.Validate();
  Metadata metadata;
  const std::unique_ptr<Agent> agent = LoadAgent(checkpoint_path, &metadata);
  // The file's CRC-32 identifies the weights beyond the path (LoadAgent has read it already).
  std::ifstream in(checkpoint_path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw CheckpointError(checkpoint_path + ": cannot read it again");
  char crc[16];
  std::snprintf(crc, sizeof(crc), "%08x", static_cast<unsigned>(Crc32(bytes.data(), bytes.size())));
  const std::string checkpoint = checkpoint_path + " (CRC-32 " + crc + ")";

  metadata["uavnav.algorithm"] = agent->algorithm();
  metadata["uavnav.observation_dim"] = std::to_string(agent->observation_dim());
  metadata["uavnav.action_dim"] = std::to_string(agent->action_dim());
  metadata["uavnav.update_steps"] = std::to_string(agent->update_steps());
  metadata["uavnav.checkpoint"] = checkpoint;
  for (const auto& [key, value] : description.metadata) metadata[key] = value;
  description.metadata = metadata;
  if (description.source.empty()) description.source = checkpoint;

  const ActorNetwork actor = agent->DeterministicActor();
  core::WriteFileAtomically(out_path, format == ExportFormat::kOnnx ? OnnxModel(actor, description)
                                                                    : CHeader(actor, description));
}

}  // namespace uavnav::policy
