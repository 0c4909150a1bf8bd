// The ONNX model of an ActorNetwork, written straight in the protobuf wire format.
//
// Why no libprotobuf: policy/ depends on Eigen only (DESIGN §1), and every find_package(uavnav)
// consumer would inherit the dependency; generating the C++ classes from onnx.proto would also
// make a Python package (python3-onnx ships the .proto) a build dependency of a C++ library.
// The model needs ten message types and two wire types, written below with the field numbers
// of onnx/onnx.proto (ONNX 1.12, the one Debian 12 ships); tests/policy/actor_export_test.cpp
// checks the encoding against the protobuf spec's examples and tests/export runs the files
// through onnx.checker and OpenCV's importer.
#include <initializer_list>
#include <string>

#include "protobuf_writer.h"
#include "uavnav/policy/actor_export.h"

namespace uavnav::policy {
namespace {

using protobuf::MessageWriter;

// onnx.proto field numbers and enum values used here.
namespace onnx {
// ModelProto
constexpr int kModelIrVersion = 1, kModelProducerName = 2, kModelDocString = 6, kModelGraph = 7,
              kModelOpsetImport = 8, kModelMetadataProps = 14;
// OperatorSetIdProto (the default domain is the empty string: left unset)
constexpr int kOpsetVersion = 2;
// StringStringEntryProto
constexpr int kEntryKey = 1, kEntryValue = 2;
// GraphProto
constexpr int kGraphNode = 1, kGraphName = 2, kGraphInitializer = 5, kGraphDocString = 10,
              kGraphInput = 11, kGraphOutput = 12;
// NodeProto
constexpr int kNodeInput = 1, kNodeOutput = 2, kNodeName = 3, kNodeOpType = 4, kNodeAttribute = 5;
// AttributeProto and its AttributeType INT
constexpr int kAttributeName = 1, kAttributeInt = 3, kAttributeType = 20;
constexpr int kAttributeTypeInt = 2;
// TensorProto and its DataType FLOAT
constexpr int kTensorDims = 1, kTensorDataType = 2, kTensorName = 8, kTensorRawData = 9;
constexpr int kDataTypeFloat = 1;
// ValueInfoProto, TypeProto, TypeProto.Tensor, TensorShapeProto, TensorShapeProto.Dimension
constexpr int kValueInfoName = 1, kValueInfoType = 2, kValueInfoDocString = 3;
constexpr int kTypeTensorType = 1;
constexpr int kTensorTypeElemType = 1, kTensorTypeShape = 2;
constexpr int kShapeDim = 1;
constexpr int kDimValue = 1, kDimParam = 2;
}  // namespace onnx

// A float tensor [rows, cols] (cols 0: a vector [rows]) in row-major order, as raw_data.
MessageWriter FloatTensor(const std::string& name, const Eigen::MatrixXf& values, bool vector) {
  MessageWriter tensor;
  tensor.Varint(onnx::kTensorDims, values.rows());
  if (!vector) tensor.Varint(onnx::kTensorDims, values.cols());
  tensor.Varint(onnx::kTensorDataType, onnx::kDataTypeFloat);
  tensor.Bytes(onnx::kTensorName, name);
  // Eigen stores column-major: the transpose's column-major order is the row-major order.
  const Eigen::MatrixXf row_major = values.transpose();
  tensor.Bytes(onnx::kTensorRawData, protobuf::LittleEndianFloats(
                                         row_major.data(), static_cast<size_t>(row_major.size())));
  return tensor;
}

// A float tensor value [batch, width], batch symbolic.
MessageWriter BatchValue(const std::string& name, int width, const std::string& doc) {
  MessageWriter batch_dim, width_dim, shape, tensor_type, type, value;
  batch_dim.Bytes(onnx::kDimParam, "batch");
  width_dim.Varint(onnx::kDimValue, width);
  shape.Message(onnx::kShapeDim, batch_dim);
  shape.Message(onnx::kShapeDim, width_dim);
  tensor_type.Varint(onnx::kTensorTypeElemType, onnx::kDataTypeFloat);
  tensor_type.Message(onnx::kTensorTypeShape, shape);
  type.Message(onnx::kTypeTensorType, tensor_type);
  value.Bytes(onnx::kValueInfoName, name);
  value.Message(onnx::kValueInfoType, type);
  value.Bytes(onnx::kValueInfoDocString, doc);
  return value;
}

MessageWriter Node(const std::string& name, const std::string& op_type,
                   std::initializer_list<std::string> inputs, const std::string& output) {
  MessageWriter node;
  for (const std::string& input : inputs) node.Bytes(onnx::kNodeInput, input);
  node.Bytes(onnx::kNodeOutput, output);
  node.Bytes(onnx::kNodeName, name);
  node.Bytes(onnx::kNodeOpType, op_type);
  return node;
}

}  // namespace

std::string OnnxModel(const ActorNetwork& actor, const ExportDescription& description) {
  description.Validate();
  actor.Validate();
  MessageWriter graph;
  std::string x = "observation";
  const int num_layers = static_cast<int>(actor.layers.size());
  for (int l = 0; l < num_layers; ++l) {
    const std::string prefix = "layer" + std::to_string(l);
    const bool last = l + 1 == num_layers;
    // y = x Wᵀ + b with W stored [out, in]: OpenCV's importer takes Gemm only with transB = 1
    // and the bias as the third input (NOTES.md).
    const std::string y = last ? "mean" : prefix + ".linear";
    MessageWriter gemm =
        Node(prefix + ".gemm", "Gemm", {x, prefix + ".weight", prefix + ".bias"}, y);
    MessageWriter trans_b;
    trans_b.Bytes(onnx::kAttributeName, "transB");
    trans_b.Varint(onnx::kAttributeInt, 1);
    trans_b.Varint(onnx::kAttributeType, onnx::kAttributeTypeInt);
    gemm.Message(onnx::kNodeAttribute, trans_b);
    graph.Message(onnx::kGraphNode, gemm);
    x = last ? "action" : prefix + ".relu";
    graph.Message(onnx::kGraphNode,
                  Node(prefix + (last ? ".tanh" : ".relu"), last ? "Tanh" : "Relu", {y}, x));
  }
  graph.Bytes(onnx::kGraphName, description.name);
  for (int l = 0; l < num_layers; ++l) {
    const std::string prefix = "layer" + std::to_string(l);
    graph.Message(onnx::kGraphInitializer,
                  FloatTensor(prefix + ".weight", actor.layers[l].weight, false));
    graph.Message(onnx::kGraphInitializer,
                  FloatTensor(prefix + ".bias", actor.layers[l].bias, true));
  }
  graph.Bytes(onnx::kGraphDocString,
              "action = tanh(mean), mean = the actor's last layer; ReLU between the layers");
  graph.Message(onnx::kGraphInput,
                BatchValue("observation", actor.observation_dim(),
                           "one observation a row, as the environment built it (no scaling here)"));
  graph.Message(onnx::kGraphOutput,
                BatchValue("action", actor.action_dim(),
                           "the deterministic action in [-1, 1], tanh of the policy mean"));

  MessageWriter model;
  model.Varint(onnx::kModelIrVersion, kOnnxIrVersion);
  model.Bytes(onnx::kModelProducerName, "uavnav");
  std::string doc = description.name + ": the deterministic policy of " + description.source;
  if (!description.notes.empty()) doc += "\n" + description.notes;
  model.Bytes(onnx::kModelDocString, doc);
  model.Message(onnx::kModelGraph, graph);
  MessageWriter opset;
  opset.Varint(onnx::kOpsetVersion, kOnnxOpsetVersion);
  model.Message(onnx::kModelOpsetImport, opset);
  for (const auto& [key, value] : description.metadata) {
    MessageWriter entry;
    entry.Bytes(onnx::kEntryKey, key);
    entry.Bytes(onnx::kEntryValue, value);
    model.Message(onnx::kModelMetadataProps, entry);
  }
  return model.bytes();
}

}  // namespace uavnav::policy
