#pragma once
/**
 * @file
 * Exported policies for other runtimes: the deterministic actor (ActorNetwork) as an ONNX model
 * or as one dependency-free C99 header, beside the library's own policy file (ExportPolicy).
 *
 * Both carry the function observation -> action of Agent::ActInto(..., deterministic = true,
 * ...) and nothing else: no observation building (the caller builds the observation the
 * environment built in training), no exploration. docs/export.md lists the graph, its opset and
 * ops, and the measured agreement with the library.
 */

#include <string>

#include "uavnav/core/enum_names.h"
#include "uavnav/policy/actor_network.h"
#include "uavnav/policy/checkpoint.h"

namespace uavnav::policy {

/** What `uavnav export --format` writes. */
enum class ExportFormat {
  kPolicy,  ///< the library's policy-only file (Agent::SavePolicy), read by LoadAgent
  kOnnx,    ///< an ONNX model (WriteOnnxModel)
  kC,       ///< a C99 header (WriteCHeader)
};

/** The format names of the command line: "policy", "onnx", "c". */
const core::EnumNames<ExportFormat>& ExportFormatNames();

/** Opset of the default ONNX domain the model imports (Gemm, Relu and Tanh as of opset 13). */
constexpr int kOnnxOpsetVersion = 13;
/** ONNX IR version written: 7, the one released with opset 13 (read by every runtime since). */
constexpr int kOnnxIrVersion = 7;

/** What an exported file says about itself besides the weights. */
struct ExportDescription {
  /**
   * The model's name: the prefix of every C identifier (`<name>_act`, `<NAME>_ACTION_DIM`) and
   * the ONNX graph name. A C identifier: a letter or '_', then letters, digits or '_'.
   */
  std::string name = "uavnav_policy";
  /** Where the weights came from, e.g. "models/navigator_sac.ckpt (CRC-32 ...)". */
  std::string source;
  /** Key-value pairs written with the model: ONNX metadata_props, lines of the C comment. */
  Metadata metadata;
  /** Free text on the inputs and outputs (observation layout, action meaning), may be multi-line.
   */
  std::string notes;

  /** @throws core::ConfigError("ExportDescription", "name", ...) when name is no C identifier. */
  void Validate() const;
};

/**
 * The ONNX model (serialised ModelProto) of `actor`: input "observation" float [batch,
 * observation_dim] (batch a symbolic dimension), output "action" float [batch, action_dim], one
 * Gemm (transB = 1: weights stored [out, in], bias the third input) per layer, Relu between
 * them, Tanh after the last. Opset kOnnxOpsetVersion, IR version kOnnxIrVersion; the
 * description goes into doc_string and metadata_props.
 * @throws core::ConfigError when the description is invalid or a weight is not finite.
 */
std::string OnnxModel(const ActorNetwork& actor, const ExportDescription& description);

/**
 * A self-contained C99 header (only <math.h>'s tanhf besides the language): the layers as
 * `static const float` arrays in row-major [out][in] order, printed with 9 significant digits
 * (exact for float), `<NAME>_OBSERVATION_DIM` and `<NAME>_ACTION_DIM`, and `static inline void
 * <name>_act(const float observation[], float action[])` evaluating the layers in float. The
 * comment above says where it came from and holds the description.
 * @throws core::ConfigError when the description is invalid or a weight is not finite.
 */
std::string CHeader(const ActorNetwork& actor, const ExportDescription& description);

/**
 * Reads the agent of `checkpoint_path` (a model, best model, resumable checkpoint or policy
 * file) and writes it to `out_path` in `format`, atomically. For kOnnx and kC the written
 * metadata is the checkpoint's, then `uavnav.algorithm`, `uavnav.observation_dim`,
 * `uavnav.action_dim`, `uavnav.update_steps` and `uavnav.checkpoint` (the path and the file's
 * CRC-32), then description.metadata (which overrides on equal keys); description.source is set
 * to the checkpoint when empty. kPolicy ignores the description (ExportPolicy).
 * @throws CheckpointError naming the file when the checkpoint is missing or corrupt;
 * @throws core::ConfigError when the description is invalid, a weight is not finite or
 *         `out_path` cannot be written.
 */
void ExportActor(const std::string& checkpoint_path, const std::string& out_path,
                 ExportFormat format, ExportDescription description = {});

}  // namespace uavnav::policy
